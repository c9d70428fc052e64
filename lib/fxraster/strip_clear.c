/* strip_clear.c - the clear of a strip's buffers (strip_clear.h). */
#include "fxraster/strip_clear.h"

/* p[0..n) = v, by whole words eight at a time where the compiler allows an
 * aliasing word (the clear: most of a strip's stores on the M0). */
#if defined(__GNUC__)
typedef uint32_t __attribute__((may_alias)) fill_word;
#endif
static void fill16(uint16_t *p, uint16_t v, size_t n)
{
#if defined(__GNUC__)
    if (n && ((uintptr_t)p & 2u)) {
        *p++ = v;
        n--;
    }
    uint32_t w = v * 0x10001u;
    fill_word *q = (fill_word *)(void *)p;
    for (; n >= 16; n -= 16, q += 8) {
        q[0] = w; q[1] = w; q[2] = w; q[3] = w; q[4] = w; q[5] = w; q[6] = w; q[7] = w;
    }
    for (; n >= 2; n -= 2)
        *q++ = w;
    p = (uint16_t *)(void *)q;
#endif
    for (size_t i = 0; i < n; i++)
        p[i] = v;
}

void nrm_fxr_clear_strip_(const nrm_fxr_strip *buf, size_t n)
{
    fill16(buf->color, NRM_FXR_BACKGROUND, n);
    fill16(buf->depth, 0xFFFF, n);
    for (size_t i = 0; buf->linear && i < 3 * n; i++)
        buf->linear[i] = 0;
    for (size_t i = 0; buf->normal && i < 3 * n; i++)
        buf->normal[i] = 0;
}
