/* The unit tests' one assertion: reports the place and the reason, counts
 * the failure and goes on (the first 20 are printed). */
#ifndef JAM_EXPECT_H
#define JAM_EXPECT_H

#include <stdio.h>

static int failures;

#define EXPECT(cond, ...)                                         \
    do {                                                          \
        if (!(cond)) {                                            \
            if (failures++ < 20) {                                \
                fprintf(stderr, "%s:%d: ", __FILE__, __LINE__);   \
                fprintf(stderr, __VA_ARGS__);                     \
                fputc('\n', stderr);                              \
            }                                                     \
        }                                                         \
    } while (0)

#endif
