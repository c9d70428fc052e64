/* output_file.c - unnamed file then link, or temporary name then rename (see output_file.h). */
#define _GNU_SOURCE /* O_TMPFILE and linkat()'s flags */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"
#include "io/output_file.h"
#include "opts/cli_opts.h"

static char pending[PATH_MAX + 32]; /* the temporary file being written, for the signal handler */
static volatile sig_atomic_t have_pending;

static void on_signal(int sig)
{
    if (have_pending)
        unlink(pending);
    signal(sig, SIG_DFL);
    raise(sig);
}

static const char *kind_of(mode_t m)
{
    return S_ISLNK(m) ? "a symbolic link" : S_ISDIR(m) ? "a directory" : S_ISCHR(m) ? "a character device"
           : S_ISBLK(m) ? "a block device" : S_ISFIFO(m) ? "a FIFO" : S_ISSOCK(m) ? "a socket" : "not a regular file";
}

/* Refuse to replace what is not a regular file, unless --force: 0 or the exit code. */
static int replaceable(const char *cmd, const char *path)
{
    struct stat st;
    if (cli_force || lstat(path, &st) != 0 || S_ISREG(st.st_mode))
        return 0;
    return cli_fail(EXIT_CANTCREAT, cmd, "%s: is %s, which an output does not replace (--force replaces it)", path,
                    kind_of(st.st_mode));
}

/* A temporary of ours that a KILL left beside path (path.tmpPID, PID no
 * longer running, a regular file): removed. */
static void remove_stale(const char *path)
{
    char dir[PATH_MAX + 1];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    const char *base = slash ? slash + 1 : path;
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == dir) dir[1] = '\0';
    else *slash = '\0';
    size_t bl = strlen(base);
    DIR *d = opendir(dir);
    if (!d)
        return;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        const char *t = e->d_name + bl;
        if (strncmp(e->d_name, base, bl) != 0 || strncmp(t, ".tmp", 4) != 0 || !t[4] || strspn(t + 4, "0123456789") != strlen(t + 4))
            continue;
        long pid = strtol(t + 4, NULL, 10);
        struct stat st;
        if (pid > 0 && pid != (long)getpid() && kill((pid_t)pid, 0) != 0 && errno == ESRCH &&
            fstatat(dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode))
            unlinkat(dirfd(d), e->d_name, 0);
    }
    closedir(d);
}

int output_check(const char *cmd, const char *path)
{
    char dir[PATH_MAX + 1];
    if (strlen(path) > PATH_MAX)
        return cli_fail(EXIT_USAGE, cmd, "%.64s...: the output path is too long", path);
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == dir)
        dir[1] = '\0';
    else
        *slash = '\0';
    if (access(dir, W_OK | X_OK) != 0)
        return cli_fail(EXIT_CANTCREAT, cmd, "%s: cannot write there: %s", path, strerror(errno));
    return replaceable(cmd, path);
}

/* Where the filesystem has O_TMPFILE (Linux 3.11, most local filesystems): an
 * unnamed file in path's directory, written through /proc/PID/fd/N and
 * linked in only when complete, so that even a KILL leaves nothing behind.
 * 1 when done (rc set), 0 when O_TMPFILE is not to be had here. */
static int commit_unnamed(const char *path, int (*writer)(const char *, const void *, char *, size_t), const void *ctx,
                          char *err, size_t errlen, int *rc)
{
#ifdef O_TMPFILE
    char dir[PATH_MAX + 1], proc[64];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == dir) dir[1] = '\0';
    else *slash = '\0';
    int fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0)
        return 0;
    snprintf(proc, sizeof proc, "/proc/%ld/fd/%d", (long)getpid(), fd); /* not self: gnuplot, a child, writes the plot */
    *rc = writer(proc, ctx, err, errlen);
    if (*rc == 0 && linkat(AT_FDCWD, proc, AT_FDCWD, path, AT_SYMLINK_FOLLOW) != 0) {
        if (errno == EEXIST) { /* replace it: link beside it, then rename over it */
            snprintf(pending, sizeof pending, "%s.tmp%ld", path, (long)getpid());
            have_pending = 1;
            unlink(pending);
            if (linkat(AT_FDCWD, proc, AT_FDCWD, pending, AT_SYMLINK_FOLLOW) != 0 || rename(pending, path) != 0) {
                snprintf(err, errlen, "cannot move into place: %s", strerror(errno));
                unlink(pending);
                *rc = 1;
            }
            have_pending = 0;
        } else {
            snprintf(err, errlen, "cannot link into place: %s", strerror(errno));
            *rc = 1;
        }
    }
    close(fd);
    return 1;
#else
    (void)path; (void)writer; (void)ctx; (void)err; (void)errlen; (void)rc;
    return 0;
#endif
}

int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx)
{
    if (strlen(path) > PATH_MAX)
        return cli_fail(EXIT_USAGE, cmd, "%.64s...: the output path is too long", path);
    int rc0 = replaceable(cmd, path);
    if (rc0)
        return rc0;
    remove_stale(path);
    char unnamed_err[256] = "";
    int unnamed_rc = 0;
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    if (commit_unnamed(path, writer, ctx, unnamed_err, sizeof unnamed_err, &unnamed_rc)) {
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGHUP, SIG_DFL);
        return unnamed_rc ? cli_fail(EXIT_CANTCREAT, cmd, "%s: %s", path, unnamed_err) : 0;
    }
    snprintf(pending, sizeof pending, "%s.tmp%ld", path, (long)getpid());
    have_pending = 1;
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    char err[256] = "";
    int rc = writer(pending, ctx, err, sizeof err);
    if (rc == 0 && rename(pending, path) != 0) {
        snprintf(err, sizeof err, "cannot rename into place: %s", strerror(errno));
        rc = 1;
    }
    if (rc != 0)
        unlink(pending);
    have_pending = 0;
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    return rc ? cli_fail(EXIT_CANTCREAT, cmd, "%s: %s", path, err) : 0;
}
