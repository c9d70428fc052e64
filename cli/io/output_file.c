/* output_file.c - unnamed file (or temporary name) staged, then linked or
 * renamed into place when the command has succeeded (see output_file.h). */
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

#define OUTPUT_MAX 16 /* files one command writes (view's screenshots are placed one at a time) */
#define TMP_LEN (PATH_MAX + 32)

typedef struct staged {
    const char *cmd, *path;
    int fd;      /* the unnamed file, or -1 for the named temporary tmp[slot] */
    int created; /* placed where nothing was: removed if a later one cannot be placed */
} staged;
static staged outs[OUTPUT_MAX];
static int nouts;
static int staging; /* output_stage(): a command's outputs wait for output_finish() */

/* The named temporaries (path.tmpPID) that exist now, for the signal handler. */
static char tmp[OUTPUT_MAX][TMP_LEN];
static volatile sig_atomic_t tmp_live[OUTPUT_MAX];
static int handlers_set;

/* The outputs checked in this run (canonical names), and its input files. */
static char checked[OUTPUT_MAX][TMP_LEN];
static int nchecked;
static struct { dev_t dev; ino_t ino; const char *path; } inputs[8];
static int ninputs;

static void on_signal(int sig)
{
    for (int i = 0; i < OUTPUT_MAX; i++)
        if (tmp_live[i])
            unlink(tmp[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void set_handlers(int on)
{
    if (on == handlers_set)
        return;
    handlers_set = on;
    signal(SIGINT, on ? on_signal : SIG_DFL);
    signal(SIGTERM, on ? on_signal : SIG_DFL);
    signal(SIGHUP, on ? on_signal : SIG_DFL);
}

static const char *kind_of(mode_t m)
{
    return S_ISLNK(m) ? "a symbolic link" : S_ISDIR(m) ? "a directory" : S_ISCHR(m) ? "a character device"
           : S_ISBLK(m) ? "a block device" : S_ISFIFO(m) ? "a FIFO" : S_ISSOCK(m) ? "a socket" : "not a regular file";
}

/* path's directory into dir, and its base name. */
static const char *split(const char *path, char dir[PATH_MAX + 1])
{
    snprintf(dir, PATH_MAX + 1, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash) snprintf(dir, PATH_MAX + 1, ".");
    else if (slash == dir) dir[1] = '\0';
    else *slash = '\0';
    return slash ? strrchr(path, '/') + 1 : path;
}

/* A path or base name too long to create: 0 or the exit code. */
static int name_fits(const char *cmd, const char *path)
{
    char dir[PATH_MAX + 1];
    if (strlen(path) > PATH_MAX)
        return cli_fail(EXIT_USAGE, cmd, "%.64s...: the output path is too long", path);
    if (strlen(split(path, dir)) > NAME_MAX)
        return cli_fail(EXIT_USAGE, cmd, "%.64s...: the file name is longer than %d bytes", path, NAME_MAX);
    return 0;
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
    const char *base = split(path, dir);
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

/* Whether a file can be created in dir: an unnamed one, or else a named probe beside path. */
static int can_create(const char *dir, const char *path)
{
#ifdef O_TMPFILE
    int fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd >= 0) {
        close(fd);
        return 1;
    }
#endif
    char probe[TMP_LEN];
    snprintf(probe, sizeof probe, "%s.tmp%ld", path, (long)getpid());
    int pfd = open(probe, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (pfd < 0)
        return 0;
    close(pfd);
    unlink(probe);
    return 1;
}

void output_input(const char *path)
{
    struct stat st;
    if (ninputs < (int)(sizeof inputs / sizeof inputs[0]) && path && stat(path, &st) == 0) {
        inputs[ninputs].dev = st.st_dev;
        inputs[ninputs].ino = st.st_ino;
        inputs[ninputs++].path = path;
    }
}

int output_check(const char *cmd, const char *path)
{
    char dir[PATH_MAX + 1], real[PATH_MAX + 1], canon[TMP_LEN];
    int rc = name_fits(cmd, path);
    if (rc)
        return rc;
    const char *base = split(path, dir);
    if (!can_create(dir, path))
        return cli_fail(EXIT_CANTCREAT, cmd, "%s: cannot write there: %s", path, strerror(errno));
    if ((rc = replaceable(cmd, path)))
        return rc;
    struct stat st;
    for (int i = 0; i < ninputs && stat(path, &st) == 0; i++)
        if (st.st_dev == inputs[i].dev && st.st_ino == inputs[i].ino)
            return cli_fail(EXIT_USAGE, cmd, "%s: is also an input (%s), which an output does not overwrite", path, inputs[i].path);
    if (!realpath(dir, real))
        return cli_fail(EXIT_CANTCREAT, cmd, "%s: cannot write there: %s", path, strerror(errno));
    snprintf(canon, sizeof canon, "%s/%s", real, base);
    for (int i = 0; i < nchecked; i++)
        if (strcmp(checked[i], canon) == 0)
            return cli_fail(EXIT_USAGE, cmd, "%s: given twice as an output", path);
    if (nchecked < OUTPUT_MAX)
        snprintf(checked[nchecked++], TMP_LEN, "%s", canon);
    return 0;
}

static int place_from(int from);

int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx)
{
    int rc = name_fits(cmd, path);
    if (rc || (rc = replaceable(cmd, path)))
        return rc;
    if (nouts == OUTPUT_MAX)
        return cli_fail(EXIT_INTERNAL, cmd, "%s: more than %d outputs", path, OUTPUT_MAX);
    remove_stale(path);
    staged *o = &outs[nouts];
    *o = (staged){cmd, path, -1, 0};
    snprintf(tmp[nouts], TMP_LEN, "%s.tmp%ld", path, (long)getpid());
    set_handlers(1);
    char err[256] = "", dir[PATH_MAX + 1];
    split(path, dir);
#ifdef O_TMPFILE
    /* an unnamed file in path's directory (Linux 3.11, most local filesystems),
     * written through /proc/PID/fd/N: a KILL leaves nothing behind */
    o->fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
#endif
    if (o->fd >= 0) {
        char proc[64];
        snprintf(proc, sizeof proc, "/proc/%ld/fd/%d", (long)getpid(), o->fd); /* not self: gnuplot, a child, writes the plot */
        if ((rc = writer(proc, ctx, err, sizeof err)) != 0)
            close(o->fd);
    } else {
        tmp_live[nouts] = 1;
        if ((rc = writer(tmp[nouts], ctx, err, sizeof err)) != 0) {
            unlink(tmp[nouts]);
            tmp_live[nouts] = 0;
        }
    }
    if (rc)
        return cli_fail(EXIT_CANTCREAT, cmd, "%s: %s", path, err);
    nouts++;
    return staging ? 0 : place_from(nouts - 1); /* a tool's file, outside a command: placed at once */
}

/* Staged file i into place: 0, or 1 with err set. */
static int place(int i, char *err, size_t errlen)
{
    staged *o = &outs[i];
    if (o->fd < 0) {
        struct stat st;
        o->created = lstat(o->path, &st) != 0;
        if (rename(tmp[i], o->path) != 0) {
            snprintf(err, errlen, "cannot rename into place: %s", strerror(errno));
            return 1;
        }
        tmp_live[i] = 0;
        return 0;
    }
    char proc[64];
    snprintf(proc, sizeof proc, "/proc/%ld/fd/%d", (long)getpid(), o->fd);
    if (linkat(AT_FDCWD, proc, AT_FDCWD, o->path, AT_SYMLINK_FOLLOW) == 0) {
        o->created = 1;
        return 0;
    }
    if (errno != EEXIST) {
        snprintf(err, errlen, "cannot link into place: %s", strerror(errno));
        return 1;
    }
    /* replace it: link beside it, then rename over it */
    unlink(tmp[i]);
    tmp_live[i] = 1;
    if (linkat(AT_FDCWD, proc, AT_FDCWD, tmp[i], AT_SYMLINK_FOLLOW) != 0 || rename(tmp[i], o->path) != 0) {
        snprintf(err, errlen, "cannot move into place: %s", strerror(errno));
        return 1;
    }
    tmp_live[i] = 0;
    return 0;
}

/* Drop staged files from..nouts-1: close the unnamed ones, remove the named temporaries. */
static void discard(int from)
{
    for (int i = from; i < nouts; i++) {
        if (outs[i].fd >= 0)
            close(outs[i].fd);
        if (tmp_live[i])
            unlink(tmp[i]);
        tmp_live[i] = 0;
    }
    nouts = from;
}

/* Place staged files from..nouts-1 in order; on a failure, remove those
 * this call created and drop the rest. */
static int place_from(int from)
{
    char err[256];
    for (int i = from; i < nouts; i++) {
        if (place(i, err, sizeof err) == 0)
            continue;
        int rc = cli_fail(EXIT_CANTCREAT, outs[i].cmd, "%s: %s", outs[i].path, err);
        for (int k = from; k < i; k++)
            if (outs[k].created)
                unlink(outs[k].path);
        discard(from);
        return rc;
    }
    discard(from);
    return 0;
}

int output_commit_now(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                      const void *ctx)
{
    int from = nouts, rc = output_commit(cmd, path, writer, ctx);
    return rc || !staging ? rc : place_from(from);
}

void output_stage(void) { staging = 1; }

int output_finish(int ok)
{
    staging = 0;
    int rc = 0;
    if (ok)
        rc = place_from(0);
    discard(0);
    set_handlers(0);
    nchecked = ninputs = 0;
    return rc;
}
