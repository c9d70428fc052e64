/* json_out.h - every --json output through cJSON (Debian's libcjson), so that
 * it is valid JSON for any file name.  A non-finite number is written as null
 * with a flag beside it: "KEY": null, "KEY_is": "inf" | "-inf" | "nan". */
#ifndef SHELLRENDER_JSON_OUT_H
#define SHELLRENDER_JSON_OUT_H

#include <stdio.h>
#include <cjson/cJSON.h>

/* Add number v to object o under key (null and its flag when not finite). */
void json_number(cJSON *o, const char *key, double v);
/* Print o (compact, one line) and a newline to f, then free it; 0, or -1 when
 * out of memory (nothing printed). */
int json_print(FILE *f, cJSON *o);

#endif
