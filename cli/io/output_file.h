/* output_file.h - every output file is written as an unnamed file in its
 * directory (O_TMPFILE) and linked into place when complete, so that an
 * error or any interruption, SIGKILL included, leaves no partial file at
 * path.  Replacing an existing file needs a name: the complete file is
 * linked as path.tmpPID and renamed over path, and a SIGKILL between the
 * two leaves that temporary; where the filesystem lacks O_TMPFILE, the
 * whole file is written under that name.  SIGINT, SIGTERM and SIGHUP remove
 * it, and the next commit to path removes one whose PID is no longer
 * running (docs/output-files.md).  What exists at path and is not a regular
 * file (a symbolic link, a device, a FIFO) is not replaced: exit 73, unless
 * --force (cli_force), which replaces it (a link itself, never its target). */
#ifndef SHELLRENDER_OUTPUT_FILE_H
#define SHELLRENDER_OUTPUT_FILE_H

#include <stddef.h>

/* Before a long run: 0 if path's directory exists and can be written and
 * path is absent, a regular file or --force was given, else the exit code
 * (73) after a one-line error naming path. */
int output_check(const char *cmd, const char *path);

/* Write `path` through writer(tmp_path, ctx, err, errlen) (0 on success).
 * Returns 0, or an exit code after printing one line naming the file. */
int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx);

#endif
