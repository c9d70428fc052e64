/* pixel_floor.c - each frame's time a shaded pixel against the pixel floor
 * (pixel_floor.h), side by side in interleaved rounds (issue 38).
 *
 *   build/rel/tools/pixel_floor [--rounds N] [--size WxH[,WxH...]] [SCENE...]
 *
 * For each scene (default sphere-16k torus big-triangles sphere-fine) and
 * size (default 640x480,1024x1024): the frame is nrm_render's classical
 * frame on one thread into sRGB8 and depth, its clear included (bench
 * --frames' srgb8 frame); its ns a shaded pixel are its time over
 * nrm_render_stats.pixels_shaded.  The floor shades 4096 of the frame's
 * covered pixels, taken evenly across it (its mix of lit, highlighted and
 * dark pixels), over and over until it has shaded as many pixels as the
 * frame: the inputs stay in cache, so the floor is the arithmetic, not the
 * memory.  Each round times the frame and then each path (the portable
 * twin on an eighth of the pixels); a figure is the median of the rounds.
 * The last column checks the floor's work: each path's colours on every
 * covered pixel (best path first) equal to the frame's, and the largest
 * difference in levels (P comes back from the depth buffer, and 1/sqrt from
 * an estimate: a level's difference is rounding).  A benchmark: nothing
 * passes or fails. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "input/scene_source.h"
#include "bench/pixel_floor_frame.h"
#include "timing.h"

#define SAMPLE 4096
#define MAX_ROUNDS 101

/* The sample: SAMPLE pixels (fewer in a small frame, a multiple of 16) evenly from f's. */
static int sample_of(const floor_frame *f, float *a[7], floor_pixels *out)
{
    size_t n = f->covered < SAMPLE ? f->covered / 16 * 16 : SAMPLE;
    if (!n)
        return 0;
    for (int k = 0; k < 7; k++)
        for (size_t i = 0; i < n; i++)
            a[k][i] = f->a[k][i * f->covered / n];
    *out = (floor_pixels){a[0], a[1], a[2], a[3], a[4], a[5], a[6], n};
    return 1;
}

/* ns a pixel of path over the sample, shaded reps times */
static double floor_ns(int path, const floor_params *p, const floor_pixels *in, uint8_t *rgb, size_t reps)
{
    double t0 = cli_now_ns();
    for (size_t r = 0; r < reps; r++)
        floor_run(path, p, in, rgb);
    return (cli_now_ns() - t0) / (double)(reps * in->n);
}

/* Each path's colours on every covered pixel against the frame's: "equal
 * P% (path ...), max L" */
static void check(const floor_frame *f, int best, char *out, size_t len)
{
    uint8_t *rgb = malloc(3 * f->px.n + 16);
    size_t at = 0;
    int worst = 0;
    at += (size_t)snprintf(out, len, "equal");
    for (int p = best; p >= 0 && rgb && at < len; p--) {
        floor_run(p, &f->prm, &f->px, rgb);
        int off;
        size_t equal = floor_frame_equal(f, rgb, &off);
        worst = off > worst ? off : worst;
        at += (size_t)snprintf(out + at, len - at, " %.2f%%", f->covered ? 100.0 * (double)equal / (double)f->covered : 100.0);
    }
    if (at < len)
        snprintf(out + at, len - at, rgb ? ", max %d" : " (no memory to check)", worst);
    free(rgb);
}

static int one(const char *name, const nrm_scene *s, int w, int h, int rounds)
{
    floor_frame f;
    if (floor_frame_make(name, s, w, h, &f))
        return EXIT_DATA;
    int best = floor_best_path(), rc = 0;
    float *a[7] = {0};
    uint8_t *rgb = malloc(3 * SAMPLE + 16);
    int ok = rgb != NULL;
    for (int k = 0; k < 7; k++)
        ok = ok && (a[k] = malloc(SAMPLE * sizeof(float))) != NULL;
    nrm_framebuffer *fb = ok ? nrm_framebuffer_create_with(w, h, NRM_FB_COLOR_SRGB8) : NULL;
    floor_pixels smp;
    if (!fb || !sample_of(&f, a, &smp) || !f.shaded) {
        fprintf(stderr, "pixel_floor: %s at %dx%d: %s\n", name, w, h, fb ? "too few pixels covered" : "out of memory");
        rc = fb ? EXIT_DATA : EXIT_INTERNAL;
    } else {
        nrm_raster_options o = nrm_raster_defaults();
        o.clear = 1;
        size_t reps = (f.shaded + smp.n - 1) / smp.n;
        double fr[MAX_ROUNDS], fl[3][MAX_ROUNDS];
        for (int r = -1; r < rounds && !rc; r++) { /* round -1: untimed, warm */
            double t0 = cli_now_ns();
            if (nrm_render(s, &o, fb, NULL) != NRM_OK)
                rc = EXIT_INTERNAL;
            double t = (cli_now_ns() - t0) / (double)f.shaded;
            for (int p = 0; p <= best; p++) {
                double v = floor_ns(p, &f.prm, &smp, rgb, p == 0 ? (reps + 7) / 8 : reps); /* the twin: an eighth */
                if (r >= 0)
                    fl[p][r] = v;
            }
            if (r >= 0)
                fr[r] = t;
        }
        if (!rc) {
            char verdict[160];
            check(&f, best, verdict, sizeof verdict);
            double m[3] = {0, 0, 0}, mf = cli_median(fr, (size_t)rounds);
            for (int p = 0; p <= best; p++)
                m[p] = cli_median(fl[p], (size_t)rounds);
            char size[24];
            snprintf(size, sizeof size, "%dx%d", w, h);
            printf("%-14s %10s %10zu %7.2f %7.2f %6.2f %8.2f %8.2f   %s\n", name, size, f.shaded, mf, best >= 2 ? m[2] : 0.0,
                   best >= 1 ? m[1] : 0.0, m[0], mf / m[best], verdict);
        }
    }
    nrm_framebuffer_destroy(fb);
    for (int k = 0; k < 7; k++)
        free(a[k]);
    free(rgb);
    floor_frame_free(&f);
    return rc;
}

int main(int argc, char **argv)
{
    int rounds = 11, nsizes = 0, sizes[8][2];
    const char *scenes[16];
    int nscenes = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--rounds") && i + 1 < argc) {
            rounds = atoi(argv[++i]);
            if (rounds < 1 || rounds > MAX_ROUNDS) {
                fprintf(stderr, "pixel_floor: --rounds %s: 1 to %d\n", argv[i], MAX_ROUNDS);
                return EXIT_USAGE;
            }
        } else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            for (char *t = strtok(argv[++i], ","); t; t = strtok(NULL, ",")) {
                int w, h;
                char end;
                if (nsizes == 8 || sscanf(t, "%dx%d%c", &w, &h, &end) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
                    fprintf(stderr, "pixel_floor: --size %s: up to 8 sizes WxH, 16 to 8192 a side\n", t);
                    return EXIT_USAGE;
                }
                sizes[nsizes][0] = w; sizes[nsizes][1] = h; nsizes++;
            }
        } else if (argv[i][0] == '-' || nscenes == 16) {
            fprintf(stderr, "pixel_floor: %s: usage: pixel_floor [--rounds N] [--size WxH,...] [SCENE...]\n", argv[i]);
            return EXIT_USAGE;
        } else {
            scenes[nscenes++] = argv[i];
        }
    }
    if (!nscenes) {
        static const char *def[] = {"sphere-16k", "torus", "big-triangles", "sphere-fine"};
        memcpy(scenes, def, sizeof def);
        nscenes = 4;
    }
    if (!nsizes) {
        sizes[0][0] = 640; sizes[0][1] = 480; sizes[1][0] = 1024; sizes[1][1] = 1024;
        nsizes = 2;
    }
    int best = floor_best_path();
    printf("# ns a shaded pixel, medians of %d rounds: the frame (classical, 1 thread, sRGB8 + depth, its clear included)\n"
           "# and the floor on each path (%s the best here); frame/floor against the best\n",
           rounds, floor_path_name(best));
    printf("%-14s %10s %10s %7s %7s %6s %8s %8s   %s\n", "scene", "size", "shaded px", "frame", "avx512", "avx2", "portable",
           "frame/fl", "the floor's colours, each path's");
    for (int i = 0; i < nscenes; i++) {
        normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
        nrm_scene *s;
        int rc = scene_open("pixel_floor", scenes[i], &no, &s);
        if (rc)
            return rc;
        for (int z = 0; z < nsizes && !rc; z++)
            rc = one(scenes[i], s, sizes[z][0], sizes[z][1], rounds);
        nrm_scene_destroy(s);
        if (rc)
            return rc;
    }
    return 0;
}
