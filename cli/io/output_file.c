/* output_file.c - temporary file, then rename (see output_file.h). */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"
#include "io/output_file.h"

static char pending[PATH_MAX + 32]; /* the temporary file being written, for the signal handler */
static volatile sig_atomic_t have_pending;

static void on_signal(int sig)
{
    if (have_pending)
        unlink(pending);
    signal(sig, SIG_DFL);
    raise(sig);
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
        return cli_fail(73, cmd, "%s: cannot write there: %s", path, strerror(errno));
    return 0;
}

int output_commit(const char *cmd, const char *path, int (*writer)(const char *, const void *, char *, size_t),
                  const void *ctx)
{
    if (strlen(path) > PATH_MAX)
        return cli_fail(EXIT_USAGE, cmd, "%.64s...: the output path is too long", path);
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
    return rc ? cli_fail(73, cmd, "%s: %s", path, err) : 0;
}
