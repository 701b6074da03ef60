/* vec.h: grow an array, reporting when memory runs out. */
#ifndef AVANIM_VEC_H
#define AVANIM_VEC_H

#include <stddef.h>

/*
 * Make room for at least need elements of elem bytes in the malloc'd
 * array whose address is pp (a T **, the array may be NULL) of *cap
 * elements: the capacity doubles from first until need fits. Returns 0,
 * or -1 when memory runs out or the size would overflow, leaving the
 * array and *cap as they were (the caller still owns and frees it).
 */
int vec_grow(void *pp, size_t *cap, size_t need, size_t elem,
    size_t first);

/* qsort's comparison of two doubles, ascending (a and b point to
 * doubles; NaNs compare equal to everything, so keep them out). */
int vec_cmp_double(const void *a, const void *b);

/* Whether the n doubles of v are all equal to the first (1 for n 0 or
 * 1): a signal that does not move. */
int vec_constant(const double *v, size_t n);

/* VEC_GROW(p, need, cap): room for need elements in the array p of cap
 * elements (a size_t), doubling from 16; 0, or -1 when out of memory. */
#define VEC_GROW(p, need, cap) \
	((need) <= (cap) ? 0 : vec_grow(&(p), &(cap), (need), sizeof *(p), 16))

/* The same, doubling from first elements. */
#define VEC_GROW_FROM(p, need, cap, first) \
	((need) <= (cap) ? 0 : vec_grow(&(p), &(cap), (need), sizeof *(p), \
	    (first)))

#endif
