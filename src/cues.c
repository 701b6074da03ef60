/* cues.c: a visual track as timed mouth shapes, in Rhubarb Lip Sync's layouts. */
#include "config.h"

#include "cues.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "font.h"
#include "frame.h"
#include "outfile.h"
#include "mouth.h"

/* The shapes' lips are the viseme table's targets for the sounds
 * Rhubarb names for them (src/viseme.c). */
const struct cue_shape cue_shapes[] = {
	{ 'A', "closed, lips pressed (P, B, M)", -1.0, -3.0, -4.0 },
	{ 'B', "slightly open (most consonants, EE)", 2.0, 0.5, 3.0 },
	{ 'C', "open (EH, AE)", 3.0, 2.0, 12.0 },
	{ 'D', "wide open (AA)", 1.0, 2.5, 20.0 },
	{ 'E', "slightly rounded (AO, ER)", -5.0, -2.0, 13.0 },
	{ 'F', "puckered (UW, OW, W)", -9.0, -6.0, 1.0 },
	{ 'G', "upper teeth on the lower lip (F, V)", 0.0, 0.0, -2.0 },
	{ 'X', "rest, the neutral mouth (pauses)", 0.0, 0.0, 0.0 },
};
const size_t cue_shape_count = sizeof cue_shapes / sizeof cue_shapes[0];

/* The mouth corners' distance in a 33-vertex mesh. */
static double
corner_distance(const struct mesh *m)
{
	return m->nverts == 33 ? m->xy[2 * 6] - m->xy[0] : 0;
}

int
cues_face_scale(const struct mesh *m, double *scale, struct averr *err)
{
	struct mesh demo;
	double ref, d = corner_distance(m);

	*scale = 1;
	if (!(d > 0))
		return 0;
	if (mouth_mesh(&demo, err) != 0)
		return -1;
	ref = corner_distance(&demo) / MOUTH_SCALE;
	mesh_free(&demo);
	if (ref > 0)
		*scale = d / ref;
	return 0;
}

char
cues_shape(const double *p, double scale)
{
	double w = p[0] / scale, h1 = p[1] / scale, h2 = p[2] / scale;

	if (h2 <= -1.5)
		return h1 <= -1.5 ? 'A' : 'G';
	if (w <= -6.5)
		return 'F';
	if (w <= -3)
		return 'E';
	if (h2 >= 15)
		return 'D';
	if (h2 >= 7)
		return 'C';
	if (h2 >= 1.5)
		return 'B';
	return 'X';
}

int
cues_from_track(const struct matrix *track, double fps, double scale,
    struct cue **out, size_t *n, struct averr *err)
{
	struct cue *c = malloc((track->rows ? track->rows : 1) * sizeof *c);
	size_t k = 0;

	*out = NULL;
	*n = 0;
	if (c == NULL)
		return averr_set(err, "out of memory");
	for (size_t t = 0; t < track->rows; t++) {
		char s = cues_shape(&MATRIX_AT(track, t, 0), scale);
		double end = (double)(t + 1) / fps;

		if (k > 0 && c[k - 1].shape == s) {
			c[k - 1].end = end;
			continue;
		}
		c[k++] = (struct cue){ (double)t / fps, end, s };
	}
	*out = c;
	*n = k;
	return 0;
}

/* A JSON string of s (a file name) with quotes and backslashes escaped. */
static void
put_json_string(FILE *fp, const char *s)
{
	fputc('"', fp);
	for (; *s != '\0'; s++) {
		if (*s == '"' || *s == '\\')
			fprintf(fp, "\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			fprintf(fp, "\\u%04x", (unsigned char)*s);
		else
			fputc(*s, fp);
	}
	fputc('"', fp);
}

/* Close the memory stream mem (over *buf, *size) and write what it
 * holds as file in the output folder, whole or not at all. */
static int
write_made(struct outdir *out, const char *file, FILE *mem, char **buf,
    size_t *size, struct averr *err)
{
	int rc;

	if (fclose(mem) != 0) {
		free(*buf);
		return averr_set(err, "out of memory");
	}
	rc = outdir_write_all(out, file, *buf, *size, err);
	free(*buf);
	return rc;
}

static int
write_tsv(struct outdir *out, const struct cue *c, size_t n, double duration,
    struct averr *err)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *fp = open_memstream(&buf, &size);

	if (fp == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < n; k++)
		fprintf(fp, "%.2f\t%c\n", c[k].start, c[k].shape);
	fprintf(fp, "%.2f\tX\n", duration);
	return write_made(out, "cues.tsv", fp, &buf, &size, err);
}

static int
write_json(struct outdir *out, const struct cue *c, size_t n, double duration,
    const char *sound, struct averr *err)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *fp = open_memstream(&buf, &size);

	if (fp == NULL)
		return averr_set(err, "out of memory");
	fputs("{\n  \"metadata\": {\n    \"soundFile\": ", fp);
	if (sound != NULL)
		put_json_string(fp, sound);
	else
		fputs("null", fp);
	fprintf(fp, ",\n    \"duration\": %.2f\n  },\n  \"mouthCues\": [\n",
	    duration);
	for (size_t k = 0; k < n; k++)
		fprintf(fp, "    { \"start\": %.2f, \"end\": %.2f, \"value\": "
		    "\"%c\" }%s\n", c[k].start, c[k].end, c[k].shape,
		    k + 1 < n ? "," : "");
	fputs("  ]\n}\n", fp);
	return write_made(out, "cues.json", fp, &buf, &size, err);
}

static int
write_track_json(struct outdir *out, const struct matrix *track, double fps,
    double scale, double to_face, struct averr *err)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *fp = open_memstream(&buf, &size);

	if (fp == NULL)
		return averr_set(err, "out of memory");
	/* face_scale tells a reader how to go back to the data's pixels,
	 * which render --track takes: divide by it. */
	fprintf(fp, "{\n  \"fps\": %.17g,\n  \"scale\": %.17g,\n  \"units\": "
	    "\"pixels of the face\",\n  \"face_scale\": %.17g,\n  "
	    "\"frames\": [\n", fps, scale * to_face, to_face);
	for (size_t t = 0; t < track->rows; t++)
		fprintf(fp, "    { \"t\": %.4f, \"w\": %.4f, \"h1\": %.4f, "
		    "\"h2\": %.4f, \"shape\": \"%c\" }%s\n",
		    ((double)t + 0.5) / fps, to_face * MATRIX_AT(track, t, 0),
		    to_face * MATRIX_AT(track, t, 1),
		    to_face * MATRIX_AT(track, t, 2),
		    cues_shape(&MATRIX_AT(track, t, 0), scale),
		    t + 1 < track->rows ? "," : "");
	fputs("  ]\n}\n", fp);
	return write_made(out, "track.json", fp, &buf, &size, err);
}

int
cues_write(struct outdir *out, const struct matrix *track, double fps,
    double scale, double to_face, const char *sound, struct averr *err)
{
	struct cue *c;
	size_t n;
	double duration = (double)track->rows / fps;
	int rc;

	if (cues_from_track(track, fps, scale, &c, &n, err) != 0)
		return -1;
	rc = write_tsv(out, c, n, duration, err);
	if (rc == 0)
		rc = write_json(out, c, n, duration, sound, err);
	if (rc == 0)
		rc = write_track_json(out, track, fps, scale, to_face, err);
	free(c);
	return rc;
}

int
cues_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, double scale, const struct frame_opts *look,
    struct image *out, struct averr *err)
{
	struct frame_maker fm;
	int n = (int)cue_shape_count, pad = 8, fs, cw, ch, label;

	memset(out, 0, sizeof *out);
	if (frame_init(&fm, img, m, r, look, "the cue sheet", err) != 0)
		return -1;
	cw = fm.width;
	ch = fm.height;
	fs = cw / 120 < 2 ? 2 : cw / 120 > 8 ? 8 : cw / 120;
	label = FONT_H * fs + 2 * pad;
	if (image_init(out, n * (cw + pad) + pad, ch + label + pad,
	    img->channels, err) != 0) {
		frame_free(&fm);
		return -1;
	}
	memset(out->px, 255, (size_t)out->width * (size_t)out->height *
	    (size_t)out->channels);
	for (int k = 0; k < n; k++) {
		double p[3] = { scale * cue_shapes[k].w, scale * cue_shapes[k].h1,
		    scale * cue_shapes[k].h2 };
		char text[2] = { cue_shapes[k].letter, '\0' };
		int x0 = pad + k * (cw + pad);
		const struct image *frame = frame_make(&fm, p);

		for (int y = 0; y < ch; y++)
			memcpy(out->px + ((size_t)(pad + y) * out->width + x0) *
			    out->channels, frame->px + (size_t)y * cw *
			    img->channels, (size_t)cw * img->channels);
		font_draw(out, x0 + (cw - font_text_width(text, fs)) / 2,
		    pad + ch + pad, text, fs, 0);
	}
	frame_free(&fm);
	return 0;
}

int
cues_export(const struct matrix *track, const struct cues_export_opts *o,
    char path[4096], char sheet[4096], struct averr *err)
{
	struct image img;
	int rc;

	sheet[0] = '\0';
	if (snprintf(path, 4096, "%s/cues.json", o->out->path) >= 4096)
		return averr_set(err, "%s: path too long", o->out->path);
	if (cues_write(o->out, track, o->fps, o->scale, o->to_face > 0 ?
	    o->to_face : 1, o->sound, err) != 0)
		return -1;
	if (!o->sheet)
		return 0;
	if (cues_sheet(o->img, o->mesh, o->rig, o->scale, o->look, &img,
	    err) != 0)
		return -1;
	if (snprintf(sheet, 4096, "%s/sheet.png", o->out->path) >= 4096) {
		image_free(&img);
		return averr_set(err, "%s: path too long", o->out->path);
	}
	rc = image_put_png(o->out, "sheet.png", &img, 6, err);
	image_free(&img);
	return rc;
}
