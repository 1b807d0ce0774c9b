/*
 * Writing Golly's RLE: runs of b (empty) and o (a particle), $ between
 * rows (consecutive ends merged as N$, trailing empty sites dropped, as
 * Golly writes them), ! at the end, lines of at most 70 characters.
 */
#include <string.h>

#include "cli.h"

#define LINE_MAX_CHARS 70

static void token(struct cli_rle *r, uint64_t count, char tag)
{
    char buf[32];
    int n = count > 1 ? snprintf(buf, sizeof buf, "%llu%c", (unsigned long long)count, tag)
                      : snprintf(buf, sizeof buf, "%c", tag);
    if (r->column + (size_t)n > LINE_MAX_CHARS) {
        fputc('\n', r->fp);
        r->column = 0;
    }
    fputs(buf, r->fp);
    r->column += (size_t)n;
}

void cli_rle_begin(struct cli_rle *r, FILE *fp, uint64_t width, uint64_t height,
                   int64_t pos_x, const char *rule)
{
    *r = (struct cli_rle){ .fp = fp };
    fprintf(fp, "#C jamscope %s: %s\n", jam_version(), cli_command_line());
    if (pos_x)
        fprintf(fp, "#CXRLE Pos=%lld,0\n", (long long)pos_x);
    fprintf(fp, "x = %llu, y = %llu", (unsigned long long)width, (unsigned long long)height);
    if (rule)
        fprintf(fp, ", rule = %s", rule);
    fputc('\n', fp);
}

void cli_rle_row(struct cli_rle *r, const char *cells, size_t count)
{
    size_t end = count;
    while (end > 0 && cells[end - 1] == '0')
        end--;
    if (end > 0 && r->ends) {
        token(r, r->ends, '$');
        r->ends = 0;
    }
    for (size_t x = 0; x < end;) {
        size_t run = 1;
        while (x + run < end && cells[x + run] == cells[x])
            run++;
        token(r, run, cells[x] == '1' ? 'o' : 'b');
        x += run;
    }
    r->ends++;
}

void cli_rle_end(struct cli_rle *r)
{
    token(r, 1, '!');
    fputc('\n', r->fp);
}
