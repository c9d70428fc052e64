/* output_file.h - every output file is written as an unnamed file in its
 * directory (O_TMPFILE) and linked into place when complete, so that an
 * error or any interruption, SIGKILL included, leaves no partial file; where
 * the filesystem lacks O_TMPFILE, to a temporary name beside it that is
 * renamed into place (SIGINT, SIGTERM and SIGHUP remove it). */
#ifndef SHELLRENDER_OUTPUT_FILE_H
#define SHELLRENDER_OUTPUT_FILE_H

#include <stddef.h>

/* Before a long run: 0 if path's directory exists and can be written, else
 * the exit code (73) after a one-line error naming path. */
int output_check(const char *cmd, const char *path);

/* Write `path` through writer(tmp_path, ctx, err, errlen) (0 on success).
 * Returns 0, or an exit code after printing one line naming the file. */
int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx);

#endif
