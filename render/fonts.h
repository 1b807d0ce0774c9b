/*
 * The faces every cairo text of jamscope's is set in, settled once a
 * process.  cairo resolves a toy face (a family name) through fontconfig
 * the first time it is used, with that first surface's font options and
 * size, and keeps the result for the process: without this, the pixels of
 * a GIF's caption would depend on whether a PDF was written before it in
 * the same process (a Python session: measured, the same animation's GIF
 * differed at byte 31 after a report).
 */
#ifndef JAM_FONTS_H
#define JAM_FONTS_H

/* Resolves the faces with an image surface's options, once. */
void jam_fonts_settle(void);

#endif
