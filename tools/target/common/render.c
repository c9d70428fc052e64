/* render.c - the integer pipeline on a target: draws the baked scene
 * (nrm_baked_scene, from `shellrender bake`) with every method and format
 * that has a fixed-point kernel, then with the baked plan's --method auto
 * where there is one, strip by strip, in the RAM of the smallest boards
 * (16 KB on the micro:bit and the sifive_e): buffers of 11.6 KB leave
 * 4.4 KB, and the linker scripts refuse a build that leaves under 4 KB of
 * stack (the deepest run, cube-hard at 240x240 on the M0, used 3.7 KB).
 * Of the buffers, 8.8 KB are an arena for up to 512 screen vertices
 * (mixed-curvature has 435) and a strip's colour and depth: the scene's
 * vertices take what they need, and the strips as many rows as the rest
 * holds (sphere-coarse: 13 rows of 160 pixels; mixed-curvature: 5; 720
 * pixels at least, 3 rows of 240), so that every strip costs its walk over
 * the triangles once.  One line a record (run by
 * tools/target/run_render.sh):
 *   scene NAME WIDTH HEIGHT ROWS      the scene and the rows a strip
 *   calibrate - - 1000 INSTRUCTIONS   a loop of 2000 instructions
 *   frame FORMAT METHOD               a frame begins (auto: "frame auto auto")
 *   strip Y0 1 HEX                    a row of RGB565 pixels, 4 hex digits each
 *   count FORMAT METHOD VERTICES STRIPS SPANS PIXELS
 * VERTICES and STRIPS are two takes of the meter (target.h), the vertex
 * stage and every strip's drawing: the frame is their sum; the text is not
 * measured.  Built for the host too (host_runtime.c, no meter): the runner
 * checks that both print the same strips, byte for byte.  Built with
 * -DTGT_ONE_KERNEL=F,S,N (format, span kind, normalizer numbers) it draws
 * that kernel's frame alone and sends no strips: what
 * tools/target/profile.sh profiles (with -DTGT_AUTO_ONLY and no kernel's
 * numbers, the plan's frame alone).
 * Built with -DTGT_FLOAT_FRAMES (a board with an FPU, and libm's sqrtf) it
 * draws the float pipeline's frames instead (nrm/float_raster.h), format
 * f32 and every float normalizer, each frame whole (240x240 at most, as
 * tgx's harness holds it on the same board: tools/bench/tgx_race.cpp):
 * 230 KB of buffers.  A float frame's vertex take includes nrm_flr_vertices(). */
#include <stddef.h>
#include "target.h"
#include "nrm/fixed_raster.h"
#include "fixed/fixed_internal.h"
#ifdef TGT_FLOAT_FRAMES
#include "nrm/float_raster.h"
#endif

extern const nrm_fxr_scene nrm_baked_scene;
extern const nrm_fxr_plan *const nrm_baked_plan;
extern const char nrm_baked_name[];

#define MAX_WIDTH 240
#define MAX_VERTICES 512
#define TEXT_PIXELS 16 /* pixels a write: a row goes out in pieces, in a small buffer */

static int32_t span_x[MAX_WIDTH], span_y[MAX_WIDTH], span_z[MAX_WIDTH];
#ifdef TGT_FLOAT_FRAMES
#define STRIP_PIXELS (240 * 240)
static uint16_t color_buf[STRIP_PIXELS], depth_buf[STRIP_PIXELS];
static nrm_fxr_screen_vertex screen_buf[MAX_VERTICES];
static nrm_flr_vertex terms[MAX_VERTICES];
#else
/* The arena: the scene's screen vertices first, then colour and depth (4
 * bytes a pixel); it is reached only through those two types. */
#define ARENA_BYTES (MAX_VERTICES * sizeof(nrm_fxr_screen_vertex) + 720 * 2 * sizeof(uint16_t))
static uint32_t arena[ARENA_BYTES / sizeof(uint32_t)];
#endif

/* The scene's screen vertices, and its strips' rows, colour and depth. */
typedef struct buffers {
    nrm_fxr_screen_vertex *screen;
    uint16_t *color, *depth;
    int rows;
} buffers;

static buffers buffers_for(const nrm_fxr_scene *s)
{
    buffers b;
#ifdef TGT_FLOAT_FRAMES
    b.screen = screen_buf;
    b.color = color_buf;
    b.depth = depth_buf;
    b.rows = STRIP_PIXELS / s->width;
#else
    size_t used = s->vertex_count * sizeof(nrm_fxr_screen_vertex); /* a multiple of 4 */
    size_t strip_pixels = (ARENA_BYTES - used) / (2 * sizeof(uint16_t));
    b.screen = (nrm_fxr_screen_vertex *)(void *)arena;
    b.color = (uint16_t *)(void *)((char *)arena + used);
    b.depth = b.color + strip_pixels;
    b.rows = (int)(strip_pixels / (size_t)s->width);
#endif
    b.rows = b.rows < s->height ? b.rows : s->height;
    return b;
}

static void send_strip(const uint16_t *color, int y0, int rows, int width)
{
#ifdef TGT_ONE_KERNEL
    (void)color; (void)y0; (void)rows; (void)width;
    return;
#endif
    char text[16 + 4 * TEXT_PIXELS];
    for (int r = 0; r < rows; r++) {
        char *p = tgt_append(text, "strip ");
        p = tgt_append_u32(p, (uint32_t)(y0 + r));
        p = tgt_append(p, " 1 ");
        for (int x = 0; x < width; x++) {
            p = tgt_append_hex16(p, color[r * width + x]);
            if ((x + 1) % TEXT_PIXELS == 0) {
                tgt_write(text);
                p = text;
            }
        }
        tgt_append(p, "\n");
        tgt_write(text);
    }
}

/* One frame; 0 when the pipeline refused it. */
static int frame(const char *fmt, const char *name, nrm_fxr_kernel k, const nrm_fxr_plan *plan)
{
    const nrm_fxr_scene *s = &nrm_baked_scene;
    const buffers b = buffers_for(s);
    const int rows = b.rows;
    nrm_fxr_screen_vertex *screen = b.screen;
    const char *head[3] = {"frame", fmt, name};
    tgt_line(head, NULL, 3);
    nrm_fxr_strip buf = {b.color, b.depth, span_x, span_y, span_z, NULL, NULL};
    if (nrm_fxr_plan_kernel(plan, &k)) /* a plan of one method, settled by bake: that method, seen once */
        plan = NULL;
    nrm_fxr_stats st = {0, 0, 0, {{0}}, {{0}}, 0};
    tgt_meter_start();
    nrm_status r = nrm_fxr_transform(s, screen);
#ifdef TGT_FLOAT_FRAMES
    if (r == NRM_OK)
        r = nrm_flr_vertices(s, screen, terms);
#endif
    tgt_meter_stop();
    uint32_t vertices = tgt_meter_take();
    if (r != NRM_OK)
        return 0;
    for (int y0 = 0; y0 < s->height; y0 += rows) {
        tgt_meter_start();
#ifdef TGT_FLOAT_FRAMES
        (void)plan;
        r = nrm_flr_draw_strip(s, screen, terms, (nrm_normalizer)k.norm, y0, rows, &buf, &st);
#else
        r = nrm_fxr_draw_strip(s, screen, k, plan, y0, rows, &buf, &st);
#endif
        tgt_meter_stop();
        if (r != NRM_OK)
            return 0;
        send_strip(b.color, y0, s->height - y0 < rows ? s->height - y0 : rows, s->width);
    }
    const char *w[7] = {"count", fmt, name, NULL, NULL, NULL, NULL};
    uint32_t n[7] = {0, 0, 0, vertices, tgt_meter_take(), st.spans, st.pixels};
    tgt_line(w, n, 7);
    return 1;
}

int main(void)
{
    const nrm_fxr_scene *s = &nrm_baked_scene;
    if (s->width > MAX_WIDTH || s->vertex_count > MAX_VERTICES) {
        tgt_write("error: the baked scene is larger than this firmware's buffers (240 wide, 512 vertices)\n");
        return 1;
    }
    const char *sw[5] = {"scene", nrm_baked_name, NULL, NULL, NULL};
    uint32_t sn[5] = {0, 0, (uint32_t)s->width, (uint32_t)s->height, (uint32_t)buffers_for(s).rows};
    tgt_line(sw, sn, 5);
    tgt_meter_init();
    const char *cal[5] = {"calibrate", "-", "-", NULL, NULL};
    uint32_t cn[5] = {0, 0, 0, 1000, tgt_calibrate()};
    tgt_line(cal, cn, 5);
#ifdef TGT_FLOAT_FRAMES
    for (int nz = 0; nz < NRM_NORMALIZER_COUNT; nz++) {
        nrm_method m = {NRM_SPAN_NLERP, (nrm_normalizer)nz};
#ifdef TGT_ONE_KERNEL
        static const int one[3] = {TGT_ONE_KERNEL};
        if (one[0] != NRM_FORMAT_F32 || nz != one[2])
            continue;
#endif
        if (!frame("f32", nrm_method_name(m), (nrm_fxr_kernel){NRM_FORMAT_F32, NRM_SPAN_NLERP, (uint8_t)nz}, NULL))
            return 1;
    }
#else
    for (int f = NRM_FORMAT_Q2_13; f <= NRM_FORMAT_Q16_16; f++)
        for (int sp = 0; sp < NRM_SPAN_KIND_COUNT; sp++)
            for (int nz = 0; nz < (sp == NRM_SPAN_NLERP ? NRM_NORMALIZER_COUNT : 1); nz++) {
                nrm_method m = {(nrm_span_kind)sp, (nrm_normalizer)nz};
#ifdef TGT_ONE_KERNEL
                static const int one[3] = {TGT_ONE_KERNEL};
                if (f != one[0] || sp != one[1] || nz != one[2])
                    continue;
#endif
                if (!nrm_fx_has_kernel_(m) || (m.span == NRM_SPAN_NLERP && m.norm == NRM_ROBUST))
                    continue; /* robust is classical in fixed point (nrm/fixed.h) */
                nrm_fxr_kernel k = {(uint8_t)f, (uint8_t)sp, (uint8_t)nz};
                if (!frame(nrm_format_name((nrm_format)f), nrm_method_name(m), k, NULL))
                    return 1;
            }
#if !defined(TGT_ONE_KERNEL) || defined(TGT_AUTO_ONLY)
    if (nrm_baked_plan && !frame("auto", "auto", (nrm_fxr_kernel){0, 0, 0}, nrm_baked_plan))
        return 1;
#endif
#endif
    const char *stw[5] = {"stack", "-", "-", NULL, NULL};
    uint32_t stn[5] = {0, 0, 0, 0, 0};
    tgt_stack(&stn[3], &stn[4]); /* how deep the frames' stack went, and its room: run_render.sh checks */
    tgt_line(stw, stn, 5);
    tgt_write("done\n");
    return 0;
}
