/* glref_shaders.c - the reference's GLSL.  INTERP is replaced by "smooth" or
 * "noperspective".  The shading equals lib/raster_scanline.c's shade(). */
#include "glref_internal.h"

const char *const glref_vertex_src =
    "#version 330 core\n"
    "layout(location = 0) in vec3 a_pos;\n"
    "layout(location = 1) in vec3 a_nrm;\n"
    "uniform mat4 u_vp, u_model;\n"
    "uniform mat3 u_nmat;\n"
    "INTERP out vec3 v_n;\n"
    "INTERP out vec3 v_p;\n"
    "void main() {\n"
    "    vec4 wp = u_model * vec4(a_pos, 1.0);\n"
    "    v_p = wp.xyz;\n"
    "    v_n = normalize(u_nmat * a_nrm);\n"
    "    gl_Position = u_vp * wp;\n"
    "}\n";

const char *const glref_fragment_nlerp_src =
    "#version 330 core\n"
    "INTERP in vec3 v_n;\n"
    "INTERP in vec3 v_p;\n"
    "uniform vec3 u_eye;\n"
    "uniform int u_nlights;\n"
    "uniform int u_ltype[8];\n"   /* 0 directional, 1 point */
    "uniform vec3 u_lvec[8];\n"   /* direction the light travels, or its position */
    "uniform vec3 u_lcolor[8];\n"
    "uniform vec3 u_ambient, u_diffuse, u_specular;\n"
    "uniform float u_shininess;\n"
    "layout(location = 0) out vec4 o_color;\n"
    "layout(location = 1) out vec4 o_normal;\n"
    "void main() {\n"
    "    vec3 n = normalize(v_n);\n"  /* Phong: exact per-pixel normalization */
    "    vec3 v = normalize(u_eye - v_p);\n"
    "    vec3 c = u_ambient;\n"
    "    for (int i = 0; i < u_nlights; i++) {\n"
    "        vec3 l = u_ltype[i] == 0 ? -u_lvec[i] : normalize(u_lvec[i] - v_p);\n"
    "        float d = dot(n, l);\n"
    "        if (!(d > 0.0)) continue;\n"
    "        vec3 h = normalize(l + v);\n"
    "        float nh = dot(n, h);\n"
    "        float sp = nh > 0.0 ? pow(nh, u_shininess) : 0.0;\n"
    "        c += u_lcolor[i] * (u_diffuse * d + u_specular * sp);\n"
    "    }\n"
    "    o_color = vec4(c, 1.0);\n"
    "    o_normal = vec4(n, 1.0);\n"
    "}\n";
