/*
 * The command-line front end's shared pieces: failing with one line on
 * stderr, parsing numbers and the model options, and output files written
 * atomically.
 */
#ifndef JAM_CLI_H
#define JAM_CLI_H

#include <stdio.h>

#include "jamscope.h"
#include "jamscope_render.h"

/* Exit codes: bad usage or input, and a failure while working. */
enum { CLI_OK = 0, CLI_FAILED = 1, CLI_USAGE = 2 };

/* A ring or a road of the public API, or NULL (out of memory): for the
 * expressions the plots and the report build their scratch lattices in. */
static inline jam_ring *cli_ring(size_t n)
{
    jam_ring *r = NULL;
    return jam_ring_create(n, &r) == JAM_OK ? r : NULL;
}
static inline jam_road *cli_road(size_t n, size_t k)
{
    jam_road *r = NULL;
    return jam_road_create(n, k, &r) == JAM_OK ? r : NULL;
}

/* Prints "jamscope: WHAT: WHY" and returns `code`. */
int cli_fail(int code, const char *what, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Prints "jamscope: WHAT: NOTE", a warning that does not fail the run. */
void cli_warn(const char *what, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Whether cli_fail has printed: a failure is reported once, by whoever
 * knows most about it. */
bool cli_reported(void);

/* Parses a non-negative decimal integer no larger than `max`; on failure
 * prints why (naming `what`) and returns CLI_USAGE. */
int cli_parse_u64(const char *what, const char *text, uint64_t max,
                  uint64_t *out);

/* The options every simulating command takes. */
struct cli_run {
    struct jam_model model;
    bool road;            /* --model road2d */
    bool nasch;           /* --model nasch */
    struct jam_nasch_params nasch_params; /* --vmax, --p, --p0, --seed */
    unsigned random_given; /* which of those were given: RANDOM_VMAX | ... */
    double road_p;        /* road2d --p: braking (0: none) */
    bool random;          /* nasch, and not rule 184 (V = 1, p = 0): no exact orbit */
    uint64_t rows;        /* -K: the road's rows (after cli_run_finish) */
    uint64_t rows_given;
    struct jam_road_rules road_rules;
    const char *lattice;  /* --lattice, NULL: the ring */
    bool line;            /* --lattice line */
    bool open;            /* --lattice open: a road fed and drained */
    double alpha, beta;   /* its --alpha and --beta; 0 when not given */
    /* road2d: --alpha A,A,... and --beta B,B,..., a rate a row */
#define CLI_ROW_RATES 64
    double row_alpha[CLI_ROW_RATES], row_beta[CLI_ROW_RATES];
    size_t row_alpha_count, row_beta_count;
    struct jam_open_zone zones[JAM_OPEN_ZONES]; /* --zone, repeated */
    size_t zone_count;
    struct jam_open_ramp ramps[JAM_OPEN_ZONES]; /* --ramp, repeated */
    size_t ramp_count;
    int64_t first, last;  /* --window A:B */
    bool windowed;
    const char *init_text;
    char *init_owned;     /* a file's pattern as a literal (init_file.c) */
    struct jam_init_spec init;
    uint64_t sites_given; /* -N, 0 when absent */
    uint64_t sites;       /* N (the window's width on the line) */
    uint64_t steps;       /* T */
    uint64_t start;       /* --start: the first step shown (ring, 1D models) */
    unsigned threads;     /* --threads of diagram and animate; 0: automatic */
    const char *output;   /* -o, NULL for stdout */
    const char *format;   /* --format, NULL when absent */
    bool tagged;          /* stats --tag X1,X2: two particles followed */
    int64_t tags[2];
    /* --tracer forward|backward[@X], up to CLI_TRACERS of them */
    size_t tracers;
    enum jam_direction tracer_dir[8];
    int64_t tracer_start[8];
    bool parsed;          /* init holds a parsed spec */
};

enum { RANDOM_VMAX = 1, RANDOM_P = 2, RANDOM_P0 = 4, RANDOM_SEED = 8, RANDOM_SPEED = 16 };

/* --init @FILE and rle:FILE: the file read into the literal it holds
 * (init_text then points at it until cli_run_release). */
int cli_init_resolve(struct cli_run *run);

/* getopt_long codes and table entries of the shared options. */
enum { OPT_MODEL = 1000, OPT_DUAL, OPT_INIT, OPT_STEPS, OPT_SITES, OPT_LATTICE,
       OPT_WINDOW, OPT_TRACER, OPT_ROWS_K, OPT_ROWS, OPT_LANES, OPT_START,
       OPT_FORMAT_OUT, OPT_VMAX, OPT_BRAKE, OPT_BRAKE0, OPT_DYN_SEED, OPT_INIT_SPEED,
       OPT_COMPETE, OPT_ALPHA, OPT_BETA, OPT_ZONE, OPT_RAMP };
#define CLI_TRACERS 8
#define CLI_RUN_LONG_OPTIONS                                       \
    { "model", required_argument, NULL, OPT_MODEL },               \
    { "dual", no_argument, NULL, OPT_DUAL },                       \
    { "init", required_argument, NULL, OPT_INIT },                 \
    { "steps", required_argument, NULL, OPT_STEPS },               \
    { "start", required_argument, NULL, OPT_START },               \
    { "sites", required_argument, NULL, OPT_SITES },               \
    { "lattice", required_argument, NULL, OPT_LATTICE },           \
    { "window", required_argument, NULL, OPT_WINDOW },             \
    { "tracer", required_argument, NULL, OPT_TRACER },             \
    { "lanes", required_argument, NULL, OPT_ROWS_K },              \
    { "rows", required_argument, NULL, OPT_ROWS },                 \
    { "lane-change", required_argument, NULL, OPT_LANES },         \
    { "compete", required_argument, NULL, OPT_COMPETE },           \
    { "output", required_argument, NULL, 'o' },                    \
    { "format", required_argument, NULL, OPT_FORMAT_OUT },         \
    { "vmax", required_argument, NULL, OPT_VMAX },                 \
    { "p", required_argument, NULL, OPT_BRAKE },                   \
    { "p0", required_argument, NULL, OPT_BRAKE0 },                 \
    { "seed", required_argument, NULL, OPT_DYN_SEED },             \
    { "init-speed", required_argument, NULL, OPT_INIT_SPEED },     \
    { "alpha", required_argument, NULL, OPT_ALPHA },               \
    { "beta", required_argument, NULL, OPT_BETA },                 \
    { "zone", required_argument, NULL, OPT_ZONE },                 \
    { "ramp", required_argument, NULL, OPT_RAMP }
#define CLI_RUN_SHORT_OPTIONS "N:K:T:o:"
#define CLI_RUN_HELP                                                        \
    "  --model @MODELS@  the model (default slow); nasch:\n"\
    "                       Nagel-Schreckenberg, random (ring and line)\n"  \
    "  --vmax V             nasch: the speed limit, 1..20 (default 5)\n"    \
    "  --p P                nasch: braking probability (default 0.25)\n"   \
    "  --p0 P0              nasch: a car standing still brakes with P0\n"  \
    "                       (slow-to-start; default: as any car, P)\n"     \
    "  --seed S             nasch: the dynamics' seed (default 1), apart\n"\
    "                       from the init's\n"                             \
    "  --init-speed 0|max   nasch: cars start standing (default) or at\n"  \
    "                       min(V, gap), in free flow\n"                   \
    "  --dual               run the dual map T*Y = (T Y*)* on the init\n"   \
    "  --init SPEC          initial configuration (required):\n"            \
    "                         0011011100010   a literal, site 0 first\n"    \
    "                         random:rho=R[,seed=S]   independent sites\n"  \
    "                         random:m=M[,seed=S]     exactly M particles\n"\
    "                         pattern:BITS    BITS repeated to fill N\n"    \
    "                         jam:m=M[,at=X]  one cluster from site X\n"    \
    "                         sturmian:rho=R[,phase=P]  regular, density R\n"\
    "                         halves:left=SPEC,right=SPEC  x < 0 and x >= 0\n"\
    "                         0011011100010@X  the literal from site X on\n"\
    "                         @FILE           a file of 0/1 rows (- stdin)\n"\
    "                         rle:FILE        Golly's RLE, its first row\n"\
    "  -N, --sites N        ring size (taken from a literal's length)\n"    \
    "  --lattice ring|line|open  periodic ring of N sites (default), the\n"\
    "                       unbounded line, computed exactly, or an open\n" \
    "                       road of N sites fed at site 0 and drained past\n"\
    "                       N-1 (the slow model or nasch)\n"                 \
    "  --alpha A, --beta B  the open road: a car enters site 0, if empty,\n" \
    "                       with probability A; the first car leaves, if\n" \
    "                       its move passes the end, with probability B\n"  \
    "                       (0 < A, B <= 1; drawn with --seed); road2d:\n"   \
    "                       each row fed and drained so, or A,A,... and\n"  \
    "                       B,B,... a rate a row\n"                          \
    "  --zone X0:X1:vmax=V,p=P  the open road: sites X0..X1 a bottleneck\n"   \
    "                       with its own speed limit and/or braking (a car\n" \
    "                       takes the rules of its site; repeat for more)\n"\
    "  --ramp X:A           the open road: an on-ramp at site X: after each\n"\
    "                       step a car appears there, if it is empty, with\n"\
    "                       probability A (repeat for more)\n"             \
    "  --window A:B         the sites A..B of the line that are shown\n"    \
    "  -K, --lanes K        road2d: the number of rows\n"                  \
    "  --rows closed|walls|periodic  road2d: beyond rows 0..K-1 virtual\n"\
    "                       full rows that count in the (x,y-2) test (the\n"\
    "                       paper's, default), walls that do not, or row\n"\
    "                       K-1 next to row 0\n"                           \
    "  --lane-change left-first|right-first|none  road2d (default\n"       \
    "                       left-first, the paper's)\n"                    \
    "  --compete occupied|moving  road2d: a right move waits when (x,y-2)\n"\
    "                       holds a particle (the paper's, default) or only\n"\
    "                       when that particle moves left into (x,y-1)\n" \
    "  --tracer forward|backward[@X]  a passive tracer starting at site X\n"\
    "                       (default 0); repeat for several\n"             \
    "  -T, --steps T        steps to run (default 0)\n"                     \
    "  --start T0           begin at step T0 (computed exactly and at once:\n"\
    "                       rings of the 1D models, any T0; the line from a\n"\
    "                       finite pattern, any T0, else a cone of 2^26 sites)\n"\
    "  -o, --output FILE    write to FILE (atomically; through a symbolic\n"     \
    "                       link; a device or pipe directly), - for stdout\n"    \
    "  --format FMT         what to write when FILE's name says no format\n"    \
    "                       (-o -, /dev/stdout); else the extension decides\n"

void cli_run_defaults(struct cli_run *run);
/* Handles one shared option; returns 1 if `opt` is not one of them, else
 * CLI_OK or CLI_USAGE. */
int cli_run_option(struct cli_run *run, int opt, const char *arg);
/* Validates the options together and fixes N; CLI_OK or CLI_USAGE. */
int cli_run_finish(struct cli_run *run, unsigned rings_needed);
/* Releases the parsed init spec. */
void cli_run_release(struct cli_run *run);

/* The open road's --alpha and --beta: a probability in (0, 1]. */
int cli_parse_rate(const char *what, const char *arg, double *p);

/* The model as titles and metadata name it: "slow (dual)", "road2d",
 * "nasch V=5 p=0.25[ p0=P0]" and, unless `brief`, " seed=S" (sim.c). */
void cli_model_label(const struct cli_run *run, bool brief, char *buf, size_t len);

/* The random model's --vmax (1..JAM_NASCH_VMAX) and a probability in
 * [0, 1] (--p, --p0, named by `what`), for every command that takes them;
 * CLI_OK or CLI_USAGE, printed. */
int cli_parse_vmax(const char *arg, unsigned *vmax);
/* A command's --help on stdout, "@MODELS@" in it the library's model
 * names ("slow|speedy|road2d|nasch"). */
void cli_help(const char *text);
/* --model NAME, looked up in the library's table (the message names every
 * model): the entry, or a usage error (said). */
int cli_parse_model(const char *arg, const struct jam_model_entry **entry);
/* A model's name from what the CLI keeps of it. */
const char *cli_model_name(bool road, bool random, enum jam_rule rule);
int cli_parse_probability(const char *what, const char *arg, double *p);

/* The run's jam_sim configuration (sim.c); its strings are the run's. */
void cli_run_config(const struct cli_run *run, struct jam_sim_config *cfg);
/* The run's simulation (sim.c), or CLI_USAGE / CLI_FAILED, printed. */
int cli_sim_open(const struct cli_run *run, jam_sim **sim);
/* Reports the failure jam_sim_error holds; returns CLI_FAILED. */
int cli_sim_failed(const jam_sim *sim);
/* From now on a big ring is stepped by two threads (unless --threads 1):
 * for callers with no other thread at work. */
void cli_sim_share_steps(jam_sim *sim, const struct cli_run *run);

/* Parses "A:B" (signed integers, A <= B). */
int cli_parse_range(const char *what, const char *text, int64_t *a, int64_t *b);

/* Reports an unknown option or a missing argument seen by getopt_long. */
int cli_bad_option(const char *command, int opt, char **argv);

/* An output stream by the library's rules (jam_output_*): stdout ("-" or
 * NULL), a device, FIFO or open descriptor written directly, or a file put
 * in place by cli_output_close only when everything was written. */
struct cli_output {
    FILE *fp;
    const char *path;  /* as given, for messages; NULL: stdout */
    jam_output *handle;
};

/* CLI_OK, CLI_USAGE (a folder, an empty name) or CLI_FAILED, printed. */
int cli_output_open(struct cli_output *out, const char *path);
/* Whether `path` names a regular file (or a new one) once its links are
 * followed: a file written by rename, beside which others can be kept. */
bool cli_output_is_file(const char *path);
/* Flushes and checks; on success puts the file in place.  With `ok` false
 * what was written goes.  Returns CLI_OK or CLI_FAILED (printed). */
int cli_output_close(struct cli_output *out, bool ok);

/* Golly's RLE, written a row at a time (rle_out.c): the header, then
 * rows of '0'/'1' cells, then the end. */
struct cli_rle {
    FILE *fp;
    size_t column;        /* characters on the current line */
    uint64_t ends;        /* row ends not yet written (merged as N$) */
};
void cli_rle_begin(struct cli_rle *r, FILE *fp, uint64_t width, uint64_t height,
                   int64_t pos_x, const char *rule);
void cli_rle_row(struct cli_rle *r, const char *cells, size_t count);
void cli_rle_end(struct cli_rle *r);

/* A terminal line "jamscope: CMD: WHAT: N s" while a long call runs
 * (ticker.c); NULL (and nothing shown) when stderr is not a terminal. */
struct cli_ticker;
struct cli_ticker *cli_ticker_start(const char *command, const char *what);
void cli_ticker_stop(struct cli_ticker *ticker);

/* Output formats (format.c): the library's rule, its refusal printed. */
/* The render library's enum jam_figure_format for png, pdf or svg. */
int cli_figure_format(enum jam_format f);
/* The format `command` writes to `path` ("-" or NULL: stdout): --format's
 * `given` (NULL if absent), else the name's extension, else `fallback`.
 * CLI_OK, or CLI_USAGE (printed, naming the formats in `allowed`) for a
 * format it cannot write or a name that says another format. */
int cli_format_pick(const char *command, const char *path, const char *given, unsigned allowed,
                    enum jam_format fallback, enum jam_format *out);

/* Streams the run's frames into a sink (begin, frames, end); closes `out`
 * (if not NULL) with the outcome.  CLI_OK or CLI_FAILED (printed). */
struct jam_sink;
int cli_stream(const struct cli_run *run, struct jam_sink *sink, struct cli_output *out);
/* --threads 1|2 of the streaming commands. */
int cli_parse_stream_threads(const char *text, unsigned *threads);

/* The command line as typed, shell-quoted, for the record in outputs. */
void cli_set_command_line(int argc, char **argv);
const char *cli_command_line(void);

/* The commands. */
int cmd_print(int argc, char **argv);
int cmd_stats(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_diagram(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_animate(int argc, char **argv);
int cmd_gallery(int argc, char **argv);

/* The whole program: argv[0] is the program's name, argv[1] the command
 * or a top-level option.  Returns the exit code. */
int cli_main(int argc, char **argv);
/* Runs the command argv[0] ("print", ...) with its options. */
int cli_dispatch(int argc, char **argv);

#endif
