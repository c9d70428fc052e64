/* view_window.c - the viewer's GLFW window; see view_window.h.  A legacy
 * (GL 2.1) context: one texture and a textured quad, nothing else.
 * libglfw.so.3 is loaded when the first window opens, so that no other
 * command loads it, or the X libraries behind it. */
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gl_dlsym.h"
#include "view/view_window.h"

/* The GLFW functions used, as glfw.Name. */
#define GLFW_FUNCTIONS(X) X(Init) X(Terminate) X(SetErrorCallback) X(WindowHint) X(CreateWindow) X(DestroyWindow) \
    X(MakeContextCurrent) X(GetProcAddress) X(SwapInterval) X(SwapBuffers) X(SetWindowUserPointer) \
    X(GetWindowUserPointer) X(SetKeyCallback) X(SetMouseButtonCallback) X(SetCursorPosCallback) X(SetScrollCallback) \
    X(GetCursorPos) X(SetWindowTitle) X(GetFramebufferSize) X(WaitEventsTimeout) X(PollEvents) X(WindowShouldClose)
static struct glfw_lib {
#define FIELD_(name) __typeof__(&glfw##name) name;
    GLFW_FUNCTIONS(FIELD_)
#undef FIELD_
} glfw;

/* Load libglfw.so.3 once (never unloaded); 0 with the reason in err. */
static int load_glfw(char *err, size_t errlen)
{
    if (glfw.Init)
        return 1;
    void *h = gl_dlopen("libglfw.so.3", "GLFW", "", err, errlen);
    if (!h)
        return 0;
    struct glfw_lib l;
    int all = 1;
#define LOAD_(name) all &= (l.name = (__typeof__(l.name))gl_dlsym(h, "glfw" #name)) != NULL;
    GLFW_FUNCTIONS(LOAD_)
#undef LOAD_
    if (!all) {
        snprintf(err, errlen, "libglfw.so.3 lacks a GLFW 3.3 function");
        return 0;
    }
    glfw = l;
    return 1;
}

/* The GL entry points used, fetched from the window's context. */
typedef struct gl_api {
    void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
    void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
    void (*Clear)(GLbitfield);
    void (*GenTextures)(GLsizei, GLuint *);
    void (*DeleteTextures)(GLsizei, const GLuint *);
    void (*BindTexture)(GLenum, GLuint);
    void (*TexParameteri)(GLenum, GLenum, GLint);
    void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void *);
    void (*PixelStorei)(GLenum, GLint);
    void (*Enable)(GLenum);
    void (*Begin)(GLenum);
    void (*End)(void);
    void (*TexCoord2f)(GLfloat, GLfloat);
    void (*Vertex2f)(GLfloat, GLfloat);
    void (*ReadBuffer)(GLenum);
    void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *);
    void (*Finish)(void);
} gl_api;

struct view_window {
    GLFWwindow *win;
    gl_api gl;
    GLuint tex;
    view_input pending;
    double last_x, last_y;
    int dragging;
};

static char glfw_error[256];
static void on_glfw_error(int code, const char *text)
{
    (void)code;
    snprintf(glfw_error, sizeof glfw_error, "%s", text);
}

static int load_api(gl_api *g)
{
#define GET_(name) (g->name = (__typeof__(g->name))glfw.GetProcAddress("gl" #name)) != NULL
    return GET_(Viewport) && GET_(ClearColor) && GET_(Clear) && GET_(GenTextures) && GET_(DeleteTextures) &&
           GET_(BindTexture) && GET_(TexParameteri) && GET_(TexImage2D) && GET_(PixelStorei) && GET_(Enable) &&
           GET_(Begin) && GET_(End) && GET_(TexCoord2f) && GET_(Vertex2f) && GET_(ReadBuffer) && GET_(ReadPixels) &&
           GET_(Finish);
#undef GET_
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)scancode; (void)mods;
    view_window *v = glfw.GetWindowUserPointer(w);
    if (action == GLFW_PRESS && v->pending.nkeys < (int)(sizeof v->pending.keys / sizeof v->pending.keys[0]))
        v->pending.keys[v->pending.nkeys++] = key;
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    (void)mods;
    view_window *v = glfw.GetWindowUserPointer(w);
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        v->dragging = action == GLFW_PRESS;
        glfw.GetCursorPos(w, &v->last_x, &v->last_y);
    }
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    view_window *v = glfw.GetWindowUserPointer(w);
    if (v->dragging) {
        v->pending.drag_x += x - v->last_x;
        v->pending.drag_y += y - v->last_y;
    }
    v->last_x = x;
    v->last_y = y;
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    (void)dx;
    view_window *v = glfw.GetWindowUserPointer(w);
    v->pending.scroll += dy;
}

view_window *view_window_open(int w, int h, const char *title, char *err, size_t errlen)
{
    if (!load_glfw(err, errlen))
        return NULL;
    glfw.SetErrorCallback(on_glfw_error);
    glfw_error[0] = '\0';
    if (!glfw.Init()) {
        snprintf(err, errlen, "no display: %s", glfw_error[0] ? glfw_error : "GLFW could not start");
        return NULL;
    }
    view_window *v = calloc(1, sizeof *v);
    if (!v) {
        glfw.Terminate();
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    glfw.WindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfw.WindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfw.WindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    v->win = glfw.CreateWindow(w, h, title, NULL, NULL);
    if (!v->win) {
        snprintf(err, errlen, "no window with a GL 2.1 context: %s", glfw_error[0] ? glfw_error : "unknown reason");
        free(v);
        glfw.Terminate();
        return NULL;
    }
    glfw.MakeContextCurrent(v->win);
    if (!load_api(&v->gl)) {
        snprintf(err, errlen, "the window's GL lacks a GL 1.1 function");
        view_window_close(v);
        return NULL;
    }
    glfw.SwapInterval(0);
    glfw.SetWindowUserPointer(v->win, v);
    glfw.SetKeyCallback(v->win, on_key);
    glfw.SetMouseButtonCallback(v->win, on_button);
    glfw.SetCursorPosCallback(v->win, on_cursor);
    glfw.SetScrollCallback(v->win, on_scroll);
    v->gl.GenTextures(1, &v->tex);
    v->gl.BindTexture(GL_TEXTURE_2D, v->tex);
    v->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    v->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    v->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    v->gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    v->gl.Enable(GL_TEXTURE_2D);
    glfw.MakeContextCurrent(NULL);
    return v;
}

void view_window_close(view_window *v)
{
    if (!v)
        return;
    if (v->tex) {
        glfw.MakeContextCurrent(v->win);
        v->gl.DeleteTextures(1, &v->tex);
        glfw.MakeContextCurrent(NULL);
    }
    glfw.DestroyWindow(v->win);
    free(v);
    glfw.Terminate();
}

void view_window_title(view_window *v, const char *title) { glfw.SetWindowTitle(v->win, title); }

/* The texture on a window-filling quad, into the back buffer. */
static void draw(view_window *v)
{
    int fw, fh;
    glfw.GetFramebufferSize(v->win, &fw, &fh);
    v->gl.Viewport(0, 0, fw, fh);
    v->gl.ClearColor(0, 0, 0, 1);
    v->gl.Clear(GL_COLOR_BUFFER_BIT);
    v->gl.BindTexture(GL_TEXTURE_2D, v->tex);
    /* row 0 of the image (the top) at t = 0, drawn at the top of the window */
    v->gl.Begin(GL_QUADS);
    v->gl.TexCoord2f(0, 1); v->gl.Vertex2f(-1, -1);
    v->gl.TexCoord2f(1, 1); v->gl.Vertex2f(1, -1);
    v->gl.TexCoord2f(1, 0); v->gl.Vertex2f(1, 1);
    v->gl.TexCoord2f(0, 0); v->gl.Vertex2f(-1, 1);
    v->gl.End();
    v->gl.Finish();
}

void view_window_show(view_window *v, const uint8_t *rgb, int w, int h)
{
    glfw.MakeContextCurrent(v->win);
    v->gl.BindTexture(GL_TEXTURE_2D, v->tex);
    v->gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    v->gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    draw(v);
    glfw.SwapBuffers(v->win);
    glfw.MakeContextCurrent(NULL); /* see gl_context_release() in glref/gl_context.h */
}

int view_window_read(view_window *v, uint8_t *out, int w, int h)
{
    int fw, fh;
    glfw.MakeContextCurrent(v->win);
    glfw.GetFramebufferSize(v->win, &fw, &fh);
    uint8_t *up = fw == w && fh == h ? malloc((size_t)w * (size_t)h * 3) : NULL;
    if (!up) {
        glfw.MakeContextCurrent(NULL);
        return 0;
    }
    draw(v); /* the last image again, read from the back buffer before any swap */
    v->gl.ReadBuffer(GL_BACK);
    v->gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    v->gl.ReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, up);
    for (int y = 0; y < h; y++) /* GL's rows are bottom-up */
        memcpy(out + (size_t)y * (size_t)w * 3, up + (size_t)(h - 1 - y) * (size_t)w * 3, (size_t)w * 3);
    free(up);
    glfw.MakeContextCurrent(NULL);
    return 1;
}

void view_window_poll(view_window *v, int wait, view_input *in)
{
    if (wait)
        glfw.WaitEventsTimeout(0.5);
    else
        glfw.PollEvents();
    *in = v->pending;
    in->close = glfw.WindowShouldClose(v->win);
    memset(&v->pending, 0, sizeof v->pending);
}
