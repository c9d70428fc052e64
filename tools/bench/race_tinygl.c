/* race_tinygl.c - TinyGL's Gouraud frame beside ours (issue 38), one
 * thread each, in interleaved rounds.  TinyGL (github:C-Chads/tinygl) is
 * built from a path to its source by tools/bench/race_peers.sh, which
 * compiles this file against it; none of its code is committed here.
 *
 *   race_tinygl SCENE WxH [ROUNDS]
 *
 * TinyGL draws the scene's mesh as a skeptic would: one display list of
 * its triangles (glArrayElement by index: TinyGL has no indexed draw), GL's
 * fixed-function lighting per vertex (GL_SMOOTH) with the scene's one
 * directional light, its material (the model's ambient as light-model
 * ambient 1), a local viewer and specular on, back faces culled, the same
 * view and projection; glClear then glCallList, into its 32-bit buffer
 * (linear colour: fixed function has no sRGB).  Ours is nrm_render's
 * classical frame, per-pixel Phong into sRGB8 and depth, its clear
 * included (race_peer.h: the rounds and the line printed). */
#include <GL/gl.h>
#include <zbuffer.h>
#include "bench/race_peer.h"
#include "exit_codes.h"
#include "nrm/mat4.h"
#include "nrm/raster.h"

typedef struct tinygl { ZBuffer *zb; GLuint list; size_t n; } tinygl;

static void draw(void *ctx)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(((tinygl *)ctx)->list);
}

static size_t drawn(void *ctx) { return race_peer_lit32((const uint32_t *)((tinygl *)ctx)->zb->pbuf, ((tinygl *)ctx)->n); }

int main(int argc, char **argv)
{
    race_peer r;
    int rc = race_peer_open(&r, "tinygl", argc, argv);
    if (rc)
        return rc;

    ZBuffer *zb = ZB_open(r.w, r.h, ZB_MODE_RGBA, 0);
    if (!zb)
        return EXIT_INTERNAL;
    glInit(zb);
    glViewport(0, 0, r.w, r.h);
    glClearColor(0, 0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glShadeModel(GL_SMOOTH);
    float proj[16], mv[16];
    nrm_render_projection(r.s, r.w, r.h, proj);
    nrm_mat4_mul(mv, r.s->camera.view, r.m->model);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(r.s->camera.view); /* the light's direction in eye space, as GL transforms it */
    GLfloat dir[4] = {-r.l->direction.x, -r.l->direction.y, -r.l->direction.z, 0}, zero[4] = {0, 0, 0, 1};
    GLfloat col[4] = {r.l->color[0], r.l->color[1], r.l->color[2], 1}, one[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, col);
    glLightfv(GL_LIGHT0, GL_SPECULAR, col);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glSetEnableSpecular(GL_TRUE);
    GLfloat ka[4] = {r.mt->ambient[0], r.mt->ambient[1], r.mt->ambient[2], 1}, kd[4] = {r.mt->diffuse[0], r.mt->diffuse[1], r.mt->diffuse[2], 1};
    GLfloat ks[4] = {r.mt->specular[0], r.mt->specular[1], r.mt->specular[2], 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ka);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, kd);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ks);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, r.mt->shininess > 128 ? 128 : r.mt->shininess);
    glLoadMatrixf(mv);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, r.m->positions);
    glNormalPointer(GL_FLOAT, 0, r.m->normals);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (size_t i = 0; i < 3 * r.m->triangle_count; i++)
        glArrayElement((GLint)r.m->indices[i]);
    glEnd();
    glEndList();

    tinygl t = {zb, list, (size_t)r.w * (size_t)r.h};
    rc = race_peer_run(&r, draw, drawn, &t);
    glClose();
    ZB_close(zb);
    race_peer_close(&r);
    return rc;
}
