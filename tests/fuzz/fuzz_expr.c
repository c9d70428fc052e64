/* fuzz_expr.c - libFuzzer harness: any bytes as a surface expression, parsed
 * and evaluated with its derivatives.  Built by `make fuzz`; replayed by `make check`. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "input/surface_expr.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char err[160];
    surface_expr *e = surface_expr_parse(text, err, sizeof err);
    if (e) {
        surface_expr_eval(e, 0.5, -1.25);
        surface_expr_eval(e, 0.0, 0.0);
        surface_expr_free(e);
    }
    free(text);
    return 0;
}
