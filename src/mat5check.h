/* mat5check.h: checking the layout of a level-5 MAT-file before it is read. */
#ifndef AVANIM_MAT5CHECK_H
#define AVANIM_MAT5CHECK_H

#include <stddef.h>

#include "error.h"

/*
 * Walk every element of a level-5 MAT-file held in memory (size bytes),
 * compressed ones inflated (never past FILE_MAX_BYTES), and check that
 * every size it claims is backed by bytes that are there: each element
 * inside its parent, each array's data as long as its dimensions say,
 * structs and cells made of whole arrays. libmatio trusts these sizes
 * and allocates what they claim, so avanim checks them first. Sparse
 * matrices, objects and function handles are refused (avanim reads
 * none). name is for messages. A level-7.3 (HDF5) file is refused with
 * one line: libhdf5 (under libmatio) trusts what a damaged file says.
 */
int mat5_check(const unsigned char *data, size_t size, const char *name,
    struct averr *err);

#endif
