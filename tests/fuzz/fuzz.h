/* The entry point every fuzz target defines: libFuzzer's, which the replay
 * main (replay.c) also calls for each file of a corpus. */
#ifndef JAM_FUZZ_H
#define JAM_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
