/* cli_args.c - error reporting and argument parsing for every subcommand. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <ctype.h>
#include "cli.h"
#include "nrm/raster.h"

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

/* One of the special values, spelt out: nan, inf, -inf, max, -max (FLT_MAX). */
static int special(const char *s, const char **end, double *out)
{
    static const struct { const char *name; double v; } names[] = {
        {"nan", NAN}, {"inf", INFINITY}, {"-inf", -INFINITY}, {"+inf", INFINITY}, {"max", FLT_MAX}, {"-max", -FLT_MAX}};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        size_t n = strlen(names[i].name);
        if (strncasecmp(s, names[i].name, n) == 0 && (s[n] == ',' || s[n] == '\0')) {
            *out = names[i].v;
            *end = s + n;
            return 0;
        }
    }
    return -1;
}

static int parse_vec3(const char *cmd, const char *what, const char *s, nrm_vec3 *out, int specials)
{
    double c[3];
    const char *p = s;
    for (int i = 0; i < 3; i++) {
        int named = specials && special(p, &p, &c[i]) == 0;
        int bad = !named && (number(p, &p, &c[i]) || fabs(c[i]) > FLT_MAX);
        if (bad || *p != (i < 2 ? ',' : '\0'))
            return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected X,Y,Z, three %s", what, s,
                            specials ? "float numbers (or nan, inf, -inf, max, -max)" : "finite float numbers");
        p++;
    }
    *out = nrm_v3((float)c[0], (float)c[1], (float)c[2]);
    return 0;
}

int cli_parse_vec3(const char *cmd, const char *what, const char *s, nrm_vec3 *out)
{
    return parse_vec3(cmd, what, s, out, 0);
}

int cli_parse_vec3_special(const char *cmd, const char *what, const char *s, nrm_vec3 *out)
{
    return parse_vec3(cmd, what, s, out, 1);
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

/* Each comma-separated item of s through parse(cmd, item, ctx); 0 or its exit code. */
static int each_item(const char *cmd, const char *what, const char *s, int (*parse)(const char *, const char *, void *),
                     void *ctx)
{
    for (const char *p = s;; p++) {
        char item[64];
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= sizeof item)
            return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected names, comma-separated", what, s);
        memcpy(item, p, len);
        item[len] = '\0';
        int rc = parse(cmd, item, ctx);
        if (rc)
            return rc;
        p += len;
        if (!*p)
            return 0;
    }
}

static int want_method(const char *cmd, const char *name, void *ctx)
{
    nrm_method m;
    int rc = cli_parse_method(cmd, name, &m);
    if (!rc)
        ((unsigned char *)ctx)[nrm_method_index(m)] = 1;
    return rc;
}

int cli_parse_method_set(const char *cmd, const char *s, unsigned char *wanted)
{
    int all = strcmp(s, "all") == 0;
    for (size_t i = 0; i < nrm_method_count(); i++)
        wanted[i] = (unsigned char)all;
    return all ? 0 : each_item(cmd, "--methods", s, want_method, wanted);
}

int cli_check_method_formats(const char *cmd, const char *methods, const unsigned char *wanted, const nrm_format *fs,
                             size_t nf)
{
    if (strcmp(methods, "all") == 0)
        return 0; /* all: each method in the formats it runs in */
    for (size_t i = 0; i < nrm_method_count(); i++)
        for (size_t f = 0; wanted[i] && f < nf; f++)
            if (!nrm_format_supports(fs[f], nrm_method_at(i)->method))
                return cli_fail(EXIT_USAGE, cmd, "%s does not run in %s (see 'shellrender methods'; --methods all skips such pairs)",
                                nrm_method_at(i)->name, nrm_format_name(fs[f]));
    return 0;
}

typedef struct format_list { nrm_format *out; size_t *n; const char *text; } format_list;

static int add_format(const char *cmd, const char *name, void *ctx)
{
    format_list *l = ctx;
    nrm_format f;
    int rc = cli_parse_format(cmd, name, &f);
    for (size_t i = 0; !rc && i < *l->n; i++)
        if (l->out[i] == f)
            rc = cli_fail(EXIT_USAGE, cmd, "bad --formats '%s': each format once", l->text);
    if (!rc)
        l->out[(*l->n)++] = f;
    return rc;
}

int cli_parse_format_list(const char *cmd, const char *s, nrm_format *out, size_t *n)
{
    *n = 0;
    format_list l = {out, n, s};
    return each_item(cmd, "--formats", s, add_format, &l);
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
    /* getopt leaves optind on a cluster of short options it is still inside
     * ("-warn" read as -w -a -r -n): then the culprit is argv[optind] itself */
    const char *bad = argv[optind_after - 1];
    if ((optind_after < 2 || bad[0] != '-') && argv[optind_after])
        bad = argv[optind_after];
    return cli_fail(EXIT_USAGE, cmd, "bad option or missing value '%s' (try 'shellrender %s --help')", bad, cmd);
}

static int is_moved_positional(char **argv, int i)
{
    const char *a = argv[i], *prev = argv[i - 1];
    if (a[0] != '-') /* first: an empty argument has no a[1] */
        return 0;
    int value_of_option = i > 1 && prev[0] == '-' && prev[1] == '-' && prev[2] && !strchr(prev, '=') &&
                          strcmp(prev, "--csv");
    int number_like = isdigit((unsigned char)a[1]) || a[1] == '.' || strncasecmp(a + 1, "inf", 3) == 0 ||
                      strncasecmp(a + 1, "max", 3) == 0;
    return number_like && !value_of_option;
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
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

int cli_parse_image_size(const char *cmd, const char *s, int *w, int *h)
{
    char *e;
    long a = strtol(s, &e, 10), b = 0;
    int ok = e != s && *e == 'x';
    if (ok) {
        const char *p = e + 1;
        b = strtol(p, &e, 10);
        ok = e != p && !*e;
    }
    if (!ok || a < 1 || b < 1 || a > NRM_RASTER_MAX_SIZE || b > NRM_RASTER_MAX_SIZE)
        return cli_fail(EXIT_USAGE, cmd, "bad --size '%s': expected WxH, each from 1 to %d", s, NRM_RASTER_MAX_SIZE);
    *w = (int)a;
    *h = (int)b;
    return 0;
}

int cli_parse_gl(const char *cmd, const char *s, glref_backend *out)
{
    if (glref_backend_parse(s, out))
        return 0;
    return cli_fail(EXIT_USAGE, cmd, "unknown --gl '%s' (osmesa or egl)", s);
}
