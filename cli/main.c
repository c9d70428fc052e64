/* main.c - shellrender: the subcommands are in commands.c, one per cmd_*.c. */
#include "cli.h"

int main(int argc, char **argv)
{
    return cli_main(argc, argv);
}
