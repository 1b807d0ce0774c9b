/* Styles: names, colours, and which colour each cell class gets. */
#include <string.h>

#include "palette.h"

#define WHITE { 255, 255, 255 }
#define BLACK { 0, 0, 0 }
#define GRID { 200, 200, 200 }
/* ColorBrewer RdYlBu end points: tell apart in print and for most forms of
 * colour blindness. */
#define FREE { 44, 123, 182 }
#define JAMMED { 215, 25, 28 }

static const struct {
    const char *name;
    struct style_palette palette;
} styles[] = {
    /* entry[] per class: hole, moving, blocked, changing rows; flow's
     * changing entry (4) is the one after the style's own, added by the
     * rasteriser only for roads. */
    [JAM_STYLE_PAPER] = { "paper", { { WHITE, BLACK, GRID }, 3, 2,
                                     { 0, 1, 1, 1 }, true } },
    [JAM_STYLE_FLOW] = { "flow", { { WHITE, FREE, JAMMED, GRID }, 4, 3,
                                   { 0, 1, 2, 4 }, false } },
    [JAM_STYLE_HOLES] = { "holes", { { WHITE, BLACK, GRID }, 3, 2,
                                     { 1, 0, 0, 0 }, true } },
    /* Density draws grey levels; the table gives its end points. */
    [JAM_STYLE_DENSITY] = { "density", { { WHITE, BLACK, GRID }, 3, 2,
                                         { 0, 1, 1, 1 }, true } },
};

const struct rgb jam_lane_change_colour = { 255, 191, 0 };

/* ColorBrewer Set1 without its red and blue, which the flow style uses. */
const struct rgb jam_tracer_colours[TRACER_COLOURS] = {
    { 255, 127, 0 }, { 77, 175, 74 }, { 152, 78, 163 }, { 166, 86, 40 },
    { 247, 129, 191 }, { 230, 171, 2 }, { 0, 191, 196 }, { 102, 102, 0 },
};

const struct style_palette *jam_palette_of(enum jam_style style)
{
    return &styles[style].palette;
}

const char *jam_style_name(enum jam_style style)
{
    if ((unsigned)style >= sizeof styles / sizeof styles[0])
        return NULL;
    return styles[style].name;
}

enum jam_status jam_style_from_name(const char *name, enum jam_style *style)
{
    for (unsigned i = 0; i < sizeof styles / sizeof styles[0]; i++) {
        if (strcmp(name, styles[i].name) == 0) {
            *style = (enum jam_style)i;
            return JAM_OK;
        }
    }
    return JAM_EINVAL;
}

/* The figures' series palettes by name (figure_surface.c holds their
 * colours); names are known in every build. */
static const char *const palette_names[] = { "okabe-ito", "tab10", "grey" };

const char *jam_palette_name(enum jam_palette p)
{
    return (unsigned)p < 3 ? palette_names[p] : NULL;
}

enum jam_status jam_palette_from_name(const char *name, enum jam_palette *palette)
{
    for (unsigned i = 0; name && i < 3; i++)
        if (strcmp(name, palette_names[i]) == 0) {
            *palette = (enum jam_palette)i;
            return JAM_OK;
        }
    return JAM_EINVAL;
}
