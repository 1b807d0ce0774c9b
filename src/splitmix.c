/*
 * SplitMix64 as a counter-based generator: output k of the stream seeded
 * with s is the finaliser applied to s + k * gamma, exactly the k-th value
 * the sequential SplitMix64 of Steele, Lea and Flood (2014) returns.  Being
 * a pure function of (seed, k), any site's random value can be computed
 * without generating the ones before it.
 */
#include "jamscope.h"

uint64_t jam_splitmix64(uint64_t seed, uint64_t k)
{
    uint64_t z = seed + k * UINT64_C(0x9E3779B97F4A7C15);
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}
