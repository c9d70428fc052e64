/* cli.h - what the shellrender subcommands share: exit codes, the one-line
 * error reporter, and argument parsing.
 *
 * Exit codes (documented in README.md):
 *   0  success
 *   1, 2, 4 `diff`'s (warning, failure (different sizes too, as idiff), unreadable image)
 *   64 usage: unknown subcommand or option, malformed or out-of-range argument
 *   65 bad input data: a malformed scene file, or input the library rejects
 *   66 an input file that cannot be opened
 *   69 no OpenGL context could be made, no display for `view`, no gnuplot for `bench --plot`
 *   70 internal error (out of memory)
 *   73 an output file that cannot be written */
#ifndef SHELLRENDER_CLI_H
#define SHELLRENDER_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "nrm/fixed.h"
#include "nrm/kernel.h"
#include "nrm/scene.h"
#include "nrm/methods.h"
#include "nrm/reference.h"

enum { EXIT_USAGE = 64, EXIT_DATA = 65, EXIT_UNAVAILABLE = 69, EXIT_INTERNAL = 70 };

/* Print "shellrender CMD: message" as one line on stderr; return code. */
int cli_fail(int code, const char *cmd, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Parsers: 0 on success, else print the error naming the input and return EXIT_USAGE. */
int cli_parse_vec3(const char *cmd, const char *what, const char *s, nrm_vec3 *out);
/* The same, with nan, inf, -inf, max and -max (FLT_MAX) allowed as components (normalize). */
int cli_parse_vec3_special(const char *cmd, const char *what, const char *s, nrm_vec3 *out);
int cli_parse_size(const char *cmd, const char *what, const char *s, size_t lo, size_t hi, size_t *out);
int cli_parse_method(const char *cmd, const char *s, nrm_method *out);
/* --methods: "all", or comma-separated names; wanted[i] (nrm_method_count()
 * entries) is 1 for each registry entry named.  0, or the exit code after the error. */
int cli_parse_method_set(const char *cmd, const char *s, unsigned char *wanted);
/* With --methods naming methods (not "all"): each runs in every format of
 * fs[0..nf-1]; 0, or the exit code after the error naming the pair. */
int cli_check_method_formats(const char *cmd, const char *methods, const unsigned char *wanted, const nrm_format *fs,
                             size_t nf);
/* --formats: comma-separated format names, each once: out (NRM_FORMAT_COUNT entries) and *n. */
int cli_parse_format_list(const char *cmd, const char *s, nrm_format *out, size_t *n);
/* A comma-separated list of numbers in [lo, hi], at most cap of them. */
int cli_parse_list(const char *cmd, const char *what, const char *s, double lo, double hi, double *out,
                   size_t cap, size_t *n);

/* Formats (opts/cli_format.c). */
int cli_parse_format(const char *cmd, const char *s, nrm_format *out);
/* Decimal vector to raw format f, rounded; out-of-range components are a usage error. */
int cli_quantize(const char *cmd, const char *what, nrm_format f, nrm_vec3 v, nrm_fx3 *out);
/* A value of format f in decimal: %.9g for f32, exact for fixed formats. */
void cli_print_value(nrm_format f, double v);
/* "f32|q2.13|q16.16": the formats method m runs in. */
void cli_print_formats(nrm_method m);

/* --size WxH, each from 1 to NRM_RASTER_MAX_SIZE (cli_args.c). */
int cli_parse_image_size(const char *cmd, const char *s, int *w, int *h);
/* A colour framebuffer to path: 8-bit sRGB PNG or float EXR by extension, via a temporary file (io/color_output.c). */
struct nrm_framebuffer;
int cli_write_color(const char *cmd, const char *path, const struct nrm_framebuffer *fb);

/* --gl osmesa|egl, the OpenGL reference's backend (cli_args.c); its getopt entry. */
#include "glref.h"
int cli_parse_gl(const char *cmd, const char *s, glref_backend *out);
#define CLI_OPTION_GL {"gl", required_argument, 0, 'G'}

/* --model nlerp|slerp|dyadic-slerp|parabola (cmd_ref.c). */
int cli_parse_model(const char *cmd, const char *s, nrm_model *out);

/* --method auto (cli_auto.c): the budget as an angle ("0.05deg": it bounds
 * the angle plus the length error, length weight 1) or as 8-bit levels
 * ("0.5lv": through the scene's largest level slopes per radian of turn and
 * per unit of length error, the angle budget and the length error's weight
 * against it, above 0), the plan, and the shares it chose. */
struct nrm_auto_plan;
struct nrm_render_stats;
int cli_auto_tolerance(const char *cmd, const char *text, const nrm_scene *s, double *tol_rad, double *length_weight);
/* The same for pixels whose N.H is at most h_max for every light (the
 * integer pipeline's plan by highlight, cli/fixed/target_plan.c). */
int cli_auto_tolerance_below(const char *cmd, const char *text, const nrm_scene *s, double h_max, double *tol_rad,
                             double *length_weight);
int cli_auto_plan(const char *cmd, double tol_rad, double length_weight, struct nrm_auto_plan **out);
void cli_auto_report(FILE *f, const struct nrm_auto_plan *p, const struct nrm_render_stats *st);

/* s ends with suffix, in any case (file extensions: ".PNG" is ".png"). */
int cli_ends_with(const char *s, const char *suffix);

/* Report a getopt failure; optind_after is getopt's optind after it returned '?'. */
int cli_bad_option(const char *cmd, char **argv, int optind_after);
/* A copy of argv (free() it) in which positional arguments such as "-1,0,0"
 * follow a "--", so that getopt does not read them as options.  NULL if out of memory. */
char **cli_protect_negative_numbers(int argc, char **argv);

/* The whole command line, argv[0] the program (commands.c). */
int cli_main(int argc, char **argv);
/* Set by the argument fuzzer (tests/fuzz/fuzz_args.c): each subcommand then
 * returns 0 once its arguments are parsed and checked, before it opens a
 * file, renders, measures or writes anything.  `surface`, whose arguments
 * are its whole work, runs in full. */
extern int cli_args_only;
/* Start getopt afresh on a new argument vector (opterr off: cli_bad_option reports). */
void cli_getopt_reset(void);

/* Subcommands: argv[0] is the subcommand's name. */
int cmd_methods(int argc, char **argv);
int cmd_normalize(int argc, char **argv);
int cmd_span(int argc, char **argv);
int cmd_table(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_scene(int argc, char **argv);
int cmd_surface(int argc, char **argv);
int cmd_render(int argc, char **argv);
int cmd_bake(int argc, char **argv);
int cmd_ref(int argc, char **argv);
int cmd_diff(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_view(int argc, char **argv);

#endif
