/* log_buffer.c - LD_PRELOAD'ed into qemu by traced.sh: qemu 7.2 flushes its
 * log after every line (util/log.c: qemu_log_unlock calls fflush), which in
 * an exec trace is one write(2) a translation block and most of the
 * tracing's time.  For the one file named by $TRACED_LOG (qemu's -D), this
 * gives the stream a large buffer (setvbuf) and makes fflush() on it do
 * nothing, so that it is written in full buffers; the bytes and their order
 * are unchanged, and exit() (semihosting's SYS_EXIT ends in it) or fclose()
 * writes the rest.  Every other stream and call goes to libc as it is. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { BUFFER = 1 << 16 };

static FILE *log_file;

/* libc's own NAME (memcpy: ISO C has no cast from an object pointer to a function's) */
static void real(const char *name, void *fn, size_t size)
{
    void *p = dlsym(RTLD_NEXT, name);
    if (!p) abort();
    memcpy(fn, &p, size);
}

static FILE *opened(FILE *f, const char *path)
{
    const char *log = getenv("TRACED_LOG");
    if (f && log && strcmp(path, log) == 0) {
        setvbuf(f, NULL, _IOFBF, BUFFER);
        log_file = f;
    }
    return f;
}

FILE *fopen(const char *path, const char *mode)
{
    static FILE *(*fn)(const char *, const char *);
    if (!fn) real("fopen", &fn, sizeof fn);
    return opened(fn(path, mode), path);
}

FILE *fopen64(const char *path, const char *mode)
{
    static FILE *(*fn)(const char *, const char *);
    if (!fn) real("fopen64", &fn, sizeof fn);
    return opened(fn(path, mode), path);
}

int fflush(FILE *f)
{
    static int (*fn)(FILE *);
    if (f && f == log_file) return 0;
    if (!fn) real("fflush", &fn, sizeof fn);
    return fn(f);
}

int fclose(FILE *f)
{
    static int (*fn)(FILE *);
    if (f && f == log_file) log_file = NULL;
    if (!fn) real("fclose", &fn, sizeof fn);
    return fn(f);
}
