/* fuzz_gltf.c - libFuzzer harness: any bytes as a .gltf or .glb file, through
 * tinygltf, our accessor checks and scene building, mesh normals, and a tiny
 * frame of the rasterizer.  Built by `make fuzz`; replayed by `make check`. */
#include <stdint.h>
#include <stdio.h>
#include <unistd.h>
#include "fuzz_file.h"
#include "io/gltf_io.h"
#include "nrm/mesh_normals.h"
#include "nrm/raster.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    if (!fuzz_file("gltf", "gltf", data, size, path))
        return 0;
    nrm_scene *s;
    gltf_report rep;
    char err[256];
    if (gltf_load(path, &s, &rep, err, sizeof err) == NRM_OK) {
        if (s->mesh_count)
            nrm_mesh_smooth_normals(&s->meshes[0], NRM_WEIGHT_ANGLE, 0.5);
        if (!s->has_camera)
            nrm_scene_frame_camera(s);
        if (!s->light_count)
            nrm_scene_add_default_light(s);
        nrm_framebuffer *fb = nrm_framebuffer_create(8, 8);
        nrm_raster_options o = {.kernel = {{NRM_SPAN_ANGULAR_STABLE, NRM_CLASSICAL}, NRM_FORMAT_F32}, .perspective = 1, .threads = 1, .plan = NULL};
        if (fb && s->has_camera)
            nrm_render(s, &o, fb, NULL);
        nrm_framebuffer_destroy(fb);
        nrm_scene_destroy(s);
    }
    unlink(path);
    return 0;
}
