/* cues.c: a visual track as timed mouth shapes, in the layouts animation tools read. */
#include "config.h"

#include "cues.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "arkit.h"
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
	{ 'G', "upper teeth on the lower lip (F, V)", 0.5, 1.5, -4.0 },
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

/* A rate (frames a second) as the shortest decimal that reads back to
 * it: 23.976, not 23.975999999999999, as an animator typed it and a
 * tool shows it. Into buf (at least 32 bytes). */
static const char *
rate_text(double fps, char *buf, size_t size)
{
	for (int d = 1; d <= 17; d++) {
		snprintf(buf, size, "%.*g", d, fps);
		if (strtod(buf, NULL) == fps && strchr(buf, 'e') == NULL)
			break;
	}
	return buf;
}

/* Where the cues go: the output folder, or an output of one file (d's
 * file) and which of the format's files it is (part, cue_file_part). */
struct cue_dest {
	struct outdir *d;
	const char *part;
};

/* Close the memory stream mem (over *buf, *size) and write what it
 * holds as file in the output folder, whole or not at all. */
static int
write_made(const struct cue_dest *out, const char *file, FILE *mem, char **buf,
    size_t *size, struct averr *err)
{
	int rc = 0;

	if (fclose(mem) != 0) {
		free(*buf);
		return averr_set(err, "out of memory");
	}
	/* An output of one file (-o take.dat) is the one of the format's
	 * files its extension names, under its own name; the others are
	 * not written. */
	if (out->d->file[0] == '\0')
		rc = outdir_write_all(out->d, file, *buf, *size, err);
	else if (strcmp(file, out->part) == 0)
		rc = outdir_write_all(out->d, out->d->file, *buf, *size, err);
	free(*buf);
	return rc;
}

static const struct {
	enum cue_format f;
	const char *word;
} format_words[] = {
	{ CUE_RHUBARB, "cues" }, { CUE_MOHO, "moho" },
	{ CUE_VISEMES, "visemes" }, { CUE_LIVE2D, "live2d" },
	{ CUE_BLENDER, "blender" }, { CUE_ARKIT, "arkit" },
};

int
cue_format_parse(const char *word, enum cue_format *out)
{
	for (size_t k = 0; k < sizeof format_words / sizeof format_words[0];
	    k++)
		if (strcmp(word, format_words[k].word) == 0) {
			*out = format_words[k].f;
			return 0;
		}
	return -1;
}

const char *
cue_format_name(enum cue_format f)
{
	for (size_t k = 0; k < sizeof format_words / sizeof format_words[0];
	    k++)
		if (format_words[k].f == f)
			return format_words[k].word;
	return "cues";
}

/* The track's row at time tm (seconds), linearly between the rows
 * whose middles are around it, in p[3]. */
static void
track_at(const struct matrix *track, double fps, double tm, double *p)
{
	double x = tm * fps - 0.5;
	size_t last = track->rows - 1, i0;
	double f;

	if (x <= 0 || last == 0) {
		for (int j = 0; j < 3; j++)
			p[j] = MATRIX_AT(track, x <= 0 ? 0 : last, j);
		return;
	}
	if (x >= (double)last) {
		for (int j = 0; j < 3; j++)
			p[j] = MATRIX_AT(track, last, j);
		return;
	}
	i0 = (size_t)x;
	f = x - (double)i0;
	for (int j = 0; j < 3; j++)
		p[j] = (1 - f) * MATRIX_AT(track, i0, j) +
		    f * MATRIX_AT(track, i0 + 1, j);
}

/* The run of one shape around frame i of s (n frames): [*a, *b). */
static void
run_of(const char *s, size_t n, size_t i, size_t *a, size_t *b)
{
	*a = i;
	*b = i;
	while (*a > 0 && s[*a - 1] == s[i])
		(*a)--;
	while (*b < n && s[*b] == s[i])
		(*b)++;
}

/* Whether the run [a, b) of shape c can give up k frames and still
 * hold: X always while a frame is left, another shape while hold are. */
static int
can_spare(char c, size_t a, size_t b, size_t k, size_t hold)
{
	return c == 'X' ? b - a > k : b - a >= k + hold;
}

/*
 * No run of a shape but X shorter than hold frames: a short run takes
 * the frames it lacks from the neighbour after it (or before it) when
 * that one can spare them, else becomes its longer neighbour. Every
 * pass removes a short run or makes one long enough, so it ends.
 */
static void
apply_min_hold(char *s, size_t n, size_t hold)
{
	size_t i = 0;

	if (hold < 2)
		return;
	while (i < n) {
		size_t a, b, need, pa, pb, na, nb;

		run_of(s, n, i, &a, &b);
		if (s[a] == 'X' || b - a >= hold || (a == 0 && b == n)) {
			i = b;
			continue;
		}
		need = hold - (b - a);
		if (b < n) {
			run_of(s, n, b, &na, &nb);
			if (can_spare(s[b], na, nb, need, hold)) {
				memset(s + b, s[a], need);
				i = b + need;
				continue;
			}
		}
		if (a > 0) {
			run_of(s, n, a - 1, &pa, &pb);
			if (can_spare(s[a - 1], pa, pb, need, hold)) {
				memset(s + a - need, s[a], need);
				i = b;
				continue;
			}
		}
		/* Neither can spare enough: the run joins the longer
		 * neighbour, then the merged run is looked at again. */
		na = nb = b;
		pa = pb = a;
		if (b < n)
			run_of(s, n, b, &na, &nb);
		if (a > 0)
			run_of(s, n, a - 1, &pa, &pb);
		memset(s + a, nb - na >= pb - pa ? s[b < n ? b : a - 1] :
		    s[a - 1], b - a);
		i = a > 0 ? pa : 0;
	}
}

int
cues_frames(const struct matrix *track, double fps, double scale,
    const struct cue_timing *t, char **shapes, size_t *n, double *out_fps,
    double *duration, struct averr *err)
{
	double rate = t->fps > 0 ? t->fps : fps;
	double whole = (double)track->rows / fps;
	/* A sound longer than the track (render --audio) ends the cues
	 * where the track does. */
	double len = t->duration > 0 && t->duration < whole ? t->duration :
	    whole;
	size_t frames = (size_t)ceil(len * rate - 1e-6);
	char *s;

	*shapes = NULL;
	*n = 0;
	if (track->rows == 0)
		return averr_set(err, "the track has no frames");
	if (frames == 0)
		frames = 1;
	s = malloc(frames);
	if (s == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < frames; k++) {
		double p[3];

		track_at(track, fps, ((double)k + 0.5) / rate, p);
		s[k] = cues_shape(p, scale);
		if (t->no_inbetweens && s[k] == 'G')
			s[k] = 'A';
	}
	apply_min_hold(s, frames, (size_t)(t->min_hold > 0 ? t->min_hold : 0));
	*shapes = s;
	*n = frames;
	*out_fps = rate;
	*duration = len;
	return 0;
}

/* The decimals of the seconds Rhubarb's files give at fps: two, as
 * Rhubarb writes them, or as many as keep frames apart (three above 100
 * fps), so that no cue is written as lasting no time and each time
 * reads back to its frame. */
static int
time_decimals(double fps)
{
	int d = 2;

	while (d < 9 && pow(10, d) < fps)
		d++;
	return d;
}

/* The cues of the frames' shapes: a cue a run, the last ending at
 * duration, or at its frame's end when duration is too near its start
 * to be told from it in time_decimals. *out is malloc'd, the
 * caller's. */
static int
cues_of_frames(const char *s, size_t n, double fps, double duration,
    struct cue **out, size_t *nc, struct averr *err)
{
	struct cue *c = malloc((n ? n : 1) * sizeof *c);
	size_t k = 0;

	*out = NULL;
	*nc = 0;
	if (c == NULL)
		return averr_set(err, "out of memory");
	for (size_t i = 0; i < n; i++) {
		double end = (double)(i + 1) / fps;

		if (k > 0 && c[k - 1].shape == s[i]) {
			c[k - 1].end = end;
			continue;
		}
		c[k++] = (struct cue){ (double)i / fps, end, s[i] };
	}
	if (k > 0 && c[k - 1].end > duration && duration - c[k - 1].start >
	    pow(10, -time_decimals(fps)))
		c[k - 1].end = duration;
	*out = c;
	*nc = k;
	return 0;
}

int
cues_from_track(const struct matrix *track, double fps, double scale,
    struct cue **out, size_t *n, struct averr *err)
{
	struct cue_timing t = { 0, 0, 0, 0 };
	char *s;
	size_t ns;
	double rate, len;
	int rc;

	*out = NULL;
	*n = 0;
	if (track->rows == 0) {
		*out = malloc(sizeof **out);
		return *out == NULL ? averr_set(err, "out of memory") : 0;
	}
	if (cues_frames(track, fps, scale, &t, &s, &ns, &rate, &len, err) != 0)
		return -1;
	rc = cues_of_frames(s, ns, rate, len, out, n, err);
	free(s);
	return rc;
}

/* A memory stream to print a file into. */
struct made {
	FILE *fp;
	char *buf;
	size_t size;
};

static int
made_open(struct made *m, struct averr *err)
{
	m->buf = NULL;
	m->size = 0;
	m->fp = open_memstream(&m->buf, &m->size);
	return m->fp == NULL ? averr_set(err, "out of memory") : 0;
}

static int
write_tsv(const struct cue_dest *out, const struct cue *c, size_t n,
    double duration, int d, struct averr *err)
{
	struct made m;

	if (made_open(&m, err) != 0)
		return -1;
	for (size_t k = 0; k < n; k++)
		fprintf(m.fp, "%.*f\t%c\n", d, c[k].start, c[k].shape);
	fprintf(m.fp, "%.*f\tX\n", d, duration);
	return write_made(out, "cues.tsv", m.fp, &m.buf, &m.size, err);
}

static int
write_json(const struct cue_dest *out, const struct cue *c, size_t n,
    double duration, int d, const char *sound, struct averr *err)
{
	struct made m;

	if (made_open(&m, err) != 0)
		return -1;
	/* a string always, as Rhubarb writes one: "" for no file */
	fputs("{\n  \"metadata\": {\n    \"soundFile\": ", m.fp);
	put_json_string(m.fp, sound != NULL ? sound : "");
	fprintf(m.fp, ",\n    \"duration\": %.*f\n  },\n  \"mouthCues\": [\n",
	    d, duration);
	for (size_t k = 0; k < n; k++)
		fprintf(m.fp, "    { \"start\": %.*f, \"end\": %.*f, \"value\": "
		    "\"%c\" }%s\n", d, c[k].start, d, c[k].end, c[k].shape,
		    k + 1 < n ? "," : "");
	fputs("  ]\n}\n", m.fp);
	return write_made(out, "cues.json", m.fp, &m.buf, &m.size, err);
}

static int
write_track_json(const struct cue_dest *out, const struct matrix *track,
    double fps, double scale, double to_face, struct averr *err)
{
	struct made m;
	char rt[32];

	if (made_open(&m, err) != 0)
		return -1;
	/* face_scale tells a reader how to go back to the data's pixels,
	 * which render --track takes: divide by it. */
	fprintf(m.fp, "{\n  \"fps\": %s,\n  \"scale\": %.17g,\n  \"units\": "
	    "\"pixels of the face\",\n  \"face_scale\": %.17g,\n  "
	    "\"frames\": [\n", rate_text(fps, rt, sizeof rt), scale * to_face,
	    to_face);
	for (size_t t = 0; t < track->rows; t++)
		fprintf(m.fp, "    { \"t\": %.4f, \"w\": %.4f, \"h1\": %.4f, "
		    "\"h2\": %.4f, \"shape\": \"%c\" }%s\n",
		    ((double)t + 0.5) / fps, to_face * MATRIX_AT(track, t, 0),
		    to_face * MATRIX_AT(track, t, 1),
		    to_face * MATRIX_AT(track, t, 2),
		    cues_shape(&MATRIX_AT(track, t, 0), scale),
		    t + 1 < track->rows ? "," : "");
	fputs("  ]\n}\n", m.fp);
	return write_made(out, "track.json", m.fp, &m.buf, &m.size, err);
}

/* Preston Blair's names, as Moho and Papagayo-NG call the mouths, for
 * Rhubarb's shapes. */
const char *
cues_preston_blair(char shape)
{
	switch (shape) {
	case 'A': return "MBP";
	case 'B': return "etc";
	case 'C': return "E";
	case 'D': return "AI";
	case 'E': return "O";
	case 'F': return "U";
	case 'G': return "FV";
	case 'H': return "L";
	default: return "rest";
	}
}

/* Moho switch data: "MohoSwitch1", then "FRAME NAME" where a shape
 * starts, frames counted from 1, and rest on the frame after the last,
 * which marks the end. */
static int
write_dat(const struct cue_dest *out, const char *s, size_t n,
    struct averr *err)
{
	struct made m;

	if (made_open(&m, err) != 0)
		return -1;
	fputs("MohoSwitch1\n", m.fp);
	for (size_t i = 0; i < n; i++)
		if (i == 0 || s[i] != s[i - 1])
			fprintf(m.fp, "%zu %s\n", i + 1,
			    cues_preston_blair(s[i]));
	fprintf(m.fp, "%zu rest\n", n + 1);
	return write_made(out, "cues.dat", m.fp, &m.buf, &m.size, err);
}

/* The 15 visemes of OVRLipSync and OpenXR, in their order, each with the
 * lips of the viseme table's class for its sounds (ECE417 pixels). */
static const struct {
	const char *name;
	double w, h1, h2;
} ovr_visemes[] = {
	{ "sil", 0.0, 0.0, 0.0 }, { "PP", -1.0, -3.0, -4.0 },
	{ "FF", 0.0, 0.0, -2.0 }, { "TH", 1.0, 1.0, 5.0 },
	{ "DD", 2.0, 0.5, 3.0 }, { "kk", 1.0, 0.5, 6.0 },
	{ "CH", -4.0, -2.0, 4.0 }, { "SS", 2.0, 0.5, 3.0 },
	{ "nn", 2.0, 0.5, 3.0 }, { "RR", -5.0, -3.0, 4.0 },
	{ "aa", 1.0, 2.5, 20.0 }, { "E", 3.0, 2.0, 12.0 },
	{ "ih", 4.0, 1.0, 5.0 }, { "oh", -5.0, -2.0, 13.0 },
	{ "ou", -8.0, -5.0, 4.0 },
};
_Static_assert(sizeof ovr_visemes / sizeof ovr_visemes[0] == CUES_VISEMES,
    "a row for each of the CUES_VISEMES visemes");
/* How far (ECE417 pixels) a viseme's weight reaches: a Gaussian of
 * this width around its lips. */
#define OVR_WIDTH 1.0

const char *
cues_viseme_name(size_t k)
{
	return k < CUES_VISEMES ? ovr_visemes[k].name : NULL;
}

void
cues_viseme_weights(const double p[3], double scale,
    double wt[CUES_VISEMES])
{
	double sum = 0, best = INFINITY;
	double d2[CUES_VISEMES];

	for (size_t k = 0; k < CUES_VISEMES; k++) {
		double dw = p[0] / scale - ovr_visemes[k].w;
		double d1 = p[1] / scale - ovr_visemes[k].h1;
		double dh = p[2] / scale - ovr_visemes[k].h2;

		d2[k] = dw * dw + d1 * d1 + dh * dh;
		if (d2[k] < best)
			best = d2[k];
	}
	/* Relative to the nearest, so lips far from all keep weights. */
	for (size_t k = 0; k < CUES_VISEMES; k++) {
		wt[k] = exp(-(d2[k] - best) / (2 * OVR_WIDTH * OVR_WIDTH));
		sum += wt[k];
	}
	for (size_t k = 0; k < CUES_VISEMES; k++)
		wt[k] /= sum;
}

/* visemes.csv and visemes.json: each frame's 15 weights. */
static int
write_visemes(const struct cue_dest *out, const struct matrix *track,
    double fps, double scale, double rate, size_t n, struct averr *err)
{
	struct made csv, js;
	double wt[CUES_VISEMES];
	char rt[32];

	if (made_open(&csv, err) != 0)
		return -1;
	if (made_open(&js, err) != 0) {
		fclose(csv.fp);
		free(csv.buf);
		return -1;
	}
	fputs("frame,time", csv.fp);
	fprintf(js.fp, "{\n  \"fps\": %s,\n  \"visemes\": [",
	    rate_text(rate, rt, sizeof rt));
	for (size_t k = 0; k < CUES_VISEMES; k++) {
		fprintf(csv.fp, ",%s", ovr_visemes[k].name);
		fprintf(js.fp, "%s\"%s\"", k ? ", " : "", ovr_visemes[k].name);
	}
	fputs("\n", csv.fp);
	fputs("],\n  \"frames\": [\n", js.fp);
	for (size_t i = 0; i < n; i++) {
		double p[3], tm = (double)i / rate;

		track_at(track, fps, ((double)i + 0.5) / rate, p);
		cues_viseme_weights(p, scale, wt);
		fprintf(csv.fp, "%zu,%.4f", i, tm);
		fprintf(js.fp, "    { \"frame\": %zu, \"time\": %.4f, "
		    "\"weights\": [", i, tm);
		for (size_t k = 0; k < CUES_VISEMES; k++) {
			fprintf(csv.fp, ",%.4f", wt[k]);
			fprintf(js.fp, "%s%.4f", k ? ", " : "", wt[k]);
		}
		fputs("\n", csv.fp);
		fprintf(js.fp, "] }%s\n", i + 1 < n ? "," : "");
	}
	fputs("  ]\n}\n", js.fp);
	if (write_made(out, "visemes.csv", csv.fp, &csv.buf, &csv.size,
	    err) != 0) {
		fclose(js.fp);
		free(js.buf);
		return -1;
	}
	return write_made(out, "visemes.json", js.fp, &js.buf, &js.size, err);
}

void
cues_live2d_params(const double p[3], double scale, double *open,
    double *form)
{
	double w = p[0] / scale, gap = (p[1] + p[2]) / scale;

	*open = gap <= 0 ? 0 : gap >= 22.5 ? 1 : gap / 22.5;
	*form = w >= 0 ? (w >= 4 ? 1 : w / 4) : (w <= -9 ? -1 : w / 9);
}

/* mouth.motion3.json: a Live2D Cubism motion, a point a frame for each
 * parameter joined by linear segments. A curve is never one point
 * alone: Cubism reads a segment after the first point and counts one,
 * so a take of one frame also has a point at its end. */
static int
write_live2d(const struct cue_dest *out, const struct matrix *track, double fps,
    double scale, double rate, size_t n, double duration, struct averr *err)
{
	static const char *const ids[2] = { "ParamMouthOpenY",
	    "ParamMouthForm" };
	struct made m;
	/* The points a curve: a frame's each, and the end for one frame. */
	size_t np = n > 1 ? n : 2;
	char rt[32];

	if (made_open(&m, err) != 0)
		return -1;
	fprintf(m.fp, "{\n  \"Version\": 3,\n  \"Meta\": {\n    \"Duration\": "
	    "%.4f,\n    \"Fps\": %s,\n    \"Loop\": false,\n    "
	    "\"AreBeziersRestricted\": true,\n    \"CurveCount\": 2,\n    "
	    "\"TotalSegmentCount\": %zu,\n    \"TotalPointCount\": %zu,\n    "
	    "\"UserDataCount\": 0,\n    \"TotalUserDataSize\": 0\n  },\n  "
	    "\"Curves\": [\n", duration, rate_text(rate, rt, sizeof rt),
	    2 * (np - 1), 2 * np);
	for (int c = 0; c < 2; c++) {
		fprintf(m.fp, "    {\n      \"Target\": \"Parameter\",\n      "
		    "\"Id\": \"%s\",\n      \"Segments\": [", ids[c]);
		for (size_t i = 0; i < np; i++) {
			double p[3], v[2];
			/* The one frame's value again at the end. */
			size_t f = i < n ? i : n - 1;
			double tm = i < n ? (double)i / rate :
			    duration >= 1e-4 ? duration : 1 / rate;

			track_at(track, fps, ((double)f + 0.5) / rate, p);
			cues_live2d_params(p, scale, &v[0], &v[1]);
			fprintf(m.fp, "%s%.4f, %.4f", i ? ", 0, " : "", tm,
			    v[c]);
		}
		fprintf(m.fp, "]\n    }%s\n", c == 0 ? "," : "");
	}
	fputs("  ]\n}\n", m.fp);
	return write_made(out, "mouth.motion3.json", m.fp, &m.buf, &m.size,
	    err);
}

/* shapekeys.json: a shape key a mouth shape, 1 on the frames that hold
 * it and 0 elsewhere. */
static int
write_blender(const struct cue_dest *out, const char *s, size_t n, double rate,
    int no_inbetweens, struct averr *err)
{
	struct made m;
	char keys[16], rt[32];
	size_t nk = 0;

	for (size_t k = 0; k < cue_shape_count; k++)
		if (!(no_inbetweens && cue_shapes[k].letter == 'G'))
			keys[nk++] = cue_shapes[k].letter;
	if (made_open(&m, err) != 0)
		return -1;
	fprintf(m.fp, "{\n  \"fps\": %s,\n  \"frame_start\": 1,\n  "
	    "\"keys\": [", rate_text(rate, rt, sizeof rt));
	for (size_t k = 0; k < nk; k++)
		fprintf(m.fp, "%s\"%c\"", k ? ", " : "", keys[k]);
	fputs("],\n  \"frames\": [\n", m.fp);
	for (size_t i = 0; i < n; i++) {
		fputs("    [", m.fp);
		for (size_t k = 0; k < nk; k++)
			fprintf(m.fp, "%s%d", k ? ", " : "", s[i] == keys[k]);
		fprintf(m.fp, "]%s\n", i + 1 < n ? "," : "");
	}
	fputs("  ]\n}\n", m.fp);
	return write_made(out, "shapekeys.json", m.fp, &m.buf, &m.size, err);
}

/* arkit.csv: a header "frame,time_s" and Apple's names of the
 * blendshapes, then each frame's weights. */
static int
write_arkit(const struct cue_dest *out, const struct matrix *track, double fps,
    double scale, double rate, size_t n, struct averr *err)
{
	struct made m;
	double v[ARKIT_SHAPES];

	if (made_open(&m, err) != 0)
		return -1;
	fputs("frame,time_s", m.fp);
	for (size_t k = 0; k < ARKIT_SHAPES; k++)
		fprintf(m.fp, ",%s", arkit_name(k));
	fputs("\n", m.fp);
	for (size_t i = 0; i < n; i++) {
		double p[3];

		track_at(track, fps, ((double)i + 0.5) / rate, p);
		arkit_weights(p, scale, v);
		fprintf(m.fp, "%zu,%.4f", i, (double)i / rate);
		for (size_t k = 0; k < ARKIT_SHAPES; k++)
			fprintf(m.fp, ",%.4f", v[k]);
		fputs("\n", m.fp);
	}
	return write_made(out, "arkit.csv", m.fp, &m.buf, &m.size, err);
}

const char *
cue_format_file(enum cue_format f)
{
	switch (f) {
	case CUE_MOHO: return "cues.dat";
	case CUE_VISEMES: return "visemes.json";
	case CUE_LIVE2D: return "mouth.motion3.json";
	case CUE_BLENDER: return "shapekeys.json";
	case CUE_ARKIT: return "arkit.csv";
	default: return "cues.json";
	}
}

/* Whether path ends in ext, in any case. */
static int
ends_in(const char *path, const char *ext)
{
	size_t n = strlen(path), k = strlen(ext);

	return n > k && path[n - k - 1] != '/' &&
	    strcasecmp(path + n - k, ext) == 0;
}

int
cue_file_ext(const char *path)
{
	return ends_in(path, ".tsv") || ends_in(path, ".json") ||
	    ends_in(path, ".dat") || ends_in(path, ".csv");
}

const char *
cue_file_part(enum cue_format f, const char *path, enum cue_format *told)
{
	int tsv = ends_in(path, ".tsv"), json = ends_in(path, ".json");
	int dat = ends_in(path, ".dat"), csv = ends_in(path, ".csv");

	if (told != NULL)
		*told = dat ? CUE_MOHO : ends_in(path, ".motion3.json") ?
		    CUE_LIVE2D : tsv || json ? CUE_RHUBARB : CUE_NONE;
	switch (f) {
	case CUE_RHUBARB:
		return tsv ? "cues.tsv" : json ? "cues.json" : NULL;
	case CUE_MOHO:
		return dat ? "cues.dat" : NULL;
	case CUE_VISEMES:
		return csv ? "visemes.csv" : json ? "visemes.json" : NULL;
	case CUE_LIVE2D:
		return json ? "mouth.motion3.json" : NULL;
	case CUE_BLENDER:
		return json ? "shapekeys.json" : NULL;
	case CUE_ARKIT:
		return csv ? "arkit.csv" : NULL;
	default:
		return NULL;
	}
}

int
cue_format_has_shapes(enum cue_format f)
{
	return f == CUE_RHUBARB || f == CUE_MOHO || f == CUE_BLENDER;
}

double
cue_format_fps(enum cue_format f)
{
	return f == CUE_MOHO ? CUE_DAT_FPS : 0;
}

int
cues_write(struct outdir *dir, const struct matrix *track, double fps,
    double scale, double to_face, const char *sound,
    enum cue_format format, const struct cue_timing *t,
    const char **main_file, struct averr *err)
{
	struct cue *c = NULL;
	struct cue_dest d = { dir, NULL }, *out = &d;
	char *s;
	size_t n, nc = 0;
	double rate, duration;
	int rc;

	*main_file = cue_format_file(format);
	if (dir->file[0] != '\0') {
		d.part = cue_file_part(format, dir->file, NULL);
		if (d.part == NULL)
			return averr_set(err, "%s: not a file %s writes",
			    dir->file, cue_format_name(format));
		*main_file = dir->file;
	}
	if (cues_frames(track, fps, scale, t, &s, &n, &rate, &duration,
	    err) != 0)
		return -1;
	switch (format) {
	case CUE_MOHO:
		rc = write_dat(out, s, n, err);
		break;
	case CUE_VISEMES:
		rc = write_visemes(out, track, fps, scale, rate, n, err);
		break;
	case CUE_LIVE2D:
		rc = write_live2d(out, track, fps, scale, rate, n, duration,
		    err);
		break;
	case CUE_BLENDER:
		rc = write_blender(out, s, n, rate, t->no_inbetweens, err);
		break;
	case CUE_ARKIT:
		rc = write_arkit(out, track, fps, scale, rate, n, err);
		break;
	default:
		rc = cues_of_frames(s, n, rate, duration, &c, &nc, err);
		/* Where the last cue ends, the sound's length but for a
		 * sound only just into its last frame. */
		if (rc == 0)
			duration = c[nc - 1].end;
		if (rc == 0)
			rc = write_tsv(out, c, nc, duration,
			    time_decimals(rate), err);
		if (rc == 0)
			rc = write_json(out, c, nc, duration,
			    time_decimals(rate), sound, err);
		if (rc == 0)
			rc = write_track_json(out, track, fps, scale,
			    to_face, err);
		break;
	}
	free(c);
	free(s);
	return rc;
}

int
cues_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, double scale, const struct frame_opts *look,
    struct image *out, char *warning, struct averr *err)
{
	struct frame_maker fm;
	int n = (int)cue_shape_count, pad = 8, fs, cw, ch, label;

	memset(out, 0, sizeof *out);
	if (frame_init(&fm, img, m, r, look, "the cue sheet", err) != 0)
		return -1;
	if (warning != NULL)
		snprintf(warning, AVERR_MAX, "%s", fm.interior.warning);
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
	const char *main_file;
	int rc;

	sheet[0] = '\0';
	if (cues_write(o->out, track, o->fps, o->scale, o->to_face > 0 ?
	    o->to_face : 1, o->sound, o->format, &o->timing, &main_file,
	    err) != 0)
		return -1;
	if (snprintf(path, 4096, "%s/%s", o->out->path, main_file) >= 4096)
		return averr_set(err, "%s: path too long", o->out->path);
	if (!o->sheet)
		return 0;
	if (cues_sheet(o->img, o->mesh, o->rig, o->scale, o->look, &img,
	    o->warning, err) != 0)
		return -1;
	if (snprintf(sheet, 4096, "%s/sheet.png", o->out->path) >= 4096) {
		image_free(&img);
		return averr_set(err, "%s: path too long", o->out->path);
	}
	rc = image_put_png(o->out, "sheet.png", &img, 6, err);
	image_free(&img);
	return rc;
}
