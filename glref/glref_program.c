/* glref_program.c - the reference's programs: parts joined after a
 * "#version" line and SPECULAR, INTERP replaced, compiled and linked, the
 * uniforms located; and the timed path's shade() with the scene's lights
 * written in as constants. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "glref_internal.h"

/* The parts, with each "INTERP" replaced by interp, after the prelude. */
static char *join(const char *prelude, const char *const *parts, size_t nparts, const char *interp)
{
    size_t n = strlen(prelude) + 1, grow = strlen(interp) > 6 ? strlen(interp) - 6 : 0;
    for (size_t i = 0; i < nparts; i++)
        for (const char *p = parts[i]; p && *p; p++)
            n += 1 + (strncmp(p, "INTERP", 6) == 0 ? grow : 0);
    char *text = malloc(n), *o = text;
    if (!text)
        return NULL;
    o += sprintf(o, "%s", prelude);
    for (size_t i = 0; i < nparts; i++)
        for (const char *p = parts[i]; p && *p;) {
            if (strncmp(p, "INTERP", 6) == 0) { o += sprintf(o, "%s", interp); p += 6; }
            else *o++ = *p++;
        }
    *o = '\0';
    return text;
}

/* One line of a GL info log, for a one-line error. */
static void one_line(char *log)
{
    for (char *c = log; *c; c++)
        if (*c == '\n') *c = ' ';
}

static GLuint shader(const gl_api *gl, GLenum type, const glref_program_src *src, const char *const *parts, size_t nparts,
                     char *err, size_t errlen)
{
    char prelude[64];
    snprintf(prelude, sizeof prelude, "#version %d core\n#define SPECULAR %d\n", src->version, src->specular);
    char *text = join(prelude, parts, nparts, src->interp);
    if (!text) {
        snprintf(err, errlen, "out of memory");
        return 0;
    }
    GLuint s = gl->CreateShader(type);
    const GLchar *srcs[1] = {text};
    gl->ShaderSource(s, 1, srcs, NULL);
    gl->CompileShader(s);
    free(text);
    GLint ok;
    gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512];
        gl->GetShaderInfoLog(s, sizeof log, NULL, log);
        one_line(log);
        snprintf(err, errlen, "GLSL: %s", log);
        gl->DeleteShader(s);
        return 0;
    }
    return s;
}

int glref_program_build(const gl_api *gl, const glref_program_src *src, glref_program *p, char *err, size_t errlen)
{
    size_t nf = 0;
    while (nf < 6 && src->fragment[nf])
        nf++;
    GLuint sh[3] = {shader(gl, GL_VERTEX_SHADER, src, &src->vertex, 1, err, errlen), 0, 0};
    if (sh[0] && src->geometry) sh[1] = shader(gl, GL_GEOMETRY_SHADER, src, &src->geometry, 1, err, errlen);
    if (sh[0] && (sh[1] || !src->geometry)) sh[2] = shader(gl, GL_FRAGMENT_SHADER, src, src->fragment, nf, err, errlen);
    *p = (glref_program){0};
    if (sh[2]) {
        p->id = gl->CreateProgram();
        for (int i = 0; i < 3; i++) if (sh[i]) gl->AttachShader(p->id, sh[i]);
        gl->LinkProgram(p->id);
        GLint ok;
        gl->GetProgramiv(p->id, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[400];
            gl->GetProgramInfoLog(p->id, sizeof log, NULL, log);
            one_line(log);
            snprintf(err, errlen, "GLSL: the program does not link: %s", log);
            gl->DeleteProgram(p->id);
            p->id = 0;
        }
    }
    for (int i = 0; i < 3; i++) if (sh[i]) gl->DeleteShader(sh[i]);
    if (!p->id)
        return 0;
    p->vp = gl->GetUniformLocation(p->id, "u_vp");
    p->eye = gl->GetUniformLocation(p->id, "u_eye");
    p->model = gl->GetUniformLocation(p->id, "u_model");
    p->nmat = gl->GetUniformLocation(p->id, "u_nmat");
    p->ambient = gl->GetUniformLocation(p->id, "u_ambient");
    p->diffuse = gl->GetUniformLocation(p->id, "u_diffuse");
    p->specular = gl->GetUniformLocation(p->id, "u_specular");
    p->shininess = gl->GetUniformLocation(p->id, "u_shininess");
    return 1;
}

/* "vec3(x, y, z)" with every float exact (9 significant digits), scaled by sign. */
static int vec3_literal(char *o, size_t n, nrm_vec3 v, float sign)
{
    return snprintf(o, n, "vec3(%.8e, %.8e, %.8e)", (double)(sign * v.x), (double)(sign * v.y), (double)(sign * v.z));
}

char *glref_lights_constant_src(const nrm_scene *s)
{
    size_t n = 256 + 256 * s->light_count;
    char *text = malloc(n), *o = text, *end = text + n;
    if (!text)
        return NULL;
    o += snprintf(o, (size_t)(end - o), "vec3 shade(vec3 n, vec3 p) {\n%s    vec3 c = u_ambient;\n",
                  /* no specular: v is not needed */
                  "#if SPECULAR\n    vec3 v = normalize(u_eye - p);\n#else\n    vec3 v = vec3(0.0);\n#endif\n");
    for (size_t i = 0; i < s->light_count; i++) {
        const nrm_light *l = &s->lights[i];
        char lv[128], lc[128];
        if (l->type == NRM_LIGHT_DIRECTIONAL) {
            vec3_literal(lv, sizeof lv, l->direction, -1.0f); /* towards the light */
        } else {
            char pos[112];
            vec3_literal(pos, sizeof pos, l->position, 1.0f);
            snprintf(lv, sizeof lv, "normalize(%s - p)", pos);
        }
        vec3_literal(lc, sizeof lc, nrm_v3(l->color[0], l->color[1], l->color[2]), 1.0f);
        o += snprintf(o, (size_t)(end - o), "    c += light_term(n, v, %s, %s);\n", lv, lc);
    }
    snprintf(o, (size_t)(end - o), "    return c;\n}\n");
    return text;
}
