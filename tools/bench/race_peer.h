/* race_peer.h - what the peers' harnesses (race_tinygl.c, race_portablegl.c)
 * share: their arguments and scene, and the timed rounds beside our frame. */
#ifndef RACE_PEER_H
#define RACE_PEER_H

#include <stddef.h>
#include <stdint.h>
#include "nrm/scene.h"

typedef struct race_peer {
    const char *name; /* the peer's, for the lines printed */
    const char *scene;
    nrm_scene *s;
    const nrm_mesh *m; /* its one mesh, light and material */
    const nrm_light *l;
    const nrm_material *mt;
    int w, h, rounds;
} race_peer;

/* "race_NAME SCENE WxH [ROUNDS]": the scene opened, of one mesh and one
 * directional light.  0, or an exit code after one line on stderr. */
int race_peer_open(race_peer *r, const char *name, int argc, char **argv);

/* In r->rounds rounds after an untimed one: the peer's frame (draw), then
 * ours (nrm_render, classical, one thread, sRGB8 and depth, its clear
 * included).  Prints "race NAME SCENE WxH: NAME x ms, ours y ms, ours/NAME
 * z; N pixels drawn, ours M", the pixels not black (drawn(ctx): the
 * peer's).  0, or an exit code. */
int race_peer_run(const race_peer *r, void (*draw)(void *ctx), size_t (*drawn)(void *ctx), void *ctx);

void race_peer_close(race_peer *r);

/* The pixels of a 32-bit buffer whose low 24 bits (RGB, in either order) are not 0. */
size_t race_peer_lit32(const uint32_t *px, size_t n);

#endif
