/* view_window.h - the viewer's window (GLFW): one sRGB8 image drawn as a
 * texture on a window-filling quad, input events, the title, and reading the
 * shown pixels back.  GLFW is loaded at run time, by the first
 * view_window_open().  Its GL functions come from glfwGetProcAddress(), so
 * that they go to the window's context and never to OSMesa's, which the
 * reference renderer links under the same names. */
#ifndef SHELLRENDER_VIEW_WINDOW_H
#define SHELLRENDER_VIEW_WINDOW_H

#include <stddef.h>
#include <stdint.h>

typedef struct view_window view_window;

/* What happened since the last view_window_poll(). */
typedef struct view_input {
    int keys[32];    /* GLFW key codes pressed, in order */
    int nkeys;
    double drag_x, drag_y; /* cursor motion with the left button held, pixels */
    double scroll;   /* wheel steps, positive away from the user */
    int close;       /* the window was asked to close */
} view_input;

/* A w x h window titled title; NULL with a one-line reason in err (no GLFW,
 * no display, no GLX, no GL 2.1). */
view_window *view_window_open(int w, int h, const char *title, char *err, size_t errlen);
void view_window_close(view_window *v);
void view_window_title(view_window *v, const char *title);
/* Draw a w x h RGB8 image, top row first, 1:1 and present it. */
void view_window_show(view_window *v, const uint8_t *rgb, int w, int h);
/* The pixels shown last, top row first, RGB8 into out (w*h*3 bytes); 0 if
 * the window's framebuffer is not w x h (a scaled display). */
int view_window_read(view_window *v, uint8_t *out, int w, int h);
/* Events since the last call (wait > 0: block until one comes). */
void view_window_poll(view_window *v, int wait, view_input *in);

#endif
