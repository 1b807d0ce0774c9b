/* jamscope: the command dispatcher. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

static const struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} commands[] = {
    { "print", cmd_print, "print the configurations t = 0..T as 0/1 lines" },
    { "stats", cmd_stats, "observables per step and the run's summary (CSV, JSON)" },
    { "diagram", cmd_diagram, "the space-time diagram: PNG, or a figure with --axes" },
    { "animate", cmd_animate, "the road as an animation (OpenGL): GIF or PNG frames" },
    { "sweep", cmd_sweep, "velocity over densities and seeds: CSV or a plot" },
    { "plot", cmd_plot, "the paper's plots: fundamental, tracer, variational, transient" },
    { "check", cmd_check, "verify the paper's claims on every small ring" },
    { "gallery", cmd_gallery, "render a gallery (gallery/README.md: the paper's figures)" },
};

static void usage(FILE *fp)
{
    fputs("usage: jamscope COMMAND [OPTIONS]   (jamscope COMMAND --help)\n\n"
          "Simulates the traffic models of M. Blank, \"Variational principles in\n"
          "the analysis of traffic flows\" (2000).\n\ncommands:\n", fp);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(fp, "  %-8s %s\n", commands[i].name, commands[i].summary);
    fputs("\n  --version  print the version\n  --help     this text\n", fp);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_USAGE;
    }
    cli_set_command_line(argc, argv);
    /* A closed pipe is a failed write, reported like any other, not a
     * silent death by SIGPIPE. */
    signal(SIGPIPE, SIG_IGN);
    const char *name = argv[1];
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 ||
        strcmp(name, "help") == 0) {
        usage(stdout);
        return CLI_OK;
    }
    if (strcmp(name, "--version") == 0) {
        printf("jamscope %s\n", jam_version());
        return CLI_OK;
    }
    return cli_dispatch(argc - 1, argv + 1);
}

int cli_dispatch(int argc, char **argv)
{
    const char *name = argv[0];
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(name, commands[i].name) == 0)
            return commands[i].run(argc, argv);
    return cli_fail(CLI_USAGE, name,
                    "unknown command (expected print, stats, diagram, animate, sweep, plot, "
                    "check or gallery; see --help)");
}
