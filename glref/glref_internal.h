/* glref_internal.h - internal to glref/: the shader parts
 * (glref_shaders.c) and the programs made of them (glref_program.c). */
#ifndef GLREF_INTERNAL_H
#define GLREF_INTERNAL_H

#include <stddef.h>
#include "gl_api.h"
#include "nrm/scene.h"

extern const char *const glref_vertex_src;
extern const char *const glref_shading_src;
extern const char *const glref_lights_uniform_src;
extern const char *const glref_fragment_nlerp_src;
extern const char *const glref_fragment_timed_src;
extern const char *const glref_vertex_span_src;
extern const char *const glref_geometry_span_src;
extern const char *const glref_fragment_span_src;
extern const char *const glref_fragment_span_main_src;

/* A program's uniform locations, looked up once when it links. */
typedef struct glref_program {
    GLuint id;
    GLint vp, eye, model, nmat, ambient, diffuse, specular, shininess;
} glref_program;

/* What a program is made of: the GLSL version, SPECULAR, the vertex,
 * optional geometry and fragment parts (the fragment's are joined in
 * order, NULL-terminated), INTERP. */
typedef struct glref_program_src {
    int version; /* 330 or 400 */
    int specular;
    const char *vertex, *geometry;
    const char *fragment[6];
    const char *interp;
} glref_program_src;

/* Compile and link src; 0 (id 0) with a one-line message in err. */
int glref_program_build(const gl_api *gl, const glref_program_src *src, glref_program *p, char *err, size_t errlen);
/* shade(n, p) for scene s with its lights as constants (at most 8):
 * the timed path's specialisation of glref_lights_uniform_src.  A string
 * the caller frees, or NULL when out of memory. */
char *glref_lights_constant_src(const nrm_scene *s);

#endif
