/* vec.c: grow an array, reporting when memory runs out. */
#include "config.h"

#include "vec.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int
vec_grow(void *pp, size_t *cap, size_t need, size_t elem, size_t first)
{
	size_t ncap = *cap != 0 ? *cap : first != 0 ? first : 1;
	void *old, *grown;

	if (need <= *cap)
		return 0;
	while (ncap < need) {
		if (ncap > SIZE_MAX / 2)
			return -1;
		ncap *= 2;
	}
	if (elem != 0 && ncap > SIZE_MAX / elem)
		return -1;
	/* pp is the address of a T *: read and write it as bytes, so that
	 * any pointer type goes through one function */
	memcpy(&old, pp, sizeof old);
	grown = realloc(old, ncap * elem);
	if (grown == NULL)
		return -1;
	memcpy(pp, &grown, sizeof grown);
	*cap = ncap;
	return 0;
}

int
vec_constant(const double *v, size_t n)
{
	for (size_t i = 1; i < n; i++)
		if (v[i] != v[0])
			return 0;
	return 1;
}

int
vec_cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}
