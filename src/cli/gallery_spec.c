#include "gallery_spec.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WORDS_MAX 256
#define NAME_MAX_LEN 200

/* Characters a command's words may hold: what needs no quoting in a shell. */
static bool word_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           strchr("-_=:,./+%@", c) != NULL;
}

static bool name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '.' || c == '_' || c == '-' || c == '%';
}

struct parser {
    struct gallery_spec *spec;
    char *why;
    size_t why_len;
    /* The command being gathered over continuation lines. */
    char *cmd;
    size_t cmd_len, cmd_cap;
    unsigned cmd_line;
};

static int fail(struct parser *p, unsigned line, size_t col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static int fail(struct parser *p, unsigned line, size_t col, const char *fmt, ...)
{
    int n = snprintf(p->why, p->why_len, "%u:%zu: ", line, col);
    if (n >= 0 && (size_t)n < p->why_len) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(p->why + n, p->why_len - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

static bool valid_name(const char *s, size_t len)
{
    if (len == 0 || len > NAME_MAX_LEN || s[0] == '.')
        return false;
    for (size_t i = 0; i < len; i++)
        if (!name_char(s[i]))
            return false;
    return true;
}

static int append(struct parser *p, const char *s, size_t len)
{
    if (p->cmd_len + len + 2 > p->cmd_cap) {
        size_t cap = 2 * (p->cmd_len + len + 2);
        char *grown = realloc(p->cmd, cap);
        if (!grown)
            return fail(p, p->cmd_line, 1, "out of memory");
        p->cmd = grown;
        p->cmd_cap = cap;
    }
    memcpy(p->cmd + p->cmd_len, s, len);
    p->cmd_len += len;
    p->cmd[p->cmd_len++] = ' ';
    p->cmd[p->cmd_len] = '\0';
    return 0;
}

/* Splits the gathered command into words and records it as an entry. */
static int finish_command(struct parser *p)
{
    struct gallery_spec *spec = p->spec;
    char *words = malloc(p->cmd_len + 1);
    char **argv = malloc((WORDS_MAX + 1) * sizeof *argv);
    if (!words || !argv) {
        free(words);
        free(argv);
        return fail(p, p->cmd_line, 1, "out of memory");
    }
    memcpy(words, p->cmd, p->cmd_len + 1);
    int argc = 0;
    for (char *s = words; *s;) {
        while (*s == ' ')
            s++;
        if (!*s)
            break;
        if (argc == WORDS_MAX) {
            free(words);
            free(argv);
            return fail(p, p->cmd_line, 1, "more than %d words in one command", WORDS_MAX);
        }
        argv[argc++] = s;
        while (*s && *s != ' ')
            s++;
        if (*s)
            *s++ = '\0';
    }
    argv[argc] = NULL;
    const char *bad = NULL, *output = NULL;
    if (argc < 2 || strcmp(argv[0], "jamscope") != 0)
        bad = "a gallery command is 'jamscope COMMAND ... -o NAME'";
    else if (strcmp(argv[1], "gallery") == 0)
        bad = "a gallery cannot run the gallery command";
    for (int i = 2; !bad && i < argc; i++) {
        if (strcmp(argv[i], "-o") != 0 && strcmp(argv[i], "--output") != 0)
            continue;
        if (output)
            bad = "more than one -o in one command";
        else if (i + 1 == argc)
            bad = "-o needs a file name";
        else
            output = argv[++i];
    }
    if (!bad && !output)
        bad = "every command writes one file: add -o NAME";
    if (!bad && !valid_name(output, strlen(output)))
        bad = "the output name is a plain file name (letters, digits, '.', '_', '-', '%'; "
              "not starting with '.')";
    if (!bad && strcmp(output, "index.html") == 0)
        bad = "index.html is the gallery's own page (jamscope gallery writes it): name the "
              "file otherwise";
    for (size_t i = 0; !bad && i < spec->count; i++)
        if (strcmp(spec->entries[i].output, output) == 0)
            bad = "another command already writes this file";
    if (bad) {
        free(words);
        free(argv);
        return fail(p, p->cmd_line, 1, "%s", bad);
    }
    if (!(spec->count & (spec->count + 1))) {
        struct gallery_entry *grown =
            realloc(spec->entries, (2 * spec->count + 2) * sizeof *grown);
        if (!grown) {
            free(words);
            free(argv);
            return fail(p, p->cmd_line, 1, "out of memory");
        }
        spec->entries = grown;
    }
    spec->entries[spec->count++] = (struct gallery_entry){
        .line = p->cmd_line, .argc = argc, .argv = argv, .output = output, .words = words,
    };
    p->cmd_len = 0;
    return 0;
}

/* One physical line inside a ```sh block. */
static int command_line(struct parser *p, unsigned line, const char *s, size_t len)
{
    bool continued = len && s[len - 1] == '\\';
    if (continued)
        len--;
    size_t start = 0;
    while (start < len && (s[start] == ' ' || s[start] == '\t'))
        start++;
    if (p->cmd_len == 0 && (start == len || s[start] == '#')) {
        if (continued && start < len)
            return fail(p, line, len + 1, "a comment cannot be continued");
        return continued ? fail(p, line, len + 1, "nothing to continue") : 0;
    }
    for (size_t i = start; i < len; i++)
        if (s[i] != ' ' && s[i] != '\t' && !word_char(s[i]))
            return fail(p, line, i + 1,
                        "character '%c' is not allowed in a gallery command (plain words, "
                        "no quoting or shell syntax)",
                        s[i] >= 0x20 && s[i] < 0x7f ? s[i] : '?');
    if (p->cmd_len == 0)
        p->cmd_line = line;
    char *copy = malloc(len - start + 1);
    if (!copy)
        return fail(p, line, 1, "out of memory");
    for (size_t i = start; i < len; i++)
        copy[i - start] = s[i] == '\t' ? ' ' : s[i];
    int rc = append(p, copy, len - start);
    free(copy);
    if (rc || continued)
        return rc;
    return finish_command(p);
}

/* The images/NAME links of a line outside code blocks. */
static int image_links(struct parser *p, unsigned line, const char *s, size_t len)
{
    static const char key[] = "](images/";
    const size_t klen = sizeof key - 1;
    for (size_t i = 0; i + klen <= len; i++) {
        if (memcmp(s + i, key, klen) != 0)
            continue;
        size_t a = i + klen, b = a;
        while (b < len && s[b] != ')')
            b++;
        if (b == len || !valid_name(s + a, b - a))
            return fail(p, line, a + 1, "an image link is images/NAME with a plain file name");
        if (!((b - a > 4 && memcmp(s + b - 4, ".png", 4) == 0) ||
              (b - a > 4 && memcmp(s + b - 4, ".gif", 4) == 0) ||
              (b - a > 4 && memcmp(s + b - 4, ".mp4", 4) == 0)))
            return fail(p, line, a + 1, "images/ holds the PNG, GIF and MP4 files the README "
                        "shows");
        struct gallery_spec *spec = p->spec;
        if (!(spec->image_count & (spec->image_count + 1))) {
            struct gallery_image *grown =
                realloc(spec->images, (2 * spec->image_count + 2) * sizeof *grown);
            if (!grown)
                return fail(p, line, 1, "out of memory");
            spec->images = grown;
        }
        char *name = malloc(b - a + 1);
        if (!name)
            return fail(p, line, 1, "out of memory");
        memcpy(name, s + a, b - a);
        name[b - a] = '\0';
        spec->images[spec->image_count++] = (struct gallery_image){ line, name };
        i = b;
    }
    return 0;
}

/* A fence line: up to three spaces, then ```; its info string. */
static bool fence(const char *s, size_t len, const char **info, size_t *info_len)
{
    size_t i = 0;
    while (i < 3 && i < len && s[i] == ' ')
        i++;
    if (len - i < 3 || memcmp(s + i, "```", 3) != 0)
        return false;
    i += 3;
    while (i < len && (s[i] == ' ' || s[i] == '\t'))
        i++;
    size_t end = len;
    while (end > i && (s[end - 1] == ' ' || s[end - 1] == '\t'))
        end--;
    *info = s + i;
    *info_len = end - i;
    return true;
}

int gallery_spec_parse(const char *text, size_t len, struct gallery_spec *spec, char *why,
                       size_t why_len)
{
    *spec = (struct gallery_spec){ 0 };
    struct parser p = { .spec = spec, .why = why, .why_len = why_len };
    bool in_block = false, sh = false;
    unsigned line = 0, block_line = 0;
    int rc = 0;
    for (size_t at = 0; at < len && rc == 0;) {
        const char *s = text + at;
        const char *nl = memchr(s, '\n', len - at);
        size_t n = nl ? (size_t)(nl - s) : len - at;
        at += n + (nl != NULL);
        line++;
        if (memchr(s, '\0', n)) {
            rc = fail(&p, line, (size_t)((const char *)memchr(s, '\0', n) - s) + 1,
                      "a NUL byte");
            break;
        }
        if (n && s[n - 1] == '\r')
            n--;
        const char *info;
        size_t info_len;
        bool is_fence = fence(s, n, &info, &info_len);
        if (is_fence && !in_block) {
            in_block = true;
            block_line = line;
            sh = info_len == 2 && memcmp(info, "sh", 2) == 0;
        } else if (is_fence && info_len == 0) {
            if (p.cmd_len)
                rc = fail(&p, line, 1, "the block ends inside a continued command");
            in_block = false;
        } else if (in_block) {
            if (sh)
                rc = command_line(&p, line, s, n);
        } else {
            rc = image_links(&p, line, s, n);
        }
    }
    if (rc == 0 && in_block)
        rc = fail(&p, block_line, 1, "this code block is never closed");
    for (size_t i = 0; rc == 0 && i < spec->image_count; i++) {
        bool made = false;
        for (size_t k = 0; k < spec->count && !made; k++)
            made = strcmp(spec->entries[k].output, spec->images[i].name) == 0;
        if (!made)
            rc = fail(&p, spec->images[i].line, 1, "images/%s is not written by any command",
                      spec->images[i].name);
    }
    free(p.cmd);
    if (rc)
        gallery_spec_free(spec);
    return rc;
}

void gallery_spec_free(struct gallery_spec *spec)
{
    for (size_t i = 0; i < spec->count; i++) {
        free(spec->entries[i].argv);
        free(spec->entries[i].words);
    }
    for (size_t i = 0; i < spec->image_count; i++)
        free(spec->images[i].name);
    free(spec->entries);
    free(spec->images);
    *spec = (struct gallery_spec){ 0 };
}
