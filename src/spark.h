/* spark.h: a sparkline: a series as one line of text, a character a
 * column whose height follows the value. */
#ifndef AVANIM_SPARK_H
#define AVANIM_SPARK_H

#include <stddef.h>

/*
 * v[0 .. n-1] (NaN values left out) as at most width columns into buf
 * (size bytes, NUL-terminated): each column the mean of its share of
 * the values, scaled from the smallest (lowest mark) to the largest
 * (highest); with unicode the eight block characters U+2581 to U+2588,
 * else the ASCII marks "_.-~=+*#". An empty series gives "".
 */
void spark_line(const double *v, size_t n, int width, int unicode, char *buf,
    size_t size);

#endif
