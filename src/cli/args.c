/* Failing with one line, parsing numbers, and the shared model options. */
#include <getopt.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* The most steps a run may ask for: far beyond any run that finishes, and
 * small enough that t, 2t and t + N never overflow. */
#define STEPS_MAX ((uint64_t)1 << 60)

static bool reported;

bool cli_reported(void)
{
    return reported;
}

/* "jamscope: WHAT: WHY" on stderr, one line: control bytes from the user's
 * arguments or files (an escape sequence, a newline) are shown as \xNN,
 * never sent to the terminal. */
static void report(const char *what, const char *fmt, va_list ap)
{
    char small[1024], *msg = small;
    va_list again;
    va_copy(again, ap);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    if (n >= (int)sizeof small && (msg = malloc((size_t)n + 1)))
        vsnprintf(msg, (size_t)n + 1, fmt, again);
    va_end(again);
    if (!msg || n < 0)
        msg = small;
    fputs("jamscope: ", stderr);
    for (int part = 0; part < 2; part++) {
        for (const unsigned char *c = (const unsigned char *)(part ? msg : what); *c; c++) {
            if (*c < 0x20 || *c == 0x7f)
                fprintf(stderr, "\\x%02x", *c);
            else
                fputc(*c, stderr);
        }
        fputs(part ? "\n" : ": ", stderr);
    }
    if (msg != small)
        free(msg);
}

int cli_fail(int code, const char *what, const char *fmt, ...)
{
    va_list ap;
    reported = true;
    va_start(ap, fmt);
    report(what, fmt, ap);
    va_end(ap);
    return code;
}

void cli_warn(const char *what, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    report(what, fmt, ap);
    va_end(ap);
}

int cli_parse_u64(const char *what, const char *text, uint64_t max,
                  uint64_t *out)
{
    char why[256];
    if (jam_parse_u64(text, strlen(text), 0, max, out, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    return CLI_OK;
}

int cli_bad_option(const char *command, int opt, char **argv)
{
    const char *text = argv[optind - 1];
    if (opt == ':')
        return cli_fail(CLI_USAGE, command, "option '%s' needs a value (see --help)",
                        text);
    if (optopt && optopt < 256 && text[0] == '-' && text[1] != '-')
        return cli_fail(CLI_USAGE, command, "unknown option '-%c' (see --help)",
                        optopt);
    return cli_fail(CLI_USAGE, command, "unknown option '%s' (see --help)", text);
}

void cli_run_defaults(struct cli_run *run)
{
    *run = (struct cli_run){ .model = { .rule = JAM_RULE_SLOW } };
    jam_nasch_params_defaults(&run->nasch_params);
    jam_road_rules_defaults(&run->road_rules);
}

/* --zone X0:X1:vmax=V,p=P (either or both). */
static int parse_zone(struct cli_run *run, const char *arg)
{
    if (run->zone_count == JAM_OPEN_ZONES)
        return cli_fail(CLI_USAGE, "--zone", "at most %d zones", JAM_OPEN_ZONES);
    struct jam_open_zone z = { 0 };
    char range[64], rest[128];
    const char *colon = strchr(arg, ':'), *second = colon ? strchr(colon + 1, ':') : NULL;
    if (!second || (size_t)(second - arg) >= sizeof range || strlen(second + 1) >= sizeof rest)
        return cli_fail(CLI_USAGE, "--zone", "expected X0:X1:vmax=V or X0:X1:p=P, got '%s'",
                        arg);
    memcpy(range, arg, (size_t)(second - arg));
    range[second - arg] = '\0';
    strcpy(rest, second + 1);
    int64_t a, b;
    if (cli_parse_range("--zone", range, &a, &b) != CLI_OK)
        return CLI_USAGE;
    if (a < 0)
        return cli_fail(CLI_USAGE, "--zone", "sites start at 0, not %lld", (long long)a);
    z.first = (uint64_t)a;
    z.last = (uint64_t)b;
    for (char *save = NULL, *kv = strtok_r(rest, ",", &save); kv;
         kv = strtok_r(NULL, ",", &save)) {
        if (strncmp(kv, "vmax=", 5) == 0) {
            if (cli_parse_vmax(kv + 5, &z.vmax) != CLI_OK)
                return CLI_USAGE;
        } else if (strncmp(kv, "p=", 2) == 0) {
            if (cli_parse_probability("--zone", kv + 2, &z.p) != CLI_OK)
                return CLI_USAGE;
            z.has_p = true;
        } else {
            return cli_fail(CLI_USAGE, "--zone", "unknown '%s' (expected vmax=V or p=P)", kv);
        }
    }
    if (!z.vmax && !z.has_p)
        return cli_fail(CLI_USAGE, "--zone", "give the zone's vmax=V or p=P");
    run->zones[run->zone_count++] = z;
    return CLI_OK;
}

/* --ramp X:A. */
static int parse_ramp(struct cli_run *run, const char *arg)
{
    if (run->ramp_count == JAM_OPEN_ZONES)
        return cli_fail(CLI_USAGE, "--ramp", "at most %d ramps", JAM_OPEN_ZONES);
    const char *colon = strchr(arg, ':');
    char site[32];
    if (!colon || (size_t)(colon - arg) >= sizeof site)
        return cli_fail(CLI_USAGE, "--ramp", "expected X:A, got '%s'", arg);
    memcpy(site, arg, (size_t)(colon - arg));
    site[colon - arg] = '\0';
    struct jam_open_ramp r;
    if (cli_parse_u64("--ramp", site, UINT64_MAX, &r.site) != CLI_OK ||
        cli_parse_rate("--ramp", colon + 1, &r.rate) != CLI_OK)
        return CLI_USAGE;
    run->ramps[run->ramp_count++] = r;
    return CLI_OK;
}

/* --alpha A or A,A,... (road2d's rows): the first rate, and the list. */
static int parse_rates(const char *what, const char *arg, double *first, double *rows,
                       size_t *count)
{
    *count = 0;
    for (const char *at = arg;;) {
        size_t len = strcspn(at, ",");
        char one[64];
        if (*count == CLI_ROW_RATES)
            return cli_fail(CLI_USAGE, what, "at most %d rates, one a row", CLI_ROW_RATES);
        if (len >= sizeof one)
            return cli_fail(CLI_USAGE, what, "'%.*s...' is not a probability", 20, at);
        snprintf(one, sizeof one, "%.*s", (int)len, at);
        if (cli_parse_rate(what, one, &rows[*count]) != CLI_OK)
            return CLI_USAGE;
        (*count)++;
        if (!at[len])
            break;
        at += len + 1;
    }
    *first = rows[0];
    if (*count == 1)
        *count = 0; /* one rate: every row's */
    return CLI_OK;
}

int cli_run_option(struct cli_run *run, int opt, const char *arg)
{
    switch (opt) {
    case OPT_MODEL: {
        const struct jam_model_entry *e;
        int rc = cli_parse_model(arg, &e);
        if (rc != CLI_OK)
            return rc;
        run->road = e->road;
        run->nasch = e->random;
        run->model.rule = e->has_rule ? e->rule : JAM_RULE_SLOW;
        return CLI_OK;
    }
    case OPT_VMAX:
        run->random_given |= RANDOM_VMAX;
        return cli_parse_vmax(arg, &run->nasch_params.vmax);
    case OPT_BRAKE:
    case OPT_BRAKE0: {
        double p;
        if (cli_parse_probability(opt == OPT_BRAKE ? "--p" : "--p0", arg, &p) != CLI_OK)
            return CLI_USAGE;
        if (opt == OPT_BRAKE) {
            run->nasch_params.p = p;
            run->road_p = p;
        } else {
            run->nasch_params.p0 = p;
            run->nasch_params.slow_to_start = true;
        }
        run->random_given |= opt == OPT_BRAKE ? RANDOM_P : RANDOM_P0;
        return CLI_OK;
    }
    case OPT_INIT_SPEED:
        if (strcmp(arg, "0") != 0 && strcmp(arg, "max") != 0)
            return cli_fail(CLI_USAGE, "--init-speed", "expected 0 or max, got '%s'", arg);
        run->nasch_params.start_moving = strcmp(arg, "max") == 0;
        run->random_given |= RANDOM_SPEED;
        return CLI_OK;
    case OPT_DYN_SEED:
        run->random_given |= RANDOM_SEED;
        return cli_parse_u64("--seed", arg, UINT64_MAX, &run->nasch_params.seed);
    case OPT_DUAL:
        run->model.dual = true;
        run->road_rules.dual = true;
        return CLI_OK;
    case OPT_ROWS_K:
    case 'K':
        if (cli_parse_u64("-K", arg, UINT64_C(1) << 32, &run->rows_given) != CLI_OK)
            return CLI_USAGE;
        if (run->rows_given == 0)
            return cli_fail(CLI_USAGE, "-K", "the road needs at least one row");
        return CLI_OK;
    case OPT_ROWS:
        if (jam_rows_from_name(arg, &run->road_rules.rows) != JAM_OK)
            return cli_fail(CLI_USAGE, "--rows", "unknown rows '%s' (expected closed, walls or "
                            "periodic)", arg);
        return CLI_OK;
    case OPT_LANES:
        if (jam_lane_change_from_name(arg, &run->road_rules.lanes) != JAM_OK)
            return cli_fail(CLI_USAGE, "--lane-change", "unknown rule '%s' (expected "
                            "left-first, right-first or none)", arg);
        return CLI_OK;
    case OPT_COMPETE:
        if (jam_compete_from_name(arg, &run->road_rules.compete) != JAM_OK)
            return cli_fail(CLI_USAGE, "--compete", "unknown reading '%s' (expected occupied "
                            "or moving)", arg);
        return CLI_OK;
    case OPT_INIT:
        run->init_text = arg;
        return CLI_OK;
    case OPT_START:
        return cli_parse_u64("--start", arg, UINT64_MAX - STEPS_MAX, &run->start);
    case OPT_STEPS:
    case 'T':
        return cli_parse_u64("--steps", arg, STEPS_MAX, &run->steps);
    case OPT_SITES:
    case 'N':
        if (cli_parse_u64("-N", arg, UINT64_MAX, &run->sites_given) != CLI_OK)
            return CLI_USAGE;
        if (run->sites_given == 0)
            return cli_fail(CLI_USAGE, "-N", "the ring needs at least one site");
        return CLI_OK;
    case 'o':
        run->output = arg;
        return CLI_OK;
    case OPT_FORMAT_OUT:
        run->format = arg;
        return CLI_OK;
    case OPT_LATTICE:
        if (!jam_sim_lattice_known(arg)) {
            char list[128];
            jam_sim_lattice_list(list, sizeof list);
            return cli_fail(CLI_USAGE, "--lattice", "unknown lattice '%s' (expected %s)", arg,
                            list);
        }
        run->lattice = arg;
        run->line = strcmp(arg, "line") == 0;
        run->open = strcmp(arg, "open") == 0;
        return CLI_OK;
    case OPT_ALPHA:
        return parse_rates("--alpha", arg, &run->alpha, run->row_alpha,
                           &run->row_alpha_count);
    case OPT_ZONE:
        return parse_zone(run, arg);
    case OPT_RAMP:
        return parse_ramp(run, arg);
    case OPT_BETA:
        return parse_rates("--beta", arg, &run->beta, run->row_beta, &run->row_beta_count);
    case OPT_TRACER: {
        if (run->tracers == CLI_TRACERS)
            return cli_fail(CLI_USAGE, "--tracer", "at most %d tracers", CLI_TRACERS);
        enum jam_direction dir;
        int64_t start;
        char why[256];
        if (jam_tracer_parse(arg, &dir, &start, why, sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "--tracer", "%s", why);
        run->tracer_dir[run->tracers] = dir;
        run->tracer_start[run->tracers++] = start;
        return CLI_OK;
    }
    case OPT_WINDOW:
        run->windowed = true;
        return cli_parse_range("--window", arg, &run->first, &run->last);
    }
    return 1;
}

void cli_help(const char *text)
{
    static const char mark[] = "@MODELS@";
    for (const char *at; (at = strstr(text, mark)); text = at + sizeof mark - 1) {
        fwrite(text, 1, (size_t)(at - text), stdout);
        for (int k = 0; k < JAM_MODEL_KINDS; k++)
            printf("%s%s", k ? "|" : "", jam_model_kind_name((enum jam_model_kind)k));
    }
    fputs(text, stdout);
}

int cli_parse_model(const char *arg, const struct jam_model_entry **entry)
{
    enum jam_model_kind kind;
    if (jam_model_kind_from_name(arg, &kind) != JAM_OK)
        return cli_fail(CLI_USAGE, "--model", "unknown model '%s' (expected %s)", arg,
                        jam_model_kind_list());
    *entry = jam_model_entry_of(kind);
    return CLI_OK;
}

const char *cli_model_name(bool road, bool random, enum jam_rule rule)
{
    return road     ? jam_model_kind_name(JAM_MODEL_ROAD2D)
           : random ? jam_model_kind_name(JAM_MODEL_NASCH)
                    : jam_rule_name(rule);
}

int cli_parse_vmax(const char *arg, unsigned *vmax)
{
    uint64_t v;
    if (cli_parse_u64("--vmax", arg, UINT64_MAX, &v) != CLI_OK)
        return CLI_USAGE;
    if (v < 1 || v > JAM_NASCH_VMAX)
        return cli_fail(CLI_USAGE, "--vmax", "V must be 1..%d, got %llu", JAM_NASCH_VMAX,
                        (unsigned long long)v);
    *vmax = (unsigned)v;
    return CLI_OK;
}

int cli_parse_probability(const char *what, const char *arg, double *p)
{
    char why[256];
    if (jam_parse_density(arg, strlen(arg), 0, p, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    return CLI_OK;
}

int cli_parse_rate(const char *what, const char *arg, double *p)
{
    if (cli_parse_probability(what, arg, p) != CLI_OK)
        return CLI_USAGE;
    if (!(*p > 0))
        return cli_fail(CLI_USAGE, what, "expected a probability in (0, 1], not %s", arg);
    return CLI_OK;
}

int cli_parse_range(const char *what, const char *text, int64_t *a, int64_t *b)
{
    char why[256];
    if (jam_parse_site_range(text, strlen(text), a, b, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, what, "%s", why);
    return CLI_OK;
}

static uint64_t physical_memory(void)
{
    return jam_physical_memory();
}

/* The road: sizes from the spec (or -N, -K), checked against memory; the
 * road itself is built from the spec by jam_sim. */
static int road_finish(struct cli_run *run, unsigned roads_needed)
{
    if (run->line)
        return cli_fail(CLI_USAGE, "--lattice", "road2d is a ring road (no --lattice line)");
    if (run->tracers)
        return cli_fail(CLI_USAGE, "--tracer", "tracers follow the 1D models");
    const char *t = run->init_text;
    uint64_t n = run->sites_given, k = run->rows_given;
    if (strchr(t, '/') || strspn(t, "01") == strlen(t)) {
        n = strcspn(t, "/");
        k = 1;
        for (const char *p = t; *p; p++)
            k += *p == '/';
    }
    if (!n || !k)
        return cli_fail(CLI_USAGE, "--init", "this generator needs the road's size "
                        "(-N and -K)");
    size_t bytes;
    if (jam_road_bytes(n, k, &bytes) != JAM_OK)
        return cli_fail(CLI_USAGE, "-K", "a %llu x %llu road is too large",
                        (unsigned long long)n, (unsigned long long)k);
    uint64_t have = physical_memory(), need = (uint64_t)bytes * roads_needed;
    if (have && need > have)
        return cli_fail(CLI_USAGE, "-K", "a %llu x %llu road needs %llu MiB, more than "
                        "this machine's %llu MiB of memory", (unsigned long long)n,
                        (unsigned long long)k, (unsigned long long)(need >> 20),
                        (unsigned long long)(have >> 20));
    run->sites = n;
    run->rows = k;
    return CLI_OK;
}

int cli_run_finish(struct cli_run *run, unsigned rings_needed)
{
    char why[256];
    if (!run->init_text)
        return cli_fail(CLI_USAGE, "--init", "an initial configuration is required "
                        "(e.g. --init 0011011100010)");
    if (!run->init_owned) {
        int rc = cli_init_resolve(run);
        if (rc != CLI_OK)
            return rc;
    }
    if (run->road && (run->random_given & (RANDOM_VMAX | RANDOM_P0 | RANDOM_SPEED)))
        return cli_fail(CLI_USAGE, (run->random_given & RANDOM_VMAX) ? "--vmax"
                                   : (run->random_given & RANDOM_P0) ? "--p0" : "--init-speed",
                        "the road brakes with --p alone");
    if (run->road && run->road_p > 0 && run->model.dual)
        return cli_fail(CLI_USAGE, "--p", "the dual road does not brake");
    if ((run->zone_count || run->ramp_count) && !run->open)
        return cli_fail(CLI_USAGE, run->zone_count ? "--zone" : "--ramp",
                        "bottlenecks and on-ramps are the open road's (--lattice open)");
    if ((run->alpha > 0 || run->beta > 0) && !run->open)
        return cli_fail(CLI_USAGE, run->alpha > 0 ? "--alpha" : "--beta",
                        "--alpha and --beta are the open road's (--lattice open)");
    if (run->open && !(run->alpha > 0 && run->beta > 0))
        return cli_fail(CLI_USAGE, "--lattice", "the open road needs --alpha A and --beta B");
    if ((run->row_alpha_count || run->row_beta_count) && !run->road)
        return cli_fail(CLI_USAGE, run->row_alpha_count ? "--alpha" : "--beta",
                        "a rate a row is road2d's (--model road2d); one rate here");
    if (run->open && run->random_given == RANDOM_SEED && !run->nasch)
        run->random_given = 0; /* the open road's entry and exit draw with it */
    if (run->random_given && !run->nasch && !run->road)
        return cli_fail(CLI_USAGE, "--model", "--vmax, --p, --p0 and --seed are the random "
                        "models' (--model nasch, or road2d with --p)");
    if (run->nasch && run->model.dual)
        return cli_fail(CLI_USAGE, "--dual", "the random model has no dual");
    run->random = (run->nasch && !jam_nasch_is_rule184(&run->nasch_params)) ||
                  (run->road && run->road_p > 0) || run->open;
    if (run->start && run->road)
        return cli_fail(CLI_USAGE, "--start", "the road runs from t = 0; --start is for "
                        "rings of the slow and speedy models");
    if (run->road)
        return road_finish(run, rings_needed);
    if (run->rows_given)
        return cli_fail(CLI_USAGE, "-K", "rows need --model road2d");
    if (jam_init_parse(run->init_text, &run->init, why, sizeof why) != JAM_OK)
        return cli_fail(CLI_USAGE, "--init", "%s", why);
    run->parsed = true;

    size_t bytes;
    if (run->line) {
        /* The line: the window is what is shown, the buffer what is held. */
        if (!run->windowed)
            return cli_fail(CLI_USAGE, "--lattice", "the line needs --window A:B");
        if (run->sites_given)
            return cli_fail(CLI_USAGE, "-N", "the line has no size; give --window A:B");
        if (!jam_init_on_line(&run->init))
            return cli_fail(CLI_USAGE, "--init", "random:m=M is not defined on the "
                            "line; use random:rho=R");
        /* The buffer jam_sim will hold: the window's light cone, and room
         * for tracers and tagged particles. */
        struct jam_sim_config cfg;
        cli_run_config(run, &cfg);
        uint64_t buffer;
        if (jam_sim_line_sites(&cfg, &buffer) != JAM_OK ||
            jam_ring_bytes(buffer, &bytes) != JAM_OK)
            return cli_fail(CLI_USAGE, "--window", "the window and its light cone "
                            "are too large");
        run->sites = (uint64_t)(run->last - run->first) + 1;
        rings_needed += 1; /* the buffer's moving mask */
    } else {
        if (run->windowed)
            return cli_fail(CLI_USAGE, "--window", "a window needs --lattice line");
        if (jam_init_sites(&run->init, run->sites_given, &run->sites, why,
                           sizeof why) != JAM_OK)
            return cli_fail(CLI_USAGE, "--init", "%s", why);
        if (jam_ring_bytes(run->sites, &bytes) != JAM_OK)
            return cli_fail(CLI_USAGE, "-N", "N=%llu is too large",
                            (unsigned long long)run->sites);
        for (size_t i = 0; i < run->tracers; i++)
            if (run->tracer_start[i] < 0 || (uint64_t)run->tracer_start[i] >= run->sites)
                return cli_fail(CLI_USAGE, "--tracer", "site %lld is not on the ring of "
                                "N=%llu", (long long)run->tracer_start[i],
                                (unsigned long long)run->sites);
    }
    /* The random model: its movers and, at V = 1, who moved (three words
     * a word); at V > 1 the cars themselves, 18 bytes each (a position and
     * a speed, now and next), as many as the spec says or one a site. */
    uint64_t cars = 0;
    if (run->nasch) {
        rings_needed += 3;
        double rho = 1;
        uint64_t held = bytes * 8;
        if (run->init.kind == JAM_INIT_RANDOM_M)
            rho = (double)run->init.m / (double)run->sites;
        else if (!jam_init_line_density(&run->init, &rho))
            rho = 1;
        if (run->nasch_params.vmax > 1)
            cars = (uint64_t)((double)held * (rho < 1 ? rho : 1) * 1.05) + 64;
    }
    uint64_t need = (uint64_t)bytes * rings_needed + 18 * cars;
    uint64_t have = physical_memory();
    if (have && (need / rings_needed < bytes || need > have))
        return cli_fail(CLI_USAGE, run->line ? "--window" : "-N",
                        "N=%llu needs %llu MiB of state, more than this "
                        "machine's %llu MiB of memory",
                        (unsigned long long)run->sites,
                        (unsigned long long)(need >> 20),
                        (unsigned long long)(have >> 20));
    return CLI_OK;
}

void cli_run_release(struct cli_run *run)
{
    free(run->init_owned);
    run->init_owned = NULL;
    if (run->parsed)
        jam_init_finish(&run->init);
    run->parsed = false;
}

static char *command_line;

void cli_set_command_line(int argc, char **argv)
{
    /* Quote what a shell would split or expand, so the line re-runs. */
    free(command_line);
    command_line = NULL;
    size_t len = 16;
    for (int i = 0; i < argc; i++)
        len += 4 * strlen(argv[i]) + 3;
    char *p = command_line = malloc(len);
    if (!p)
        return;
    for (int i = 0; i < argc; i++) {
        const char *a = i == 0 ? "jamscope" : argv[i];
        bool plain = *a && strspn(a, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                     "0123456789-_=:,./+%@") == strlen(a);
        if (i)
            *p++ = ' ';
        if (!plain)
            *p++ = '\'';
        for (; *a; a++) {
            if (*a == '\'' && !plain) {
                memcpy(p, "'\\''", 4);
                p += 4;
            } else {
                *p++ = *a;
            }
        }
        if (!plain)
            *p++ = '\'';
    }
    *p = '\0';
}

const char *cli_command_line(void)
{
    return command_line ? command_line : "jamscope";
}
