/* glref_internal.h - internal to glref/: the shader sources. */
#ifndef GLREF_INTERNAL_H
#define GLREF_INTERNAL_H

extern const char *const glref_vertex_src;
extern const char *const glref_fragment_nlerp_src;
extern const char *const glref_vertex_span_src;
extern const char *const glref_geometry_span_src;
extern const char *const glref_fragment_span_src;
extern const char *const glref_fragment_span_main_src;

#endif
