/* json_out.c - JSON through cJSON (json_out.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "io/json_out.h"

void json_number(cJSON *o, const char *key, double v)
{
    if (isfinite(v)) {
        cJSON_AddNumberToObject(o, key, v);
        return;
    }
    char flag[128];
    snprintf(flag, sizeof flag, "%s_is", key);
    cJSON_AddNullToObject(o, key);
    cJSON_AddStringToObject(o, flag, isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
}

int json_print(FILE *f, cJSON *o)
{
    char *s = o ? cJSON_PrintUnformatted(o) : NULL;
    cJSON_Delete(o);
    if (!s)
        return -1;
    fputs(s, f);
    fputc('\n', f);
    free(s);
    return 0;
}
