/* cueread.c: other tools' mouth cues read back into cues and a visual track. */
#include "config.h"

#include "cueread.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jsonread.h"
#include "vec.h"

/* A growing list of cues. */
struct cue_list {
	struct cue *c;
	size_t n, cap;
};

static int
push(struct cue_list *l, double start, char shape, const char *name,
    struct averr *err)
{
	if (l->n >= CUEREAD_MAX_CUES)
		return averr_set(err, "%s: more than %d cues", name,
		    CUEREAD_MAX_CUES);
	if (VEC_GROW(l->c, l->n + 1, l->cap) != 0)
		return averr_set(err, "out of memory");
	l->c[l->n].start = start;
	l->c[l->n].end = start;
	l->c[l->n].shape = shape;
	l->n++;
	return 0;
}

static const char letters[] = "ABCDEFGHX";

/* A shape's letter from Rhubarb's letter; 0 for another word. */
static char
shape_of(const char *word)
{
	if (word[0] != '\0' && word[1] == '\0' &&
	    strchr(letters, word[0]) != NULL)
		return word[0];
	return 0;
}

/* A shape's letter from Preston Blair's name (switch data), or else
 * Rhubarb's letter ("E" is Preston Blair's, C); 0 for neither. */
static char
shape_of_blair(const char *word)
{
	for (const char *p = letters; *p != '\0'; p++)
		if (strcmp(word, cues_preston_blair(*p)) == 0)
			return *p;
	/* Papagayo's W and Q sounds pucker the lips as U does. */
	if (strcmp(word, "WQ") == 0)
		return 'F';
	return shape_of(word);
}

/* Whether word is a Preston Blair name that is no Rhubarb letter (any
 * but E and rest), which tells that a switch file names its shapes so.
 * rest tells nothing: Papagayo-NG's Rhubarb set names its shapes A to H
 * and its rest "rest". */
static int
blair_only(const char *word)
{
	return shape_of(word) == 0 && shape_of_blair(word) != 0 &&
	    strcmp(word, "rest") != 0;
}

/* Fleming and Dobbs's mouths, Papagayo's other set, each the shape of
 * its sounds' lips in the viseme table (as the OVR visemes of
 * src/cues.c classify): AA D, EHSZ C (EH), FV G, GK B, IY B, MBP A,
 * NLTDR B, O E, SH E (lips pushed forward, as CH), TH B, rest X. */
static const struct {
	const char *name;
	char shape;
	int own;	/* no Preston Blair name: tells the set */
} fleming_dobbs[] = {
	{ "AA", 'D', 1 }, { "EHSZ", 'C', 1 }, { "FV", 'G', 0 },
	{ "GK", 'B', 1 }, { "IY", 'B', 1 }, { "MBP", 'A', 0 },
	{ "NLTDR", 'B', 1 }, { "O", 'E', 0 }, { "SH", 'E', 1 },
	{ "TH", 'B', 1 }, { "rest", 'X', 0 },
};

/* A shape's letter from Fleming and Dobbs's name; 0 for another. With
 * own, only for a name that is none of Preston Blair's. */
static char
shape_of_fd(const char *word, int own)
{
	for (size_t k = 0; k < sizeof fleming_dobbs / sizeof fleming_dobbs[0];
	    k++)
		if (strcmp(word, fleming_dobbs[k].name) == 0 &&
		    (!own || fleming_dobbs[k].own))
			return fleming_dobbs[k].shape;
	return 0;
}

/* Whether word is a Rhubarb letter that is no Preston Blair name (any
 * but E), which tells that a switch file names its shapes in letters. */
static int
letter_only(const char *word)
{
	return shape_of(word) != 0 && strcmp(word, "E") != 0;
}

/* Each cue ends where the next starts, the last at end; starts must
 * increase. */
static int
close_cues(struct cue_list *l, double end, const char *name,
    struct averr *err)
{
	for (size_t k = 0; k < l->n; k++) {
		double next = k + 1 < l->n ? l->c[k + 1].start : end;

		if (!(next > l->c[k].start))
			return averr_set(err, "%s: cue %zu (at %g s) does not "
			    "start before the next (%g s)", name, k + 1,
			    l->c[k].start, next);
		l->c[k].end = next;
	}
	return 0;
}

/* Whether s holds only spaces and tabs: nothing follows a line's
 * fields (a second cue run into the line would be lost). */
static int
blank(const char *s)
{
	return s[strspn(s, " \t")] == '\0';
}

/* A line of a cue file, as long as the line is: a file's lines are
 * read whole, however long (trailing spaces, a field padded out). */
struct line {
	char *s;
	size_t cap;
};

/* The next line of *p into l (without its end), advancing *p; 1 for a
 * line, 0 at the end of the text, -1 (err set, naming name) when it
 * cannot be held. */
static int
next_line(const char **p, struct line *l, const char *name,
    struct averr *err)
{
	size_t n = strcspn(*p, "\n");

	if (**p == '\0')
		return 0;
	if (VEC_GROW(l->s, n + 1, l->cap) != 0)
		return averr_set(err, "%s: out of memory for a line of %zu "
		    "bytes", name, n);
	memcpy(l->s, *p, n);
	*p += n;
	if (**p == '\n')
		(*p)++;
	if (n > 0 && l->s[n - 1] == '\r')
		n--;
	l->s[n] = '\0';
	return 1;
}

/* The word at the start of s (after spaces and tabs) into word (64
 * bytes), *rest after it; -1 for none or one too long to be a name. */
static int
take_word(const char *s, char word[64], const char **rest)
{
	size_t n;

	s += strspn(s, " \t");
	n = strcspn(s, " \t");
	if (n == 0 || n > 63)
		return -1;
	memcpy(word, s, n);
	word[n] = '\0';
	*rest = s + n;
	return 0;
}

static int
parse_tsv(const char *text, const char *name, struct cue_list *l,
    double *end, struct averr *err)
{
	struct line ln = { NULL, 0 };
	char word[64];
	const char *p = text, *rest;
	int lineno = 0, got;
	double t = 0;
	char s = 0;

	/* The CSVs of weights a frame avanim writes, named. */
	if (strncmp(text, "frame,time", 10) == 0)
		return averr_set(err, "%s: %s weights a frame (CSV), not mouth "
		    "cues: give the cues.tsv, cues.json, cues.dat or "
		    "shapekeys.json render writes for the same track", name,
		    strncmp(text, "frame,time_s,", 13) == 0 ? "ARKit's "
		    "blendshapes'" : "the visemes'");
	while ((got = next_line(&p, &ln, name, err)) == 1) {
		char *e, *line = ln.s;
		const char *q;

		lineno++;
		if (line[strspn(line, " \t")] == '\0')
			continue;
		t = strtod(line, &e);
		/* A time is decimal: strtod's hex (0x10) is no time. */
		q = line + strspn(line, " \t");
		if (e > q && strspn(q, "0123456789.eE+-") < (size_t)(e - q))
			e = line;
		if (e == line || !isfinite(t) || t < 0 || (*e != '\t' &&
		    *e != ' ') || take_word(e, word, &rest) != 0 ||
		    (s = shape_of(word)) == 0) {
			free(ln.s);
			return averr_set(err, "%s: line %d: not START<TAB>SHAPE "
			    "with a shape A to H or X", name, lineno);
		}
		if (!blank(rest)) {
			free(ln.s);
			return averr_set(err, "%s: line %d: more than "
			    "START<TAB>SHAPE (a cue a line)", name, lineno);
		}
		if (push(l, t, s, name, err) != 0) {
			free(ln.s);
			return -1;
		}
	}
	free(ln.s);
	if (got < 0)
		return -1;
	if (l->n < 2)
		return averr_set(err, "%s: no cues (a TSV needs a cue and its "
		    "end line)", name);
	/* The last line is where the cues end. */
	l->n--;
	*end = t;
	return close_cues(l, *end, name, err);
}

/* The frame and name of a switch line into *f and word; -1 for a line
 * that does not start so. *rest gets what follows the name. */
static int
switch_line(const char *line, long *f, char word[64], const char **rest)
{
	char *e;

	line += strspn(line, " \t");
	if (strspn(line, "+0123456789") == 0)
		return -1;
	*f = strtol(line, &e, 10);
	if (e == line || (*e != ' ' && *e != '\t'))
		return -1;
	return take_word(e, word, rest);
}

/* A switch file's key: its frame, its line's place, its shape. */
struct key {
	long frame;
	size_t order;
	char shape;
};

/* Keys by frame, then in the order of their lines. */
static int
key_cmp(const void *a, const void *b)
{
	const struct key *x = a, *y = b;

	if (x->frame != y->frame)
		return x->frame < y->frame ? -1 : 1;
	return x->order < y->order ? -1 : x->order > y->order;
}

static int
parse_dat(const char *text, const char *name, double fps, struct cue_list *l,
    double *end, struct averr *err)
{
	struct line ln = { NULL, 0 };
	struct key *keys = NULL;
	size_t nk = 0, kcap = 0;
	char word[64];
	const char *p = text, *rest;
	int lineno = 1, blair = 0, letters_seen = 0, fd = 0, got, rc = -1;
	long last = 0, f;

	if (next_line(&p, &ln, name, err) < 0)
		return -1;
	/* Preston Blair's names (as Moho, Papagayo-NG and avanim write
	 * them; E is C), Fleming and Dobbs's (Papagayo's other set) or
	 * Rhubarb's letters (its .dat by default, and Papagayo-NG's
	 * Rhubarb set, whose rest is "rest"; E is E): any of Fleming and
	 * Dobbs's names that Preston Blair has not (AA, EHSZ, GK, IY,
	 * NLTDR, SH, TH) tells theirs, else any Preston Blair name but E
	 * and rest Preston Blair's, else any letter but E the letters; a
	 * file of only E and rest is Preston Blair's, Papagayo-NG's
	 * default. */
	for (const char *q = p; !fd &&
	    (got = next_line(&q, &ln, name, err)) != 0; ) {
		if (got < 0)
			goto out;
		if (switch_line(ln.s, &f, word, &rest) != 0)
			continue;
		fd = shape_of_fd(word, 1) != 0;
		blair |= blair_only(word);
		letters_seen |= letter_only(word);
	}
	if (!letters_seen)
		blair = 1;
	while ((got = next_line(&p, &ln, name, err)) == 1) {
		const char *line = ln.s;
		char s;

		lineno++;
		if (line[strspn(line, " \t")] == '\0')
			continue;
		if (switch_line(line, &f, word, &rest) != 0 ||
		    f < 1 || f > 100000000L || (s = fd ? shape_of_fd(word, 0) :
		    blair ? shape_of_blair(word) : strcmp(word, "rest") == 0 ?
		    'X' : shape_of(word)) == 0) {
			averr_set(err, "%s: line %d: not FRAME NAME with "
			    "%s", name, lineno, fd ? "a Fleming and Dobbs name "
			    "(AA, EHSZ, FV, GK, IY, MBP, NLTDR, O, rest, SH, "
			    "TH), as the file's others are" : "a Preston "
			    "Blair name (AI, E, etc, FV, L, MBP, O, rest, U, "
			    "WQ), a Fleming and Dobbs name (AA, EHSZ, GK, IY, "
			    "NLTDR, SH, TH) or a shape A to H or X");
			goto out;
		}
		if (!blank(rest)) {
			averr_set(err, "%s: line %d: more than FRAME "
			    "NAME (a switch a line)", name, lineno);
			goto out;
		}
		if (nk >= CUEREAD_MAX_CUES) {
			averr_set(err, "%s: more than %d switches", name,
			    CUEREAD_MAX_CUES);
			goto out;
		}
		if (VEC_GROW(keys, nk + 1, kcap) != 0) {
			averr_set(err, "out of memory");
			goto out;
		}
		keys[nk] = (struct key){ f, nk, s };
		nk++;
	}
	if (got < 0)
		goto out;
	if (nk == 0) {
		averr_set(err, "%s: no switches after MohoSwitch1", name);
		goto out;
	}
	/* Moho keys a switch layer by frame, whatever the order of the
	 * lines, and a frame keyed twice takes its last name: the keys in
	 * frame order, a frame's last line its key (Papagayo-NG writes a
	 * rest on the frame of the shape before it). */
	qsort(keys, nk, sizeof *keys, key_cmp);
	for (size_t k = 0; k < nk; k++) {
		if (k + 1 < nk && keys[k + 1].frame == keys[k].frame)
			continue;
		last = keys[k].frame;
		if (push(l, (double)(last - 1) / fps, keys[k].shape, name,
		    err) != 0)
			goto out;
	}
	/* The last key is the end: Rhubarb, Papagayo and avanim close
	 * the mouth on the frame after the sound, a key Moho holds to
	 * the end of the layer. It is a rest, or where Rhubarb's shape
	 * set has no X the closed mouth it writes for it (A, MBP); a
	 * last shape of another kind is held for its frame. */
	if (l->n > 1 && (l->c[l->n - 1].shape == 'X' ||
	    l->c[l->n - 1].shape == 'A')) {
		l->n--;
		*end = (double)(last - 1) / fps;
	} else {
		*end = (double)last / fps;
	}
	rc = close_cues(l, *end, name, err);
out:
	free(keys);
	free(ln.s);
	return rc;
}

/* Blender's shape keys as avanim writes them (shapekeys.json: fps,
 * keys of shape letters, frames of a value a key, 1 for the shape the
 * frame holds): a cue a run of frames, a frame of no key at 1 a rest;
 * *rate gets the fps. */
static int
parse_shapekeys(const struct jsonread *root, const char *name,
    struct cue_list *l, double *end, double *rate, struct averr *err)
{
	const struct jsonread *keys = jsonread_get(root, "keys");
	const struct jsonread *frames = jsonread_get(root, "frames");
	double fps = jsonread_number(root, "fps");

	if (keys == NULL || keys->type != JSON_ARRAY || frames == NULL ||
	    frames->type != JSON_ARRAY || !isfinite(fps) || fps <= 0 ||
	    fps > 1000 || frames->nkids == 0)
		return averr_set(err, "%s: not shape keys (fps, keys and "
		    "frames, as render --format blender writes them)", name);
	for (size_t k = 0; k < keys->nkids; k++)
		if (keys->kids[k].type != JSON_STRING ||
		    shape_of(keys->kids[k].string) == 0)
			return averr_set(err, "%s: shape key %zu: not a shape A "
			    "to H or X", name, k + 1);
	for (size_t i = 0; i < frames->nkids; i++) {
		const struct jsonread *f = &frames->kids[i];
		char shape = 'X';

		if (f->type != JSON_ARRAY || f->nkids != keys->nkids)
			return averr_set(err, "%s: frame %zu: not a value for "
			    "each of the %zu keys", name, i + 1, keys->nkids);
		for (size_t k = 0; k < f->nkids; k++) {
			if (f->kids[k].type != JSON_NUMBER)
				return averr_set(err, "%s: frame %zu: key %zu "
				    "is no number", name, i + 1, k + 1);
			if (f->kids[k].number >= 0.5)
				shape = keys->kids[k].string[0];
		}
		if (l->n > 0 && l->c[l->n - 1].shape == shape)
			continue;
		if (push(l, (double)i / fps, shape, name, err) != 0)
			return -1;
	}
	*end = (double)frames->nkids / fps;
	*rate = fps;
	return close_cues(l, *end, name, err);
}

static int
parse_json(const char *text, const char *name, struct cue_list *l,
    double *end, double *rate, struct averr *err)
{
	struct jsonread root;
	const struct jsonread *cues, *voices;
	double sound;
	int rc = -1;

	if (jsonread_parse(text, name, &root, err) != 0)
		return -1;
	cues = jsonread_get(&root, "mouthCues");
	voices = jsonread_get(&root, "voices");
	/* Papagayo-NG's JSON: a project (.pg2) of voices, or one voice
	 * exported (its phrases): named for what they are. */
	if (cues == NULL && voices != NULL && voices->type == JSON_ARRAY) {
		averr_set(err, "%s: a Papagayo-NG project (.pg2, %zu voice%s), "
		    "which is not read: give the switch data Papagayo-NG "
		    "exports for a voice (MOHO, .dat)", name, voices->nkids,
		    voices->nkids == 1 ? "" : "s");
		goto out;
	}
	if (cues == NULL && jsonread_get(&root, "phrases") != NULL) {
		averr_set(err, "%s: a Papagayo-NG voice in JSON, which is not "
		    "read: give the switch data Papagayo-NG exports for it "
		    "(MOHO, .dat)", name);
		goto out;
	}
	if (cues == NULL && jsonread_get(&root, "keys") != NULL &&
	    jsonread_get(&root, "frames") != NULL) {
		rc = parse_shapekeys(&root, name, l, end, rate, err);
		goto out;
	}
	/* The files of weights a frame avanim writes beside its cues,
	 * named for what they are. */
	if (cues == NULL && (jsonread_get(&root, "Curves") != NULL ||
	    jsonread_get(&root, "visemes") != NULL ||
	    jsonread_get(&root, "face_scale") != NULL)) {
		averr_set(err, "%s: %s, not mouth cues: give the cues.tsv, "
		    "cues.json, cues.dat or shapekeys.json render writes for "
		    "the same track", name, jsonread_get(&root, "Curves") !=
		    NULL ? "a Live2D motion (motion3.json), parameters a "
		    "frame" : jsonread_get(&root, "visemes") != NULL ?
		    "visemes' weights a frame (visemes.json)" : "a continuous "
		    "track (track.json)");
		goto out;
	}
	if (cues == NULL || cues->type != JSON_ARRAY) {
		averr_set(err, "%s: no mouthCues array of cues (not Rhubarb's "
		    "JSON)", name);
		goto out;
	}
	/* metadata.duration is the sound's length, as Rhubarb writes it:
	 * the cues last as long, at rest after the last one, and what
	 * runs on past it is cut there. */
	sound = jsonread_number(jsonread_get(&root, "metadata"), "duration");
	if (!(isfinite(sound) && sound > 0))
		sound = 0;
	if (cues->nkids == 0) {
		/* No cues for a sound: the mouth rests throughout. */
		if (sound == 0) {
			averr_set(err, "%s: mouthCues holds no cues, and no "
			    "metadata.duration says how long the sound is",
			    name);
			goto out;
		}
		if (push(l, 0, 'X', name, err) != 0)
			goto out;
		l->c[0].end = sound;
		*end = sound;
		rc = 0;
		goto out;
	}
	for (size_t k = 0; k < cues->nkids; k++) {
		const struct jsonread *c = &cues->kids[k];
		const struct jsonread *v = jsonread_get(c, "value");
		double s = jsonread_number(c, "start");
		double e = jsonread_number(c, "end");
		char shape = v != NULL && v->type == JSON_STRING ?
		    shape_of(v->string) : 0;

		if (!isfinite(s) || !isfinite(e) || s < 0 || !(e > s) ||
		    shape == 0) {
			averr_set(err, "%s: mouth cue %zu: not a start, a later "
			    "end and a value A to H or X", name, k + 1);
			goto out;
		}
		if (k > 0 && fabs(s - l->c[l->n - 1].end) > 1e-6) {
			averr_set(err, "%s: mouth cue %zu starts at %g s, not "
			    "where cue %zu ends (%g s)", name, k + 1, s, k,
			    l->c[l->n - 1].end);
			goto out;
		}
		if (push(l, s, shape, name, err) != 0)
			goto out;
		l->c[l->n - 1].end = e;
	}
	*end = l->c[l->n - 1].end;
	if (sound > 0 && sound < *end) {
		while (l->n > 1 && l->c[l->n - 1].start >= sound)
			l->n--;
		if (l->c[l->n - 1].start >= sound) {
			averr_set(err, "%s: mouth cue 1 starts at %g s, after "
			    "the sound's metadata.duration (%g s)", name,
			    l->c[0].start, sound);
			goto out;
		}
		l->c[l->n - 1].end = sound;
		*end = sound;
	}
	if (sound > *end)
		*end = sound;
	rc = 0;
out:
	jsonread_free(&root);
	return rc;
}

int
cueread_parse(const char *text, const char *name, double dat_fps,
    struct cue **out, size_t *n, double *end, enum cueread_kind *kind,
    double *rate, struct averr *err)
{
	struct cue_list l = { NULL, 0, 0 };
	const char *p = text;
	double own = 0;
	int rc;

	/* A UTF-8 byte order mark, as Windows editors save text, is no
	 * part of the cues. */
	if (strncmp(p, "\xef\xbb\xbf", 3) == 0) {
		p += 3;
		text = p;
	}
	while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
		p++;
	/* Two other files a user may give, named for what they are. */
	if (*p == '<')
		return averr_set(err, "%s: XML, which is not read: give "
		    "Rhubarb's TSV or JSON (rhubarb -f tsv or -f json)", name);
	if (strncmp(p, "lipsync version", 15) == 0)
		return averr_set(err, "%s: a Papagayo project (.pgo), which is "
		    "not read: give the switch data Papagayo exports (.dat)",
		    name);
	if (strncmp(p, "MohoSwitch1", 11) == 0) {
		*kind = CUEREAD_DAT;
		rc = parse_dat(p, name, dat_fps, &l, end, err);
	} else if (*p == '{') {
		*kind = CUEREAD_JSON;
		rc = parse_json(text, name, &l, end, &own, err);
	} else {
		*kind = CUEREAD_TSV;
		rc = parse_tsv(text, name, &l, end, err);
	}
	if (rc != 0) {
		free(l.c);
		return -1;
	}
	*out = l.c;
	*n = l.n;
	if (rate != NULL)
		*rate = own;
	return 0;
}

const char *
cueread_kind_name(enum cueread_kind kind)
{
	return kind == CUEREAD_DAT ? "dat" : kind == CUEREAD_JSON ? "json" :
	    "tsv";
}

/* The lips of a shape letter (H as B). */
static const struct cue_shape *
lips_of(char shape)
{
	if (shape == 'H')
		shape = 'B';
	for (size_t k = 0; k < cue_shape_count; k++)
		if (cue_shapes[k].letter == shape)
			return &cue_shapes[k];
	return &cue_shapes[cue_shape_count - 1];
}

int
cueread_track(const struct cue *c, size_t n, double fps, size_t frames,
    struct matrix *out, struct averr *err)
{
	size_t k = 0;
	/* The cues end with the frame their end falls in: a sound only
	 * just into its last frame has that frame the last cue's, as
	 * cues_write writes it, not a rest. */
	double last_end = n > 0 ? ceil(c[n - 1].end * fps - 1e-6) / fps : 0;

	if (matrix_init(out, frames, 3, err) != 0)
		return -1;
	for (size_t t = 0; t < frames; t++) {
		double mid = ((double)t + 0.5) / fps;
		const struct cue_shape *s;

		while (k < n && (k + 1 < n ? c[k].end : last_end) <= mid)
			k++;
		s = lips_of(k < n && c[k].start <= mid ? c[k].shape : 'X');
		MATRIX_AT(out, t, 0) = s->w;
		MATRIX_AT(out, t, 1) = s->h1;
		MATRIX_AT(out, t, 2) = s->h2;
	}
	return 0;
}
