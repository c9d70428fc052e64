/* fuzz_image.c - libFuzzer harness: any bytes as the PNG or EXR file that
 * `diff` reads.  Built by `make fuzz`; replayed by `make check`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include "fuzz_file.h"
#include "io/image_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    if (!fuzz_file("image", "img", data, size, path))
        return 0;
    int w, h;
    float *rgb;
    char err[256];
    if (image_read(path, &w, &h, &rgb, err, sizeof err) == 0)
        free(rgb);
    unlink(path);
    return 0;
}
