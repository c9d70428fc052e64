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
#include "opts/cli_opts.h"
#include "progress.h"

int cli_failed;

int cli_fail(int code, const char *cmd, const char *fmt, ...)
{
    va_list ap;
    progress_end();
    cli_notes_drop();
    cli_failed = 1;
    va_start(ap, fmt);
    fprintf(stderr, "shellrender%s%s: ", *cmd ? " " : "", cmd);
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
    if (isspace((unsigned char)*s)) /* strtod would skip it */
        return -1;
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
    if (!(*s >= '0' && *s <= '9') || e == s || *e || errno == ERANGE || v < lo || v > hi) /* no sign, no space */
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

void cli_selection_init(method_selection *s, const nrm_format *fs, size_t n)
{
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < n && i < NRM_FORMAT_COUNT; i++)
        s->formats[s->nformats++] = fs[i];
}

typedef struct add_ctx { method_selection *s; int allow_auto; } add_ctx;

static int add_method(const char *cmd, const char *name, void *ctx)
{
    add_ctx *a = ctx;
    if (strcmp(name, "all") == 0) {
        a->s->all = 1;
        return 0;
    }
    if (strcmp(name, "auto") == 0) {
        if (!a->allow_auto)
            return cli_fail(EXIT_USAGE, cmd, "--method auto is for render, compare and view; %s times each method", cmd);
        a->s->is_auto = 1;
        return 0;
    }
    nrm_method m;
    int rc = cli_parse_method(cmd, name, &m);
    if (!rc && nrm_method_index(m) < CLI_MAX_METHODS) {
        a->s->named[nrm_method_index(m)] = 1;
        a->s->any_named = 1;
    }
    return rc;
}

int cli_selection_add_methods(const char *cmd, method_selection *s, const char *list, int allow_auto)
{
    add_ctx a = {s, allow_auto};
    return each_item(cmd, "--method", list, add_method, &a);
}

int cli_selection_finish(const char *cmd, method_selection *s, int default_all)
{
    if (!s->any_named && !s->all && default_all)
        s->all = 1;
    for (size_t i = 0; i < nrm_method_count() && i < CLI_MAX_METHODS; i++) {
        if (!s->named[i])
            continue;
        nrm_method m = nrm_method_at(i)->method;
        size_t runs = 0;
        for (size_t f = 0; f < s->nformats; f++) {
            int ok = nrm_format_supports(s->formats[f], m);
            if (!ok && s->formats_given && !s->all)
                return cli_fail(EXIT_USAGE, cmd, "%s does not run in %s (see 'shellrender methods')", nrm_method_at(i)->name,
                                nrm_format_name(s->formats[f]));
            runs += (size_t)ok;
        }
        if (!runs && !s->all) {
            char names[64] = "";
            for (size_t f = 0; f < s->nformats; f++)
                snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", f ? "," : "",
                         nrm_format_name(s->formats[f]));
            return cli_fail(EXIT_USAGE, cmd, "%s runs in none of %s (see 'shellrender methods')", nrm_method_at(i)->name, names);
        }
    }
    return 0;
}

int cli_selection_runs(const method_selection *s, size_t i, nrm_format f)
{
    if (i >= CLI_MAX_METHODS || !(s->all || s->named[i]) || !nrm_format_supports(f, nrm_method_at(i)->method))
        return 0;
    for (size_t k = 0; k < s->nformats; k++)
        if (s->formats[k] == f)
            return 1;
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
            rc = cli_fail(EXIT_USAGE, cmd, "bad --format '%s': each format once", l->text);
    if (!rc)
        l->out[(*l->n)++] = f;
    return rc;
}

int cli_parse_format_list(const char *cmd, const char *s, nrm_format *out, size_t *n)
{
    *n = 0;
    format_list l = {out, n, s};
    return each_item(cmd, "--format", s, add_format, &l);
}

int cli_selection_set_formats(const char *cmd, method_selection *s, const char *list)
{
    s->formats_given = 1;
    return cli_parse_format_list(cmd, list, s->formats, &s->nformats);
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

int cli_parse_whole_list(const char *cmd, const char *what, const char *s, double lo, double hi, double *out,
                         size_t cap, size_t *n)
{
    for (const char *p = s;; p++) { /* decimal digits only: no sign, point, exponent or 0x */
        size_t len = strspn(p, "0123456789");
        if (len == 0 || (p[len] != ',' && p[len] != '\0'))
            return cli_fail(EXIT_USAGE, cmd, "bad %s '%s': expected up to %zu whole numbers from %g to %g, comma-separated",
                            what, s, cap, lo, hi);
        p += len;
        if (!*p)
            break;
    }
    return cli_parse_list(cmd, what, s, lo, hi, out, cap, n);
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
    int ok = e != s && *e == 'x' && s[0] >= '0' && s[0] <= '9' && e[1] >= '0' && e[1] <= '9'; /* no sign, no space */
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

int cli_parse_image_sizes(const char *cmd, const char *s, int *w, int *h, size_t cap, size_t *n)
{
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return cli_fail(EXIT_USAGE, cmd, "bad --size '%.40s...': too long", s);
    snprintf(buf, sizeof buf, "%s", s);
    *n = 0;
    for (char *p = buf, *tok; (tok = strsep(&p, ",")) != NULL;) {
        if (*n == cap)
            return cli_fail(EXIT_USAGE, cmd, "bad --size '%s': at most %zu sizes", s, cap);
        int rc = cli_parse_image_size(cmd, tok, &w[*n], &h[*n]);
        if (rc)
            return rc;
        (*n)++;
    }
    return 0;
}

int cli_parse_gl(const char *cmd, const char *s, glref_backend *out)
{
    if (glref_backend_parse(s, out))
        return 0;
    return cli_fail(EXIT_USAGE, cmd, "unknown --gl '%s' (osmesa or egl)", s);
}
