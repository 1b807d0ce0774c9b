/*
 * One kernel body compiled three times, for the x86-64 baseline (SSE2),
 * for AVX2 and for AVX-512, and called through the variant jam_isa_active
 * chose (isa.c).  Not a public header.
 *
 *   static inline __attribute__((always_inline)) void NAME_body(PARAMS) {...}
 *   JAM_ISA_VARIANTS(NAME, (PARAMS), (ARGS))
 *
 * defines `static void NAME(PARAMS)`.  The body is inlined into each
 * variant and vectorised there for that variant's registers; elsewhere
 * than x86-64 with GCC or clang there is the one plain variant.
 */
#ifndef JAM_ISA_H
#define JAM_ISA_H

#include "jamscope.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define JAM_ISA_DISPATCH 1
#define JAM_TARGET_AVX2 __attribute__((target("avx2,bmi,bmi2,popcnt")))
#define JAM_TARGET_AVX512 \
    __attribute__((target("avx512f,avx512bw,avx512vl,avx512dq,avx2,bmi,bmi2,popcnt")))

#define JAM_ISA_VARIANTS(name, params, args)                                  \
    static void name##_base params { name##_body args; }                      \
    JAM_TARGET_AVX2 static void name##_avx2 params { name##_body args; }      \
    JAM_TARGET_AVX512 static void name##_avx512 params { name##_body args; }  \
    static void name params                                                   \
    {                                                                         \
        switch (jam_isa_active()) {                                           \
        case JAM_ISA_AVX512:                                                  \
            name##_avx512 args;                                               \
            return;                                                           \
        case JAM_ISA_AVX2:                                                    \
            name##_avx2 args;                                                 \
            return;                                                           \
        case JAM_ISA_BASELINE:                                                \
            break;                                                            \
        }                                                                     \
        name##_base args;                                                     \
    }
#else
#define JAM_ISA_DISPATCH 0
#define JAM_ISA_VARIANTS(name, params, args) \
    static void name params { name##_body args; }
#endif

#define JAM_KERNEL_BODY static inline __attribute__((always_inline)) void

#endif
