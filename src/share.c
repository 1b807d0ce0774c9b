/*
 * A thread's share of a ring (jamscope_private.h): its words and a halo
 * of `radius` words each side in a ring of their own, stepped alone.  The
 * private ring's two ends meet where the halos do, so wrong values start
 * there and spread `radius` sites a step, and the share's own words stay
 * exact for JAM_SHARE_STEPS = 64 steps; then the halos come again from
 * the neighbours' shares.  Threads meet once every 64 steps instead of
 * every step (a meeting cost 1.6 us on this project's machine, as much as
 * stepping 10^6 sites).
 */
#include <stdlib.h>
#include <string.h>

#include "jamscope_private.h"
#include "ring_internal.h"

struct jam_share {
    struct jam_model model;
    size_t first, end, halo; /* the ring's words [first, end), halo words each side */
    jam_ring *cur, *next;    /* words first - halo .. end + halo - 1 */
};

enum jam_status jam_share_create(const struct jam_model *model, const jam_ring *ring,
                                 size_t first, size_t end, jam_share **out)
{
    *out = NULL;
    unsigned radius = jam_rule_describe(model->rule)->radius;
    size_t words = ring->words, halo = radius;
    if (radius == 0 || ring->sites % 64 || end <= first || end > words ||
        end - first < halo || words - (end - first) < halo)
        return JAM_EINVAL;
    jam_share *s = calloc(1, sizeof *s);
    if (!s)
        return JAM_ENOMEM;
    *s = (struct jam_share){ *model, first, end, halo, NULL, NULL };
    size_t len = end - first + 2 * halo;
    s->cur = jam_ring_new(64 * len);
    s->next = jam_ring_new(64 * len);
    if (!s->cur || !s->next) {
        jam_share_destroy(s);
        return JAM_ENOMEM;
    }
    for (size_t i = 0; i < len; i++)
        s->cur->w[i] = ring->w[(first + words - halo + i) % words];
    *out = s;
    return JAM_OK;
}

void jam_share_step(jam_share *s)
{
    jam_model_step(&s->model, s->cur, s->next);
    jam_ring *tmp = s->cur;
    s->cur = s->next;
    s->next = tmp;
}

const uint64_t *jam_share_words(const jam_share *s)
{
    return s->cur->w + s->halo;
}

size_t jam_share_halo(const jam_share *s)
{
    return s->halo;
}

void jam_share_set_halo(jam_share *s, const uint64_t *left, const uint64_t *right)
{
    memcpy(s->cur->w, left, s->halo * sizeof *left);
    memcpy(s->cur->w + s->halo + (s->end - s->first), right, s->halo * sizeof *right);
}

void jam_share_store(const jam_share *s, jam_ring *ring)
{
    memcpy(ring->w + s->first, jam_share_words(s), (s->end - s->first) * sizeof *ring->w);
}

void jam_share_destroy(jam_share *s)
{
    if (s) {
        jam_ring_destroy(s->cur);
        jam_ring_destroy(s->next);
        free(s);
    }
}
