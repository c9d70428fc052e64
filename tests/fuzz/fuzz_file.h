/* fuzz_file.h - for harnesses whose code under test reads a path: the input
 * bytes written to a file of this process's own. */
#ifndef NRM_FUZZ_FILE_H
#define NRM_FUZZ_FILE_H

#include <stdint.h>
#include <stdio.h>
#include <unistd.h>

/* Write data to /tmp/fuzz-TAG-PID.EXT into path[64]; 0 on failure. */
static inline int fuzz_file(const char *tag, const char *ext, const uint8_t *data, size_t size, char path[64])
{
    snprintf(path, 64, "/tmp/fuzz-%s-%ld.%s", tag, (long)getpid(), ext);
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    return 1;
}

#endif
