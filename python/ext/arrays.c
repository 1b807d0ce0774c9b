/* Bit rows into numpy's bytes. */
#include "ext.h"

/* Byte b's eight sites as eight bytes 0/1, little-endian: site x first. */
static uint64_t spread[256];

static void spread_init(void)
{
    for (unsigned b = 0; b < 256; b++) {
        uint64_t v = 0;
        for (unsigned i = 0; i < 8; i++)
            v |= (uint64_t)((b >> i) & 1) << (8 * i);
        spread[b] = v;
    }
}

void ext_unpack(const uint64_t *bits, size_t n, uint8_t *out)
{
    if (!spread[255])
        spread_init();
    size_t x = 0;
    for (; x + 8 <= n; x += 8) {
        uint64_t v = spread[(bits[x >> 6] >> (x & 63)) & 0xff];
        memcpy(out + x, &v, 8);
    }
    for (; x < n; x++)
        out[x] = (uint8_t)((bits[x >> 6] >> (x & 63)) & 1);
}

PyObject *ext_state_array(const jam_sim *sim)
{
    size_t n = jam_sim_sites(sim), k = jam_sim_rows(sim);
    bool road = jam_sim_is_road(sim);
    npy_intp dims[2] = { (npy_intp)k, (npy_intp)n };
    PyObject *a = road ? PyArray_SimpleNew(2, dims, NPY_UINT8)
                       : PyArray_SimpleNew(1, dims + 1, NPY_UINT8);
    if (!a)
        return NULL;
    uint8_t *p = PyArray_DATA((PyArrayObject *)a);
    if (road) {
        const jam_road *r = jam_sim_road(sim);
        for (size_t y = 0; y < k; y++)
            ext_unpack(jam_road_words(r) + y * jam_road_stride(r), n, p + y * n);
    } else if (jam_sim_is_line(sim)) {
        for (size_t x = 0; x < n; x++)
            p[x] = (uint8_t)jam_sim_site(sim, x, 0);
    } else {
        ext_unpack(jam_ring_words(jam_sim_ring(sim)), n, p);
    }
    return a;
}
