/*
 * A plain main for the fuzz targets, for builds without libFuzzer: runs the
 * target once on every file named (a folder: on each file in it, in name
 * order), so the corpora and every crash ever found are replayed by
 * `meson test` under the sanitizers of the build.
 *
 *   replay [--mutate SECONDS [--seed S]] FILE|FOLDER...
 *
 * --mutate then goes on for SECONDS with inputs mutated from the corpus by
 * a seeded generator (the long suite's fuzzing under ASan, without clang):
 * bytes flipped, inserted, deleted or repeated, lines (a command line's
 * arguments) spliced in from other inputs, numbers replaced by edge cases.
 * Each mutated input is written to ./replay-last-input before it runs, so
 * the one that made the target abort is on disk, to become a corpus file.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "fuzz.h"

struct input {
    uint8_t *data;
    size_t len;
};

static struct input *inputs;
static size_t count;

static int load(const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "replay: %s: cannot open\n", path);
        return 1;
    }
    size_t cap = 1 << 16, len = 0;
    uint8_t *buf = malloc(cap);
    size_t n;
    while (buf && (n = fread(buf + len, 1, cap - len, fp)) > 0) {
        len += n;
        if (len == cap) {
            uint8_t *grown = realloc(buf, cap *= 2);
            if (!grown)
                free(buf);
            buf = grown;
        }
    }
    fclose(fp);
    struct input *grown = buf ? realloc(inputs, (count + 1) * sizeof *inputs) : NULL;
    if (!grown) {
        free(buf);
        return 1;
    }
    inputs = grown;
    inputs[count++] = (struct input){ buf, len };
    return 0;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int load_folder(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 1;
    char **names = NULL;
    size_t n = 0;
    int rc = 0;
    for (struct dirent *e; (e = readdir(d));) {
        if (e->d_name[0] == '.')
            continue;
        char **grown = realloc(names, (n + 1) * sizeof *names);
        if (!grown) {
            rc = 1;
            break;
        }
        names = grown;
        size_t len = strlen(dir) + strlen(e->d_name) + 2;
        if (!(names[n] = malloc(len))) {
            rc = 1;
            break;
        }
        snprintf(names[n++], len, "%s/%s", dir, e->d_name);
    }
    closedir(d);
    qsort(names, n, sizeof *names, by_name);
    for (size_t k = 0; k < n; k++) {
        if (!rc)
            rc = load(names[k]);
        free(names[k]);
    }
    free(names);
    return rc;
}

/* xorshift64*: the mutations are a function of --seed alone. */
static uint64_t rng = 0x9e3779b97f4a7c15u;

static uint64_t next(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 0x2545f4914f6cdd1du;
}

static size_t below(size_t n)
{
    return n ? (size_t)(next() % n) : 0;
}

static const char *const edge_numbers[] = {
    "0", "1", "2", "3", "7", "63", "64", "65", "128", "4095", "-1", "1/3", "0.5", "2/0",
    "4294967296", "18446744073709551615", "18446744073709551616", "9223372036854775808",
    "1e3", "0x10", "00", "",
};

/* One mutation of `in` into `out` (capacity `cap`); returns the length. */
static size_t mutate(const struct input *in, uint8_t *out, size_t cap)
{
    size_t len = in->len < cap ? in->len : cap;
    memcpy(out, in->data, len);
    for (int round = 0, rounds = 1 + (int)below(4); round < rounds; round++) {
        size_t at = below(len + 1);
        switch (below(6)) {
        case 0: /* flip */
            if (len)
                out[below(len)] ^= (uint8_t)(1u << below(8));
            break;
        case 1: /* insert a byte the input already has, or a separator */
            if (len < cap) {
                memmove(out + at + 1, out + at, len - at);
                out[at] = len && below(2) ? out[below(len)] : (uint8_t)":,=\n-"[below(5)];
                len++;
            }
            break;
        case 2: { /* delete a range */
            size_t n = below(len - (at < len ? at : len) + 1);
            memmove(out + at, out + at + n, len - at - n);
            len -= n;
            break;
        }
        case 3: { /* repeat a range */
            size_t n = below(len - (at < len ? at : len) + 1);
            if (len + n <= cap) {
                memmove(out + at + n, out + at, len - at);
                len += n;
            }
            break;
        }
        case 4: { /* a line of another input, spliced in at a line start */
            const struct input *o = &inputs[below(count)];
            size_t s = below(o->len), e = s;
            while (s > 0 && o->data[s - 1] != '\n')
                s--;
            while (e < o->len && o->data[e] != '\n')
                e++;
            while (at > 0 && out[at - 1] != '\n')
                at--;
            size_t n = e - s + 1;
            if (o->len && len + n <= cap) {
                memmove(out + at + n, out + at, len - at);
                memcpy(out + at, o->data + s, n - 1);
                out[at + n - 1] = '\n';
                len += n;
            }
            break;
        }
        default: { /* a run of digits replaced by an edge case */
            size_t s = at;
            while (s < len && !(out[s] >= '0' && out[s] <= '9'))
                s++;
            size_t e = s;
            while (e < len && out[e] >= '0' && out[e] <= '9')
                e++;
            const char *num = edge_numbers[below(sizeof edge_numbers / sizeof edge_numbers[0])];
            size_t n = strlen(num);
            if (s < len && len - (e - s) + n <= cap) {
                memmove(out + s + n, out + e, len - e);
                memcpy(out + s, num, n);
                len = len - (e - s) + n;
            }
        }
        }
    }
    return len;
}

int main(int argc, char **argv)
{
    double seconds = 0;
    int i = 1;
    for (; i + 1 < argc && argv[i][0] == '-' && argv[i][1] == '-'; i += 2) {
        if (strcmp(argv[i], "--mutate") == 0)
            seconds = atof(argv[i + 1]);
        else if (strcmp(argv[i], "--seed") == 0)
            rng ^= strtoull(argv[i + 1], NULL, 10) * 0x9e3779b97f4a7c15u;
        else
            break;
    }
    for (; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) != 0) {
            fprintf(stderr, "replay: %s: not found\n", argv[i]);
            return 1;
        }
        if ((S_ISDIR(st.st_mode) ? load_folder(argv[i]) : load(argv[i])) != 0)
            return 1;
    }
    for (size_t k = 0; k < count; k++)
        LLVMFuzzerTestOneInput(inputs[k].data, inputs[k].len);
    printf("replayed %zu inputs\n", count);
    if (seconds > 0 && count) {
        size_t cap = 1 << 14, runs = 0;
        uint8_t *buf = malloc(cap);
        if (!buf)
            return 1;
        time_t end = time(NULL) + (time_t)seconds;
        while (time(NULL) < end) {
            size_t len = mutate(&inputs[below(count)], buf, cap);
            /* Written before the run: if the target aborts, the input that
             * did it is on disk. */
            FILE *fp = fopen("replay-last-input", "wb");
            if (fp) {
                fwrite(buf, 1, len, fp);
                fclose(fp);
            }
            LLVMFuzzerTestOneInput(buf, len);
            runs++;
        }
        remove("replay-last-input");
        free(buf);
        printf("mutated %zu inputs in %.0f s\n", runs, seconds);
    }
    for (size_t k = 0; k < count; k++)
        free(inputs[k].data);
    free(inputs);
    return count ? 0 : 1;
}
