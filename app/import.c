/* import.c: what the imports share: one transaction, the visual track,
 * and a feature set made from speech recordings. */
#include "config.h"

#include "import.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "align.h"
#include "audio.h"
#include "csv.h"
#include "cueread.h"
#include "face.h"
#include "featureset.h"
#include "fileio.h"
#include "frontend.h"
#include "image.h"
#include "json.h"
#include "matfile.h"
#include "mesh.h"
#include "meshfit.h"
#include "mouthfind.h"
#include "mouth.h"
#include "phonetic.h"
#include "rig.h"
#include "store-face.h"
#include "store-set.h"

int
import_in_one_transaction(const char *db_path, put_fn put, void *arg,
    struct averr *err)
{
	struct store *st;
	int rc;

	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (store_begin(st, err) != 0) {
		store_close(st);
		return -1;
	}
	rc = put(st, arg, err);
	if (rc == 0)
		rc = store_commit(st, err);
	else
		store_rollback(st);
	store_close(st);
	return rc;
}

void
import_opts_default(struct import_opts *o)
{
	memset(o, 0, sizeof *o);
	o->fps = 30;
	o->coeffs = 12;
	o->context = 2;
	o->cmn = -1;
	o->cmd = "import";
}

int
import_put_set(struct store *st, void *arg, struct averr *err)
{
	struct import_set *p = arg;

	return store_set_put(st, &p->fs, p->replace, err);
}

int
import_load_visual(const char *path, struct matrix *v, char sha[65],
    struct averr *err)
{
	if (csv_load_track(path, v, err) != 0)
		return -1;
	if (sha256_file(path, sha, err) != 0) {
		matrix_free(v);
		return -1;
	}
	return 0;
}


/* Label utterance k with character k mod strlen(labels) of labels. */
static void
label_cycle(struct featureset *fs, const char *labels)
{
	size_t n = strlen(labels);

	for (int k = 0; k < fs->nsegs; k++) {
		fs->segs[k].label[0] = labels[(size_t)k % n];
		fs->segs[k].label[1] = '\0';
	}
}

/* The provenance text: the files with their hashes and the framing. */
static char *
wav_provenance(const struct import_opts *o, const struct audio_opts *ao,
    const struct audio_signal *sig, char (*sha)[65], const int *decoded,
    const char *vsha, int estimated)
{
	size_t cap = 512 + (size_t)o->nfiles * 600 +
	    (o->visual ? strlen(o->visual) : 0);
	char *s;
	size_t at = 0;

	for (int k = 0; k < o->nfiles; k++)
		cap += strlen(o->files[k]);
	if ((s = malloc(cap)) == NULL)
		return NULL;
	at += (size_t)snprintf(s + at, cap - at, "speech recordings:");
	for (int k = 0; k < o->nfiles; k++)
		at += (size_t)snprintf(s + at, cap - at, " %s (%g Hz, %zu "
		    "samples, sha256 %s%s)%s", o->files[k], sig[k].rate,
		    sig[k].n, sha[k], decoded[k] ? ", its sound decoded by "
		    "ffmpeg" : "", k + 1 < o->nfiles ? ";" : "");
	at += (size_t)snprintf(s + at, cap - at, "; real cepstrum at %g Hz, "
	    "%d coefficients, context %d, window %s%g s, %g fps; silence "
	    "model %s", ao->rate, ao->coeffs, ao->context, ao->window > 0 ?
	    "" : "2 hops = ", ao->window > 0 ? ao->window : 2.0 / ao->fps,
	    ao->fps, !estimated ? "given" : ao->cmn == FRONTEND_CMN_CAUSAL ?
	    "none (causal: the energy floor alone)" : "estimated (Otsu)");
	if (o->visual != NULL)
		snprintf(s + at, cap - at, "; visual %s (sha256 %s)", o->visual,
		    vsha);
	else if (o->track != NULL)
		snprintf(s + at, cap - at, "; visual track phonetic: phones %s "
		    "by PocketSphinx, through the viseme table of avanim-demo(1),"
		    " in pixels of the face %s", o->text || o->text_file ?
		    "of the transcript aligned" : "recognised", "demo-mouth");
	return s;
}

/* The sha256 that identifies the import: the file's, or for several
 * files the sha256 of their hashes one after the other. */
static void
wav_identity(char (*sha)[65], int n, char out[65])
{
	char *all;

	if (n == 1) {
		memcpy(out, sha[0], 65);
		return;
	}
	all = malloc((size_t)n * 64 + 1);
	if (all == NULL) {
		out[0] = '\0';
		return;
	}
	for (int k = 0; k < n; k++)
		memcpy(all + (size_t)k * 64, sha[k], 64);
	sha256_hex(all, (size_t)n * 64, out);
	free(all);
}

void
import_sounds_free(struct set_sound *sounds, int n)
{
	for (int k = 0; sounds != NULL && k < n; k++)
		free(sounds[k].data);
	free(sounds);
}

/* The phonetic track of the signals as fs's visual track, marked
 * derived with the recogniser's settings and the phones. */
static int
phonetic_visual(const struct import_opts *o, const struct audio_signal *sig,
    const size_t *counts, struct featureset *fs, struct averr *err)
{
	struct phonetic_result r;
	char **texts = NULL, *buf = NULL;
	int rc = -1;
	const char *lang;
	int dtw = import_aligns_dtw(o, &lang);
	struct align_opts ao = { lang, 0, 0 };

	if (phonetic_load_texts(o->text, o->text_file, o->nfiles, &texts,
	    &buf, err) == 0 &&
	    (dtw ? align_signals(sig, (size_t)o->nfiles, counts,
	    (const char *const *)o->files, (const char *const *)texts, &ao,
	    o->fps, MOUTH_SCALE, &r, &fs->visual, err) :
	    phonetic_signals(sig, (size_t)o->nfiles, counts,
	    (const char *const *)o->files, (const char *const *)texts,
	    o->ps_model, o->fps, MOUTH_SCALE, o->progress, o->progress_ctx,
	    &r, &fs->visual, err)) == 0) {
		for (size_t k = 0; k < r.warnings.n; k++)
			fprintf(stderr, "avanim: %s: warning: %s\n", o->cmd,
			    r.warnings.v[k]);
		fs->track_kind = strdup("phonetic");
		fs->track_settings = strdup(r.settings);
		fs->track_phones = phonetic_phones_json(&r);
		rc = fs->track_kind && fs->track_settings && fs->track_phones ?
		    0 : averr_set(err, "out of memory");
		phonetic_result_free(&r);
	}
	free(texts);
	free(buf);
	return rc;
}

/*
 * A transcript needs speech to lay its words on: refuse a file none of
 * whose frames is speech (featureset_is_speech, the test animate --model
 * auto makes of a take with no speech), silence or room tone alone.
 * counts[k] frames are file k's, in order.
 */
static int
transcript_has_speech(const struct import_opts *o,
    const struct featureset *fs, const size_t *counts, struct averr *err)
{
	size_t t = 0;

	for (int k = 0; k < o->nfiles; k++) {
		size_t end = t + counts[k], speech = 0;

		for (; t < end && t < fs->audio.rows; t++)
			speech += (size_t)featureset_is_speech(fs, t);
		if (speech == 0)
			return averr_set(err, "%s: the recording has no speech "
			    "for the transcript's words (no frame above the "
			    "silence floor): is it the right recording?",
			    o->files[k]);
	}
	return 0;
}

/* Whether lang is English, which PocketSphinx's model speaks. */
static int
is_english(const char *lang)
{
	return strcmp(lang, "en") == 0 || strncmp(lang, "en-", 3) == 0 ||
	    strncmp(lang, "en+", 3) == 0;
}

int
import_aligns_dtw(const struct import_opts *o, const char **lang)
{
	*lang = o->lang != NULL ? o->lang : "en-us";
	if (o->align != NULL)
		return strcmp(o->align, "dtw") == 0;
	return o->lang != NULL && !is_english(o->lang);
}

int
import_check_align(const char *lang, const char *align, struct averr *err)
{
	if (align != NULL && strcmp(align, "dtw") != 0 &&
	    strcmp(align, "pocketsphinx") != 0)
		return averr_set(err, "--align is pocketsphinx or dtw");
	if (lang != NULL && (lang[0] == '\0' || strlen(lang) > 40 ||
	    strpbrk(lang, " \t\n/") != NULL))
		return averr_set(err, "--lang is an eSpeak NG voice such as de, "
		    "fi or en-us");
	if (lang != NULL && align != NULL && strcmp(align, "pocketsphinx") ==
	    0 && !is_english(lang))
		return averr_set(err, "PocketSphinx aligns English only; "
		    "--lang %s aligns with --align dtw", lang);
	return 0;
}

int
import_put_wav(struct store *st, void *arg, struct averr *err)
{
	struct import_wav *w = arg;

	if (import_put_set(st, &w->p, err) != 0)
		return -1;
	/* Cues without --audio have no sound: none is named the set's. */
	if (w->nsounds == 0)
		return 0;
	return store_set_put_sounds(st, w->p.fs.id, w->sounds, w->nsounds,
	    err);
}

/*
 * Read sound file f into snd (the bytes the store keeps) and sig
 * (decoded to mono), and its own sha256 into sha: the file's bytes, or
 * for a file only ffmpeg reads (M4A, WebM, a video) the WAV it decoded
 * (*decoded 1). Headerless samples laid out as raw says (NULL: a sound
 * file) are kept as a WAV of the same samples. stop is asked while
 * ffmpeg decodes.
 */
static int
load_sound(const char *f, const struct audio_raw *raw,
    const struct audio_stop *stop, struct set_sound *snd,
    struct audio_signal *sig, char sha[65], int *decoded, struct averr *err)
{
	struct filebuf fb = { 0 };
	struct audio_file af;

	*decoded = 0;
	if (raw == NULL) {
		if (audio_read_file(f, stop, &af, sig, err) != 0)
			return -1;
		memcpy(sha, af.sha256, 65);
		*decoded = af.decoded;
		fb.data = af.data;
		fb.size = af.size;
	} else {
		unsigned char *wav;
		size_t n;
		int rc;

		if (filebuf_read(&fb, f, FILE_MAX_BYTES, err) != 0)
			return -1;
		rc = audio_raw_wav(fb.data, fb.size, raw, f, &wav, &n, err);
		filebuf_free(&fb);
		if (rc != 0)
			return -1;
		fb.data = (char *)wav;
		fb.size = n;
		if (audio_decode(fb.data, fb.size, f, sig, err) != 0) {
			filebuf_free(&fb);
			return -1;
		}
	}
	/* what the store checks its copy against: the bytes it keeps */
	sha256_hex(fb.data, fb.size, snd->sha256);
	if (raw != NULL)
		memcpy(sha, snd->sha256, 65);
	snd->name = (char *)f;
	snd->data = fb.data;
	snd->size = fb.size;
	return 0;
}

/* The front-end options o asks for. */
static void
wav_audio_opts(const struct import_opts *o, struct audio_opts *ao)
{
	audio_opts_default(ao);
	ao->fps = o->fps;
	ao->coeffs = o->coeffs;
	ao->context = o->context;
	ao->window = o->window;
	if (o->has_floor)
		ao->floor = o->floor;
	if (o->cmn >= 0)
		ao->cmn = (enum frontend_cmn)o->cmn;
}

int
import_wav_set(const struct import_opts *o, struct featureset *fs,
    struct set_sound **sounds, struct averr *err)
{
	return import_wav_set_signals(o, fs, sounds, NULL, err);
}

int
import_wav_set_signals(const struct import_opts *o, struct featureset *fs,
    struct set_sound **sounds, struct audio_signal **signals,
    struct averr *err)
{
	struct audio_signal *sig = NULL;
	struct audio_opts ao;
	struct audio_stop stop;
	struct set_sound *snd = NULL;
	size_t *counts = NULL;
	int *dec = NULL;
	char (*sha)[65] = NULL;
	char vsha[65] = "";
	int rc = -1;

	featureset_init(fs);
	if (sounds != NULL)
		*sounds = NULL;
	if (signals != NULL)
		*signals = NULL;
	wav_audio_opts(o, &ao);
	stop.fn = o->progress;
	stop.ctx = o->progress_ctx;
	sig = calloc((size_t)o->nfiles, sizeof *sig);
	sha = calloc((size_t)o->nfiles, sizeof *sha);
	counts = calloc((size_t)o->nfiles, sizeof *counts);
	dec = calloc((size_t)o->nfiles, sizeof *dec);
	snd = calloc((size_t)o->nfiles, sizeof *snd);
	if (sig == NULL || sha == NULL || counts == NULL || dec == NULL ||
	    snd == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (int k = 0; k < o->nfiles; k++) {
		const char *f = o->files[k];

		if (load_sound(f, o->has_raw ? &o->raw : NULL, &stop, &snd[k],
		    &sig[k], sha[k], &dec[k], err) != 0)
			goto out;
		/* Accepted, but the front end hears nothing above half
		 * the rate: say so, once, as the manual does. */
		if (sig[k].rate < FRONTEND_RATE)
			fprintf(stderr, "avanim: %s: warning: %s: %g Hz, under "
			    "the %d Hz avanim analyses at: nothing above %g Hz "
			    "is heard; a transcript (--text) helps\n", o->cmd,
			    f, sig[k].rate, FRONTEND_RATE, sig[k].rate / 2);
		if (audio_opts_check(&ao, sig[k].rate, f, err) != 0)
			goto out;
		/* Shorter than one video frame is no recording to learn
		 * from; it is most often a header with no data behind it. */
		if ((double)sig[k].n < sig[k].rate / ao.fps) {
			averr_set(err, "%s: %zu samples, shorter than one "
			    "frame (1/%g s)", f, sig[k].n, ao.fps);
			goto out;
		}
	}
	if (audio_features_until(sig, (size_t)o->nfiles, &ao, &stop,
	    &fs->audio, counts, &fs->energy, err) != 0)
		goto out;
	audio_frontend(&ao, &fs->fe);
	fs->has_silence = 1;
	if (o->has_silence) {
		fs->silence[0] = o->silence[0];
		fs->silence[1] = o->silence[1];
	} else if (ao.cmn == FRONTEND_CMN_CAUSAL) {
		/* the estimate looks at the whole recording, which a live
		 * stream cannot: the energy floor alone tells silence */
		fs->has_silence = 0;
	} else if (audio_silence_estimate(&fs->audio, fs->silence, err) != 0) {
		goto out;
	}
	if (o->track != NULL && (o->text != NULL || o->text_file != NULL) &&
	    transcript_has_speech(o, fs, counts, err) != 0)
		goto out;
	if (o->track != NULL && phonetic_visual(o, sig, counts, fs, err) != 0)
		goto out;
	for (int k = 0; k < o->nfiles; k++)
		snd[k].frames = (int64_t)counts[k];
	if (o->visual != NULL) {
		if (import_load_visual(o->visual, &fs->visual, vsha,
		    err) != 0)
			goto out;
		if (fs->visual.rows != fs->audio.rows) {
			averr_set(err, "%s: %zu frames, but the audio of %s%s "
			    "gives %zu at %g fps", o->visual, fs->visual.rows,
			    o->files[0], o->nfiles > 1 ? " and the rest" : "",
			    fs->audio.rows, o->fps);
			goto out;
		}
	}
	fs->name = strdup(o->name);
	fs->source = strdup(o->files[0]);
	fs->fps = o->fps;
	wav_identity(sha, o->nfiles, fs->sha256);
	fs->provenance = wav_provenance(o, &ao, sig, sha, dec, vsha,
	    !o->has_silence);
	if (fs->name == NULL || fs->source == NULL || fs->provenance == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (featureset_validate(fs, o->files[0], err) != 0 ||
	    featureset_segment_default(fs, err) != 0)
		goto out;
	if (o->labels != NULL)
		label_cycle(fs, o->labels);
	rc = 0;
	if (sounds != NULL) {
		*sounds = snd;
		snd = NULL;
	}
	if (signals != NULL) {
		*signals = sig;
		sig = NULL;
	}
out:
	if (rc != 0)
		featureset_free(fs);
	for (int k = 0; sig != NULL && k < o->nfiles; k++)
		audio_signal_free(&sig[k]);
	import_sounds_free(snd, o->nfiles);
	free(sig);
	free(sha);
	free(counts);
	free(dec);
	return rc;
}

/* --- the kinds of import, each storing in one transaction ---------- */

int
app_import_wav(const char *db_path, const struct import_opts *o,
    struct featureset *fs, struct averr *err)
{
	struct import_wav w;
	int rc;

	memset(&w, 0, sizeof w);
	w.p.replace = o->replace;
	if (import_wav_set(o, &w.p.fs, &w.sounds, err) != 0)
		return -1;
	w.nsounds = o->nfiles;
	rc = import_in_one_transaction(db_path, import_put_wav, &w, err);
	import_sounds_free(w.sounds, w.nsounds);
	*fs = w.p.fs;
	if (rc != 0)
		featureset_free(fs);
	return rc;
}

struct mat_sets {
	struct featureset fs[3];
	int replace;
};

static int
put_sets(struct store *st, void *arg, struct averr *err)
{
	struct mat_sets *m = arg;

	for (int k = 0; k < 3; k++)
		if (store_set_put(st, &m->fs[k], m->replace, err) != 0)
			return -1;
	return 0;
}

static char *
join_name(const char *prefix, const char *suffix)
{
	size_t n = strlen(prefix) + strlen(suffix) + 2;
	char *s = malloc(n);

	if (s != NULL)
		snprintf(s, n, "%s/%s", prefix, suffix);
	return s;
}

int
app_import_mat(const char *db_path, const struct import_opts *o,
    struct featureset out[3], struct averr *err)
{
	static const char *const suffix[3] = { "train", "validate", "test" };
	static const char *const var[3] = { "av_train", "av_validate",
	    "testAudio" };
	struct matfile_av av;
	struct mat_sets sets;
	char sha[65];
	int rc = -1;

	memset(out, 0, 3 * sizeof *out);
	if (matfile_read_av(o->files[0], &av, err) != 0)
		return -1;
	if (sha256_file(o->files[0], sha, err) != 0) {
		matfile_free(&av);
		return -1;
	}
	memset(&sets, 0, sizeof sets);
	sets.replace = o->replace;
	/* The matrices move into the sets, which free them. */
	sets.fs[0].audio = av.train_audio;
	sets.fs[0].visual = av.train_visual;
	sets.fs[1].audio = av.valid_audio;
	sets.fs[1].visual = av.valid_visual;
	sets.fs[2].audio = av.test_audio;
	for (int k = 0; k < 3; k++) {
		struct featureset *fs = &sets.fs[k];
		char prov[64];

		fs->name = join_name(o->name, suffix[k]);
		fs->source = strdup(o->files[0]);
		memcpy(fs->sha256, sha, sizeof sha);
		snprintf(prov, sizeof prov, "MAT-file variable %s", var[k]);
		fs->provenance = strdup(prov);
		fs->fps = o->fps;
		fs->has_silence = 1;
		fs->silence[0] = av.silence[0];
		fs->silence[1] = av.silence[1];
		if (fs->name == NULL || fs->source == NULL ||
		    fs->provenance == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
		if (featureset_validate(fs, o->files[0], err) != 0 ||
		    featureset_segment_default(fs, err) != 0)
			goto out;
	}
	if (import_in_one_transaction(db_path, put_sets, &sets, err) != 0)
		goto out;
	rc = 0;
out:
	for (int k = 0; k < 3; k++) {
		if (rc == 0)
			out[k] = sets.fs[k];
		else
			featureset_free(&sets.fs[k]);
	}
	return rc;
}

int
app_import_csv(const char *db_path, const struct import_opts *o,
    struct featureset *out, struct averr *err)
{
	struct import_set set;
	struct featureset *fs = &set.fs;
	char vsha[65] = "";
	char prov[512];
	int rc = -1;

	memset(&set, 0, sizeof set);
	set.replace = o->replace;
	if (csv_load(o->audio, &fs->audio, NULL, err) != 0 ||
	    sha256_file(o->audio, fs->sha256, err) != 0)
		goto out;
	if (o->visual != NULL) {
		if (import_load_visual(o->visual, &fs->visual, vsha, err) != 0)
			goto out;
		if (fs->visual.rows != fs->audio.rows) {
			averr_set(err, "%s: %zu frames, but %s has %zu",
			    o->visual, fs->visual.rows, o->audio,
			    fs->audio.rows);
			goto out;
		}
	}
	if (o->has_silence && fs->audio.cols < 2) {
		averr_set(err, "%s: a silence model needs at least 2 values "
		    "a row, the file has %zu", o->audio, fs->audio.cols);
		goto out;
	}
	fs->name = strdup(o->name);
	fs->source = strdup(o->audio);
	fs->fps = o->fps;
	fs->has_silence = o->has_silence;
	fs->silence[0] = o->silence[0];
	fs->silence[1] = o->silence[1];
	if (o->visual != NULL)
		snprintf(prov, sizeof prov, "CSV files: audio %s, visual %s "
		    "(sha256 %s)", o->audio, o->visual, vsha);
	else
		snprintf(prov, sizeof prov, "CSV file: audio %s", o->audio);
	fs->provenance = strdup(prov);
	if (featureset_validate(fs, o->audio, err) != 0 ||
	    featureset_segment_default(fs, err) != 0 ||
	    import_in_one_transaction(db_path, import_put_set, &set, err) != 0)
		goto out;
	rc = 0;
out:
	if (rc == 0)
		*out = *fs;
	else
		featureset_free(fs);
	return rc;
}

struct face_put {
	struct face face;
	int replace;
};

static int
put_face(struct store *st, void *arg, struct averr *err)
{
	struct face_put *p = arg;

	return store_face_put(st, &p->face, p->replace, err);
}

/* The mesh of the face: the file o->mesh, or with --fit and no --mesh
 * the demo's drawn mouth as the template. */
static int
load_face_mesh(struct face *f, const struct import_opts *o, struct averr *err)
{
	struct filebuf buf;
	int rc;

	if (o->mesh == NULL) {
		f->mesh_source = strdup("the demo's drawn mouth");
		return f->mesh_source == NULL ? averr_set(err, "out of memory") :
		    mouth_mesh(&f->mesh, err);
	}
	if (filebuf_read(&buf, o->mesh, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = mesh_parse(&f->mesh, buf.data, buf.size, o->mesh, err);
	sha256_hex(buf.data, buf.size, f->mesh_sha256);
	filebuf_free(&buf);
	f->mesh_source = strdup(o->mesh);
	if (rc == 0 && f->mesh_source == NULL)
		return averr_set(err, "out of memory");
	return rc;
}

/* The rig of the face: the file o->rig, or the ece417 rig for a mesh of
 * its 33 vertices. */
static int
load_face_rig(struct face *f, const struct import_opts *o, struct rig *rig,
    struct averr *err)
{
	struct filebuf buf;

	if (o->rig != NULL) {
		if (filebuf_read(&buf, o->rig, FILE_MAX_BYTES, err) != 0)
			return -1;
		f->rig = buf.data;
		if (rig_parse(rig, buf.data, buf.size, o->rig, err) != 0)
			return -1;
		return rig_check_mesh(rig, &f->mesh, o->rig, err);
	}
	if (f->mesh.nverts != FACE_ECE417_VERTICES)
		return averr_set(err, "%s: %d vertices, but the ece417 rig "
		    "needs %d: give a rig file with --rig", f->mesh_source,
		    f->mesh.nverts, FACE_ECE417_VERTICES);
	f->rig = strdup("ece417");
	rig_ece417(rig);
	return f->rig == NULL ? averr_set(err, "out of memory") : 0;
}

/* --fit: the template mesh placed on the image by the corners (and the
 * lips), its scale the ratio of the mouth widths. */
static int
fit_face_mesh(struct face *f, const struct import_opts *o,
    const struct fit_target *t, const struct rig *rig, struct averr *err)
{
	struct mesh fitted;
	double ratio;

	if (meshfit_place(&f->mesh, rig, t, f->image.width, f->image.height,
	    o->image, &fitted, &ratio, err) != 0)
		return -1;
	mesh_free(&f->mesh);
	f->mesh = fitted;
	f->scale = ratio;
	return rig_check_mesh(rig, &f->mesh, o->image, err);
}

/* --fit auto: the corners and lips found in the image (--lips, when
 * given, wins over the lips found) into t, and what was found into
 * found for the command to say. */
static int
fit_face_auto(const struct face *f, const struct import_opts *o,
    struct fit_target *t, struct import_found *found, struct averr *err)
{
	if (mouthfind(&f->image, o->image, &found->m, err) != 0)
		return -1;
	mouthfind_target(&found->m, &f->mesh, t->has_lips, t,
	    &found->thickened);
	if (found->m.has_inner && !t->has_inner) {
		t->has_inner = 1;
		memcpy(t->inner, found->m.inner, sizeof t->inner);
	}
	found->found = 1;
	found->target = *t;
	return 0;
}

int
app_import_face(const char *db_path, const struct import_opts *o,
    struct fit_target *target, struct import_found *found, struct face *out,
    struct averr *err)
{
	struct import_found ignored;
	struct face_put p;
	struct face *f = &p.face;
	struct rig rig;
	char warning[AVERR_MAX];
	int rc = -1;

	if (found == NULL)
		found = &ignored;
	memset(found, 0, sizeof *found);
	face_init(f);
	memset(&rig, 0, sizeof rig);
	p.replace = o->replace;
	if (image_load(&f->image, o->image, warning, err) != 0)
		goto out;
	if (warning[0] != '\0')
		fprintf(stderr, "avanim: %s: warning: %s\n", o->cmd, warning);
	if (sha256_file(o->image, f->sha256, err) != 0 ||
	    load_face_mesh(f, o, err) != 0 ||
	    load_face_rig(f, o, &rig, err) != 0)
		goto out;
	if (o->fit != NULL && strcmp(o->fit, "auto") == 0 &&
	    fit_face_auto(f, o, target, found, err) != 0)
		goto out;
	/* A vertex outside the image means the image is too small for the
	 * mesh: the message names the image. */
	if (o->fit != NULL ? fit_face_mesh(f, o, target, &rig, err) != 0 :
	    mesh_check_fits(&f->mesh, f->image.width, f->image.height,
	    o->image, err) != 0)
		goto out;
	f->name = strdup(o->name);
	f->source = strdup(o->image);
	if (f->name == NULL || f->source == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (import_in_one_transaction(db_path, put_face, &p, err) != 0)
		goto out;
	rc = 0;
out:
	rig_free(&rig);
	if (rc == 0)
		*out = *f;
	else
		face_free(f);
	return rc;
}

/* Where the set's track came from, for its provenance: "mouth cues
 * FILE (tsv, 30 fps, 12 cues)" and what came before (may be NULL). */
static char *
cues_provenance(const char *file, enum cueread_kind kind, double fps,
    size_t ncues, const char *before)
{
	char *s = NULL;
	size_t size = 0;
	FILE *fp = open_memstream(&s, &size);

	if (fp == NULL)
		return NULL;
	fprintf(fp, "visual track from the mouth cues %s (%s, %g fps, %zu "
	    "cues)%s%s", file, cueread_kind_name(kind), fps, ncues,
	    before != NULL ? "; " : "; no sound", before != NULL ? before : "");
	if (fclose(fp) != 0) {
		free(s);
		return NULL;
	}
	return s;
}

/* The audio of a set without sound: a column of zeros a frame. */
static int
silent_audio(struct featureset *fs, size_t frames, const char *file,
    struct averr *err)
{
	if (matrix_init(&fs->audio, frames, 1, err) != 0)
		return -1;
	fs->name = NULL;
	fs->source = strdup(file);
	if (fs->source == NULL || sha256_file(file, fs->sha256, err) != 0)
		return fs->source == NULL ? averr_set(err, "out of memory") : -1;
	return 0;
}

/* Switch data ending before this share of its sound is warned of: a 24
 * fps file read at 30 ends at 80% of it, a 25 fps one at 83%. */
#define DAT_SHORT 0.85

/*
 * The common rates other than fps at which switch data read at fps as
 * ending at end (seconds) would end with a sound of len seconds (its
 * frames at fps): into buf as "30", "24 or 25", "24, 25 or 30"; "" for
 * none. Rates at which the cues end with the sound, within a frame of
 * that rate and of fps (and Rhubarb's 0.005 s), as Rhubarb's, Papagayo's
 * and avanim's own files do, are given alone when there are any; else
 * those at which they end neither before DAT_SHORT of it nor more than
 * a frame after. An NTSC rate (23.976, 29.97, 59.94) is given only when
 * the whole rate beside it does not fit as well: a short take cannot
 * tell them apart, a long one can (a 29.97 fps file read at 30 ends 0.6
 * s early after 10 minutes). Returns whether the rates given end with
 * the sound.
 */
static int
dat_rates(double end, double fps, double len, char *buf, size_t size)
{
	static const double rates[] = { 12, 15, 23.976, 24, 25, 29.97, 30,
	    48, 50, 59.94, 60 };
	const size_t nrates = sizeof rates / sizeof rates[0];
	double frames = end * fps, fit[sizeof rates / sizeof rates[0]];
	int exact[sizeof rates / sizeof rates[0]];
	int near[sizeof rates / sizeof rates[0]];
	size_t n = 0, used = 0, nexact = 0;

	for (size_t k = 0; k < nrates; k++) {
		double e = frames / rates[k];

		exact[k] = rates[k] != fps &&
		    fabs(e - len) <= 1 / rates[k] + 1 / fps + 0.005;
		near[k] = rates[k] != fps && e >= DAT_SHORT * len &&
		    e <= len + 1 / rates[k] + 0.005;
		nexact += (size_t)exact[k];
	}
	for (size_t k = 0; k < nrates; k++) {
		const int *fits = nexact > 0 ? exact : near;
		/* 23.976 beside 24, 29.97 beside 30, 59.94 beside 60 */
		int ntsc = rates[k] != floor(rates[k]);

		if (fits[k] && !(ntsc && fits[k + 1]))
			fit[n++] = rates[k];
	}
	buf[0] = '\0';
	for (size_t k = 0; k < n && used < size; k++) {
		int w = snprintf(buf + used, size - used, "%s%g", k == 0 ? "" :
		    k + 1 == n ? " or " : ", ", fit[k]);

		if (w < 0)
			break;
		used += (size_t)w;
	}
	return nexact > 0;
}

/* What a switch file ending at end against a sound of len seconds,
 * read at fps, may be: "a switch file counted at another rate? 24 or
 * 25 fps would fit: give --fps" ("30 fps would fit: give --fps 30" for
 * one rate; "give --fps" for none). Returns dat_rates's. */
static int
dat_hint(double end, double fps, double len, char *buf, size_t size)
{
	char rates[96];
	int one, exact;

	exact = dat_rates(end, fps, len, rates, sizeof rates);
	one = rates[0] != '\0' && strchr(rates, ' ') == NULL;
	snprintf(buf, size, "a switch file counted at another rate? %s%s"
	    "give --fps%s%s", rates, rates[0] != '\0' ? " fps would fit: " :
	    "", one ? " " : "", one ? rates : "");
	return exact;
}

int
import_cues_set(const struct import_opts *o, struct featureset *fs,
    struct set_sound **sounds, struct averr *err)
{
	struct filebuf buf = { NULL, 0 };
	struct cue *c = NULL;
	size_t n = 0, frames;
	double end, len;
	char hint[160] = "";
	int other_fits = 0;
	enum cueread_kind kind;
	const char *file = o->files[0];
	const char *nul;
	char *prov;
	/* Switch data says no rate: the one given, else the 24 fps the
	 * tools that write it count in, its frames the set's. */
	double dat_fps = o->has_fps ? o->fps : CUE_DAT_FPS, fps = o->fps;
	double own;		/* the rate the file records, or 0 */
	int rc = -1;

	featureset_init(fs);
	if (sounds != NULL)
		*sounds = NULL;
	if (filebuf_read(&buf, file, 64 * 1024 * 1024, err) != 0)
		return -1;
	/* The text ends at a NUL: what followed it would be lost unread. */
	nul = memchr(buf.data, '\0', buf.size);
	if (nul != NULL) {
		averr_set(err, "%s: byte %zu is NUL: cues are text (ASCII or "
		    "UTF-8, not UTF-16)", file, (size_t)(nul - buf.data) + 1);
		goto out;
	}
	if (cueread_parse(buf.data, file, dat_fps, &c, &n, &end, &kind,
	    &own, err) != 0)
		goto out;
	if (kind == CUEREAD_DAT)
		fps = dat_fps;
	/* Shape keys say their rate: the set is made at it, and an --fps
	 * that says another is a mistake, not a resampling. */
	if (own > 0 && o->has_fps && fabs(o->fps - own) > 1e-9 * own) {
		averr_set(err, "%s: shape keys at %g fps, not the --fps %g "
		    "given: the set is made at the file's rate (drop --fps)",
		    file, own, o->fps);
		goto out;
	}
	if (own > 0)
		fps = own;
	if (end * fps > (double)(MATRIX_MAX_ELEMS / 3)) {
		averr_set(err, "%s: the cues end at %g s, more than the %zu "
		    "frames a set may hold at %g fps", file, end,
		    MATRIX_MAX_ELEMS / 3, fps);
		goto out;
	}
	if (o->audio != NULL) {
		struct import_opts wo = *o;
		char *files[1] = { (char *)o->audio };

		wo.fps = fps;
		wo.files = files;
		wo.nfiles = 1;
		wo.visual = NULL;
		wo.track = NULL;
		if (import_wav_set(&wo, fs, sounds, err) != 0)
			goto out;
		frames = fs->audio.rows;
		/* Cues running on past the sound (beyond a frame and the
		 * TSV's rounding to 0.01 s) were made for another; but a
		 * last rest that runs on is the mouth at rest after the
		 * sound, cut where the sound ends. */
		len = (double)frames / fps;
		if (kind == CUEREAD_DAT)
			other_fits = dat_hint(end, fps, len, hint, sizeof hint);
		if (kind != CUEREAD_DAT && n > 1 && c[n - 1].shape == 'X' &&
		    c[n - 1].start < len && end > len)
			end = c[n - 1].end = len;
		if (end > ((double)frames + 1) / fps + 0.005) {
			averr_set(err, "%s: the cues end at %g s, after the "
			    "sound %s (%zu frames, %g s at %g fps)%s%s", file,
			    end, o->audio, frames, len, fps,
			    hint[0] != '\0' ? "; " : "", hint);
			goto out;
		}
		/* Switch data ending well before its sound, or short of it
		 * where at another rate it would end with it, may be
		 * counted at another rate: it is taken, and said. */
		if (kind == CUEREAD_DAT && end < DAT_SHORT * len)
			fprintf(stderr, "avanim: %s: warning: %s: the cues end "
			    "at %g s, %.0f%% into the sound %s (%g s at %g "
			    "fps): %s\n", o->cmd, file, end, 100 * end / len,
			    o->audio, len, fps, hint);
		else if (kind == CUEREAD_DAT && other_fits &&
		    end < len - 2 / fps - 0.005)
			fprintf(stderr, "avanim: %s: warning: %s: the cues end "
			    "at %g s, %.3g s before the sound %s (%g s at %g "
			    "fps): %s\n", o->cmd, file, end, len - end,
			    o->audio, len, fps, hint);
	} else {
		/* As many frames as the cues last; an end within Rhubarb's
		 * rounding (0.005 s, or less than half a frame) of a frame's
		 * end is that frame's end, not a sliver of one more. */
		frames = (size_t)ceil((end - fmin(0.005, 0.5 / fps)) *
		    fps - 1e-6);
		if (frames == 0)
			frames = 1;
		if (silent_audio(fs, frames, file, err) != 0)
			goto out;
		fs->fps = fps;
		fs->name = strdup(o->name);
		if (fs->name == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
	}
	matrix_free(&fs->visual);
	if (cueread_track(c, n, fps, frames, &fs->visual, err) != 0)
		goto out;
	prov = cues_provenance(file, kind, fps, n, fs->provenance);
	if (prov == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	free(fs->provenance);
	fs->provenance = prov;
	if (featureset_validate(fs, file, err) != 0)
		goto out;
	if (o->audio == NULL && featureset_segment_default(fs, err) != 0)
		goto out;
	rc = 0;
out:
	if (rc != 0) {
		featureset_free(fs);
		if (sounds != NULL && *sounds != NULL) {
			import_sounds_free(*sounds, 1);
			*sounds = NULL;
		}
	}
	free(c);
	filebuf_free(&buf);
	return rc;
}

int
app_import_cues(const char *db_path, const struct import_opts *o,
    struct featureset *fs, struct averr *err)
{
	struct import_wav w;
	int rc;

	memset(&w, 0, sizeof w);
	w.p.replace = o->replace;
	if (import_cues_set(o, &w.p.fs, &w.sounds, err) != 0)
		return -1;
	w.nsounds = w.sounds != NULL ? 1 : 0;
	rc = import_in_one_transaction(db_path, import_put_wav, &w, err);
	import_sounds_free(w.sounds, w.nsounds);
	*fs = w.p.fs;
	if (rc != 0)
		featureset_free(fs);
	return rc;
}
