/* jamscope: the program; everything it does is cli_main's (commands.c). */
#include "cli.h"

int main(int argc, char **argv)
{
    return cli_main(argc, argv);
}
