/* mat5check.c: checking the layout of a level-5 MAT-file before it is read. */
#include "config.h"

#include "mat5check.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "fileio.h"
#include "matrix.h"

/* MAT-file data types and array classes (the level-5 format). */
enum { MI_INT8 = 1, MI_UINT8, MI_INT16, MI_UINT16, MI_INT32, MI_UINT32,
    MI_SINGLE, MI_DOUBLE = 9, MI_INT64 = 12, MI_UINT64, MI_MATRIX,
    MI_COMPRESSED, MI_UTF8, MI_UTF16, MI_UTF32 };
enum { CLS_CELL = 1, CLS_STRUCT, CLS_OBJECT, CLS_CHAR, CLS_SPARSE,
    CLS_DOUBLE, CLS_SINGLE, CLS_INT8, CLS_UINT8, CLS_INT16, CLS_UINT16,
    CLS_INT32, CLS_UINT32, CLS_INT64, CLS_UINT64 };

#define MAX_DEPTH 16
#define MAX_CHILDREN ((uint64_t)1 << 20)	/* struct or cell elements */

struct walk {
	const char *name;
	int swap;
	struct averr *err;
};

static uint32_t
rd32(const struct walk *w, const unsigned char *p)
{
	if (w->swap)
		return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
		    (uint32_t)p[2] << 8 | p[3];
	return (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[1] << 8 | p[0];
}

static int
bad(struct walk *w, const char *what)
{
	return averr_set(w->err, "%s: the MAT-file is damaged or truncated "
	    "(%s)", w->name, what);
}

/* One data element at *p (n bytes left): its type, payload and length;
 * advances *p and *n past it and its padding to 8 bytes. */
static int
next_element(struct walk *w, const unsigned char **p, size_t *n,
    uint32_t *type, const unsigned char **payload, uint32_t *len)
{
	uint32_t w0;
	size_t total;

	if (*n < 8)
		return bad(w, "an element runs past its end");
	w0 = rd32(w, *p);
	if ((w0 >> 16) != 0) {
		/* Small element: type and length in one word, data in the
		 * next four bytes. */
		*type = w0 & 0xffff;
		*len = w0 >> 16;
		if (*len > 4)
			return bad(w, "a small element longer than 4 bytes");
		*payload = *p + 4;
		total = 8;
	} else {
		*type = w0;
		*len = rd32(w, *p + 4);
		if (*len > *n - 8)
			return bad(w, "an element runs past its end");
		*payload = *p + 8;
		total = 8 + (size_t)*len;
		/* Elements are padded to 8 bytes, compressed ones not. */
		if (*type != MI_COMPRESSED)
			total += (8 - total % 8) % 8;
		if (total > *n)
			total = *n;	/* the last padding may be missing */
	}
	*p += total;
	*n -= total;
	return 0;
}

static size_t
type_size(uint32_t type)
{
	switch (type) {
	case MI_INT8: case MI_UINT8: case MI_UTF8: return 1;
	case MI_INT16: case MI_UINT16: case MI_UTF16: return 2;
	case MI_INT32: case MI_UINT32: case MI_SINGLE: case MI_UTF32: return 4;
	case MI_DOUBLE: case MI_INT64: case MI_UINT64: return 8;
	default: return 0;
	}
}

static int check_array(struct walk *w, const unsigned char *p, size_t n,
    int depth);

/* count arrays (miMATRIX elements) in a row, filling [p, p + n). */
static int
check_children(struct walk *w, const unsigned char **p, size_t *n,
    uint64_t count, int depth)
{
	for (uint64_t k = 0; k < count; k++) {
		const unsigned char *pl;
		uint32_t type, len;

		if (next_element(w, p, n, &type, &pl, &len) != 0)
			return -1;
		if (type != MI_MATRIX)
			return bad(w, "a struct or cell member is not an array");
		if (len > 0 && check_array(w, pl, len, depth + 1) != 0)
			return -1;
	}
	return 0;
}

/* The data of a numeric or text array: its element holds exactly
 * elems values of its type. */
static int
check_data(struct walk *w, const unsigned char **p, size_t *n,
    uint64_t elems)
{
	const unsigned char *pl;
	uint32_t type, len;
	size_t sz;

	if (next_element(w, p, n, &type, &pl, &len) != 0)
		return -1;
	sz = type_size(type);
	if (sz == 0)
		return bad(w, "array data of an unknown type");
	if ((uint64_t)len != elems * sz)
		return bad(w, "array data shorter or longer than its "
		    "dimensions say");
	return 0;
}

static int
check_array(struct walk *w, const unsigned char *p, size_t n, int depth)
{
	const unsigned char *pl;
	uint32_t type, len, cls, flags;
	uint64_t elems = 1;

	if (depth > MAX_DEPTH)
		return bad(w, "arrays nested too deep");
	if (next_element(w, &p, &n, &type, &pl, &len) != 0)
		return -1;
	if (type != MI_UINT32 || len != 8)
		return bad(w, "an array without its flags");
	flags = rd32(w, pl);
	cls = flags & 0xff;
	if (next_element(w, &p, &n, &type, &pl, &len) != 0)
		return -1;
	if (type != MI_INT32 || len < 8 || len % 4 != 0 || len > 4 * 32)
		return bad(w, "an array without valid dimensions");
	for (uint32_t d = 0; d < len / 4; d++) {
		uint32_t dim = rd32(w, pl + 4 * d);

		if (dim > 0 && elems > MATRIX_MAX_ELEMS / dim)
			return averr_set(w->err, "%s: an array claims more "
			    "than the limit of %zu elements", w->name,
			    MATRIX_MAX_ELEMS);
		elems *= dim;
	}
	if (next_element(w, &p, &n, &type, &pl, &len) != 0)
		return -1;
	if (type != MI_INT8)
		return bad(w, "an array without a name");
	switch (cls) {
	case CLS_DOUBLE: case CLS_SINGLE: case CLS_INT8: case CLS_UINT8:
	case CLS_INT16: case CLS_UINT16: case CLS_INT32: case CLS_UINT32:
	case CLS_INT64: case CLS_UINT64: case CLS_CHAR:
		if (check_data(w, &p, &n, elems) != 0)
			return -1;
		if ((flags & 0x0800) && check_data(w, &p, &n, elems) != 0)
			return -1;
		return 0;
	case CLS_STRUCT: {
		uint32_t namelen, nfields;

		if (next_element(w, &p, &n, &type, &pl, &len) != 0)
			return -1;
		if (type != MI_INT32 || len != 4)
			return bad(w, "a struct without its field name length");
		namelen = rd32(w, pl);
		if (next_element(w, &p, &n, &type, &pl, &len) != 0)
			return -1;
		if (type != MI_INT8 || namelen == 0 || namelen > 64 ||
		    len % namelen != 0)
			return bad(w, "a struct without valid field names");
		nfields = len / namelen;
		if (nfields > 0 && elems > MAX_CHILDREN / nfields)
			return bad(w, "a struct with too many members");
		return check_children(w, &p, &n, elems * nfields, depth);
	}
	case CLS_CELL:
		if (elems > MAX_CHILDREN)
			return bad(w, "a cell array with too many members");
		return check_children(w, &p, &n, elems, depth);
	default:
		return averr_set(w->err, "%s: the MAT-file holds a sparse "
		    "matrix, object or function handle, which avanim does not "
		    "read", w->name);
	}
}

/* Inflate a compressed element into a buffer that grows with what comes
 * out (up to FILE_MAX_BYTES), never with what the data claims. */
static int
inflate_element(struct walk *w, const unsigned char *in, size_t n,
    unsigned char **out, size_t *outlen)
{
	z_stream z;
	size_t cap = n * 4 + 4096, got = 0;
	unsigned char *buf = malloc(cap);
	int rc;

	*out = NULL;
	memset(&z, 0, sizeof z);
	if (buf == NULL || inflateInit(&z) != Z_OK) {
		free(buf);
		return averr_set(w->err, "%s: out of memory", w->name);
	}
	z.next_in = (unsigned char *)(uintptr_t)in;
	z.avail_in = (uInt)(n > UINT32_MAX ? UINT32_MAX : n);
	do {
		if (got == cap) {
			unsigned char *g;

			if (cap >= FILE_MAX_BYTES) {
				inflateEnd(&z);
				free(buf);
				return averr_set(w->err, "%s: a compressed "
				    "variable inflates past the limit of %zu "
				    "bytes", w->name, FILE_MAX_BYTES);
			}
			cap = cap * 2 > FILE_MAX_BYTES ? FILE_MAX_BYTES :
			    cap * 2;
			g = realloc(buf, cap);
			if (g == NULL) {
				inflateEnd(&z);
				free(buf);
				return averr_set(w->err, "%s: out of memory",
				    w->name);
			}
			buf = g;
		}
		z.next_out = buf + got;
		z.avail_out = (uInt)(cap - got > UINT32_MAX ? UINT32_MAX :
		    cap - got);
		rc = inflate(&z, Z_NO_FLUSH);
		got = (size_t)(z.next_out - buf);
	} while (rc == Z_OK);
	inflateEnd(&z);
	if (rc != Z_STREAM_END) {
		free(buf);
		return bad(w, "a compressed variable does not inflate");
	}
	*out = buf;
	*outlen = got;
	return 0;
}

int
mat5_check(const unsigned char *data, size_t size, const char *name,
    struct averr *err)
{
	struct walk w = { name, 0, err };
	const unsigned char *p = data + 128;
	size_t n;

	if (size < 128)
		return averr_set(err, "%s: not a readable MAT-file (%zu bytes, "
		    "shorter than its header)", name, size);
	if ((data[124] == 0x00 && data[125] == 0x02) ||
	    (data[124] == 0x02 && data[125] == 0x00) ||
	    (size >= 520 && memcmp(data + 512, "\211HDF\r\n\032\n", 8) == 0))
		return averr_set(err, "%s: a MATLAB v7.3 (HDF5) MAT-file, which "
		    "avanim does not read (its HDF5 reader crashes on damaged "
		    "files); save it again with save(..., '-v7')", name);
	if (data[126] == 'I' && data[127] == 'M')
		w.swap = 0;
	else if (data[126] == 'M' && data[127] == 'I')
		w.swap = 1;
	else
		return averr_set(err, "%s: not a readable MAT-file (no level-5 "
		    "header)", name);
	n = size - 128;
	while (n > 0) {
		const unsigned char *pl;
		uint32_t type, len;

		if (next_element(&w, &p, &n, &type, &pl, &len) != 0)
			return -1;
		if (type == MI_MATRIX) {
			if (len > 0 && check_array(&w, pl, len, 0) != 0)
				return -1;
		} else if (type == MI_COMPRESSED) {
			unsigned char *in;
			size_t inlen = 0;
			int rc;

			if (inflate_element(&w, pl, len, &in, &inlen) != 0)
				return -1;
			const unsigned char *q = in;
			size_t m = inlen;

			rc = next_element(&w, &q, &m, &type, &pl, &len);
			if (rc == 0 && type != MI_MATRIX)
				rc = bad(&w, "a compressed element that is not "
				    "an array");
			if (rc == 0 && len > 0)
				rc = check_array(&w, pl, len, 0);
			free(in);
			if (rc != 0)
				return -1;
		} else {
			return averr_set(err, "%s: not a readable MAT-file "
			    "(element of type %u at the top level)", name,
			    type);
		}
	}
	return 0;
}
