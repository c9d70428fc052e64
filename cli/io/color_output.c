/* color_output.c - a framebuffer's colour to a file: 8-bit sRGB PNG or float
 * linear EXR, by the name's extension, through a temporary file. */
#include <stdint.h>
#include <stdlib.h>
#include "cli.h"
#include "io/image_io.h"
#include "io/output_file.h"
#include "nrm/color.h"
#include "nrm/raster.h"

int cli_write_color(const char *cmd, const char *path, const nrm_framebuffer *fb)
{
    int w = nrm_framebuffer_width(fb), h = nrm_framebuffer_height(fb);
    if (cli_ends_with(path, ".exr")) {
        image_rgbf im = {w, h, nrm_framebuffer_color(fb)};
        return output_commit(cmd, path, image_write_exr, &im);
    }
    if (nrm_framebuffer_srgb8(fb)) { /* encoded as it was drawn */
        image_rgb8 im = {w, h, nrm_framebuffer_srgb8(fb)};
        return output_commit(cmd, path, image_write_png, &im);
    }
    size_t n = (size_t)w * (size_t)h;
    uint8_t *rgb = malloc(3 * n);
    if (!rgb)
        return cli_fail(EXIT_INTERNAL, cmd, "out of memory for the %dx%d image", w, h);
    const float *c = nrm_framebuffer_color(fb);
    for (size_t i = 0; i < 3 * n; i++)
        rgb[i] = nrm_srgb8(c[i]);
    image_rgb8 im = {w, h, rgb};
    int rc = output_commit(cmd, path, image_write_png, &im);
    free(rgb);
    return rc;
}

int cli_check_color_names(const char *cmd, const char *out, const char *normals_out)
{
    if (!cli_ends_with(out, ".png") && !cli_ends_with(out, ".exr"))
        return cli_fail(EXIT_USAGE, cmd, "bad -o '%s': the name must end in .png or .exr", out);
    if (normals_out && !cli_ends_with(normals_out, ".exr"))
        return cli_fail(EXIT_USAGE, cmd, "bad --normals-out '%s': the name must end in .exr", normals_out);
    return 0;
}
