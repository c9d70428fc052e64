/* cli_args.c - error reporting and argument parsing for every subcommand. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ctype.h>
#include "cli.h"

int cli_fail(int code, const char *cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "shellrender %s: ", cmd);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return code;
}

/* strtod that must consume a whole, finite field ending at one of `ends`. */
static int number(const char *s, const char **end, double *out)
{
    errno = 0;
    char *e;
    double v = strtod(s, &e);
    if (e == s || errno == ERANGE || !isfinite(v))
        return -1;
    *end = e;
    *out = v;
    return 0;
}

int cli_parse_vec3(const char *cmd, const char *what, const char *s, nrm_vec3 *out)
{
    double c[3];
    const char *p = s;
    for (int i = 0; i < 3; i++) {
        if (number(p, &p, &c[i]) || *p != (i < 2 ? ',' : '\0') || fabs(c[i]) > FLT_MAX)
            return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected X,Y,Z, three finite float numbers", what, s);
        p++;
    }
    *out = nrm_v3((float)c[0], (float)c[1], (float)c[2]);
    return 0;
}

int cli_parse_size(const char *cmd, const char *what, const char *s, size_t lo, size_t hi, size_t *out)
{
    errno = 0;
    char *e;
    unsigned long long v = strtoull(s, &e, 10);
    if (*s == '-' || e == s || *e || errno == ERANGE || v < lo || v > hi)
        return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected a whole number from %zu to %zu", what, s, lo, hi);
    *out = (size_t)v;
    return 0;
}

int cli_parse_method(const char *cmd, const char *s, nrm_method *out)
{
    if (nrm_method_parse(s, out) == NRM_OK)
        return 0;
    return cli_fail(EXIT_USAGE, cmd, "unknown method '%s' (see 'shellrender methods')", s);
}

int cli_parse_method_list(const char *cmd, const char *s, nrm_method *out, size_t cap, size_t *n)
{
    *n = 0;
    for (const char *p = s;; p++) {
        char name[64];
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= sizeof name || *n == cap)
            return cli_fail(EXIT_USAGE, cmd, "bad --methods '%s': expected up to %zu method names, comma-separated", s, cap);
        memcpy(name, p, len);
        name[len] = '\0';
        int rc = cli_parse_method(cmd, name, &out[(*n)++]);
        if (rc)
            return rc;
        p += len;
        if (!*p)
            return 0;
    }
}

int cli_parse_list(const char *cmd, const char *what, const char *s, double lo, double hi, double *out,
                   size_t cap, size_t *n)
{
    const char *p = s;
    *n = 0;
    for (;;) {
        double v;
        if (*n == cap || number(p, &p, &v) || v < lo || v > hi || (*p != ',' && *p != '\0'))
            return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected up to %zu numbers from %g to %g, comma-separated",
                            what, s, cap, lo, hi);
        out[(*n)++] = v;
        if (*p++ == '\0')
            return 0;
    }
}

int cli_bad_option(const char *cmd, char **argv, int optind_after)
{
    return cli_fail(EXIT_USAGE, cmd, "bad option or missing value '%s' (try 'shellrender %s --help')",
                    argv[optind_after - 1], cmd);
}

static int is_moved_positional(char **argv, int i)
{
    const char *a = argv[i], *prev = argv[i - 1];
    int value_of_option = i > 1 && prev[0] == '-' && prev[1] == '-' && prev[2] && !strchr(prev, '=') &&
                          strcmp(prev, "--csv");
    return a[0] == '-' && (isdigit((unsigned char)a[1]) || a[1] == '.') && !value_of_option;
}

char **cli_protect_negative_numbers(int argc, char **argv)
{
    /* getopt reads "-1,0,0" as options: move such positional numbers behind
     * "--", before anything the user already put there. */
    char **out = malloc((size_t)(argc + 2) * sizeof *out);
    if (!out)
        return NULL;
    int n = 0, end = 1;
    while (end < argc && strcmp(argv[end], "--") != 0)
        end++;
    out[n++] = argv[0];
    for (int i = 1; i < end; i++)
        if (!is_moved_positional(argv, i))
            out[n++] = argv[i];
    out[n++] = "--";
    for (int i = 1; i < end; i++)
        if (is_moved_positional(argv, i))
            out[n++] = argv[i];
    for (int i = end + 1; i < argc; i++)
        out[n++] = argv[i];
    out[n] = NULL;
    return out;
}

int cli_ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}
