/* bake_source.c - a baked scene as C source (bake_source.h). */
#include <stdio.h>
#include "fixed/bake_source.h"

/* A C string literal of s: only printable ASCII, quotes and backslashes escaped. */
static void put_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c >= 32 && c < 127) fputc(c, f);
        else fprintf(f, "\\%03o", c);
    }
    fputc('"', f);
}

/* Before element i of a list laid out `per` a line. */
static const char *sep(size_t i, size_t per) { return i == 0 ? "\n    " : i % per ? ", " : ",\n    "; }

static void put_u16s(FILE *f, const char *decl, const uint16_t *v, size_t n)
{
    fprintf(f, "%s[%zu] = {", decl, n ? n : 1);
    for (size_t i = 0; i < n; i++)
        fprintf(f, "%s%u", sep(i, 16), v[i]);
    fputs(n ? "\n};\n" : "0};\n", f);
}

static void put_scene(FILE *f, const nrm_baked *b)
{
    const nrm_fxr_scene *s = &b->scene;
    fprintf(f, "static const nrm_fxr_vertex vertices[%u] = {", s->vertex_count ? s->vertex_count : 1);
    for (uint32_t i = 0; i < s->vertex_count; i++) {
        const nrm_fxr_vertex *v = &s->vertices[i];
        fprintf(f, "%s{{%d, %d, %d}, {%d, %d, %d}}", sep(i, 3), v->p[0], v->p[1], v->p[2], v->n[0], v->n[1], v->n[2]);
    }
    fputs("\n};\n", f);
    uint32_t tris = 0;
    for (uint32_t i = 0; i < s->mesh_count; i++)
        tris = s->meshes[i].first + s->meshes[i].count > tris ? s->meshes[i].first + s->meshes[i].count : tris;
    put_u16s(f, "static const uint16_t indices", s->indices, 3 * (size_t)tris);
    fprintf(f, "static const nrm_fxr_mesh meshes[%u] = {", s->mesh_count ? s->mesh_count : 1);
    for (uint32_t i = 0; i < s->mesh_count; i++)
        fprintf(f, "\n    {%u, %u, %u, %d},", s->meshes[i].first, s->meshes[i].count, s->meshes[i].material,
                (int)s->meshes[i].back);
    fputs("\n};\n", f);
    for (uint32_t i = 0; i < s->material_count; i++) {
        char decl[48];
        snprintf(decl, sizeof decl, "static const uint16_t pow%u", i);
        put_u16s(f, decl, s->materials[i].pow, NRM_FXR_POW_N + 1);
    }
    fprintf(f, "static const nrm_fxr_material materials[%u] = {", s->material_count ? s->material_count : 1);
    for (uint32_t i = 0; i < s->material_count; i++) {
        const nrm_fxr_material *m = &s->materials[i];
        fprintf(f, "\n    {{%u, %u, %u}, {%u, %u, %u}, {%u, %u, %u}, pow%u},", m->ambient[0], m->ambient[1], m->ambient[2],
                m->diffuse[0], m->diffuse[1], m->diffuse[2], m->specular[0], m->specular[1], m->specular[2], i);
    }
    fputs(s->material_count ? "\n};\n" : "{{0}}};\n", f);
    fprintf(f, "static const nrm_fxr_light lights[%u] = {", s->light_count ? s->light_count : 1);
    for (uint32_t i = 0; i < s->light_count; i++) {
        const nrm_fxr_light *l = &s->lights[i];
        fprintf(f, "\n    {%d, {%d, %d, %d}, {%u, %u, %u}},", (int)l->point, l->v[0], l->v[1], l->v[2], l->color[0],
                l->color[1], l->color[2]);
    }
    fputs(s->light_count ? "\n};\n" : "{0}};\n", f);
    fprintf(f, "const nrm_fxr_scene nrm_baked_scene = {\n    %d, %d,\n    {", (int)s->width, (int)s->height);
    for (int r = 0; r < 4; r++)
        fprintf(f, "{%ld, %ld, %ld, %ld}%s", (long)s->m[r][0], (long)s->m[r][1], (long)s->m[r][2], (long)s->m[r][3],
                r < 3 ? ", " : "},\n");
    fprintf(f, "    {%d, %d, %d},\n    vertices, %u, indices, meshes, %u, materials, %u, lights, %u\n};\n", s->eye[0],
            s->eye[1], s->eye[2], s->vertex_count, s->mesh_count, s->material_count, s->light_count);
}

static void put_plan(FILE *f, const nrm_fxr_plan *p)
{
    fprintf(f, "static const uint32_t plan_d_upper[%u] = {", p->psi_bins);
    for (uint32_t i = 0; i < p->psi_bins; i++)
        fprintf(f, "%s%lu", i ? ", " : "", (unsigned long)p->d_upper[i]);
    fprintf(f, "};\nstatic const uint16_t plan_h_upper[%u] = {", p->highlight_bins > 1 ? p->highlight_bins - 1 : 1);
    for (uint32_t i = 0; i + 1 < p->highlight_bins; i++)
        fprintf(f, "%s%u", i ? ", " : "", p->h_upper[i]);
    if (p->highlight_bins < 2)
        fputs("0", f);
    uint32_t n = p->highlight_bins * NRM_FXR_PLAN_RATIOS * (p->psi_bins + 1) * p->length_bins;
    fprintf(f, "};\nstatic const nrm_fxr_kernel plan_cell[%u] = {", n);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "%s{%u, %u, %u}", sep(i, 6), p->cell[i].format, p->cell[i].span, p->cell[i].norm);
    fprintf(f, "\n};\nstatic const nrm_fxr_plan plan = {%u, %u, %u, plan_d_upper, plan_h_upper, plan_cell};\n"
               "const nrm_fxr_plan *const nrm_baked_plan = &plan;\n", p->psi_bins, p->length_bins, p->highlight_bins);
}

int bake_source_write(const char *path, const void *ctx, char *err, size_t errlen)
{
    const bake_source *bs = ctx;
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, errlen, "cannot create it");
        return 1;
    }
    fputs("/* A scene baked for the integer pipeline (nrm/fixed_raster.h), made by\n *   ", f);
    for (const char *c = bs->command; *c; c++) /* no comment terminator from the command line */
        fputc(*c == '*' && c[1] == '/' ? '_' : *c, f);
    fputs("\n * Do not edit: bake it again. */\n#include <stddef.h>\n#include \"nrm/fixed_raster.h\"\n\n", f);
    fputs("const char nrm_baked_name[] = ", f);
    put_string(f, bs->name);
    fputs(";\n", f);
    put_scene(f, bs->baked);
    if (bs->plan)
        put_plan(f, bs->plan);
    else
        fputs("const nrm_fxr_plan *const nrm_baked_plan = NULL;\n", f);
    int bad = ferror(f);
    if (fclose(f) || bad) {
        snprintf(err, errlen, "write error");
        return 1;
    }
    return 0;
}
