/* jamscope plot --from: a sweep's CSV as a figure (plot_from.c). */
#ifndef JAM_PLOT_FROM_H
#define JAM_PLOT_FROM_H

#include "jamscope_render.h"

/* A density sweep's CSV (a row a point, or a density for the random
 * model; merged shards too) as the fundamental or tracer figure: per
 * density, the mean velocity and flow, or the mean |speed| of the two
 * tracers.  CLI_OK, or the code of the line printed. */
int plot_from_points(const char *path, bool tracer, jam_figure **fig);
/* An open road's sweep CSV (sweep --lattice open) as the phase diagram. */
int plot_from_phase(const char *path, jam_figure **fig);

#endif
