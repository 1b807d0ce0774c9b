/*
 * The one palette table: the colours of every style and what each kind of
 * cell is drawn with.  Not a public header.
 */
#ifndef JAM_PALETTE_H
#define JAM_PALETTE_H

#include <stdint.h>

#include "jamscope_render.h"

/* What a cell holds, as the styles tell it apart. */
enum cell_class { CELL_HOLE, CELL_MOVING, CELL_BLOCKED, CELL_CHANGING, CELL_CLASSES };

struct rgb {
    uint8_t r, g, b;
};

struct style_palette {
    /* Palette entries; entry `grid` (the last) draws the grid. */
    struct rgb colours[4];
    unsigned count;             /* entries including the grid colour */
    unsigned grid;
    uint8_t entry[CELL_CLASSES]; /* the entry each cell class is drawn in */
    bool grey;                  /* every colour is a grey */
};

const struct style_palette *jam_palette_of(enum jam_style style);

/* The colour of particles changing rows, in the flow style of a road. */
extern const struct rgb jam_lane_change_colour;

/* The tracers' colours, in order. */
#define TRACER_COLOURS 8
extern const struct rgb jam_tracer_colours[TRACER_COLOURS];

#endif
