// The public headers compile as C++ and their functions link from C++.
#include "jamscope.h"
#include "jamscope_render.h"

int main()
{
    jam_ring *r = nullptr;
    if (jam_ring_create(13, &r) != JAM_OK)
        return 1;
    jam_ring_set(r, 3, true);
    bool ok = jam_ring_count(r) == 1 && jam_strerror(JAM_ENOTSUP) != nullptr;
    jam_ring_destroy(r);
    jam_ring *none = r;
    ok = ok && jam_ring_create(0, &none) == JAM_EINVAL && none == nullptr;
    struct jam_diagram_options o;
    jam_diagram_options_defaults(&o);
    return ok && o.style == JAM_STYLE_PAPER ? 0 : 1;
}
