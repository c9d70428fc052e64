/* surface_expr.c - recursive-descent parser to a postfix program, and its
 * evaluation on dual numbers (forward-mode automatic differentiation). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "input/surface_expr.h"

enum op { OP_NUM, OP_S, OP_T, OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_POW, OP_NEG,
          OP_SIN, OP_COS, OP_TAN, OP_EXP, OP_LOG, OP_SQRT };

typedef struct insn { enum op op; double num; } insn;

struct surface_expr { insn *code; size_t n; };

typedef struct parser {
    const char *text, *p;
    insn *code;
    size_t n;
    int depth;
    char *err;
    size_t errlen;
    int failed;
} parser;

static void perr(parser *ps, const char *what)
{
    if (!ps->failed)
        snprintf(ps->err, ps->errlen, "%s at column %d", what, (int)(ps->p - ps->text) + 1);
    ps->failed = 1;
}

static void emit(parser *ps, enum op op, double num)
{
    ps->code[ps->n].op = op;
    ps->code[ps->n].num = num;
    ps->n++; /* code has room for one instruction per character, more than enough */
}

static void skip(parser *ps) { while (isspace((unsigned char)*ps->p)) ps->p++; }

static void expr(parser *ps);

static void primary(parser *ps)
{
    skip(ps);
    if (ps->failed) return;
    if (++ps->depth > SURFACE_EXPR_MAX_DEPTH) { perr(ps, "expression nested too deeply"); return; }
    const char *p = ps->p;
    if (isdigit((unsigned char)*p) || *p == '.') {
        char *end;
        double v = strtod(p, &end);
        if (end == p || !isfinite(v)) { perr(ps, "bad number"); return; }
        ps->p = end;
        emit(ps, OP_NUM, v);
    } else if (*p == '(') {
        ps->p++;
        expr(ps);
        skip(ps);
        if (*ps->p != ')') { perr(ps, "expected ')'"); return; }
        ps->p++;
    } else if (isalpha((unsigned char)*p)) {
        static const struct { const char *name; enum op op; } fn[] = {
            {"sin", OP_SIN}, {"cos", OP_COS}, {"tan", OP_TAN}, {"exp", OP_EXP}, {"log", OP_LOG}, {"sqrt", OP_SQRT}};
        size_t len = 0;
        while (isalnum((unsigned char)p[len])) len++;
        ps->p += len;
        if (len == 1 && (*p == 's' || *p == 't')) { emit(ps, *p == 's' ? OP_S : OP_T, 0); ps->depth--; return; }
        if (len == 2 && strncmp(p, "pi", 2) == 0) { emit(ps, OP_NUM, M_PI); ps->depth--; return; }
        for (size_t i = 0; i < sizeof fn / sizeof fn[0]; i++)
            if (strlen(fn[i].name) == len && strncmp(p, fn[i].name, len) == 0) {
                skip(ps);
                if (*ps->p != '(') { perr(ps, "expected '(' after a function name"); return; }
                primary(ps); /* the parenthesized argument */
                emit(ps, fn[i].op, 0);
                ps->depth--;
                return;
            }
        ps->p = p;
        perr(ps, "unknown name (the variables are s and t)");
        return;
    } else {
        perr(ps, *p ? "unexpected character" : "unexpected end of expression");
        return;
    }
    ps->depth--;
}

static void unary(parser *ps);

static void power(parser *ps)
{
    primary(ps);
    skip(ps);
    if (*ps->p == '^') {
        ps->p++;
        unary(ps); /* right-associative: 2^-t, s^t^2 */
        emit(ps, OP_POW, 0);
    }
}

static void unary(parser *ps)
{
    skip(ps);
    if (*ps->p == '-' || *ps->p == '+') {
        int neg = *ps->p == '-';
        ps->p++;
        if (++ps->depth > SURFACE_EXPR_MAX_DEPTH) { perr(ps, "expression nested too deeply"); return; }
        unary(ps);
        ps->depth--;
        if (neg) emit(ps, OP_NEG, 0);
        return;
    }
    power(ps);
}

static void term(parser *ps)
{
    unary(ps);
    for (skip(ps); !ps->failed && (*ps->p == '*' || *ps->p == '/'); skip(ps)) {
        char c = *ps->p++;
        unary(ps);
        emit(ps, c == '*' ? OP_MUL : OP_DIV, 0);
    }
}

static void expr(parser *ps)
{
    term(ps);
    for (skip(ps); !ps->failed && (*ps->p == '+' || *ps->p == '-'); skip(ps)) {
        char c = *ps->p++;
        term(ps);
        emit(ps, c == '+' ? OP_ADD : OP_SUB, 0);
    }
}

surface_expr *surface_expr_parse(const char *text, char *err, size_t errlen)
{
    size_t len = strlen(text);
    if (len > SURFACE_EXPR_MAX_LEN) {
        snprintf(err, errlen, "expression longer than %d characters", SURFACE_EXPR_MAX_LEN);
        return NULL;
    }
    parser ps = {text, text, malloc((len + 1) * sizeof(insn)), 0, 0, err, errlen, 0};
    surface_expr *e = malloc(sizeof *e);
    if (!ps.code || !e) {
        free(ps.code); free(e);
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    expr(&ps);
    skip(&ps);
    if (!ps.failed && *ps.p)
        perr(&ps, "unexpected character");
    if (ps.failed) {
        free(ps.code); free(e);
        return NULL;
    }
    e->code = ps.code;
    e->n = ps.n;
    return e;
}

void surface_expr_free(surface_expr *e)
{
    if (e) free(e->code);
    free(e);
}

static dual2 d2(double v, double ds, double dt) { dual2 r = {v, ds, dt}; return r; }

/* f(a) with derivative f'(a) by the chain rule. */
static dual2 chain(dual2 a, double f, double fp) { return d2(f, fp * a.ds, fp * a.dt); }

static dual2 dpow(dual2 a, dual2 b)
{
    if (b.ds == 0 && b.dt == 0 && b.v == floor(b.v) && fabs(b.v) <= 1024) {
        int n = (int)fabs(b.v);
        dual2 r = d2(1, 0, 0), x = a;
        for (; n; n >>= 1) { /* square and multiply, with the product rule */
            if (n & 1) r = d2(r.v * x.v, r.ds * x.v + r.v * x.ds, r.dt * x.v + r.v * x.dt);
            x = d2(x.v * x.v, 2 * x.v * x.ds, 2 * x.v * x.dt);
        }
        if (b.v < 0) r = chain(r, 1 / r.v, -1 / (r.v * r.v));
        return r;
    }
    double v = pow(a.v, b.v), la = log(a.v); /* a^b = exp(b ln a) */
    return d2(v, v * (b.ds * la + b.v * a.ds / a.v), v * (b.dt * la + b.v * a.dt / a.v));
}

dual2 surface_expr_eval(const surface_expr *e, double s, double t)
{
    dual2 st[SURFACE_EXPR_MAX_LEN + 1];
    size_t k = 0;
    for (size_t i = 0; i < e->n; i++) {
        const insn *in = &e->code[i];
        dual2 a = k >= 1 ? st[k - 1] : d2(0, 0, 0), b = k >= 2 ? st[k - 2] : d2(0, 0, 0);
        switch (in->op) {
        case OP_NUM: st[k++] = d2(in->num, 0, 0); break;
        case OP_S: st[k++] = d2(s, 1, 0); break;
        case OP_T: st[k++] = d2(t, 0, 1); break;
        case OP_ADD: st[k - 2] = d2(b.v + a.v, b.ds + a.ds, b.dt + a.dt); k--; break;
        case OP_SUB: st[k - 2] = d2(b.v - a.v, b.ds - a.ds, b.dt - a.dt); k--; break;
        case OP_MUL: st[k - 2] = d2(b.v * a.v, b.ds * a.v + b.v * a.ds, b.dt * a.v + b.v * a.dt); k--; break;
        case OP_DIV: st[k - 2] = d2(b.v / a.v, (b.ds * a.v - b.v * a.ds) / (a.v * a.v), (b.dt * a.v - b.v * a.dt) / (a.v * a.v)); k--; break;
        case OP_POW: st[k - 2] = dpow(b, a); k--; break;
        case OP_NEG: st[k - 1] = d2(-a.v, -a.ds, -a.dt); break;
        case OP_SIN: st[k - 1] = chain(a, sin(a.v), cos(a.v)); break;
        case OP_COS: st[k - 1] = chain(a, cos(a.v), -sin(a.v)); break;
        case OP_TAN: st[k - 1] = chain(a, tan(a.v), 1 / (cos(a.v) * cos(a.v))); break;
        case OP_EXP: st[k - 1] = chain(a, exp(a.v), exp(a.v)); break;
        case OP_LOG: st[k - 1] = chain(a, log(a.v), 1 / a.v); break;
        case OP_SQRT: st[k - 1] = chain(a, sqrt(a.v), 0.5 / sqrt(a.v)); break;
        }
    }
    return st[0];
}
