/*
 * What this machine holds: its physical memory, against which what a
 * simulation or an array would take is checked before any of it is
 * allocated (an allocation the kernel overcommits fails later, on first
 * touch, as the OOM killer).
 */
#include <unistd.h>

#include "jamscope.h"

uint64_t jam_physical_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0)
        return 0;
    return (uint64_t)pages * (uint64_t)page;
}
