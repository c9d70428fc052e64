/* race_peer.c - the peers' harnesses' arguments and rounds (race_peer.h). */
#include <stdio.h>
#include <stdlib.h>
#include "bench/race_peer.h"
#include "exit_codes.h"
#include "input/scene_source.h"
#include "nrm/raster.h"
#include "timing.h"

#define MAX_ROUNDS 101

int race_peer_open(race_peer *r, const char *name, int argc, char **argv)
{
    r->name = name;
    r->s = NULL;
    r->rounds = argc > 3 ? atoi(argv[3]) : 21;
    if (argc < 3 || sscanf(argv[2], "%dx%d", &r->w, &r->h) != 2 || r->w < 1 || r->h < 1 || r->w > NRM_RASTER_MAX_SIZE ||
        r->h > NRM_RASTER_MAX_SIZE || r->rounds < 1 || r->rounds > MAX_ROUNDS) {
        fprintf(stderr, "race_%s: usage: race_%s SCENE WxH [ROUNDS (1 to %d)]\n", name, name, MAX_ROUNDS);
        return EXIT_USAGE;
    }
    r->scene = argv[1];
    normals_opt no = {NORMALS_KEEP, 180, NRM_WEIGHT_ANGLE};
    int rc = scene_open(name, r->scene, &no, &r->s);
    if (rc)
        return rc;
    if (r->s->light_count != 1 || r->s->lights[0].type != NRM_LIGHT_DIRECTIONAL || r->s->mesh_count != 1) {
        fprintf(stderr, "race_%s: %s: one mesh and one directional light only\n", name, r->scene);
        return EXIT_DATA;
    }
    r->m = &r->s->meshes[0];
    r->l = &r->s->lights[0];
    r->mt = &r->s->materials[r->m->material];
    return 0;
}

size_t race_peer_lit32(const uint32_t *px, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        k += (px[i] & 0xffffffu) != 0;
    return k;
}

int race_peer_run(const race_peer *r, void (*draw)(void *ctx), size_t (*drawn)(void *ctx), void *ctx)
{
    nrm_framebuffer *fb = nrm_framebuffer_create_with(r->w, r->h, NRM_FB_COLOR_SRGB8);
    if (!fb)
        return EXIT_INTERNAL;
    nrm_raster_options o = nrm_raster_defaults();
    o.clear = 1;
    double tp[MAX_ROUNDS], ts[MAX_ROUNDS];
    for (int k = -1; k < r->rounds; k++) { /* round -1: untimed, warm */
        double t0 = cli_now_ms();
        draw(ctx);
        double t1 = cli_now_ms();
        if (nrm_render(r->s, &o, fb, NULL) != NRM_OK) {
            nrm_framebuffer_destroy(fb);
            return EXIT_INTERNAL;
        }
        double t2 = cli_now_ms();
        if (k >= 0) {
            tp[k] = t1 - t0;
            ts[k] = t2 - t1;
        }
    }
    const uint8_t *rgb = nrm_framebuffer_srgb8(fb);
    size_t n = (size_t)r->w * (size_t)r->h, ours = 0;
    for (size_t i = 0; i < n; i++) /* drawn: not black (the scenes' ambient is not 0) */
        ours += (rgb[3 * i] | rgb[3 * i + 1] | rgb[3 * i + 2]) != 0;
    double p = cli_median(tp, (size_t)r->rounds), sw = cli_median(ts, (size_t)r->rounds);
    printf("race %s %s %dx%d: %s %.3f ms, ours %.3f ms, ours/%s %.2f; %zu pixels drawn, ours %zu\n", r->name, r->scene,
           r->w, r->h, r->name, p, sw, r->name, sw / p, drawn(ctx), ours);
    nrm_framebuffer_destroy(fb);
    return 0;
}

void race_peer_close(race_peer *r)
{
    nrm_scene_destroy(r->s);
    r->s = NULL;
}
