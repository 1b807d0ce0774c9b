/* One animation image as a PNG (png_frame.c). */
#ifndef JAMSCOPE_PNG_FRAME_H
#define JAMSCOPE_PNG_FRAME_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "jamscope_render.h"

/* zlib's level for frames when none is asked for. */
#define JAM_PNG_FRAME_LEVEL 3

/* Copies the width x height RGBA image into dst as RGB, top row first
 * (flip: it comes last row first, as OpenGL reads it); false if a pixel
 * is not opaque (dst is then to be filled with the RGBA image). */
bool jam_png_frame_pack(uint8_t *dst, const uint8_t *rgba, unsigned width, unsigned height,
                        bool flip);
/* Writes the width x height image of `channels` (3: RGB, 4: RGBA) to fp
 * at zlib `level` (0..9; -1: JAM_PNG_FRAME_LEVEL): JAM_OK, JAM_ENOMEM, or
 * JAM_EIO with why[]. */
enum jam_status jam_png_frame_write(FILE *fp, const uint8_t *pixels, unsigned channels,
                                    unsigned width, unsigned height, int level, char *why,
                                    size_t why_len);

#endif
