/* surface_expr.h - expressions in s and t with exact partial derivatives, for
 * analytic surfaces X(s,t), Y(s,t), Z(s,t) (the seed paper's V(s,t)).
 *
 * Grammar: numbers, s, t, pi, + - * / ^ (right-associative, binds tighter
 * than unary minus: -t^2 = -(t^2)), parentheses, and sin cos tan exp log sqrt.
 * Derivatives are forward-mode automatic differentiation on dual numbers,
 * exact to rounding (not finite differences).  x^n for a constant integer n
 * is a product, valid for any x; other powers need x > 0 (else NaN).
 * Limits: SURFACE_EXPR_MAX_LEN characters and SURFACE_EXPR_MAX_DEPTH nesting. */
#ifndef SHELLRENDER_SURFACE_EXPR_H
#define SHELLRENDER_SURFACE_EXPR_H

#include <stddef.h>

#define SURFACE_EXPR_MAX_LEN 4096
#define SURFACE_EXPR_MAX_DEPTH 64

typedef struct surface_expr surface_expr;

/* A value and its partial derivatives d/ds, d/dt. */
typedef struct dual2 { double v, ds, dt; } dual2;

/* Parse text; NULL on error, with a one-line message (naming the position) in err. */
surface_expr *surface_expr_parse(const char *text, char *err, size_t errlen);
void surface_expr_free(surface_expr *e);
dual2 surface_expr_eval(const surface_expr *e, double s, double t);

#endif
