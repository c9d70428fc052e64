/* cli_opts.c - parsing and --help from a command's table (cli_opts.h). */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "cli.h"
#include "opts/cli_opts.h"

int cli_quiet, cli_force, cli_allow_outside_paths;

/* Notes wait here until the step that issued them has succeeded (cli_notes_flush()). */
static char notes[4096];
static size_t notes_len;

void cli_notes_flush(void)
{
    fwrite(notes, 1, notes_len, stderr);
    notes_len = 0;
}

void cli_notes_drop(void)
{
    notes_len = 0;
}

void cli_note(const char *cmd, const char *fmt, ...)
{
    if (cli_quiet)
        return;
    char line[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = snprintf(line, sizeof line, "shellrender %s: ", cmd);
    if (n > 0 && (size_t)n < sizeof line)
        vsnprintf(line + n, sizeof line - (size_t)n, fmt, ap);
    va_end(ap);
    size_t len = strlen(line);
    if (notes_len + len + 1 > sizeof notes)
        cli_notes_flush();
    memcpy(notes + notes_len, line, len);
    notes[notes_len + len] = '\n';
    notes_len += len + 1;
}

static size_t count_opts(const cli_command *cmd)
{
    size_t n = 0;
    while (cmd->opts && cmd->opts[n].id)
        n++;
    return n;
}

/* The entry a getopt result stands for: by its long index, else by its character. */
static const cli_opt *entry_for(const cli_command *cmd, int c, int longindex)
{
    size_t n = count_opts(cmd);
    if (longindex >= 0 && (size_t)longindex < n)
        return &cmd->opts[longindex];
    for (size_t i = 0; i < n; i++)
        if (c > 0 && c < 0x100 ? cmd->opts[i].short_name == c : cmd->opts[i].id == c)
            return &cmd->opts[i];
    return NULL;
}

/* Does argument a (an option) take the next argument as its value? */
static int takes_value(const cli_command *cmd, const char *a)
{
    size_t n = count_opts(cmd);
    if (a[0] != '-' || a[1] == '\0')
        return 0;
    if (a[1] == '-' || (cmd->flags & CLI_SINGLE_DASH && a[2])) {
        const char *name = a + (a[1] == '-' ? 2 : 1);
        if (strchr(name, '='))
            return 0;
        size_t len = strlen(name);
        for (size_t i = 0; i < n; i++)
            if (strncmp(cmd->opts[i].name, name, len) == 0 && cmd->opts[i].arg == CLI_ARG)
                return 1;
        return 0;
    }
    for (size_t i = 0; i < n; i++)
        if (cmd->opts[i].short_name == a[1] && cmd->opts[i].arg == CLI_ARG)
            return a[2] == '\0';
    return 0;
}

static int is_number_operand(const cli_command *cmd, char **argv, int i)
{
    const char *a = argv[i];
    if (a[0] != '-')
        return 0;
    int number_like = isdigit((unsigned char)a[1]) || a[1] == '.' || strncasecmp(a + 1, "inf", 3) == 0 ||
                      strncasecmp(a + 1, "max", 3) == 0;
    return number_like && !(i > 1 && takes_value(cmd, argv[i - 1]));
}

/* The "--" put in by move_number_operands(), which no option takes as its value. */
static const char inserted_end[] = "--";

/* getopt reads "-1,0,0" as options: such operands move behind a "--",
 * before anything the user already put there. */
static char **move_number_operands(const cli_command *cmd, int argc, char **argv)
{
    char **out = malloc((size_t)(argc + 2) * sizeof *out);
    if (!out)
        return NULL;
    int n = 0, end = 1;
    while (end < argc && strcmp(argv[end], "--") != 0)
        end++;
    out[n++] = argv[0];
    for (int i = 1; i < end; i++)
        if (!is_number_operand(cmd, argv, i))
            out[n++] = argv[i];
    out[n++] = (char *)inserted_end;
    for (int i = 1; i < end; i++)
        if (is_number_operand(cmd, argv, i))
            out[n++] = argv[i];
    for (int i = end + 1; i < argc; i++)
        out[n++] = argv[i];
    out[n] = NULL;
    return out;
}

/* The rearranged argument vector of the last parse (CLI_NUMBER_OPERANDS):
 * kept until the next, since a command may return from inside its loop. */
static char **rearranged;

void cli_parse_begin(cli_parser *p, const cli_command *cmd, int argc, char **argv)
{
    memset(p, 0, sizeof *p);
    p->cmd = cmd;
    p->argc = argc;
    p->argv = argv;
    cli_quiet = cli_force = cli_allow_outside_paths = 0;
    size_t n = count_opts(cmd), k = 0;
    char *s = p->shorts;
    for (size_t i = 0; i < n && k < CLI_MAX_OPTS; i++) {
        const cli_opt *o = &cmd->opts[i];
        p->lo[k++] = (struct option){o->name, o->arg == CLI_NOARG ? no_argument : o->arg == CLI_ARG ? required_argument
                                                                                              : optional_argument,
                                     NULL, o->id};
        if (o->short_name) {
            *s++ = o->short_name;
            if (o->arg == CLI_ARG)
                *s++ = ':';
        }
    }
    if (!(cmd->flags & CLI_OWN_QUIET)) {
        p->lo[k++] = (struct option){"quiet", no_argument, NULL, CLI_ID_QUIET};
        *s++ = 'q';
    }
    p->lo[k++] = (struct option){"help", no_argument, NULL, CLI_ID_HELP};
    *s++ = 'h';
    *s = '\0';
    p->lo[k] = (struct option){NULL, 0, NULL, 0};
    free(rearranged);
    rearranged = NULL;
    if (cmd->flags & CLI_NUMBER_OPERANDS) {
        rearranged = move_number_operands(cmd, argc, argv);
        if (rearranged) {
            p->argv = rearranged;
            while (p->argv[p->argc])
                p->argc++;
        }
    }
    opterr = 0;
    optind = 0; /* glibc: 0 re-initializes getopt, dropping any state left from an earlier argument vector */
}

static int bad_option(cli_parser *p)
{
    const char *cmd = p->cmd->name;
    char **argv = p->argv;
    /* getopt leaves optind on a cluster of short options it is still inside
     * ("-xyz" read as -x -y -z): then the culprit is argv[optind] itself */
    const char *bad = argv[optind - 1];
    if ((optind < 2 || bad[0] != '-') && optind < p->argc)
        bad = argv[optind];
    const cli_opt *o = optopt ? entry_for(p->cmd, optopt, -1) : NULL;
    char name[64];
    snprintf(name, sizeof name, "%.*s", (int)strcspn(bad, "="), bad);
    if (o && o->arg == CLI_ARG)
        return cli_fail(EXIT_USAGE, cmd, "option '%s' needs a value (%s) (try 'shellrender %s --help')", name,
                        o->metavar ? o->metavar : "VALUE", cmd);
    if (strchr(bad, '=') && optopt && o && o->arg == CLI_NOARG)
        return cli_fail(EXIT_USAGE, cmd, "option '%s' takes no value (try 'shellrender %s --help')", name, cmd);
    return cli_fail(EXIT_USAGE, cmd, "unknown or ambiguous option '%s' (try 'shellrender %s --help')", bad, cmd);
}

static int finish(cli_parser *p)
{
    int rc = 0;
    for (int i = optind; i < p->argc; i++) {
        if (p->nops == CLI_MAX_OPERANDS) {
            rc = cli_fail(EXIT_USAGE, p->cmd->name, "more than %d arguments", CLI_MAX_OPERANDS);
            break;
        }
        p->ops[p->nops++] = p->argv[i];
    }
    for (size_t i = 0; !rc && i < p->nrenamed; i++)
        cli_note(p->cmd->name, "--%s is an old spelling, kept for this release only: use %s", p->renamed[i]->name,
                 p->renamed[i]->renamed_to);
    p->rc = rc;
    return rc ? -1 : 0;
}

int cli_next(cli_parser *p, const char **arg)
{
    const cli_command *cmd = p->cmd;
    *arg = NULL;
    for (;;) {
        int li = -1;
        int c = cmd->flags & CLI_SINGLE_DASH ? getopt_long_only(p->argc, p->argv, p->shorts, p->lo, &li)
                                             : getopt_long(p->argc, p->argv, p->shorts, p->lo, &li);
        if (c == -1)
            return finish(p);
        if (c == '?') {
            p->rc = bad_option(p);
            return -1;
        }
        if (c == CLI_ID_HELP || c == 'h') {
            cli_print_help(stdout, cmd);
            p->rc = 0;
            return -1;
        }
        if ((c == CLI_ID_QUIET || c == 'q') && !(cmd->flags & CLI_OWN_QUIET)) {
            cli_quiet = 1;
            continue;
        }
        if (c == CLI_ID_FORCE) {
            cli_force = 1;
            continue;
        }
        if (c == CLI_ID_ALLOW_OUTSIDE) {
            cli_allow_outside_paths = 1;
            continue;
        }
        const cli_opt *o = entry_for(cmd, c, li);
        if (o && o->renamed_to) {
            size_t k = 0;
            while (k < p->nrenamed && p->renamed[k] != o)
                k++;
            if (k == p->nrenamed && k < CLI_MAX_NOTES)
                p->renamed[p->nrenamed++] = o;
        }
        *arg = optarg;
        if (o && optarg == inserted_end) {
            p->rc = cli_fail(EXIT_USAGE, cmd->name, "option '--%s' needs a value (%s) (try 'shellrender %s --help')", o->name,
                             o->metavar ? o->metavar : "VALUE", cmd->name);
            return -1;
        }
        if (o && o->arg == CLI_OPTARG && !optarg) {
            const char *next = optind < p->argc ? p->argv[optind] : NULL;
            const char *suffix = c == CLI_ID_JSON ? ".json" : c == CLI_ID_CSV ? ".csv" : NULL;
            if (next && (strcmp(next, "-") == 0 || (suffix && next[0] != '-' && cli_ends_with(next, suffix)))) {
                *arg = next;
                optind++;
            } else {
                *arg = "-";
                if (next && next[0] != '-')
                    p->untaken = next;
            }
        }
        if (o && *arg && !**arg && o->metavar && strncmp(o->metavar, "FILE", 4) == 0) {
            p->rc = cli_fail(EXIT_USAGE, cmd->name, "option '--%s' needs a file name, not an empty one", o->name);
            return -1;
        }
        return c;
    }
}

int cli_operands(cli_parser *p, int min, int max)
{
    const cli_command *cmd = p->cmd;
    if (p->nops >= min && (max < 0 || p->nops <= max))
        return 0;
    char usage[160];
    snprintf(usage, sizeof usage, "usage: shellrender %s [OPTION]...%s%s", cmd->name, cmd->operands && *cmd->operands ? " " : "",
             cmd->operands ? cmd->operands : "");
    if (p->nops < min)
        return cli_fail(EXIT_USAGE, cmd->name, "missing %s (%s)", cmd->operands, usage);
    const char *extra = p->ops[max];
    if (p->untaken && strcmp(p->untaken, extra) == 0)
        return cli_fail(EXIT_USAGE, cmd->name, "unexpected argument '%s' (a --json or --csv file whose name does not "
                                               "end in .json or .csv is written --json=FILE)", extra);
    return cli_fail(EXIT_USAGE, cmd->name, "unexpected argument '%s' (%s)", extra, usage);
}

/* "  -o, --output=FILE" and the like. */
static void label(char *buf, size_t len, const cli_opt *o)
{
    int at = o->short_name ? snprintf(buf, len, "  -%c, --%s", o->short_name, o->name) : snprintf(buf, len, "      --%s", o->name);
    const char *m = o->metavar ? o->metavar : "VALUE";
    if (at > 0 && (size_t)at < len && o->arg == CLI_ARG)
        snprintf(buf + at, len - (size_t)at, "=%s", m);
    else if (at > 0 && (size_t)at < len && o->arg == CLI_OPTARG)
        snprintf(buf + at, len - (size_t)at, "[=%s]", m);
}

void cli_print_help(FILE *f, const cli_command *cmd)
{
    size_t n = count_opts(cmd);
    fprintf(f, "Usage: shellrender %s", cmd->name);
    if (cmd->operands)
        fprintf(f, " [OPTION]...%s%s", *cmd->operands ? " " : "", cmd->operands);
    fprintf(f, "\n%s\n\nOptions:\n", cmd->summary);
    char buf[96];
    int width = 24;
    for (size_t i = 0; i < n; i++) {
        const cli_opt *o = &cmd->opts[i];
        label(buf, sizeof buf, o);
        if (!o->renamed_to && (int)strlen(buf) + 2 > width && strlen(buf) <= 26) /* a longer one does not widen the column */
            width = (int)strlen(buf) + 2;
    }
    for (size_t i = 0; i < n; i++) {
        const cli_opt *o = &cmd->opts[i];
        if (o->renamed_to)
            continue;
        label(buf, sizeof buf, o);
        int pad = width - (int)strlen(buf);
        if (pad < 2) /* its help on the next line, in the column */
            fprintf(f, "%s\n%*s%s", buf, width, "", o->help);
        else
            fprintf(f, "%s%*s%s", buf, pad, "", o->help);
        if (o->dflt)
            fprintf(f, " (default: %s)", o->dflt);
        fputc('\n', f);
    }
    if (!(cmd->flags & CLI_OWN_QUIET))
        fprintf(f, "%-*s%s\n", width, "  -q, --quiet", "no progress and no notes on stderr");
    fprintf(f, "%-*s%s\n", width, "  -h, --help", "show this help and exit");
    if (cmd->more)
        fprintf(f, "\n%s", cmd->more);
    fputc('\n', f);
    cli_print_exit_codes(f, cmd->exits);
}
