/* cli.h - what the shellrender subcommands share: the one-line error
 * reporter, argument parsing and the subcommands.  The exit codes and their
 * meanings are in exit_codes.h, each command's options in its table
 * (opts/cli_opts.h). */
#ifndef SHELLRENDER_CLI_H
#define SHELLRENDER_CLI_H

#include <stddef.h>
#include <stdio.h>
#include "nrm/fixed.h"
#include "nrm/kernel.h"
#include "nrm/scene.h"
#include "nrm/methods.h"
#include "nrm/reference.h"

#include "exit_codes.h"

/* Print "shellrender CMD: message" as one line on stderr (any progress line
 * cleared first); return code. */
int cli_fail(int code, const char *cmd, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Set by cli_fail(): this run has failed, and cli_main() drops its outputs and notes. */
extern int cli_failed;

/* Parsers: 0 on success, else print the error naming the input and return EXIT_USAGE. */
int cli_parse_vec3(const char *cmd, const char *what, const char *s, nrm_vec3 *out);
/* The same, with nan, inf, -inf, max and -max (FLT_MAX) allowed as components (normalize). */
int cli_parse_vec3_special(const char *cmd, const char *what, const char *s, nrm_vec3 *out);
int cli_parse_size(const char *cmd, const char *what, const char *s, size_t lo, size_t hi, size_t *out);
int cli_parse_method(const char *cmd, const char *s, nrm_method *out);

/* --method LIST and --format LIST where a command runs several (bench,
 * compare, bench --frames): --method may be given more than once, the lists
 * adding up; "all" is every method, "auto" (where allowed) the per-span
 * choice.  A named method runs in each format of the list that it has; an
 * explicit --format it lacks is an error naming both. */
#define CLI_MAX_METHODS 64
typedef struct method_selection {
    unsigned char named[CLI_MAX_METHODS]; /* by registry index */
    int any_named, all, is_auto;
    nrm_format formats[NRM_FORMAT_COUNT];
    size_t nformats;
    int formats_given;
} method_selection;
/* Empty: no method named, the formats fs[0..n-1] by default. */
void cli_selection_init(method_selection *s, const nrm_format *fs, size_t n);
/* One --method LIST; 0, or the exit code after the error. */
int cli_selection_add_methods(const char *cmd, method_selection *s, const char *list, int allow_auto);
/* One --format LIST (each format once). */
int cli_selection_set_formats(const char *cmd, method_selection *s, const char *list);
/* After the options: with no method named (and not all), every method if
 * default_all, else none; then each named method in the formats: an explicit
 * format it lacks is an error, and so is a method in none of the default
 * formats.  0, or the exit code after the error. */
int cli_selection_finish(const char *cmd, method_selection *s, int default_all);
/* Whether registry method i runs in format f in this selection. */
int cli_selection_runs(const method_selection *s, size_t i, nrm_format f);
/* --format LIST: comma-separated format names, each once: out (NRM_FORMAT_COUNT entries) and *n. */
int cli_parse_format_list(const char *cmd, const char *s, nrm_format *out, size_t *n);
/* A comma-separated list of numbers in [lo, hi], at most cap of them. */
int cli_parse_list(const char *cmd, const char *what, const char *s, double lo, double hi, double *out,
                   size_t cap, size_t *n);
/* The same for whole numbers, written in decimal digits only (--threads, --pixels). */
int cli_parse_whole_list(const char *cmd, const char *what, const char *s, double lo, double hi, double *out,
                         size_t cap, size_t *n);

/* Formats (opts/cli_format.c). */
int cli_parse_format(const char *cmd, const char *s, nrm_format *out);
/* Decimal vector to raw format f, rounded; out-of-range components are a usage error. */
int cli_quantize(const char *cmd, const char *what, nrm_format f, nrm_vec3 v, nrm_fx3 *out);
/* A value of format f in decimal: %.9g for f32, exact for fixed formats. */
void cli_print_value(FILE *out, nrm_format f, double v);
/* "f32|q2.13|q16.16": the formats method m runs in, on f. */
void cli_print_formats(FILE *f, nrm_method m);

/* --size WxH, each from 1 to NRM_RASTER_MAX_SIZE (cli_args.c). */
int cli_parse_image_size(const char *cmd, const char *s, int *w, int *h);
/* --size WxH[,WxH...]: at most cap sizes into w[], h[] and *n. */
int cli_parse_image_sizes(const char *cmd, const char *s, int *w, int *h, size_t cap, size_t *n);
/* A colour framebuffer to path: 8-bit sRGB PNG or float EXR by extension, via a temporary file (io/color_output.c). */
struct nrm_framebuffer;
int cli_write_color(const char *cmd, const char *path, const struct nrm_framebuffer *fb);
/* The names of a frame's outputs (cli_write_color's, and --normals-out's,
 * which may be NULL): 0, or EXIT_USAGE after one line unless -o ends in .png
 * or .exr and --normals-out in .exr. */
int cli_check_color_names(const char *cmd, const char *out, const char *normals_out);

/* --gl osmesa|egl, the OpenGL reference's backend (cli_args.c); its getopt entry. */
#include "glref.h"
int cli_parse_gl(const char *cmd, const char *s, glref_backend *out);
#define CLI_OPTION_GL {"gl", required_argument, 0, 'G'}

/* --model nlerp|slerp|dyadic-slerp|parabola (cmd_ref.c). */
int cli_parse_model(const char *cmd, const char *s, nrm_model *out);

/* --method auto's budget when --tolerance is not given. */
#define CLI_AUTO_DEFAULT_TOLERANCE "0.5lv"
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
/* 1 with the budget into *levels where text is one in levels ("0.5lv"), else 0. */
int cli_tolerance_levels(const char *text, double *levels);
int cli_auto_plan(const char *cmd, double tol_rad, double length_weight, struct nrm_auto_plan **out);
void cli_auto_report(FILE *f, const struct nrm_auto_plan *p, const struct nrm_render_stats *st);

/* s ends with suffix, in any case (file extensions: ".PNG" is ".png"). */
int cli_ends_with(const char *s, const char *suffix);

/* The whole command line, argv[0] the program (commands.c). */
int cli_main(int argc, char **argv);
/* Set by the argument fuzzer (tests/fuzz/fuzz_args.c): each subcommand then
 * returns 0 once its arguments are parsed and checked, before it opens a
 * file, renders, measures or writes anything.  `surface`, whose arguments
 * are its whole work, runs in full. */
extern int cli_args_only;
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
/* Their option tables, for the help, the man page and the command list. */
struct cli_command;
extern const struct cli_command cli_cmd_methods, cli_cmd_normalize, cli_cmd_span, cli_cmd_table, cli_cmd_bench,
    cli_cmd_bench_frames, cli_cmd_scene, cli_cmd_surface, cli_cmd_render, cli_cmd_bake, cli_cmd_ref, cli_cmd_diff,
    cli_cmd_compare, cli_cmd_view;

#endif
