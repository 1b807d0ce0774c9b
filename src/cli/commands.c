/* jamscope: the command dispatcher, the top-level options and the process's
 * signal dispositions (cli_main, called by main.c and by the command-line
 * fuzz target). */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "jam_config.h"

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
    { "plot", cmd_plot, "fundamental, tracer, variational, transient, hysteresis, profile" },
    { "check", cmd_check, "verify the paper's claims on every small ring" },
    { "report", cmd_report, "the paper, verified: check's claims and figures as a PDF" },
    { "gallery", cmd_gallery, "render a gallery (gallery/README.md: the paper's figures)" },
};

static void usage(FILE *fp)
{
    fputs("usage: jamscope COMMAND [OPTIONS]   (jamscope COMMAND --help)\n\n"
          "Simulates the traffic models of M. Blank, \"Variational principles in\n"
          "the analysis of traffic flows\" (2000), and their random versions\n"
          "(--model nasch: Nagel-Schreckenberg).\n\ncommands:\n", fp);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(fp, "  %-8s %s\n", commands[i].name, commands[i].summary);
    fputs("\n  help CMD   CMD's options (the same as jamscope CMD --help)\n"
          "  --version  the version and what this binary was built with\n"
          "  --help     this text\n", fp);
}

static void version(void)
{
    printf("jamscope %s\n", jam_version());
    static const struct {
        const char *what;
        bool has;
    } parts[] = {
        { "PNG diagrams (libpng)", JAM_HAS_PNG },
        { "figures: PNG, PDF, SVG (cairo)", JAM_HAS_CAIRO },
        { "animations (OpenGL through OSMesa)", JAM_HAS_OSMESA },
        { "animations through EGL", JAM_HAS_EGL },
        { "GIF (giflib)", JAM_HAS_GIF },
        { "MPI sweeps", JAM_HAS_MPI },
    };
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        printf("  %-36s %s\n", parts[i].what, parts[i].has ? "yes" : "no");
    /* The kernels' vector variants: all are built (x86-64), the best the
     * processor has runs. */
    printf("  %-36s", "vector kernels");
    for (int isa = JAM_ISA_BASELINE; isa <= JAM_ISA_AVX512; isa++)
        printf("%s %s", isa == JAM_ISA_BASELINE ? "" : ",", jam_isa_name((enum jam_isa)isa));
    printf(" (this processor: %s)\n", jam_isa_name(jam_isa_best()));
}

int cli_main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_USAGE;
    }
    cli_set_command_line(argc, argv);
    /* A closed pipe is a failed write, reported like any other, not a
     * silent death by SIGPIPE. */
    signal(SIGPIPE, SIG_IGN);
    /* Past a file-size limit (ulimit -f) a write fails with EFBIG, and the
     * output is abandoned like any failed write, its temporary removed. */
    signal(SIGXFSZ, SIG_IGN);
    const char *name = argv[1];
    if (strcmp(name, "help") == 0 && argc == 3) {
        char help_flag[] = "--help";
        char *args[] = { argv[2], help_flag, NULL };
        return cli_dispatch(2, args);
    }
    if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0 ||
        strcmp(name, "help") == 0) {
        usage(stdout);
        return CLI_OK;
    }
    if (strcmp(name, "--version") == 0) {
        version();
        return fflush(stdout) == 0 && !ferror(stdout) ? CLI_OK : CLI_FAILED;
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
