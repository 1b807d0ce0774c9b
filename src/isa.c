/*
 * Which vector instructions the ring kernels use: the best the processor
 * has, found at the first call, unless jam_isa_limit caps it.  The binary
 * is built for the x86-64 baseline and runs anywhere; the wider variants
 * are only entered after the processor said it has them.
 */
#include <stdatomic.h>

#include "isa.h"

/* -1 until the first call. */
static atomic_int active = -1;

static enum jam_isa detect(void)
{
#if JAM_ISA_DISPATCH
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2"))
        return JAM_ISA_AVX512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2"))
        return JAM_ISA_AVX2;
#endif
    return JAM_ISA_BASELINE;
}

enum jam_isa jam_isa_best(void)
{
    static atomic_int best = -1;
    int b = atomic_load_explicit(&best, memory_order_relaxed);
    if (b < 0) {
        b = (int)detect();
        atomic_store_explicit(&best, b, memory_order_relaxed);
    }
    return (enum jam_isa)b;
}

enum jam_isa jam_isa_active(void)
{
    int a = atomic_load_explicit(&active, memory_order_relaxed);
    if (a < 0) {
        a = (int)jam_isa_best();
        atomic_store_explicit(&active, a, memory_order_relaxed);
    }
    return (enum jam_isa)a;
}

enum jam_isa jam_isa_limit(enum jam_isa max)
{
    enum jam_isa best = jam_isa_best();
    enum jam_isa use = max < best ? max : best;
    atomic_store_explicit(&active, (int)use, memory_order_relaxed);
    return use;
}

const char *jam_isa_name(enum jam_isa isa)
{
    switch (isa) {
    case JAM_ISA_BASELINE:
        return JAM_ISA_DISPATCH ? "x86-64 baseline (SSE2)" : "portable C";
    case JAM_ISA_AVX2:
        return "AVX2";
    case JAM_ISA_AVX512:
        return "AVX-512";
    }
    return "?";
}
