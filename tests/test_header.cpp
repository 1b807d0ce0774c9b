// The public header compiles as C++ and its functions link from C++.
#include "jamscope.h"

int main()
{
    jam_ring *r = jam_ring_create(13);
    jam_ring_set(r, 3, true);
    bool ok = jam_ring_count(r) == 1 && jam_strerror(JAM_OK) != nullptr;
    jam_ring_destroy(r);
    return ok ? 0 : 1;
}
