/* cli_opts.h - each command's options as one table (cli_command), from
 * which come its getopt_long() parsing, its GNU-style --help and the man
 * page: a synopsis, a one-line description, one option a line with its
 * argument and default, then the exit codes (exit_codes.c).
 *
 * Every command also takes -h/--help and -q/--quiet (no progress and no
 * notes on stderr; diff gives -q idiff's meaning).  An old spelling kept for
 * one release is an entry with renamed_to set: it works as before, prints a
 * one-line note on stderr after the options are read (unless --quiet), and
 * is left out of --help.
 *
 * --json[=FILE] and --csv[=FILE] (CLI_OPT_JSON, CLI_OPT_CSV): no FILE or
 * "-" is stdout; after a space, the next argument is taken as FILE when it
 * is "-" or ends in .json (.csv), so that `diff --json A.png B.png` still
 * reads A.png as an image; any other name needs the "=" form. */
#ifndef SHELLRENDER_CLI_OPTS_H
#define SHELLRENDER_CLI_OPTS_H

#include <getopt.h>
#include <stddef.h>
#include "exit_codes.h"

enum { CLI_NOARG, CLI_ARG, CLI_OPTARG };

typedef struct cli_opt {
    int id;                 /* > 0, what cli_next() returns: a character, or a code from 0x100 */
    char short_name;        /* 0: none */
    const char *name;       /* the long name, without "--" */
    int arg;                /* CLI_NOARG, CLI_ARG or CLI_OPTARG */
    const char *metavar;    /* the argument's name in --help: NAME, LIST, WxH, FILE */
    const char *help;       /* one line */
    const char *dflt;       /* the default, as --help shows it; NULL: none */
    const char *renamed_to; /* an old spelling: what replaces it (the note says so); not in --help */
} cli_opt;

/* Command flags. */
enum {
    CLI_SINGLE_DASH = 1u << 0,     /* long options with one dash too (idiff's -warn): getopt_long_only() */
    CLI_NUMBER_OPERANDS = 1u << 1, /* operands such as -1,0,0 are numbers, not options (normalize) */
    CLI_OWN_QUIET = 1u << 2        /* the command's table has its own -q (diff) */
};

typedef struct cli_command {
    const char *name;     /* "render", or "bench --frames" */
    const char *operands; /* the synopsis after [OPTION]...: "[SCENE]", "A B", ""; NULL: no [OPTION]... */
    const char *summary;  /* one line */
    const char *more;     /* lines after the options (keys, notes), or NULL */
    const cli_opt *opts;  /* ends with an entry whose id is 0 */
    unsigned exits;       /* CLI_EXITS_* */
    unsigned flags;       /* CLI_SINGLE_DASH, ... */
} cli_command;

/* The shared entries.  --json and --csv return these ids with the file ("-": stdout). */
enum { CLI_ID_JSON = 0x180, CLI_ID_CSV, CLI_ID_QUIET, CLI_ID_HELP, CLI_ID_FORCE, CLI_ID_ALLOW_OUTSIDE };
#define CLI_OPT_JSON {CLI_ID_JSON, 0, "json", CLI_OPTARG, "FILE", "the results as JSON (docs/json.md) on stdout, or in FILE", NULL, NULL}
#define CLI_OPT_CSV {CLI_ID_CSV, 0, "csv", CLI_OPTARG, "FILE", "the results as CSV on stdout, or in FILE", NULL, NULL}
/* Taken by cli_next() itself, which sets cli_force and cli_allow_outside_paths. */
#define CLI_OPT_FORCE {CLI_ID_FORCE, 0, "force", CLI_NOARG, NULL, "replace an output that is not a regular file (a symbolic link, a device)", NULL, NULL}
#define CLI_OPT_ALLOW_OUTSIDE {CLI_ID_ALLOW_OUTSIDE, 0, "allow-outside-paths", CLI_NOARG, NULL, "read buffer files outside the scene's directory (docs/input-limits.md)", NULL, NULL}
#define CLI_OPT_END {0, 0, NULL, 0, NULL, NULL, NULL, NULL}

#define CLI_MAX_OPTS 48
#define CLI_MAX_OPERANDS 16
#define CLI_MAX_NOTES 8

typedef struct cli_parser {
    const cli_command *cmd;
    int argc;
    char **argv;  /* the command's arguments (argv[0] its name), perhaps rearranged (CLI_NUMBER_OPERANDS) */
    struct option lo[CLI_MAX_OPTS + 3];
    char shorts[3 * CLI_MAX_OPTS + 8];
    const cli_opt *renamed[CLI_MAX_NOTES]; /* old spellings met, for the notes */
    size_t nrenamed;
    const char *untaken; /* an argument after --json/--csv that was not taken as its file (for the hint) */
    int rc;              /* after cli_next() < 0: what the command returns (0 after --help) */
    /* after the end: the operands */
    const char *ops[CLI_MAX_OPERANDS];
    int nops;
} cli_parser;

/* Start parsing argv (argv[0] the command's name) by cmd's table. */
void cli_parse_begin(cli_parser *p, const cli_command *cmd, int argc, char **argv);
/* The next option's id, with *arg its argument (NULL where it takes none;
 * "-" for --json or --csv without a file); 0 at the end, when p->ops holds
 * the operands and the notes for old spellings are printed; -1 when the
 * command is to return p->rc now (0 after --help, EXIT_USAGE after a bad
 * option, reported). */
int cli_next(cli_parser *p, const char **arg);
/* After the end: a usage error unless the operands number from min to max
 * (-1: any), naming what is wrong; 0 when they do. */
int cli_operands(cli_parser *p, int min, int max);

/* The command's --help on f. */
void cli_print_help(FILE *f, const cli_command *cmd);
/* Set by -q/--quiet: no progress and no notes on stderr. */
extern int cli_quiet;
/* Set by --force: output_commit() replaces what is not a regular file. */
extern int cli_force;
/* Set by --allow-outside-paths: a scene's buffer uris may leave its directory (gltf_check.h). */
extern int cli_allow_outside_paths;
/* A one-line note on stderr, "shellrender CMD: ..." (nothing under --quiet),
 * held until cli_notes_flush(): progress_begin() (the work starts) and
 * cli_main() after a success flush them, cli_fail() drops them, so that an
 * error is the one line. */
void cli_note(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void cli_notes_flush(void);
void cli_notes_drop(void);

#endif
