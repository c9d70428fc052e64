/* queue_compare.h - what the queue's tests share (test_queue.c,
 * test_group.c): two queues' appended entries compared bit for bit. */
#ifndef NRM_TESTS_QUEUE_COMPARE_H
#define NRM_TESTS_QUEUE_COMPARE_H

#include <string.h>
#include "raster/4_pass2/queue_kernels.h"

/* Entries from .. n-1 of a and b (what a call appended) are the same bits. */
static int same_entries(const nrm_shade_batch_ *a, const nrm_shade_batch_ *b, size_t from)
{
    if (a->n != b->n)
        return 0;
    for (size_t i = from; i < a->n; i++)
        if (a->px[i] != b->px[i] || memcmp(&a->nx[i], &b->nx[i], 4) || memcmp(&a->ny[i], &b->ny[i], 4) ||
            memcmp(&a->nz[i], &b->nz[i], 4) || memcmp(&a->qx[i], &b->qx[i], 4) || memcmp(&a->qy[i], &b->qy[i], 4) ||
            memcmp(&a->qz[i], &b->qz[i], 4) || memcmp(&a->qw[i], &b->qw[i], 4))
            return 0;
    return 1;
}

#endif
