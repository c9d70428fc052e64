/* commands.c - the subcommand table and the dispatcher behind main(). */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "io/output_file.h"
#include "nrm/version.h"
#include "opts/cli_opts.h"

int cli_args_only;

static const struct {
    int (*run)(int, char **);
    const cli_command *spec;
} commands[] = {
    {cmd_methods, &cli_cmd_methods}, {cmd_normalize, &cli_cmd_normalize}, {cmd_span, &cli_cmd_span},
    {cmd_table, &cli_cmd_table},     {cmd_render, &cli_cmd_render},       {cmd_bake, &cli_cmd_bake},
    {cmd_ref, &cli_cmd_ref},         {cmd_diff, &cli_cmd_diff},           {cmd_compare, &cli_cmd_compare},
    {cmd_scene, &cli_cmd_scene},     {cmd_surface, &cli_cmd_surface},     {cmd_view, &cli_cmd_view},
    {cmd_bench, &cli_cmd_bench},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
    fprintf(f, "Usage: shellrender COMMAND [OPTION]... [ARGUMENT]...\n"
               "The command line of libnormal: normalization methods, a software rasterizer, an OpenGL reference.\n"
               "\nCommands:\n");
    for (size_t i = 0; i < NCOMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].spec->name, commands[i].spec->summary);
    fprintf(f, "\nOptions:\n"
               "  -h, --help     show this help and exit\n"
               "      --version  show the version and exit\n"
               "\n'shellrender COMMAND --help' (or -h, or 'shellrender help COMMAND') describes one command.\n\n");
    cli_print_exit_codes(f, CLI_EXITS_ALL);
}

/* One command, then what it wrote: stdout checked, its notes shown and its
 * files placed when it succeeded, all dropped when it failed. */
static int run(size_t i, int argc, char **argv)
{
    cli_failed = 0;
    output_stage();
    int rc = commands[i].run(argc, argv);
    if (!cli_failed && (fflush(stdout) != 0 || ferror(stdout)))
        rc = cli_fail(EXIT_CANTCREAT, argv[0], "stdout: write error");
    int placed = output_finish(!cli_failed);
    if (placed)
        rc = placed;
    if (!cli_failed)
        cli_notes_flush();
    cli_notes_drop();
    return rc;
}

int cli_main(int argc, char **argv)
{
    if (argc < 2)
        return cli_fail(EXIT_USAGE, "", "missing command (try 'shellrender --help')");
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "version") == 0) {
        printf("shellrender %s (libnormal %d.%d.%d)\n", NRM_VERSION_STRING, NRM_VERSION_MAJOR, NRM_VERSION_MINOR,
               NRM_VERSION_PATCH);
        return 0;
    }
    if (strcmp(argv[1], "help") == 0 && argc > 2) { /* help COMMAND: that command's --help */
        for (size_t i = 0; i < NCOMMANDS; i++)
            if (strcmp(argv[2], commands[i].spec->name) == 0) {
                cli_print_help(stdout, commands[i].spec);
                return 0;
            }
        return cli_fail(EXIT_USAGE, "help", "unknown command '%s' (try 'shellrender --help')", argv[2]);
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return 0;
    }
    for (size_t i = 0; i < NCOMMANDS; i++)
        if (strcmp(argv[1], commands[i].spec->name) == 0)
            return run(i, argc - 1, argv + 1);
    return cli_fail(EXIT_USAGE, "", "unknown command '%s' (try 'shellrender --help')", argv[1]);
}
