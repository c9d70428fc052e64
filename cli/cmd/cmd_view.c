/* cmd_view.c - `shellrender view [SCENE] [--method NAME|auto] [--format F]
 * [--size WxH] [--tolerance T] [--threads N] [--frames N --screenshot FILE.png]
 * [--reference] [--split] [--heatmap levels|degrees]`: the software
 * rasterizer's image in a GLFW window, beside the OpenGL reference.
 *
 * Keys: M / N next / previous method, F next format, R reference, S split,
 * H heatmap (off, levels, degrees), P screenshot, C reset the camera, Q or
 * Esc quit; drag to orbit, wheel to zoom.  Before any interaction the camera
 * and size are those of `shellrender render` of the same scene. */
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"
#include "io/image_io.h"
#include "nrm/auto.h"
#include "nrm/color.h"
#include "nrm/mat4.h"
#include "nrm/raster.h"
#include "io/output_file.h"
#include "input/scene_source.h"
#include "view/view_compose.h"
#include "view/view_window.h"
#include "glref.h"
#include "opts/cli_opts.h"
#include "opts/render_request.h"
#include "timing.h"

#define MAX_FRAMES 100000

enum { OPT_FRAMES = 0x200, OPT_SCREENSHOT, OPT_REFERENCE, OPT_SPLIT, OPT_HEATMAP, OPT_GL };

static const cli_opt opts[] = {
    REQ_OPT_METHOD,
    REQ_OPT_FORMAT,
    REQ_OPT_TOLERANCE,
    REQ_OPT_SIZE,
    REQ_OPT_THREADS,
    {OPT_FRAMES, 0, "frames", CLI_ARG, "N", "render N frames, save the last to --screenshot and exit", NULL, NULL},
    {OPT_SCREENSHOT, 0, "screenshot", CLI_ARG, "FILE", "with --frames, the PNG to save", NULL, NULL},
    {OPT_REFERENCE, 0, "reference", CLI_NOARG, NULL, "start on the OpenGL reference", NULL, NULL},
    {OPT_SPLIT, 0, "split", CLI_NOARG, NULL, "start split: software left, OpenGL right", NULL, NULL},
    {OPT_HEATMAP, 0, "heatmap", CLI_ARG, "H", "start on the error heatmap: levels or degrees", NULL, NULL},
    {OPT_GL, 0, "gl", CLI_ARG, "BACKEND", "OpenGL: osmesa, or egl (EGL's surfaceless platform)", "osmesa", NULL},
    CLI_OPT_ALLOW_OUTSIDE,
    CLI_OPT_END};

const cli_command cli_cmd_view = {
    "view", "[SCENE]", "Show SCENE in a window, the software rasterizer beside the OpenGL reference.",
    "The camera and size are those of 'shellrender render' of the same scene.  Keys: M/N next/previous\n"
    "method, F format, R OpenGL reference, S split screen, H heatmap (levels, degrees, off), P\n"
    "screenshot, C reset camera, Q quit; drag to orbit, wheel to zoom.  Needs a display (X11; Xvfb will\n"
    "do); without one, use 'shellrender render'.  llvmpipe's threads (LP_NUM_THREADS) are --threads.\n",
    opts, CLI_EXITS_SCENE | CLI_EXITS_SERVICE, 0};

/* One entry of the method cycle: a method in a format, or auto. */
typedef struct choice { nrm_kernel k; int is_auto; } choice;

typedef struct camera_state {
    float view0[16];        /* the scene's camera, as `render` uses it */
    nrm_vec3 eye0, target, up;
    double yaw, pitch, zoom; /* 0, 0, 1: the scene's own camera */
} camera_state;

typedef struct view_state {
    nrm_scene *s;
    choice *choices;
    size_t nchoices, cur;
    nrm_auto_plan *plan;
    const char *tolerance, *scene_name;
    nrm_raster_options ro;
    nrm_framebuffer *fb;
    glref *g;
    glref_backend gl;        /* --gl */
    int w, h, show_ref, split;
    view_heat heat;
    uint8_t *soft, *ref, *out;
    float *ref_n;
    double ms, classical_ms, max_lv, max_deg;
    char title[512];
    int have_ref;
    camera_state cam;
} view_state;

static void camera_init(camera_state *c, const nrm_scene *s)
{
    float inv[16];
    memcpy(c->view0, s->camera.view, sizeof c->view0);
    nrm_mat4_invert(inv, s->camera.view);
    c->eye0 = nrm_mat4_point(inv, nrm_v3(0, 0, 0));
    c->up = nrm_mat4_dir(inv, nrm_v3(0, 1, 0));
    nrm_vec3 lo, hi;
    nrm_scene_bounds(s, &lo, &hi);
    c->target = nrm_v3_scale(nrm_v3_add(lo, hi), 0.5f);
    c->yaw = c->pitch = 0;
    c->zoom = 1;
}

/* Rodrigues: v rotated by angle a about unit axis k. */
static nrm_vec3 rotate(nrm_vec3 v, nrm_vec3 k, double a)
{
    double c = cos(a), s = sin(a), d = (double)k.x * v.x + (double)k.y * v.y + (double)k.z * v.z;
    nrm_vec3 kv = {k.y * v.z - k.z * v.y, k.z * v.x - k.x * v.z, k.x * v.y - k.y * v.x};
    return nrm_v3((float)(v.x * c + kv.x * s + k.x * d * (1 - c)), (float)(v.y * c + kv.y * s + k.y * d * (1 - c)),
                  (float)(v.z * c + kv.z * s + k.z * d * (1 - c)));
}

static void camera_apply(const camera_state *c, nrm_scene *s)
{
    if (c->yaw == 0 && c->pitch == 0 && c->zoom == 1) {
        memcpy(s->camera.view, c->view0, sizeof c->view0);
        return;
    }
    nrm_vec3 off = nrm_v3_sub(c->eye0, c->target);
    nrm_vec3 up = nrm_normalize_robust(c->up);
    off = rotate(off, up, c->yaw);
    nrm_vec3 right = nrm_normalize_robust(nrm_v3(up.y * off.z - up.z * off.y, up.z * off.x - up.x * off.z,
                                                 up.x * off.y - up.y * off.x));
    off = rotate(off, right, c->pitch);
    nrm_vec3 eye = nrm_v3_add(c->target, nrm_v3_scale(off, (float)c->zoom));
    if (!nrm_mat4_look_at(s->camera.view, eye, c->target, up))
        memcpy(s->camera.view, c->view0, sizeof c->view0);
}

#define VIEW_TIMED_FRAMES 3 /* the title's times: medians of this many frames, after a warm-up */

static int frame_software(view_state *v, const choice *ch, double *ms)
{
    nrm_raster_options ro = v->ro;
    ro.kernel = ch->k;
    ro.plan = ch->is_auto ? v->plan : NULL;
    nrm_render_stats st;
    nrm_framebuffer_clear(v->fb);
    double t0 = cli_now_ms();
    nrm_status r = nrm_render(v->s, &ro, v->fb, &st);
    *ms = cli_now_ms() - t0;
    if (r != NRM_OK)
        return cli_fail(r == NRM_E_NOMEM ? EXIT_INTERNAL : EXIT_DATA, "view", "%s", nrm_strerror(r));
    return 0;
}

static void to_srgb8(const float *c, size_t n, uint8_t *out)
{
    for (size_t i = 0; i < 3 * n; i++)
        out[i] = nrm_srgb8(c[i]);
}

/* The reference and classical's time, again after the camera moved. */
static int frame_reference(view_state *v)
{
    size_t n = (size_t)v->w * (size_t)v->h;
    choice classical = {{{NRM_SPAN_NLERP, NRM_CLASSICAL}, NRM_FORMAT_F32}, 0};
    double t[VIEW_TIMED_FRAMES];
    int rc = frame_software(v, &classical, &t[0]); /* the first frame warms caches and threads */
    for (int k = 0; k < VIEW_TIMED_FRAMES && !rc; k++)
        rc = frame_software(v, &classical, &t[k]);
    v->classical_ms = cli_median(t, VIEW_TIMED_FRAMES);
    if (rc || !v->g)
        return rc;
    double ms;
    glref_camera_changed(v->g);
    float *rgb = malloc(3 * n * sizeof *rgb);
    if (!rgb)
        return cli_fail(EXIT_INTERNAL, "view", "out of memory");
    v->have_ref = glref_draw(v->g, NRM_MODEL_NLERP, v->ro.perspective, &ms) == NRM_OK;
    if (v->have_ref) {
        glref_read(v->g, rgb, v->ref_n);
        to_srgb8(rgb, n, v->ref);
    }
    glref_release(v->g);
    free(rgb);
    return 0;
}

static void choice_name(const view_state *v, const choice *c, char *buf, size_t len)
{
    if (c->is_auto)
        snprintf(buf, len, "auto %s", v->tolerance);
    else
        snprintf(buf, len, "%s %s", nrm_method_name(c->k.method), nrm_format_name(c->k.format));
}

static int frame(view_state *v, view_window *win, int camera_moved)
{
    size_t n = (size_t)v->w * (size_t)v->h;
    int rc;
    if (camera_moved && (rc = frame_reference(v)))
        return rc;
    double t[VIEW_TIMED_FRAMES];
    for (int k = 0; k < VIEW_TIMED_FRAMES; k++) /* the last one is shown */
        if ((rc = frame_software(v, &v->choices[v->cur], &t[k])))
            return rc;
    v->ms = cli_median(t, VIEW_TIMED_FRAMES);
    to_srgb8(nrm_framebuffer_color(v->fb), n, v->soft);
    view_frame f = {v->w, v->h, v->soft, v->have_ref ? v->ref : NULL, nrm_framebuffer_normals(v->fb),
                    v->have_ref ? v->ref_n : NULL};
    view_errors(&f, &v->max_lv, &v->max_deg);
    view_compose(&f, v->show_ref, v->split, v->heat, v->out);
    view_window_show(win, v->out, v->w, v->h);
    char name[96], title[512];
    choice_name(v, &v->choices[v->cur], name, sizeof name);
    static const char *const heat_names[VIEW_HEAT_COUNT] = {"", " | heatmap 0-4 lv", " | heatmap 0-0.5 deg"};
    if (v->have_ref)
        snprintf(title, sizeof title, "shellrender view: %s | %s | %.2f ms (%.2fx classical) | max %g lv, %.3g deg vs GL%s%s%s",
                 v->scene_name, name, v->ms, v->ms / v->classical_ms, v->max_lv, v->max_deg,
                 v->show_ref ? " | showing GL" : "", v->split ? " | split: GL right" : "", heat_names[v->heat]);
    else
        snprintf(title, sizeof title, "shellrender view: %s | %s | %.2f ms (%.2fx classical) | no GL reference",
                 v->scene_name, name, v->ms, v->ms / v->classical_ms);
    view_window_title(win, title);
    snprintf(v->title, sizeof v->title, "%s", title);
    return 0;
}

static int save_screenshot(view_state *v, view_window *win, const char *path)
{
    uint8_t *px = malloc((size_t)v->w * (size_t)v->h * 3);
    if (!px)
        return cli_fail(EXIT_INTERNAL, "view", "out of memory");
    if (!view_window_read(win, px, v->w, v->h)) /* a scaled window: the image itself */
        memcpy(px, v->out, (size_t)v->w * (size_t)v->h * 3);
    image_rgb8 im = {v->w, v->h, px};
    int rc = output_commit_now("view", path, image_write_png, &im);
    free(px);
    return rc;
}

/* Apply one key; 1 if the picture must be drawn again, 2 if the camera moved too, -1 to quit. */
static int key(view_state *v, view_window *win, int k, int *shots)
{
    size_t n = v->nchoices;
    switch (k) {
    case GLFW_KEY_Q: case GLFW_KEY_ESCAPE: return -1;
    case GLFW_KEY_M: v->cur = (v->cur + 1) % n; return 1;
    case GLFW_KEY_N: v->cur = (v->cur + n - 1) % n; return 1;
    case GLFW_KEY_F: /* the next entry with the same method in another format */
        for (size_t j = 1; j < n; j++) {
            const choice *c = &v->choices[(v->cur + j) % n], *me = &v->choices[v->cur];
            if (!c->is_auto && !me->is_auto && c->k.method.span == me->k.method.span && c->k.method.norm == me->k.method.norm) {
                v->cur = (v->cur + j) % n;
                return 1;
            }
        }
        return 0;
    case GLFW_KEY_R: v->show_ref = !v->show_ref; return 1;
    case GLFW_KEY_S: v->split = !v->split; return 1;
    case GLFW_KEY_H: v->heat = (view_heat)((v->heat + 1) % VIEW_HEAT_COUNT); return 1;
    case GLFW_KEY_C: camera_init(&v->cam, v->s); camera_apply(&v->cam, v->s); return 2;
    case GLFW_KEY_P: {
        char path[64];
        snprintf(path, sizeof path, "view-%03d.png", ++*shots);
        if (save_screenshot(v, win, path) == 0)
            fprintf(stderr, "shellrender view: saved %s\n", path);
        return 0;
    }
    default: return 0;
    }
}

static int make_choices(view_state *v, const choice *first)
{
    size_t cap = 1 + NRM_FORMAT_COUNT * nrm_method_count();
    v->choices = malloc(cap * sizeof *v->choices);
    if (!v->choices)
        return cli_fail(EXIT_INTERNAL, "view", "out of memory");
    v->nchoices = 0;
    v->choices[v->nchoices++] = *first;
    for (size_t i = 0; i < nrm_method_count(); i++)
        for (int f = 0; f < NRM_FORMAT_COUNT; f++) {
            choice c = {{nrm_method_at(i)->method, (nrm_format)f}, 0};
            if (nrm_format_supports(c.k.format, c.k.method) &&
                (first->is_auto || c.k.format != first->k.format || c.k.method.span != first->k.method.span ||
                 c.k.method.norm != first->k.method.norm))
                v->choices[v->nchoices++] = c;
        }
    return 0;
}

static int run(view_state *v, size_t frames, const char *screenshot)
{
    char err[320];
    view_window *win = view_window_open(v->w, v->h, "shellrender view", err, sizeof err);
    if (!win)
        return cli_fail(EXIT_UNAVAILABLE, "view", "%s; 'shellrender render' writes the same image to a file without one",
                        err);
    /* the reference after the window: without a display nothing else starts */
    glref_config gc = {v->gl, v->ro.threads}; /* llvmpipe's threads as the software's */
    v->g = glref_create(&gc, v->w, v->h, err, sizeof err);
    if (v->g && glref_load(v->g, v->s) != NRM_OK) {
        glref_destroy(v->g);
        v->g = NULL;
    }
    if (v->g)
        glref_release(v->g);
    cli_notes_flush(); /* the window is up: the scene's notes now, not when it closes */
    int rc = frame(v, win, 1), shots = 0;
    for (size_t done = 1; !rc && (frames == 0 || done < frames); done++) {
        view_input in;
        view_window_poll(win, frames == 0, &in);
        int redraw = frames > 0, moved = 0;
        for (int i = 0; i < in.nkeys && redraw >= 0; i++) {
            int r = key(v, win, in.keys[i], &shots);
            if (r < 0) redraw = -1;
            else if (r) { redraw = 1; moved |= r == 2; }
        }
        if (redraw < 0 || in.close)
            break;
        if (in.drag_x != 0 || in.drag_y != 0 || in.scroll != 0) {
            v->cam.yaw -= in.drag_x * 0.01;
            v->cam.pitch = fmax(-1.5, fmin(1.5, v->cam.pitch - in.drag_y * 0.01));
            v->cam.zoom = fmax(0.05, fmin(20, v->cam.zoom * pow(0.9, in.scroll)));
            camera_apply(&v->cam, v->s);
            redraw = moved = 1;
        }
        if (redraw)
            rc = frame(v, win, moved);
    }
    if (!rc && screenshot)
        rc = save_screenshot(v, win, screenshot);
    if (!rc && screenshot) /* headless runs report what the title showed */
        printf("%s -> %s\n", v->title + strlen("shellrender view: "), screenshot);
    view_window_close(win);
    return rc;
}

int cmd_view(int argc, char **argv)
{
    view_state v = {0};
    render_request req;
    size_t frames = 0;
    const char *screenshot = NULL, *arg;
    cli_parser p;
    int c, rc;
    render_request_init(&req);
    cli_parse_begin(&p, &cli_cmd_view, argc, argv);
    while ((c = cli_next(&p, &arg)) > 0) {
        if ((rc = render_request_option("view", &req, c, arg)) >= 0) {
            if (rc) return rc;
            continue;
        }
        switch (c) {
        case OPT_FRAMES: if ((rc = cli_parse_size("view", "--frames", arg, 1, MAX_FRAMES, &frames))) return rc; break;
        case OPT_SCREENSHOT: screenshot = arg; break;
        case OPT_GL: if ((rc = cli_parse_gl("view", arg, &v.gl))) return rc; break;
        case OPT_REFERENCE: v.show_ref = 1; break;
        case OPT_SPLIT: v.split = 1; break;
        case OPT_HEATMAP:
            if (strcmp(arg, "levels") == 0) v.heat = VIEW_HEAT_LEVELS;
            else if (strcmp(arg, "degrees") == 0) v.heat = VIEW_HEAT_DEGREES;
            else return cli_fail(EXIT_USAGE, "view", "bad --heatmap '%s': expected levels or degrees", arg);
            break;
        }
    }
    if (c < 0)
        return p.rc;
    if ((rc = cli_operands(&p, 0, 1)))
        return rc;
    const char *scene = p.nops ? p.ops[0] : NULL;
    if ((rc = render_request_check("view", &req)))
        return rc;
    if (screenshot && !cli_ends_with(screenshot, ".png"))
        return cli_fail(EXIT_USAGE, "view", "bad --screenshot '%s': the name must end in .png", screenshot);
    if ((screenshot != NULL) != (frames > 0))
        return cli_fail(EXIT_USAGE, "view", "--frames N and --screenshot FILE go together");
    if (cli_args_only)
        return 0;
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    v.scene_name = scene ? scene : "default";
    if ((rc = scene_open("view", scene, &no, &v.s)))
        return rc;
    double tol, length_weight;
    v.w = req.w;
    v.h = req.h;
    v.tolerance = req.tolerance;
    size_t n = (size_t)v.w * (size_t)v.h;
    if ((rc = render_request_options("view", &req, v.s, &v.ro, &v.plan, &tol, &length_weight)))
        goto done;
    choice first = {req.kernel, req.is_auto};
    if ((rc = make_choices(&v, &first)))
        goto done;
    v.fb = nrm_framebuffer_create(v.w, v.h);
    v.soft = malloc(3 * n);
    v.ref = malloc(3 * n);
    v.out = malloc(3 * n);
    v.ref_n = malloc(3 * n * sizeof *v.ref_n);
    if (!v.fb || !v.soft || !v.ref || !v.out || !v.ref_n) {
        rc = cli_fail(EXIT_INTERNAL, "view", "out of memory for a %dx%d view", v.w, v.h);
        goto done;
    }
    camera_init(&v.cam, v.s);
    rc = run(&v, frames, screenshot);
done:
    glref_destroy(v.g); /* after the window is gone: the reference's context current again */
    nrm_framebuffer_destroy(v.fb);
    free(v.soft); free(v.ref); free(v.out); free(v.ref_n); free(v.choices);
    nrm_auto_plan_destroy(v.plan);
    nrm_scene_destroy(v.s);
    return rc;
}
