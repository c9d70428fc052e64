/* tgx_race.cpp - the other side of the race (docs/race-tgx.md): vindar/tgx's
 * Renderer3D draws the scene of tools/bench/tgx_scene.c (the header named by
 * RACE_HEADER) into RGB565 with a 16-bit z-buffer, Gouraud shading with
 * perspective, on the same boards and meter as our firmware
 * (tools/target/boards/, common/meter.c).  C++ because tgx is a header-only
 * C++ library (templates); this file holds none of its code, only calls,
 * with tgx found by -isystem TGX/src (so that its headers' warnings stay out
 * of this file's -Werror).
 *
 * Build-time choices:
 *   FB_W, FB_H   the frame
 *   TILE_H       rows a strip: the frame is drawn strip by strip into one
 *                strip's colour and depth buffers (setOffset), tgx's way on
 *                a board whose RAM holds no whole frame; FB_H for one
 *   RACE_MESH3D  0: drawTriangles() on the index arrays, the like-for-like
 *                entry (every triangle transforms and lights its vertices);
 *                1: drawMesh() on a Mesh3D of triangle chains (2 vertices
 *                reused a step, the bounding box tested once), tgx's
 *                recommended static-mesh path
 * Records (common/render.c's, so that host/strips_to_png reads them):
 *   scene NAME WIDTH HEIGHT ROWS, calibrate - - 1000 INSTRUCTIONS,
 *   frame tgx PATH, strip Y 1 HEX (a row), count tgx PATH 0 FRAME STRIPS 0.
 * The frame is one take of the meter: every strip's clear (fillScreen,
 * clearZbuffer) and draw, as our frame counts its strips' clears; the text
 * is not measured.  The specular pow table tgx builds on its first draw is
 * built before, by an empty draw, as our bake builds ours. */
#include <new>
#include <stdint.h>
#include <tgx.h>
extern "C" {
#include "target.h"
}
#include RACE_HEADER

#ifndef RACE_MESH3D
#define RACE_MESH3D 0
#endif
#if RACE_MESH3D
#define RACE_PATH "mesh3d"
#else
#define RACE_PATH "tri"
#endif

using namespace tgx;

static const Shader LOADED = SHADER_PERSPECTIVE | SHADER_ZBUFFER | SHADER_GOURAUD | SHADER_NOTEXTURE;
typedef Renderer3D<RGB565, LOADED, uint16_t, RACE_LIGHTS, 0> renderer_t;
static_assert(sizeof(fVec3) == 3 * sizeof(float), "fVec3 is three floats");

/* No static constructors: the boards' reset runs none. */
alignas(renderer_t) static unsigned char renderer_store[sizeof(renderer_t)];
static uint16_t fb[FB_W * TILE_H], zbuf[FB_W * TILE_H];

static const fVec3 *vec3s(const float *p) { return reinterpret_cast<const fVec3 *>(p); }

static void send_rows(int y0, int rows)
{
    char text[16 + 4 * 16];
    for (int r = 0; r < rows; r++) {
        char *p = tgt_append(text, "strip ");
        p = tgt_append_u32(p, (uint32_t)(y0 + r));
        p = tgt_append(p, " 1 ");
        for (int x = 0; x < FB_W; x++) {
            p = tgt_append_hex16(p, fb[r * FB_W + x]);
            if ((x + 1) % 16 == 0) {
                tgt_write(text);
                p = text;
            }
        }
        tgt_append(p, "\n");
        tgt_write(text);
    }
}

static void setup(renderer_t &r, Image<RGB565> &im)
{
    r.setViewportSize(FB_W, FB_H);
    r.setImage(&im);
    r.setZbuffer(zbuf);
    r.setPerspective(race_camera[0], (float)FB_W / (float)FB_H, race_camera[1], race_camera[2]);
    fMat4 id;
    id.setIdentity();
    r.setModelMatrix(id);
    r.setViewMatrix(fMat4(race_view));
    r.setCulling(RACE_CULL ? 1 : 0);
    r.setShaders(SHADER_GOURAUD);
    const float *a = race_ambient;
    r.setLightAmbiant(RGBf(a[0], a[1], a[2]));
    r.setDirectionalLightCount(RACE_LIGHTS);
    for (int i = 0; i < RACE_LIGHTS; i++) {
        const float *d = race_light_direction + 3 * i, *c = race_light_diffuse + 3 * i, *s = race_light_specular + 3 * i;
        r.setDirectionalLight(i, fVec3(d[0], d[1], d[2]), RGBf(c[0], c[1], c[2]), RGBf(s[0], s[1], s[2]));
    }
    /* white, and every strength 1: the light colours carry the material (tgx_scene.c) */
    r.setMaterial(RGBf(1.0f, 1.0f, 1.0f), 1.0f, 1.0f, 1.0f, RACE_EXPONENT);
}

int main(void)
{
    renderer_t &r = *new (renderer_store) renderer_t();
    Image<RGB565> im(fb, FB_W, TILE_H);
#if RACE_MESH3D
    Mesh3D<RGB565> mesh;
    mesh.id = 1;
    mesh.nb_vertices = RACE_VERTICES;
    mesh.nb_texcoords = 0;
    mesh.nb_normals = RACE_VERTICES;
    mesh.nb_faces = RACE_TRIANGLES;
    mesh.len_face = RACE_FACE_LEN;
    mesh.vertice = vec3s(race_position);
    mesh.texcoord = nullptr;
    mesh.normal = vec3s(race_normal);
    mesh.face = race_face;
    mesh.texture = nullptr;
    mesh.color = RGBf(1.0f, 1.0f, 1.0f);
    mesh.ambiant_strength = 1.0f;
    mesh.diffuse_strength = 1.0f;
    mesh.specular_strength = 1.0f;
    mesh.specular_exponent = RACE_EXPONENT;
    mesh.next = nullptr;
    mesh.bounding_box = fBox3(race_box[0], race_box[1], race_box[2], race_box[3], race_box[4], race_box[5]);
    mesh.name = RACE_SCENE;
#endif
    setup(r, im);
    const char *sw[5] = {"scene", RACE_SCENE, nullptr, nullptr, nullptr};
    uint32_t sn[5] = {0, 0, FB_W, FB_H, TILE_H};
    tgt_line(sw, sn, 5);
    tgt_meter_init();
    const char *cal[5] = {"calibrate", "-", "-", nullptr, nullptr};
    uint32_t cn[5] = {0, 0, 0, 1000, tgt_calibrate()};
    tgt_line(cal, cn, 5);
    r.drawTriangles(0, race_index, vec3s(race_position), race_index, vec3s(race_normal)); /* the pow table */
    const char *head[3] = {"frame", "tgx", RACE_PATH};
    tgt_line(head, nullptr, 3);
    uint32_t strips = 0;
    for (int y0 = 0; y0 < FB_H; y0 += TILE_H) {
        const int rows = FB_H - y0 < TILE_H ? FB_H - y0 : TILE_H;
        tgt_meter_start();
        im.set(fb, FB_W, rows);
        r.setOffset(0, y0);
        im.fillScreen(RGB565((uint16_t)RACE_BACKGROUND));
        r.clearZbuffer();
#if RACE_MESH3D
        r.drawMesh(&mesh);
#else
        r.drawTriangles(RACE_TRIANGLES, race_index, vec3s(race_position), race_index, vec3s(race_normal));
#endif
        tgt_meter_stop();
        strips++;
        send_rows(y0, rows);
    }
    const char *w[7] = {"count", "tgx", RACE_PATH, nullptr, nullptr, nullptr, nullptr};
    uint32_t n[7] = {0, 0, 0, 0, tgt_meter_take(), strips, 0};
    tgt_line(w, n, 7);
    tgt_write("done\n");
    return 0;
}
