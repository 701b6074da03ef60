/* synceval.c: the sync score of a mouth track on a set's sound, joined with
 * the store. */
#include "config.h"

#include "synceval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "eval.h"
#include "jsonread.h"
#include "model.h"
#include "predict.h"
#include "run.h"
#include "store-eval.h"
#include "store-set.h"
#include "table.h"
#include "vec.h"

/* A set's own visual track (or another set's over the same frames). */
static int
set_track(struct store *st, const char *name, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	struct featureset other;
	const struct featureset *from = fs;
	int rc = -1;

	featureset_init(&other);
	if (name != NULL && strcmp(name, fs->name) != 0) {
		if (store_set_get(st, name, &other, err) != 0)
			goto out;
		from = &other;
	}
	if (from->visual.rows == 0) {
		averr_set(err, "%s has no visual track to score", from->name);
		goto out;
	}
	/* A switch file is a set at its own rate (24 fps by default):
	 * the frames of another rate are not the sound's. */
	if (from->fps != fs->fps) {
		averr_set(err, "%s is at %g fps, %s at %g fps: a track is "
		    "scored at its sound's rate (make both at one rate, with "
		    "--fps)", from->name, from->fps, fs->name, fs->fps);
		goto out;
	}
	if (from->visual.rows != fs->audio.rows) {
		averr_set(err, "%s: its track has %zu frames, %s has %zu: not "
		    "the same sound", from->name, from->visual.rows, fs->name,
		    fs->audio.rows);
		goto out;
	}
	rc = matrix_init(track, from->visual.rows, from->visual.cols, err);
	if (rc == 0)
		memcpy(track->data, from->visual.data, from->visual.rows *
		    from->visual.cols * sizeof *track->data);
out:
	featureset_free(&other);
	return rc;
}

static int
file_track(const char *path, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	if (csv_load_track(path, track, err) != 0)
		return -1;
	if (track->rows != fs->audio.rows) {
		averr_set(err, "%s: %zu x %zu values, expected %zu frames of "
		    "w,h1,h2 (those of %s)", path, track->rows, track->cols,
		    fs->audio.rows, fs->name);
		matrix_free(track);
		return -1;
	}
	return 0;
}

static int
run_track(struct store *st, const char *run, const struct featureset *fs,
    struct matrix *track, char *note, size_t size, struct averr *err)
{
	struct model model;
	int rc;

	if (run_load_model(st, run, &model, note, size, err) != 0) {
		model_free(&model);
		return -1;
	}
	rc = predict_track(&model, fs, track, err);
	model_free(&model);
	return rc;
}

int
sync_source_track(struct store *st, const struct sync_source *src,
    const struct featureset *fs, struct matrix *track, char *desc,
    const char **run, char *note, size_t size, struct averr *err)
{
	enum store_kind kind;
	int64_t id;

	*run = NULL;
	if (note != NULL && size > 0)
		note[0] = '\0';
	if (src->neutral) {
		snprintf(desc, SYNC_TRACK_MAX, "neutral");
		return matrix_init(track, fs->audio.rows, VIS_DIMS, err);
	}
	if (src->file != NULL) {
		snprintf(desc, SYNC_TRACK_MAX, "file %s", src->file);
		return file_track(src->file, fs, track, err);
	}
	if (src->name == NULL) {
		snprintf(desc, SYNC_TRACK_MAX, "set %s", fs->name);
		return set_track(st, NULL, fs, track, err);
	}
	if (store_resolve(st, src->name, &kind, &id, err) != 0)
		return -1;
	/* the bare name as given, less a "run:" or "set:" */
	{
		const char *bare = strchr(src->name, ':') != NULL &&
		    (strncmp(src->name, "run:", 4) == 0 ||
		    strncmp(src->name, "set:", 4) == 0) ? src->name + 4 :
		    src->name;

		if (kind == STORE_RUN) {
			*run = bare;
			snprintf(desc, SYNC_TRACK_MAX, "run %s", bare);
			return run_track(st, bare, fs, track, note, size, err);
		}
		if (kind == STORE_SET) {
			snprintf(desc, SYNC_TRACK_MAX, "set %s", bare);
			return set_track(st, bare, fs, track, err);
		}
	}
	{
		const char *word = store_kind_name(kind);

		return averr_set(err, "%s is %s %s, not a run or a set",
		    src->name, strchr("aeiou", word[0]) != NULL ? "an" : "a",
		    word);
	}
}

void
sync_eval_free(struct sync_eval *e)
{
	sync_result_free(&e->r);
	free(e->labels);
	free(e->first);
	free(e->last);
	e->labels = NULL;
	e->first = e->last = NULL;
}

static int
alloc_utts(struct sync_eval *e, size_t n)
{
	e->labels = calloc(n > 0 ? n : 1, sizeof *e->labels);
	e->first = calloc(n > 0 ? n : 1, sizeof *e->first);
	e->last = calloc(n > 0 ? n : 1, sizeof *e->last);
	return e->labels && e->first && e->last ? 0 : -1;
}

/* What the score reads of fs: its envelope delayed by shift_ms into
 * *sound (malloc'd, fs->audio.rows values; *what names it) and its
 * utterances into *spans (malloc'd, *nspans; none: the whole set). */
static int
sync_inputs(const struct featureset *fs, double shift_ms, double **sound,
    struct sync_span **spans, size_t *nspans, const char **what,
    struct averr *err)
{
	size_t n = fs->audio.rows;
	double *env = malloc((n > 0 ? n : 1) * sizeof *env);

	*nspans = fs->nsegs > 0 ? (size_t)fs->nsegs : 0;
	*sound = malloc((n > 0 ? n : 1) * sizeof **sound);
	*spans = calloc(*nspans > 0 ? *nspans : 1, sizeof **spans);
	if (env == NULL || *sound == NULL || *spans == NULL) {
		averr_set(err, "out of memory");
		goto fail;
	}
	if (sync_envelope(fs, env, what, err) != 0)
		goto fail;
	sync_shift(env, n, shift_ms * fs->fps / 1000, *sound);
	for (size_t i = 0; i < *nspans; i++) {
		(*spans)[i].start = (size_t)fs->segs[i].first;
		(*spans)[i].len = (size_t)(fs->segs[i].last -
		    fs->segs[i].first + 1);
	}
	free(env);
	return 0;
fail:
	free(env);
	free(*sound);
	free(*spans);
	*sound = NULL;
	*spans = NULL;
	return -1;
}

int
sync_eval_silent(const struct featureset *fs, struct averr *err)
{
	double *sound;
	struct sync_span *spans;
	size_t nspans;
	const char *what;
	int silent;

	if (sync_inputs(fs, 0, &sound, &spans, &nspans, &what, err) != 0)
		return -1;
	silent = vec_constant(sound, fs->audio.rows);
	free(sound);
	free(spans);
	return silent;
}

int
sync_eval_diff(const struct featureset *fs, const struct matrix *a,
    const struct matrix *b, struct sync_diff *d, struct averr *err)
{
	size_t n = fs->audio.rows, nspans;
	double *ma = NULL, *mb = NULL, *sound = NULL;
	struct sync_span *spans = NULL;
	struct sync_opts o;
	const char *what;
	int rc = -1;

	if (a->rows != n || b->rows != n || a->cols != VIS_DIMS ||
	    b->cols != VIS_DIMS)
		return averr_set(err, "%s: a track has other frames than the "
		    "set's %zu", fs->name, n);
	sync_opts_default(&o, fs->fps);
	ma = malloc((n > 0 ? n : 1) * sizeof *ma);
	mb = malloc((n > 0 ? n : 1) * sizeof *mb);
	if (ma == NULL || mb == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t t = 0; t < n; t++) {
		ma[t] = MATRIX_AT(a, t, VIS_H2);
		mb[t] = MATRIX_AT(b, t, VIS_H2);
	}
	if (sync_inputs(fs, 0, &sound, &spans, &nspans, &what, err) != 0)
		goto out;
	if (sync_diff(ma, mb, sound, n, spans, nspans, &o, d, err) != 0) {
		averr_prefix(err, fs->name);
		goto out;
	}
	rc = 0;
out:
	free(ma);
	free(mb);
	free(sound);
	free(spans);
	return rc;
}

int
sync_eval_track(const struct featureset *fs, const struct matrix *track,
    const char *track_desc, double shift_ms, struct sync_eval *e,
    struct averr *err)
{
	size_t n = fs->audio.rows, nspans;
	double *mouth = NULL, *shifted = NULL;
	struct sync_span *spans = NULL;
	int rc = -1;

	memset(e, 0, sizeof *e);
	snprintf(e->track, sizeof e->track, "%s", track_desc);
	snprintf(e->set, sizeof e->set, "%s", fs->name);
	e->mouth = "h2";
	e->fps = fs->fps;
	e->shift_ms = shift_ms;
	sync_opts_default(&e->opts, fs->fps);
	if (track->rows != n || track->cols != VIS_DIMS)
		return averr_set(err, "%s: the track has %zu frames, the set "
		    "%zu", fs->name, track->rows, n);
	if (!isfinite(shift_ms) || fabs(shift_ms) > 10000)
		return averr_set(err, "--shift: %g ms: give at most 10000 ms "
		    "either way", shift_ms);
	if (sync_inputs(fs, shift_ms, &shifted, &spans, &nspans, &e->envelope,
	    err) != 0)
		goto out;
	/* nothing moves in time with a sound that does not move: no score
	 * (a silent recording, or one delayed past its end) */
	if (n > 0 && vec_constant(shifted, n)) {
		if (shift_ms != 0)
			averr_set(err, "%s: the sound delayed by %+g ms is the same "
			    "in every frame (it is %.2f s long): no track can be "
			    "in time with it", fs->name, shift_ms,
			    (double)n / fs->fps);
		else if (shifted[0] == 0 && strcmp(e->envelope, "c0") == 0)
			/* features that are all 0: none were made from a
			 * sound (cues imported without --audio) */
			averr_set(err, "%s: the set has no sound to score "
			    "against (its audio features are 0 in every frame, "
			    "as for cues imported without --audio; import them "
			    "with --audio SOUND)", fs->name);
		else
			averr_set(err, "%s: the sound is silent (its %s envelope "
			    "is the same in every frame): no track can be in "
			    "time with it", fs->name, e->envelope);
		goto out;
	}
	mouth = malloc((n > 0 ? n : 1) * sizeof *mouth);
	if (mouth == NULL || alloc_utts(e, nspans > 0 ? nspans : 1) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t t = 0; t < n; t++)
		mouth[t] = MATRIX_AT(track, t, VIS_H2);
	if (sync_measure(mouth, shifted, n, spans, nspans, &e->opts, &e->r,
	    err) != 0) {
		averr_prefix(err, fs->name);
		goto out;
	}
	{
		struct sync_result ra;

		if (sync_inner_area(track, mouth, err) != 0 ||
		    sync_measure(mouth, shifted, n, spans, nspans, &e->opts,
		    &ra, err) != 0)
			goto out;
		e->area = ra.overall;
		sync_result_free(&ra);
	}
	/* the band the score averaged over: its frames show no rate above
	 * half the frame rate (under 14 frames a second, less than 7 Hz) */
	if (e->opts.band_hi_hz > fs->fps / 2)
		e->opts.band_hi_hz = fs->fps / 2;
	for (size_t i = 0; i < e->r.nutt; i++) {
		if (nspans > 0) {
			snprintf(e->labels[i], sizeof e->labels[i], "%s",
			    fs->segs[i].label);
			e->first[i] = fs->segs[i].first;
			e->last[i] = fs->segs[i].last;
		} else {
			e->first[i] = 0;
			e->last[i] = (int)n - 1;
		}
	}
	rc = 0;
out:
	if (rc != 0)
		sync_eval_free(e);
	free(mouth);
	free(shifted);
	free(spans);
	return rc;
}

/* "interval95": [lo, hi] (null for NaN). */
static void
interval_json(struct json *j, double lo, double hi)
{
	json_key(j, "interval95");
	json_array_begin(j);
	json_double(j, lo);
	json_double(j, hi);
	json_array_end(j);
}

void
sync_diff_json(struct json *j, const struct sync_diff *d)
{
	json_object_begin(j);
	json_kv_double(j, "difference", d->diff);
	interval_json(j, d->lo, d->hi);
	json_kv_double(j, "se", d->se);
	json_kv_int(j, "segments", (int64_t)d->units);
	json_key(j, "apart");
	json_bool(j, sync_diff_apart(d));
	json_object_end(j);
}

static void
score_json(struct json *j, const struct sync_score *s)
{
	json_kv_int(j, "frames", (int64_t)s->frames);
	json_kv_double(j, "coherence", s->coherence);
	interval_json(j, s->lo, s->hi);
	json_kv_double(j, "lag_ms", s->lag_ms);
	json_kv_double(j, "peak_corr", s->peak_corr);
	json_key(j, "null");
	json_object_begin(j);
	json_kv_int(j, "n", (int64_t)s->nnull);
	json_kv_double(j, "mean", s->null_mean);
	json_kv_double(j, "sd", s->null_sd);
	json_object_end(j);
	json_kv_double(j, "z", s->z);
	json_kv_double(j, "percentile", s->percentile);
	json_kv_double(j, "p", s->p);
}

void
sync_eval_json_fields(struct json *j, const struct sync_eval *e)
{
	json_kv_string(j, "track", e->track);
	json_kv_string(j, "set", e->set);
	json_kv_string(j, "mouth", e->mouth);
	json_kv_string(j, "envelope", e->envelope);
	json_kv_double(j, "fps", e->fps);
	json_kv_double(j, "shift_ms", e->shift_ms);
	json_kv_double(j, "band_lo_hz", e->opts.band_lo_hz);
	json_kv_double(j, "band_hi_hz", e->opts.band_hi_hz);
	json_kv_double(j, "segment_s", e->opts.segment_s);
	json_kv_string(j, "lag_sign", "positive: the mouth leads the sound");
	json_key(j, "overall");
	json_object_begin(j);
	score_json(j, &e->r.overall);
	json_object_end(j);
	json_key(j, "inner_area");
	json_object_begin(j);
	score_json(j, &e->area);
	json_object_end(j);
	json_key(j, "utterances");
	json_array_begin(j);
	for (size_t i = 0; i < e->r.nutt; i++) {
		json_object_begin(j);
		json_kv_string(j, "label", e->labels[i]);
		json_kv_int(j, "first", e->first[i]);
		json_kv_int(j, "last", e->last[i]);
		score_json(j, &e->r.utt[i]);
		json_object_end(j);
	}
	json_array_end(j);
}

static void
write_doc(struct json *j, const void *arg)
{
	json_object_begin(j);
	json_kv_string(j, "kind", "sync");
	sync_eval_json_fields(j, arg);
	json_object_end(j);
}

char *
sync_eval_json(const struct sync_eval *e)
{
	return eval_json_text(write_doc, e);
}

/* A number that JSON keeps as null when it is not finite. */
static double
number_or_nan(const struct jsonread *v, const char *key)
{
	return jsonread_number(v, key);
}

static void
score_parse(const struct jsonread *v, struct sync_score *s)
{
	const struct jsonread *null = jsonread_get(v, "null");
	const struct jsonread *iv = jsonread_get(v, "interval95");

	s->frames = (size_t)fmax(0, number_or_nan(v, "frames"));
	s->coherence = number_or_nan(v, "coherence");
	/* scores stored before intervals were given have none */
	s->lo = s->hi = NAN;
	if (iv != NULL && iv->type == JSON_ARRAY && iv->nkids == 2 &&
	    iv->kids[0].type == JSON_NUMBER && iv->kids[1].type == JSON_NUMBER) {
		s->lo = iv->kids[0].number;
		s->hi = iv->kids[1].number;
	}
	s->lag_ms = number_or_nan(v, "lag_ms");
	s->peak_corr = number_or_nan(v, "peak_corr");
	s->nnull = null ? (size_t)fmax(0, jsonread_number(null, "n")) : 0;
	s->null_mean = null ? jsonread_number(null, "mean") : NAN;
	s->null_sd = null ? jsonread_number(null, "sd") : NAN;
	s->z = number_or_nan(v, "z");
	s->percentile = number_or_nan(v, "percentile");
	s->p = number_or_nan(v, "p");
}

/* The string at key, "" when there is none. */
static const char *
text_of(const struct jsonread *v, const char *key)
{
	const struct jsonread *s = jsonread_get(v, key);

	return s != NULL && s->type == JSON_STRING ? s->string : "";
}

int
sync_eval_parse(const char *text, const char *name, struct sync_eval *e,
    struct averr *err)
{
	struct jsonread doc;
	const struct jsonread *o, *u;
	int rc = -1;

	memset(e, 0, sizeof *e);
	if (jsonread_parse(text, name, &doc, err) != 0)
		return -1;
	o = jsonread_get(&doc, "overall");
	u = jsonread_get(&doc, "utterances");
	if (o == NULL || u == NULL || u->type != JSON_ARRAY) {
		averr_set(err, "%s: not a sync score", name);
		goto out;
	}
	snprintf(e->track, sizeof e->track, "%s", text_of(&doc, "track"));
	snprintf(e->set, sizeof e->set, "%s", text_of(&doc, "set"));
	/* the names the figures were made with are static strings */
	e->mouth = "h2";
	e->envelope = strcmp(text_of(&doc, "envelope"), "energy") == 0 ?
	    "energy" : "c0";
	e->fps = jsonread_number(&doc, "fps");
	e->shift_ms = jsonread_number(&doc, "shift_ms");
	sync_opts_default(&e->opts, e->fps);
	e->opts.band_lo_hz = jsonread_number(&doc, "band_lo_hz");
	e->opts.band_hi_hz = jsonread_number(&doc, "band_hi_hz");
	e->opts.segment_s = jsonread_number(&doc, "segment_s");
	score_parse(o, &e->r.overall);
	if (jsonread_get(&doc, "inner_area") != NULL)
		score_parse(jsonread_get(&doc, "inner_area"), &e->area);
	else
		e->area.coherence = NAN;
	if ((e->r.utt = calloc(u->nkids > 0 ? u->nkids : 1,
	    sizeof *e->r.utt)) == NULL || alloc_utts(e, u->nkids) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	e->r.nutt = u->nkids;
	for (size_t i = 0; i < u->nkids; i++) {
		snprintf(e->labels[i], sizeof e->labels[i], "%s",
		    text_of(&u->kids[i], "label"));
		e->first[i] = (int)jsonread_number(&u->kids[i], "first");
		e->last[i] = (int)jsonread_number(&u->kids[i], "last");
		score_parse(&u->kids[i], &e->r.utt[i]);
	}
	rc = 0;
out:
	if (rc != 0)
		sync_eval_free(e);
	jsonread_free(&doc);
	return rc;
}

int
sync_eval_print(FILE *fp, const struct sync_eval *e)
{
	const struct sync_score *o = &e->r.overall;
	struct table t;
	static const char *const head[] = { ">UTT", "LABEL", ">FRAMES",
	    ">COHERENCE", ">NULL", ">Z", ">PCT", ">P", ">LAG MS" };

	fprintf(fp, "track        %s\n", e->track);
	fprintf(fp, "sound        %s's %s envelope at %g frames a second%s",
	    e->set, e->envelope, e->fps, e->shift_ms != 0 ? "" : "\n");
	if (e->shift_ms != 0)
		fprintf(fp, ",\n             delayed %+g ms (a self-test)\n",
		    e->shift_ms);
	fprintf(fp, "coherence    %.3f  (%s with the envelope, %g-%g Hz)\n",
	    o->coherence, e->mouth, e->opts.band_lo_hz, e->opts.band_hi_hz);
	if (isfinite(o->lo))
		fprintf(fp, "interval     %.3f to %.3f  (95%%, the jackknife over "
		    "the 2 s segments)\n", o->lo, o->hi);
	fprintf(fp, "null         %.3f +- %.3f over %zu shifted or re-paired "
	    "sounds\n", o->null_mean, o->null_sd, o->nnull);
	fprintf(fp, "score        z %.2f, percentile %.1f, p %.4f\n", o->z,
	    o->percentile, o->p);
	if (isfinite(o->lag_ms))
		fprintf(fp, "lag          %+.0f ms (%s), correlation %.2f\n",
		    o->lag_ms, o->lag_ms > 0 ? "the mouth leads the sound" :
		    o->lag_ms < 0 ? "the mouth follows the sound" : "together",
		    o->peak_corr);
	else if (isfinite(o->peak_corr))
		fprintf(fp, "lag          - (no peak within +-%g ms; the "
		    "correlation is largest at the edge, %.2f)\n",
		    e->opts.max_lag_ms, o->peak_corr);
	else
		fprintf(fp, "lag          - (the track does not move)\n");
	if (isfinite(e->area.coherence)) {
		char lag[32] = "-";

		if (isfinite(e->area.lag_ms))
			snprintf(lag, sizeof lag, "%+.0f ms", e->area.lag_ms);
		/* two lines, within 80 columns as the rest */
		fprintf(fp, "inner area   coherence %.3f, null %.3f +- %.3f, z "
		    "%.2f, percentile %.1f,\n             lag %s (the lips' "
		    "opening on the drawn mouth)\n", e->area.coherence,
		    e->area.null_mean, e->area.null_sd, e->area.z,
		    e->area.percentile, lag);
	}
	fputc('\n', fp);
	table_init(&t, 9, head);
	for (size_t i = 0; i < e->r.nutt; i++) {
		const struct sync_score *s = &e->r.utt[i];
		char lag[32] = "-";

		if (isfinite(s->lag_ms))
			snprintf(lag, sizeof lag, "%+.0f", s->lag_ms);
		table_addf(&t, "%zu\t%s\t%zu\t%.3f\t%.3f\t%.2f\t%.1f\t%.3f\t"
		    "%s", i, e->labels[i][0] ? e->labels[i] : "-",
		    s->frames, s->coherence, s->null_mean, s->z,
		    s->percentile, s->p, lag);
	}
	return table_print(&t, fp);
}

char *
sync_eval_report(const struct sync_eval *e)
{
	char *text = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&text, &len);
	int rc;

	if (fp == NULL)
		return NULL;
	rc = sync_eval_print(fp, e);
	if (fclose(fp) != 0 || rc != 0) {
		free(text);
		return NULL;
	}
	return text;
}

int
sync_stored_track(const char *json, const char *name, char *track,
    size_t size, double *shift, struct sync_score *overall,
    struct averr *err)
{
	struct jsonread doc;

	*shift = 0;
	if (size > 0)
		track[0] = '\0';
	/* no score until one is read */
	if (overall != NULL)
		score_parse(NULL, overall);
	if (json == NULL)
		return 0;
	if (jsonread_parse(json, name, &doc, err) != 0)
		return -1;
	snprintf(track, size, "%s", text_of(&doc, "track"));
	*shift = jsonread_number(&doc, "shift_ms");
	if (!isfinite(*shift))
		*shift = 0;
	if (overall != NULL)
		score_parse(jsonread_get(&doc, "overall"), overall);
	jsonread_free(&doc);
	return 0;
}

/* Whether a and b are the same run, NULL for none. */
static int
same_run(const char *a, const char *b)
{
	return a == NULL || b == NULL ? a == b : strcmp(a, b) == 0;
}

/* The newest sync score of track (its description, "run NAME", "set
 * NAME" or "neutral") on set made without a delay of the sound into
 * *id, 0 when there is none: a self-test (--shift) is not the track's
 * score, and is never replaced by it. run is the track's run, NULL for
 * none: only the scores stored with it are read. */
static int
track_score_id(struct store *st, const char *run, const char *track,
    const char *set, int64_t *id, struct averr *err)
{
	struct eval_record *list, ev;
	char name[32], stored[SYNC_TRACK_MAX];
	double shift;
	size_t n;
	int rc = 0;

	*id = 0;
	if (store_eval_list(st, &list, &n, err) != 0)
		return -1;
	for (size_t k = n; k-- > 0 && *id == 0 && rc == 0;) {
		if (strcmp(list[k].kind, "sync") != 0 ||
		    !same_run(list[k].run_name, run) ||
		    list[k].set_name == NULL ||
		    strcmp(list[k].set_name, set) != 0)
			continue;
		if ((rc = store_eval_get(st, list[k].id, &ev, err)) != 0)
			break;
		snprintf(name, sizeof name, "eval-%lld", (long long)ev.id);
		rc = sync_stored_track(ev.result, name, stored, sizeof stored,
		    &shift, NULL, err);
		if (rc == 0 && shift == 0 && strcmp(stored, track) == 0)
			*id = ev.id;
		store_eval_free(&ev);
	}
	store_eval_list_free(list, n);
	return rc;
}

/* Whether a later score of this track replaces the earlier: a run's,
 * a set's and the neutral track's do; a file's does not (the file may
 * have changed in between). */
static int
track_kept_up(const char *track)
{
	return strncmp(track, "file ", 5) != 0;
}

int
sync_eval_store(struct store *st, const char *run,
    const struct sync_eval *e, const char *json, int64_t *id, int *replaced,
    struct averr *err)
{
	struct eval_record ev;
	int64_t old = 0;
	int rc;

	memset(&ev, 0, sizeof ev);
	snprintf(ev.kind, sizeof ev.kind, "sync");
	ev.run_name = (char *)run;
	ev.set_name = (char *)e->set;
	ev.frames = (int64_t)e->r.overall.frames;
	/* no error in pixels: the columns stay empty */
	for (int d = 0; d < 4; d++)
		ev.rmse[d] = NAN;
	ev.result = (char *)json;
	if (replaced != NULL)
		*replaced = 0;
	if (store_begin(st, err) != 0)
		return -1;
	/* a self-test is added beside the track's score, never in its
	 * place */
	rc = replaced != NULL && e->shift_ms == 0 && track_kept_up(e->track) ?
	    track_score_id(st, run, e->track, e->set, &old, err) : 0;
	if (rc == 0 && old != 0) {
		rc = store_eval_update(st, old, &ev, err);
		*replaced = rc == 0;
	} else if (rc == 0) {
		rc = store_eval_put(st, &ev, err);
	}
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	*id = ev.id;
	return store_commit(st, err);
}

/* Whether a scores above b. */
static int
better(const struct sync_eval *a, const struct sync_eval *b)
{
	const struct sync_score *x = &a->r.overall, *y = &b->r.overall;

	if (x->coherence != y->coherence)
		return x->coherence > y->coherence;
	return x->z > y->z;
}

/* src's track on fs, scored into *e; *run as sync_source_track. With
 * keep not NULL the track is kept there (free with matrix_free). */
static int
score_source(struct store *st, const struct sync_source *src,
    const struct featureset *fs, double shift_ms, struct sync_eval *e,
    const char **run, char *note, size_t size, struct matrix *keep,
    struct averr *err)
{
	struct matrix track;
	char desc[SYNC_TRACK_MAX];
	int rc;

	memset(e, 0, sizeof *e);
	memset(&track, 0, sizeof track);
	if (sync_source_track(st, src, fs, &track, desc, run, note, size,
	    err) != 0) {
		matrix_free(&track);
		return -1;
	}
	rc = sync_eval_track(fs, &track, desc, shift_ms, e, err);
	if (rc == 0 && keep != NULL)
		*keep = track;
	else
		matrix_free(&track);
	return rc;
}

/* The n scores' order into rank[], the best first (insertion: n is
 * small). */
static void
rank_scores(const struct sync_eval *out, int n, int *rank)
{
	for (int k = 0; k < n; k++)
		rank[k] = k;
	for (int k = 1; k < n; k++)
		for (int i = k; i > 0 && better(&out[rank[i]],
		    &out[rank[i - 1]]); i--) {
			int t = rank[i];

			rank[i] = rank[i - 1];
			rank[i - 1] = t;
		}
}

int
sync_compare(struct store *st, const struct sync_source *src, int n,
    const char *set, struct sync_eval *out, int *rank,
    struct sync_diff *next, struct averr *err)
{
	struct featureset fs;
	struct matrix *tracks = calloc(n > 0 ? (size_t)n : 1, sizeof *tracks);
	int rc = 0;

	memset(out, 0, (size_t)n * sizeof *out);
	featureset_init(&fs);
	if (tracks == NULL)
		return averr_set(err, "out of memory");
	if (store_set_get(st, set, &fs, err) != 0) {
		free(tracks);
		return -1;
	}
	for (int k = 0; k < n && rc == 0; k++) {
		char note[RUN_WHY_MAX + 256];
		const char *run;

		rc = score_source(st, &src[k], &fs, 0, &out[k], &run, note,
		    sizeof note, &tracks[k], err);
		if (rc == 0)
			run_note_print("compare", note);
	}
	if (rc == 0) {
		rank_scores(out, n, rank);
		for (int k = 0; k + 1 < n && rc == 0; k++)
			rc = sync_eval_diff(&fs, &tracks[rank[k]],
			    &tracks[rank[k + 1]], &next[k], err);
	}
	for (int k = 0; k < n; k++)
		matrix_free(&tracks[k]);
	free(tracks);
	featureset_free(&fs);
	if (rc != 0) {
		for (int k = 0; k < n; k++)
			sync_eval_free(&out[k]);
		return -1;
	}
	return 0;
}

int
sync_eval_on_set(struct store *st, const struct sync_source *src,
    const char *set, double shift_ms, int add_new, struct sync_eval *e,
    char **json, char **report, int64_t *id, int *replaced, char *note,
    size_t size, struct averr *err)
{
	struct featureset fs;
	const char *run;
	int rc = -1;

	memset(e, 0, sizeof *e);
	*json = NULL;
	if (report != NULL)
		*report = NULL;
	*replaced = 0;
	featureset_init(&fs);
	if (store_set_get(st, set, &fs, err) != 0 ||
	    score_source(st, src, &fs, shift_ms, e, &run, note, size, NULL,
	    err) != 0)
		goto out;
	/* the report is made before the score is stored: a score that
	 * could not be shown is not kept */
	if ((*json = sync_eval_json(e)) == NULL || (report != NULL &&
	    (*report = sync_eval_report(e)) == NULL)) {
		averr_set(err, "out of memory");
		goto out;
	}
	rc = sync_eval_store(st, run, e, *json, id, add_new ? NULL : replaced,
	    err);
out:
	if (rc != 0) {
		sync_eval_free(e);
		free(*json);
		*json = NULL;
		if (report != NULL) {
			free(*report);
			*report = NULL;
		}
	}
	featureset_free(&fs);
	return rc;
}

int
app_eval_sync(const char *db_path, const struct sync_source *src,
    const char *set, double shift_ms, int add_new, struct sync_made *made,
    struct averr *err)
{
	struct store *st;
	int rc;

	memset(made, 0, sizeof *made);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	rc = sync_eval_on_set(st, src, set, shift_ms, add_new, &made->e,
	    &made->json, &made->report, &made->id, &made->replaced,
	    made->note, sizeof made->note, err);
	store_close(st);
	return rc;
}

void
sync_made_free(struct sync_made *made)
{
	sync_eval_free(&made->e);
	free(made->json);
	free(made->report);
	made->json = NULL;
	made->report = NULL;
}

int
app_compare_sync(const char *db_path, const struct sync_source *src,
    int n, const char *set, struct sync_eval *out, int *rank,
    struct sync_diff *next, struct averr *err)
{
	struct store *st;
	int rc;

	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	rc = sync_compare(st, src, n, set, out, rank, next, err);
	store_close(st);
	return rc;
}
