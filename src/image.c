/* image.c: reading PNG and JPEG, writing PNG (libpng, libjpeg-turbo). */
#include "config.h"

#include "image.h"
#include "outfile.h"

#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>
#include <libexif/exif-data.h>
#include <libexif/exif-log.h>
#include <libexif/exif-utils.h>
#include <png.h>
#include <zlib.h>

#include "fileio.h"

int
image_init(struct image *img, int width, int height, int channels,
    struct averr *err)
{
	img->width = img->height = img->channels = 0;
	img->px = NULL;
	if (width <= 0 || height <= 0 || width > IMAGE_MAX_SIDE ||
	    height > IMAGE_MAX_SIDE ||
	    (size_t)width * (size_t)height > IMAGE_MAX_PIXELS)
		return averr_set(err, "image of %d x %d pixels is outside the "
		    "limits (1 to %d a side, %zu pixels)", width, height,
		    IMAGE_MAX_SIDE, IMAGE_MAX_PIXELS);
	if (channels != 1 && channels != 3)
		return averr_set(err, "image with %d channels (1 or 3 expected)",
		    channels);
	img->px = calloc((size_t)width * (size_t)height, (size_t)channels);
	if (img->px == NULL)
		return averr_set(err, "out of memory for a %d x %d image",
		    width, height);
	img->width = width;
	img->height = height;
	img->channels = channels;
	return 0;
}

void
image_free(struct image *img)
{
	free(img->px);
	img->px = NULL;
	img->width = img->height = img->channels = 0;
}

/*
 * Pixels that grow with the rows a decoder actually produces, so that a
 * small file claiming a large image costs only the rows it holds. An
 * image that must be decoded whole (interlaced PNG, progressive JPEG)
 * is refused when it claims more pixel bytes than IMAGE_CLAIM_RATIO per
 * byte of file, which no real photograph or drawing of that size needs.
 */
#define IMAGE_CLAIM_RATIO 4096

struct rowbuf {
	uint8_t *px;
	size_t rowbytes;
	size_t rows;		/* room for this many rows */
};

/* Row y of b, making room for it; NULL when memory runs out. */
static uint8_t *
rowbuf_row(struct rowbuf *b, size_t y, size_t height)
{
	if (y >= b->rows) {
		size_t n = b->rows == 0 ? 16 : b->rows * 2;
		uint8_t *g;

		if (n > height)
			n = height;
		if (n <= y)
			n = y + 1;
		g = realloc(b->px, n * b->rowbytes);
		if (g == NULL)
			return NULL;
		b->px = g;
		b->rows = n;
	}
	return b->px + y * b->rowbytes;
}

/* Check that decoding w x h x channels whole is plausible for size
 * bytes of file. */
static int
plausible_whole(size_t w, size_t h, int channels, size_t size)
{
	return w * h * (size_t)channels / IMAGE_CLAIM_RATIO <= size;
}

/* Hand b over to img as its pixels. */
static void
rowbuf_to_image(struct rowbuf *b, struct image *img, int w, int h,
    int channels)
{
	img->px = b->px;
	img->width = w;
	img->height = h;
	img->channels = channels;
	b->px = NULL;
}

/* --- orientation ------------------------------------------------- */

/* What libexif said while reading a block. */
struct exif_seen {
	int corrupt;
	int nomem;
};

static void
exif_on_log(ExifLog *log, ExifLogCode code, const char *domain,
    const char *format, va_list args, void *data)
{
	struct exif_seen *seen = data;

	(void)log;
	(void)domain;
	(void)format;
	(void)args;
	if (code == EXIF_LOG_CODE_CORRUPT_DATA)
		seen->corrupt = 1;
	else if (code == EXIF_LOG_CODE_NO_MEMORY)
		seen->nomem = 1;
}

/* Warn (into warning, AVERR_MAX bytes, when not NULL) that name's
 * orientation is not used, and why. */
static void
exif_warn(char *warning, const char *name, const char *why)
{
	if (warning != NULL)
		snprintf(warning, AVERR_MAX, "%s: %s: its orientation is "
		    "ignored, the image is taken as stored", name, why);
}

/*
 * The EXIF orientation (1 to 8) of block, size bytes beginning
 * "Exif\0\0" (a JPEG's APP1 segment), into *orientation: 1 when it has
 * none. A block too damaged to read its first IFD, or an orientation
 * that is not one SHORT from 1 to 8, leaves 1 and a warning. Fails only
 * when memory runs out.
 */
static int
exif_orientation(const unsigned char *block, size_t size, const char *name,
    int *orientation, char *warning, struct averr *err)
{
	struct exif_seen seen = { 0, 0 };
	ExifData *ed;
	ExifLog *log;
	ExifEntry *e;
	ExifContent *ifd0;

	*orientation = 1;
	if (size > 0xffffffffu)
		size = 0xffffffffu;
	ed = exif_data_new();
	log = exif_log_new();
	if (ed == NULL || log == NULL) {
		if (ed != NULL)
			exif_data_unref(ed);
		if (log != NULL)
			exif_log_unref(log);
		return averr_set(err, "%s: out of memory", name);
	}
	exif_log_set_func(log, exif_on_log, &seen);
	exif_data_log(ed, log);
	/* Read the block as it is: no entries added or "fixed". */
	exif_data_unset_option(ed, EXIF_DATA_OPTION_FOLLOW_SPECIFICATION);
	exif_data_load_data(ed, block, (unsigned int)size);
	ifd0 = ed->ifd[EXIF_IFD_0];
	e = ifd0 != NULL ? exif_content_get_entry(ifd0, EXIF_TAG_ORIENTATION) :
	    NULL;
	if (seen.nomem) {
		averr_set(err, "%s: out of memory reading its EXIF block",
		    name);
	} else if (e != NULL) {
		unsigned v = 0;

		if (e->format == EXIF_FORMAT_SHORT && e->components == 1 &&
		    e->data != NULL && e->size >= 2)
			v = exif_get_short(e->data,
			    exif_data_get_byte_order(ed));
		if (v >= 1 && v <= 8) {
			*orientation = (int)v;
		} else {
			char why[64];

			if (e->format == EXIF_FORMAT_SHORT &&
			    e->components == 1)
				snprintf(why, sizeof why, "EXIF orientation "
				    "%u is not 1 to 8", v);
			else
				snprintf(why, sizeof why, "its EXIF "
				    "orientation is not one number");
			exif_warn(warning, name, why);
		}
	} else if (seen.corrupt || ifd0 == NULL || ifd0->count == 0) {
		exif_warn(warning, name, "its EXIF block is damaged");
	}
	exif_data_unref(ed);
	exif_log_unref(log);
	return seen.nomem ? -1 : 0;
}

/*
 * Turn img as EXIF orientation o says a viewer shows it, so that its
 * first row is the top and its first column the left: 2 mirrors it left
 * to right, 3 turns it 180 degrees, 4 mirrors it top to bottom, 5
 * transposes it, 6 turns it 90 degrees clockwise, 7 transposes it across
 * the other diagonal, 8 turns it 90 degrees counter-clockwise; 1 (or any
 * other value) leaves it as it is.
 */
static int
image_orient(struct image *img, int o, struct averr *err)
{
	ptrdiff_t w = img->width, h = img->height, origin, dx, dy;
	size_t c = (size_t)img->channels;
	struct image out;

	switch (o) {
	case 2: origin = w - 1;			dx = -1; dy = w; break;
	case 3: origin = (h - 1) * w + w - 1;	dx = -1; dy = -w; break;
	case 4: origin = (h - 1) * w;		dx = 1;  dy = -w; break;
	case 5: origin = 0;			dx = w;  dy = 1; break;
	case 6: origin = (h - 1) * w;		dx = -w; dy = 1; break;
	case 7: origin = (h - 1) * w + w - 1;	dx = -w; dy = -1; break;
	case 8: origin = w - 1;			dx = w;  dy = -1; break;
	default: return 0;
	}
	if (image_init(&out, o >= 5 ? img->height : img->width,
	    o >= 5 ? img->width : img->height, img->channels, err) != 0)
		return -1;
	for (int y = 0; y < out.height; y++) {
		ptrdiff_t at = origin + y * dy;	/* the source pixel */
		uint8_t *dst = out.px + (size_t)y * (size_t)out.width * c;

		for (int x = 0; x < out.width; x++, dst += c, at += dx)
			memcpy(dst, img->px + (size_t)at * c, c);
	}
	image_free(img);
	*img = out;
	return 0;
}

/* --- PNG ------------------------------------------------------------ */

struct png_reader {
	const unsigned char *data;
	size_t size;
	size_t pos;
};

struct png_failure {
	char msg[256];
	int exif_bad;		/* libpng dropped an eXIf chunk */
};

static void
png_read_mem(png_structp png, png_bytep out, png_size_t n)
{
	struct png_reader *r = png_get_io_ptr(png);

	if (n > r->size - r->pos)
		png_error(png, "file is truncated");
	memcpy(out, r->data + r->pos, n);
	r->pos += n;
}

static void
png_on_error(png_structp png, png_const_charp msg)
{
	struct png_failure *f = png_get_error_ptr(png);

	snprintf(f->msg, sizeof f->msg, "%s", msg);
	png_longjmp(png, 1);
}

static void
png_on_warning(png_structp png, png_const_charp msg)
{
	struct png_failure *f = png_get_error_ptr(png);

	/* the warnings are not shown, but a damaged eXIf chunk is said */
	if (f != NULL && strncmp(msg, "eXIf", 4) == 0)
		f->exif_bad = 1;
}

/* The orientation of a PNG's eXIf chunk (exif, n bytes: a TIFF header
 * and IFDs, as in a JPEG's APP1 after "Exif\0\0"), as
 * exif_orientation gives it. */
static int
png_exif_orientation(const unsigned char *exif, size_t n, const char *name,
    int *orientation, char *warning, struct averr *err)
{
	unsigned char *block = malloc(n + 6);
	int rc;

	*orientation = 1;
	if (block == NULL)
		return averr_set(err, "%s: out of memory", name);
	memcpy(block, "Exif\0\0", 6);
	memcpy(block + 6, exif, n);
	rc = exif_orientation(block, n + 6, name, orientation, warning, err);
	free(block);
	return rc;
}

static int
png_decode(struct image *img, const void *data, size_t size, const char *name,
    int *orientation, char *warning, struct averr *err)
{
	struct png_reader reader = { data, size, 0 };
	struct png_failure fail = { "", 0 };
	png_structp png;
	png_infop info;
	struct rowbuf buf = { NULL, 0, 0 };
	struct rowbuf *volatile bufp = &buf;
	png_uint_32 w, h;
	int depth, type, channels, interlaced;

	img->px = NULL;
	png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &fail,
	    png_on_error, png_on_warning);
	if (png == NULL)
		return averr_set(err, "%s: out of memory", name);
	info = png_create_info_struct(png);
	if (info == NULL) {
		png_destroy_read_struct(&png, NULL, NULL);
		return averr_set(err, "%s: out of memory", name);
	}
	if (setjmp(png_jmpbuf(png))) {
		free(bufp->px);
		png_destroy_read_struct(&png, &info, NULL);
		return averr_set(err, "%s: not a readable PNG: %s", name,
		    fail.msg);
	}
	png_set_read_fn(png, &reader, png_read_mem);
	png_set_user_limits(png, IMAGE_MAX_SIDE, IMAGE_MAX_SIDE);
	png_read_info(png, info);
	png_get_IHDR(png, info, &w, &h, &depth, &type, &interlaced, NULL,
	    NULL);
	if ((size_t)w * h > IMAGE_MAX_PIXELS)
		png_error(png, "image larger than the limit");
	if (depth == 16)
		png_set_strip_16(png);
	if (type & PNG_COLOR_MASK_ALPHA)
		png_set_strip_alpha(png);
	if (type == PNG_COLOR_TYPE_PALETTE)
		png_set_palette_to_rgb(png);
	if (type == PNG_COLOR_TYPE_GRAY && depth < 8)
		png_set_expand_gray_1_2_4_to_8(png);
	if (png_get_valid(png, info, PNG_INFO_tRNS))
		png_set_strip_alpha(png);
	png_read_update_info(png, info);
	channels = png_get_channels(png, info);
	if (channels != 1 && channels != 3)
		png_error(png, "unsupported channel layout");
	buf.rowbytes = (size_t)w * (size_t)channels;
	if (interlaced != PNG_INTERLACE_NONE) {
		/* Seven passes over the whole image: it is decoded whole. */
		png_bytep *rows;
		png_set_interlace_handling(png);

		if (!plausible_whole(w, h, channels, size))
			png_error(png, "an interlaced image of that size in "
			    "so few bytes is implausible");
		if (rowbuf_row(&buf, h - 1, h) == NULL ||
		    (rows = malloc(h * sizeof *rows)) == NULL)
			png_error(png, "out of memory");
		for (png_uint_32 y = 0; y < h; y++)
			rows[y] = buf.px + y * buf.rowbytes;
		png_read_image(png, rows);
		free(rows);
	} else {
		for (png_uint_32 y = 0; y < h; y++) {
			png_bytep row = rowbuf_row(&buf, y, h);

			if (row == NULL)
				png_error(png, "out of memory");
			png_read_row(png, row, NULL);
		}
	}
	/* chunks after the pixels too: an eXIf may come there */
	png_read_end(png, info);
	rowbuf_to_image(&buf, img, (int)w, (int)h, channels);
	*orientation = 1;
#ifdef PNG_eXIf_SUPPORTED
	{
		png_uint_32 nexif = 0;
		png_bytep exif = NULL;

		if (png_get_eXIf_1(png, info, &nexif, &exif) != 0 &&
		    exif != NULL && nexif > 0) {
			if (png_exif_orientation(exif, nexif, name, orientation,
			    warning, err) != 0) {
				png_destroy_read_struct(&png, &info, NULL);
				image_free(img);
				return -1;
			}
		} else if (fail.exif_bad) {
			exif_warn(warning, name, "its eXIf chunk is damaged");
		}
	}
#endif
	png_destroy_read_struct(&png, &info, NULL);
	return 0;
}

int
image_write_png(const struct image *img, FILE *fp, const char *path,
    int compression, struct averr *err)
{
	struct png_failure fail = { "", 0 };
	png_structp png;
	png_infop info;

	png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &fail,
	    png_on_error, png_on_warning);
	info = png != NULL ? png_create_info_struct(png) : NULL;
	if (info == NULL) {
		png_destroy_write_struct(&png, NULL);
		return averr_set(err, "%s: out of memory", path);
	}
	errno = 0;
	if (setjmp(png_jmpbuf(png))) {
		/* a failed write says only "Write Error": errno says why */
		int e = errno;

		png_destroy_write_struct(&png, &info);
		if (ferror(fp) && e != 0)
			return averr_set(err, "%s: cannot write PNG: %s", path,
			    strerror(e));
		return averr_set(err, "%s: cannot write PNG: %s", path,
		    fail.msg);
	}
	png_init_io(png, fp);
	png_set_compression_level(png, compression);
	if (compression <= 1) {
		/*
		 * Fast: the "sub" filter, then Huffman codes alone (no search
		 * for repeats), in zlib buffers small enough that malloc keeps
		 * them from one frame to the next. On the course's 130 x 79
		 * frames this writes 2.5x the frames a second of level 1 with
		 * the "up" filter, and 9% fewer bytes (bench-speed.sh).
		 */
		png_set_filter(png, 0, PNG_FILTER_SUB);
		png_set_compression_strategy(png, Z_HUFFMAN_ONLY);
		png_set_compression_window_bits(png, 13);
		png_set_compression_mem_level(png, 6);
	} else {
		png_set_filter(png, 0, PNG_ALL_FILTERS);
	}
	png_set_IHDR(png, info, (png_uint_32)img->width,
	    (png_uint_32)img->height, 8,
	    img->channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
	    PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
	    PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	for (int y = 0; y < img->height; y++)
		png_write_row(png, img->px +
		    (size_t)y * (size_t)img->width * (size_t)img->channels);
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	return 0;
}

int
image_save_png(const struct image *img, const char *path, int compression,
    const struct outguard *guard, struct averr *err)
{
	struct outfile f;

	if (outfile_open(&f, path, guard, err) != 0)
		return -1;
	if (image_write_png(img, f.fp, path, compression, err) != 0) {
		outfile_abandon(&f);
		return -1;
	}
	return outfile_commit(&f, 0, err);
}

/* --- JPEG ----------------------------------------------------------- */

struct jpeg_failure {
	struct jpeg_error_mgr mgr;
	jmp_buf jump;
	char msg[JMSG_LENGTH_MAX];
};

static void
jpeg_on_error(j_common_ptr cinfo)
{
	struct jpeg_failure *f = (struct jpeg_failure *)cinfo->err;

	(*cinfo->err->format_message)(cinfo, f->msg);
	longjmp(f->jump, 1);
}

static void
jpeg_on_message(j_common_ptr cinfo, int level)
{
	struct jpeg_failure *f = (struct jpeg_failure *)cinfo->err;

	/* A corrupt-data warning means the pixels are not what the file
	 * meant: refuse it rather than import a damaged face. */
	if (level < 0) {
		(*cinfo->err->format_message)(cinfo, f->msg);
		longjmp(f->jump, 1);
	}
}

/*
 * The n CMYK pixels at px (4 bytes each) as RGB (3 bytes each) in the
 * same buffer, from its start. An Adobe file (Photoshop's, and most
 * others) stores the inks inverted, 255 for none.
 */
static void
cmyk_to_rgb(uint8_t *px, size_t n, int inverted)
{
	for (size_t i = 0; i < n; i++) {
		const uint8_t *in = px + 4 * i;
		unsigned k = inverted ? in[3] : 255u - in[3];
		uint8_t rgb[3];

		for (int c = 0; c < 3; c++) {
			unsigned v = inverted ? in[c] : 255u - in[c];

			rgb[c] = (uint8_t)((v * k + 127) / 255);
		}
		memcpy(px + 3 * i, rgb, 3);
	}
}

static int
jpeg_decode(struct image *img, const void *data, size_t size,
    const char *name, int *orientation, char *warning, struct averr *err)
{
	struct jpeg_decompress_struct cinfo;
	struct jpeg_failure fail;
	int cmyk;
	struct rowbuf buf = { NULL, 0, 0 };
	struct rowbuf *volatile bufp = &buf;

	img->px = NULL;
	cinfo.err = jpeg_std_error(&fail.mgr);
	fail.mgr.error_exit = jpeg_on_error;
	fail.mgr.emit_message = jpeg_on_message;
	fail.msg[0] = '\0';
	if (setjmp(fail.jump)) {
		jpeg_destroy_decompress(&cinfo);
		free(bufp->px);
		bufp->px = NULL;
		return averr_set(err, "%s: not a readable JPEG: %s", name,
		    fail.msg);
	}
	jpeg_create_decompress(&cinfo);
	jpeg_mem_src(&cinfo, data, (unsigned long)size);
	jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xffff);
	jpeg_read_header(&cinfo, TRUE);
	/* The first APP1 segment that is EXIF (others hold XMP). */
	*orientation = 1;
	for (jpeg_saved_marker_ptr m = cinfo.marker_list; m != NULL;
	    m = m->next) {
		if (m->marker != JPEG_APP0 + 1 || m->data_length < 6 ||
		    memcmp(m->data, "Exif\0\0", 6) != 0)
			continue;
		if (exif_orientation(m->data, m->data_length, name,
		    orientation, warning, err) != 0) {
			jpeg_destroy_decompress(&cinfo);
			return -1;
		}
		break;
	}
	cmyk = cinfo.jpeg_color_space == JCS_CMYK ||
	    cinfo.jpeg_color_space == JCS_YCCK;
	cinfo.out_color_space = cmyk ? JCS_CMYK :
	    cinfo.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
	if (cinfo.image_width > IMAGE_MAX_SIDE ||
	    cinfo.image_height > IMAGE_MAX_SIDE) {
		jpeg_destroy_decompress(&cinfo);
		return averr_set(err, "%s: image of %u x %u pixels is larger "
		    "than the limit of %d a side", name, cinfo.image_width,
		    cinfo.image_height, IMAGE_MAX_SIDE);
	}
	/* libjpeg's own buffers (a progressive image's coefficients) are
	 * capped too. */
	cinfo.mem->max_memory_to_use = 512L * 1024 * 1024;
	if (cinfo.progressive_mode &&
	    !plausible_whole(cinfo.image_width, cinfo.image_height,
	    cinfo.num_components, size)) {
		jpeg_destroy_decompress(&cinfo);
		return averr_set(err, "%s: a progressive image of %u x %u "
		    "pixels in %zu bytes is implausible", name,
		    cinfo.image_width, cinfo.image_height, size);
	}
	jpeg_start_decompress(&cinfo);
	buf.rowbytes = (size_t)cinfo.output_width *
	    (size_t)cinfo.output_components;
	while (cinfo.output_scanline < cinfo.output_height) {
		JSAMPROW row = rowbuf_row(bufp, cinfo.output_scanline,
		    cinfo.output_height);

		if (row == NULL) {
			snprintf(fail.msg, sizeof fail.msg, "out of memory");
			longjmp(fail.jump, 1);
		}
		jpeg_read_scanlines(&cinfo, &row, 1);
	}
	jpeg_finish_decompress(&cinfo);
	if (cmyk)
		cmyk_to_rgb(buf.px, (size_t)cinfo.output_width *
		    cinfo.output_height, cinfo.saw_Adobe_marker);
	rowbuf_to_image(&buf, img, (int)cinfo.output_width,
	    (int)cinfo.output_height, cmyk ? 3 : cinfo.output_components);
	jpeg_destroy_decompress(&cinfo);
	return 0;
}

/* --- either --------------------------------------------------------- */

int
image_decode(struct image *img, const void *data, size_t size,
    const char *name, char *warning, struct averr *err)
{
	static const unsigned char png_sig[8] = { 0x89, 'P', 'N', 'G', '\r',
	    '\n', 0x1a, '\n' };
	const unsigned char *p = data;

	int orientation = 1, rc;

	img->width = img->height = img->channels = 0;
	img->px = NULL;
	if (warning != NULL)
		warning[0] = '\0';
	if (size >= 8 && memcmp(p, png_sig, 8) == 0)
		rc = png_decode(img, data, size, name, &orientation, warning,
		    err);
	else if (size >= 3 && p[0] == 0xff && p[1] == 0xd8 && p[2] == 0xff)
		rc = jpeg_decode(img, data, size, name, &orientation, warning,
		    err);
	else if (size == 0)
		return averr_set(err, "%s: empty file, not an image", name);
	else
		return averr_set(err, "%s: not a PNG or JPEG image", name);
	if (rc == 0 && image_orient(img, orientation, err) != 0) {
		image_free(img);
		return averr_prefix(err, name);
	}
	return rc;
}

int
image_load(struct image *img, const char *path, char *warning,
    struct averr *err)
{
	struct filebuf buf;
	int rc;

	img->width = img->height = img->channels = 0;
	img->px = NULL;
	if (warning != NULL)
		warning[0] = '\0';
	if (filebuf_read(&buf, path, IMAGE_FILE_MAX, err) != 0)
		return -1;
	rc = image_decode(img, buf.data, buf.size, path, warning, err);
	filebuf_free(&buf);
	return rc;
}

int
image_put_png(struct outdir *out, const char *name, const struct image *img,
    int level, struct averr *err)
{
	struct outfile f;

	if (outdir_file(out, name, &f, err) != 0)
		return -1;
	if (image_write_png(img, f.fp, f.path, level, err) != 0) {
		outfile_abandon(&f);
		return -1;
	}
	return outdir_commit(out, &f, err);
}
