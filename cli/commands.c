/* commands.c - the subcommand table and the dispatcher behind main(). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "nrm/version.h"

int cli_args_only;

void cli_getopt_reset(void)
{
    opterr = 0;
    optind = 0; /* glibc: 0 re-initializes getopt, dropping any state left from an earlier argument vector */
}

static const struct {
    const char *name;
    int (*run)(int, char **);
    const char *summary;
} commands[] = {
    {"methods", cmd_methods, "list every method: source, cost, error"},
    {"normalize", cmd_normalize, "normalize one vector: --method NAME [--format F] X,Y,Z"},
    {"span", cmd_span, "interpolate a span: --method NAME --from X,Y,Z --to X,Y,Z --pixels M [--format F] [--csv]"},
    {"table", cmd_table, "measure every method's worst error: [--angles LIST] [--pixels LIST] [--format F] [--csv]"},
    {"render", cmd_render, "draw a scene with the software rasterizer: [SCENE] [-o FILE] [--method NAME] [--size WxH]"},
    {"bake", cmd_bake, "a scene as fixed-point C data for the Cortex-M0 target: [SCENE] -o FILE.c [--size WxH]"},
    {"ref", cmd_ref, "draw a scene with the OpenGL reference: [SCENE] [-o FILE] [--size WxH]"},
    {"diff", cmd_diff, "compare two PNG or EXR images: A B [--warn T] [--fail T] [-o DIFF.png] [--json]"},
    {"compare", cmd_compare, "every method beside OpenGL: [SCENE] [--methods LIST] [--size WxH] [--repeat N] [--json]"},
    {"scene", cmd_scene, "load and describe a scene: [SCENE] [--normals MODE] [--weight W] [--list]"},
    {"surface", cmd_surface, "point and true normal of V(s,t): --x EXPR --y EXPR --z EXPR --at S,T"},
    {"view", cmd_view, "an interactive window, software beside OpenGL: [SCENE] [--method NAME|auto] [--size WxH]"},
    {"bench", cmd_bench, "time and error of every method and format: [--methods LIST] [--spans LIST] [--angles LIST] [--csv FILE] [--plot FILE.svg]"},
};

static void usage(FILE *f)
{
    fprintf(f, "usage: shellrender COMMAND [OPTIONS]\n\ncommands:\n");
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    fprintf(f, "\n'shellrender COMMAND --help' or 'shellrender help COMMAND' describes one command;\n"
               "'shellrender --version' prints the version.\n");
}

int cli_main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "version") == 0) {
        printf("shellrender %s (libnormal %d.%d.%d)\n", NRM_VERSION_STRING, NRM_VERSION_MAJOR, NRM_VERSION_MINOR,
               NRM_VERSION_PATCH);
        return 0;
    }
    if (strcmp(argv[1], "help") == 0 && argc > 2) { /* help COMMAND: that command's --help */
        for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
            if (strcmp(argv[2], commands[i].name) == 0) {
                char *args[] = {argv[2], (char *)"--help", NULL};
                return commands[i].run(2, args);
            }
        fprintf(stderr, "shellrender: help: unknown command '%s' (try 'shellrender --help')\n", argv[2]);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return 0;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(argv[1], commands[i].name) == 0)
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "shellrender: unknown command '%s' (try 'shellrender --help')\n", argv[1]);
    return EXIT_USAGE;
}
