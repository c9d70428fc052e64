/* output_file.h - every output file is written as an unnamed file in its
 * directory (O_TMPFILE) and linked into place when the whole command has
 * succeeded, so that an error or any interruption, SIGKILL included, leaves
 * no partial file at path, and a failed command none of its outputs.
 * Replacing an existing file needs a name: the complete file is linked as
 * path.tmpPID and renamed over path, and a SIGKILL between the two leaves
 * that temporary; where the filesystem lacks O_TMPFILE, the whole file is
 * written under that name and held there until then.  SIGINT, SIGTERM and SIGHUP remove
 * it, and the next commit to path removes one whose PID is no longer
 * running (docs/output-files.md).  What exists at path and is not a regular
 * file (a symbolic link, a device, a FIFO) is not replaced: exit 73, unless
 * --force (cli_force), which replaces it (a link itself, never its target). */
#ifndef SHELLRENDER_OUTPUT_FILE_H
#define SHELLRENDER_OUTPUT_FILE_H

#include <stddef.h>

/* Before a long run: 0 if path's name fits (PATH_MAX, and NAME_MAX for its
 * base name: else exit 64), its directory exists and a file can be created
 * there, and path is absent, a regular file or --force was given, else the
 * exit code (73) after a one-line error naming path.  A path checked before
 * in this run, or one that is an input given to output_input(), is a usage
 * error (64): outputs are checked after the inputs are named. */
int output_check(const char *cmd, const char *path);
/* An input file of this run (nothing if it does not exist), for output_check(). */
void output_input(const char *path);

/* Write `path` through writer(tmp_path, ctx, err, errlen) (0 on success);
 * after output_stage() staged, nothing at path until output_finish(), else
 * (a tool outside cli_main()) placed at once.  Returns 0, or an exit code
 * after printing one line naming the file. */
int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx);
/* The same, placed at once (view's screenshots, taken while it runs). */
int output_commit_now(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                      const void *ctx);
/* Before a command (cli_main()): its outputs wait for output_finish(). */
void output_stage(void);
/* Once, after the command (cli_main()): ok, every staged file linked or
 * renamed into place in order, and where one cannot be, the files this run
 * created removed and 73 after one line; not ok, every staged file dropped.
 * Returns 0 or that exit code. */
int output_finish(int ok);

#endif
