/* fuzz_args.c - libFuzzer harness: any bytes as a shellrender command line,
 * one argument per line (or NUL-separated), through every subcommand's
 * argument parsing and checks.  cli_args_only stops each command before it
 * opens, renders or writes anything.  Built by `make fuzz`; replayed by `make check`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

#define MAX_ARGS 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int quiet;
    if (!quiet) { /* --help and listings go to stdout; errors stay on stderr */
        quiet = freopen("/dev/null", "w", stdout) != NULL;
        cli_args_only = 1;
    }
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char *argv[MAX_ARGS + 2] = {"shellrender"};
    int argc = 1;
    for (char *p = text, *end = text + size; p <= end && argc <= MAX_ARGS;) {
        size_t n = strcspn(p, "\n");
        p[n] = '\0';
        argv[argc++] = p;
        p += n + 1;
    }
    argv[argc] = NULL;
    cli_main(argc, argv);
    fflush(stdout);
    free(text);
    return 0;
}
