/* audio.c: speech signals (libsndfile, libsoxr; other formats through
 * ffmpeg) and their real cepstra (FFTW3). */
#include "config.h"

#include "audio.h"

#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <fftw3.h>
#include <soxr.h>
#include <sndfile.h>

#include "ffaudio.h"
#include "fileio.h"
#include "libload.h"
#include "vec.h"

static const double TWO_PI = 6.283185307179586476925;

void
audio_opts_default(struct audio_opts *o)
{
	o->fps = 30;
	o->window = 0;
	o->coeffs = 12;
	o->context = 2;
	o->rate = FRONTEND_RATE;
	o->cmn = FRONTEND_CMN_RECORDING;
	o->floor = FRONTEND_FLOOR_DBFS;
	o->cmn_tau = FRONTEND_CMN_TAU;
}

void
audio_frontend(const struct audio_opts *o, struct frontend *fe)
{
	frontend_avanim(fe, o->fps, o->window, o->coeffs, o->context, o->cmn);
	fe->rate = o->rate;
	fe->floor_dbfs = o->floor;
	if (o->cmn == FRONTEND_CMN_CAUSAL)
		fe->cmn_tau = o->cmn_tau;
}

size_t
audio_feature_dims(const struct audio_opts *o)
{
	return (size_t)o->coeffs * (size_t)(2 * o->context + 1);
}

size_t
audio_frame_count(size_t n, double rate, double fps)
{
	double q;

	if (rate == floor(rate) && fps == floor(fps) && rate >= 1 &&
	    fps >= 1) {
		uint64_t r = (uint64_t)rate, f = (uint64_t)fps;

		return (size_t)(((uint64_t)n * f + r - 1) / r);
	}
	/* A rate or frame rate with a fraction: a quotient within rounding
	 * of a whole number is that number. */
	q = (double)n * fps / rate;
	if (fabs(q - nearbyint(q)) < 1e-9 * (q > 1 ? q : 1))
		return (size_t)nearbyint(q);
	return (size_t)ceil(q);
}

size_t
audio_window_length(const struct audio_opts *o, double rate)
{
	double len = o->window > 0 ? o->window * rate : 2 * rate / o->fps;
	size_t n = (size_t)llround(len);

	return n < 8 ? 8 : n;
}

int
audio_opts_check(const struct audio_opts *o, double rate, const char *name,
    struct averr *err)
{
	if (!(o->fps > 0 && o->fps <= 1000))
		return averr_set(err, "%s: frame rate %g is not in (0, 1000]",
		    name, o->fps);
	if (o->rate > 0)
		rate = o->rate;
	if (rate / o->fps < 1)
		return averr_set(err, "%s: %g Hz gives less than one sample a "
		    "frame at %g frames a second", name, rate, o->fps);
	if (o->coeffs < 2 || o->coeffs > AUDIO_MAX_COEFFS)
		return averr_set(err, "%s: %d coefficients, expected 2 to %d",
		    name, o->coeffs, AUDIO_MAX_COEFFS);
	if (o->context < 0 || o->context > AUDIO_MAX_CONTEXT)
		return averr_set(err, "%s: context %d, expected 0 to %d", name,
		    o->context, AUDIO_MAX_CONTEXT);
	if (o->window < 0 || o->window > 1)
		return averr_set(err, "%s: window of %g s, expected 0 (twice "
		    "the hop) to 1 s", name, o->window);
	if (o->cmn == FRONTEND_CMN_CAUSAL && !(o->cmn_tau >= 0.1 &&
	    o->cmn_tau <= 1000))
		return averr_set(err, "%s: a causal mean over %g s, expected "
		    "0.1 to 1000 s", name, o->cmn_tau);
	if ((size_t)o->coeffs > audio_window_length(o, rate) / 2 + 1)
		return averr_set(err, "%s: %d coefficients need a window of at "
		    "least %d samples, it has %zu", name, o->coeffs,
		    2 * (o->coeffs - 1), audio_window_length(o, rate));
	return 0;
}

void
audio_signal_free(struct audio_signal *s)
{
	free(s->x);
	memset(s, 0, sizeof *s);
}

/* Read the opened sound file sf (info as sf_open filled it) into out and
 * close it; name is for messages. */
static int
decode(SNDFILE *sf, const SF_INFO *info, const char *name,
    struct audio_signal *out, struct averr *err)
{
	double *buf = NULL;
	size_t want, got = 0, cap;
	enum { CHUNK = 4096 };

	if (info->channels < 1 || info->channels > AUDIO_MAX_CHANNELS) {
		averr_set(err, "%s: %d channels, expected 1 to %d", name,
		    info->channels, AUDIO_MAX_CHANNELS);
		goto fail;
	}
	if (info->samplerate < AUDIO_MIN_RATE ||
	    info->samplerate > AUDIO_MAX_RATE) {
		averr_set(err, "%s: sample rate %d Hz, expected %d to %d", name,
		    info->samplerate, AUDIO_MIN_RATE, AUDIO_MAX_RATE);
		goto fail;
	}
	if (info->frames <= 0) {
		averr_set(err, "%s: no samples", name);
		goto fail;
	}
	if ((uint64_t)info->frames > AUDIO_MAX_SAMPLES) {
		averr_set(err, "%s: %lld samples, more than the %zu avanim "
		    "reads", name, (long long)info->frames, AUDIO_MAX_SAMPLES);
		goto fail;
	}
	want = (size_t)info->frames;
	/* The samples grow as they are read, so memory follows what the
	 * file holds, not what its header claims. */
	cap = want < CHUNK ? want : CHUNK;
	out->x = malloc(cap * sizeof *out->x);
	buf = malloc((size_t)CHUNK * (size_t)info->channels * sizeof *buf);
	if (out->x == NULL || buf == NULL) {
		averr_set(err, "%s: out of memory", name);
		goto fail;
	}
	while (got < want) {
		sf_count_t ask = (sf_count_t)(want - got < CHUNK ? want - got :
		    CHUNK);
		sf_count_t n = sf_readf_double(sf, buf, ask);

		if (n <= 0)
			break;
		if (VEC_GROW(out->x, got + (size_t)n, cap) != 0) {
			averr_set(err, "%s: out of memory for %zu samples",
			    name, got + (size_t)n);
			goto fail;
		}
		for (sf_count_t i = 0; i < n; i++) {
			double sum = 0;

			for (int c = 0; c < info->channels; c++)
				sum += buf[(size_t)i * (size_t)info->channels +
				    (size_t)c];
			sum /= info->channels;
			if (!isfinite(sum)) {
				averr_set(err, "%s: sample %zu is not finite",
				    name, got + (size_t)i + 1);
				goto fail;
			}
			out->x[got + (size_t)i] = sum;
		}
		got += (size_t)n;
	}
	if (got < want) {
		averr_set(err, "%s: the file ends after %zu of the %zu samples "
		    "its header claims", name, got, want);
		goto fail;
	}
	free(buf);
	sf_close(sf);
	out->n = want;
	out->rate = info->samplerate;
	return 0;
fail:
	free(buf);
	sf_close(sf);
	audio_signal_free(out);
	return -1;
}

/* The little-endian number of 4 bytes at p. */
static uint32_t
le32(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[3] << 24;
}

/*
 * A WAV file (RIFF WAVE) whose data chunk says it holds more bytes than
 * the file has after it is refused: libsndfile reads what is there
 * without a word, so a file cut short (or a header of a stream, size
 * 0xffffffff) would pass as a shorter sound. head holds the file's
 * first bytes (n of them), size is the whole file's. Other formats
 * pass.
 */
static int
wav_check_length(const unsigned char *head, size_t n, uint64_t size,
    const char *name, struct averr *err)
{
	size_t at = 12;

	if (n < 12 || memcmp(head, "RIFF", 4) != 0 ||
	    memcmp(head + 8, "WAVE", 4) != 0)
		return 0;
	while (at + 8 <= n) {
		uint32_t len = le32(head + at + 4);
		uint64_t have = size - (at + 8);

		if (memcmp(head + at, "data", 4) == 0) {
			if (len > have)
				return averr_set(err, "%s: cut short: its header "
				    "says %lu bytes of sound, and the file holds "
				    "%llu", name, (unsigned long)len,
				    (unsigned long long)have);
			return 0;
		}
		at += 8 + (size_t)len + (len & 1);
	}
	return 0;
}

/*
 * Whether the n bytes of head begin a container that only ffmpeg reads:
 * MP4 (M4A, 3GP, MOV: "ftyp" at byte 4), Matroska or WebM (EBML), ASF
 * (WMA). libsndfile would take such a file named .mp3 for MP3 and fail.
 */
static int
ffmpeg_container(const unsigned char *head, size_t n)
{
	static const unsigned char ebml[4] = { 0x1a, 0x45, 0xdf, 0xa3 };
	static const unsigned char asf[4] = { 0x30, 0x26, 0xb2, 0x75 };

	if (n >= 8 && memcmp(head + 4, "ftyp", 4) == 0)
		return 1;
	return n >= 4 && (memcmp(head, ebml, 4) == 0 ||
	    memcmp(head, asf, 4) == 0);
}

/*
 * Whether a file named path, of which head holds the first n bytes, is
 * named .mp3 and holds no MPEG audio there (no ID3 tag, no frame sync):
 * libsndfile goes by such a name, and its MP3 decoder prints to stderr
 * as it gives up.
 */
static int
mp3_in_name_only(const char *path, const unsigned char *head, size_t n)
{
	size_t len = strlen(path);

	if (len < 4 || strcasecmp(path + len - 4, ".mp3") != 0)
		return 0;
	if (n >= 3 && memcmp(head, "ID3", 3) == 0)
		return 0;
	for (size_t i = 0; i + 1 < n; i++)
		if (head[i] == 0xff && (head[i + 1] & 0xe0) == 0xe0)
			return 0;
	return 1;
}

/* wav_check_length on the file at path; *theirs set when it is one of
 * ffmpeg_container's, or holds no MP3 though named so. */
static int
wav_check_file(const char *path, int *theirs, struct averr *err)
{
	unsigned char head[65536];
	FILE *fp = fopen(path, "rb");
	size_t n;
	long size;

	*theirs = 0;
	if (fp == NULL)
		return 0;	/* sf_open says why */
	n = fread(head, 1, sizeof head, fp);
	size = fseek(fp, 0, SEEK_END) == 0 ? ftell(fp) : -1;
	fclose(fp);
	if (size < 0)
		return 0;
	*theirs = ffmpeg_container(head, n) || mp3_in_name_only(path, head, n);
	return wav_check_length(head, n, (uint64_t)size, path, err);
}

/* libsndfile's error (not in sndfile.h) when a file it took for MP3 by
 * its name holds no MPEG frame; the file is known to be a regular one. */
#define SNDFILE_NO_MPEG_FRAME 7

/*
 * The one place a sound file is opened: the file at path, checked, with
 * libsndfile into *sf (info filled), or, when libsndfile does not know
 * its format, *sf NULL and its first audio stream decoded by ffmpeg
 * into *wav (*wav_size bytes, a 16-bit WAV, the caller's to free).
 */
static int
sound_open(const char *path, const struct audio_stop *stop, SNDFILE **sf,
    SF_INFO *info, unsigned char **wav, size_t *wav_size, struct averr *err)
{
	int theirs, code;

	*sf = NULL;
	*wav = NULL;
	*wav_size = 0;
	memset(info, 0, sizeof *info);
	if (file_check_regular(path, err) != 0 ||
	    wav_check_file(path, &theirs, err) != 0)
		return -1;
	if (!theirs) {
		if (libload_sndfile(err) != 0)
			return -1;
		*sf = sf_open(path, SFM_READ, info);
		if (*sf != NULL)
			return 0;
	}
	/* M4A, WebM, a video's soundtrack, whatever its name says: ffmpeg's,
	 * when it is there */
	code = theirs ? SF_ERR_UNRECOGNISED_FORMAT : sf_error(NULL);
	if (code == SF_ERR_UNRECOGNISED_FORMAT ||
	    code == SNDFILE_NO_MPEG_FRAME)
		return ffaudio_wav(path, stop != NULL ? stop->fn : NULL,
		    stop != NULL ? stop->ctx : NULL, wav, wav_size, err);
	return averr_set(err, "%s: not a sound file avanim can read (WAV, "
	    "FLAC, OGG or MP3): %s", path, sf_strerror(NULL));
}

int
audio_load(const char *path, struct audio_signal *out, struct averr *err)
{
	SF_INFO info;
	SNDFILE *sf;
	unsigned char *wav;
	size_t n;
	int rc;

	memset(out, 0, sizeof *out);
	if (sound_open(path, NULL, &sf, &info, &wav, &n, err) != 0)
		return -1;
	if (sf != NULL)
		return decode(sf, &info, path, out, err);
	rc = audio_decode(wav, n, path, out, err);
	free(wav);
	return rc;
}

int
audio_read_file(const char *path, const struct audio_stop *stop,
    struct audio_file *f, struct audio_signal *out, struct averr *err)
{
	struct filebuf fb = { 0 };
	SF_INFO info;
	SNDFILE *sf;
	unsigned char *wav;
	size_t n;

	memset(f, 0, sizeof *f);
	memset(out, 0, sizeof *out);
	if (sound_open(path, stop, &sf, &info, &wav, &n, err) != 0)
		return -1;
	if (sf == NULL) {
		/* the file is the user's, so is its hash; the sound kept is
		 * the WAV ffmpeg made of it */
		if (sha256_file(path, f->sha256, err) != 0 ||
		    audio_decode(wav, n, path, out, err) != 0) {
			free(wav);
			return -1;
		}
		f->data = wav;
		f->size = n;
		f->decoded = 1;
		return 0;
	}
	sf_close(sf);
	/* read once: the bytes decoded are the bytes hashed and kept */
	if (filebuf_read(&fb, path, FILE_MAX_BYTES, err) != 0)
		return -1;
	if (audio_decode(fb.data, fb.size, path, out, err) != 0) {
		filebuf_free(&fb);
		return -1;
	}
	sha256_hex(fb.data, fb.size, f->sha256);
	f->data = fb.data;
	f->size = fb.size;
	return 0;
}

void
audio_file_free(struct audio_file *f)
{
	free(f->data);
	memset(f, 0, sizeof *f);
}

/* libsndfile's virtual I/O over a buffer in memory. */
struct membuf {
	const unsigned char *data;
	sf_count_t size, pos;
};

static sf_count_t
mem_length(void *user)
{
	return ((struct membuf *)user)->size;
}

static sf_count_t
mem_seek(sf_count_t offset, int whence, void *user)
{
	struct membuf *m = user;
	sf_count_t to = whence == SEEK_SET ? offset : whence == SEEK_CUR ?
	    m->pos + offset : m->size + offset;

	if (to < 0 || to > m->size)
		return -1;
	m->pos = to;
	return to;
}

static sf_count_t
mem_read(void *ptr, sf_count_t count, void *user)
{
	struct membuf *m = user;

	if (count > m->size - m->pos)
		count = m->size - m->pos;
	if (count <= 0)
		return 0;
	memcpy(ptr, m->data + m->pos, (size_t)count);
	m->pos += count;
	return count;
}

static sf_count_t
mem_write(const void *ptr, sf_count_t count, void *user)
{
	(void)ptr;
	(void)count;
	(void)user;
	return 0;
}

static sf_count_t
mem_tell(void *user)
{
	return ((struct membuf *)user)->pos;
}

int
audio_decode(const void *data, size_t size, const char *name,
    struct audio_signal *out, struct averr *err)
{
	SF_VIRTUAL_IO io = { mem_length, mem_seek, mem_read, mem_write,
	    mem_tell };
	struct membuf m = { data, (sf_count_t)size, 0 };
	SF_INFO info;
	SNDFILE *sf;

	memset(out, 0, sizeof *out);
	memset(&info, 0, sizeof info);
	if (wav_check_length(data, size, size, name, err) != 0 ||
	    libload_sndfile(err) != 0)
		return -1;
	sf = sf_open_virtual(&io, SFM_READ, &info, &m);
	if (sf == NULL)
		return averr_set(err, "%s: not a sound file avanim can read "
		    "(WAV, FLAC, OGG or MP3): %s", name, sf_strerror(NULL));
	return decode(sf, &info, name, out, err);
}

size_t
audio_pcm_bytes(enum audio_pcm f)
{
	static const size_t bytes[] = { 1, 2, 3, 4, 4, 8 };

	return bytes[f];
}

int
audio_raw_parse(const char *text, struct audio_raw *out, struct averr *err)
{
	static const char *const names[] = { "u8", "s16", "s24", "s32", "f32",
	    "f64" };
	char fmt[16], extra;
	double rate;
	int ch;

	if (sscanf(text, "%lf,%15[a-z0-9],%d%c", &rate, fmt, &ch,
	    &extra) != 3)
		return averr_set(err, "--raw '%s': RATE,FORMAT,CHANNELS "
		    "expected, as 16000,s16,1", text);
	if (!(rate >= AUDIO_MIN_RATE && rate <= AUDIO_MAX_RATE) ||
	    rate != floor(rate))
		return averr_set(err, "--raw: a rate of %g Hz, expected a whole "
		    "number from %d to %d", rate, AUDIO_MIN_RATE,
		    AUDIO_MAX_RATE);
	if (ch < 1 || ch > AUDIO_MAX_CHANNELS)
		return averr_set(err, "--raw: %d channels, expected 1 to %d",
		    ch, AUDIO_MAX_CHANNELS);
	{
		size_t n = strlen(fmt);

		/* s16le and the like: little-endian is what there is */
		if (n > 2 && strcmp(fmt + n - 2, "le") == 0)
			fmt[n - 2] = '\0';
	}
	for (size_t k = 0; k < sizeof names / sizeof names[0]; k++)
		if (strcmp(fmt, names[k]) == 0) {
			out->rate = rate;
			out->format = (enum audio_pcm)k;
			out->channels = ch;
			return 0;
		}
	return averr_set(err, "--raw: format '%s' is u8, s16, s24, s32, f32 "
	    "or f64", fmt);
}

int
audio_raw_check(const void *data, size_t size, const char *name,
    struct averr *err)
{
	static const struct {
		const char *magic, *at8, *kind;
	} heads[] = {
		{ "RIFF", "WAVE", "WAV" },
		{ "RF64", "WAVE", "WAV" },
		{ "fLaC", NULL, "FLAC" },
		{ "OggS", NULL, "OGG" },
	};
	const unsigned char *p = data;

	for (size_t k = 0; k < sizeof heads / sizeof heads[0]; k++)
		if (size >= 12 && memcmp(p, heads[k].magic, 4) == 0 &&
		    (heads[k].at8 == NULL || memcmp(p + 8, heads[k].at8,
		    4) == 0))
			return averr_set(err, "%s: a %s file, not samples "
			    "without a header: drop --raw", name,
			    heads[k].kind);
	return 0;
}

/* v as 2 or 4 little-endian bytes at p. */
static void
put_le(unsigned char *p, uint32_t v, int bytes)
{
	for (int k = 0; k < bytes; k++)
		p[k] = (unsigned char)(v >> (8 * k));
}

int
audio_raw_wav(const void *data, size_t size, const struct audio_raw *raw,
    const char *name, unsigned char **wav, size_t *wav_size,
    struct averr *err)
{
	enum { HEAD = 44 };
	size_t bs = audio_pcm_bytes(raw->format);
	size_t block = bs * (size_t)raw->channels;
	int is_float = raw->format == AUDIO_PCM_F32 ||
	    raw->format == AUDIO_PCM_F64;
	unsigned char *w;

	*wav = NULL;
	*wav_size = 0;
	if (size == 0)
		return averr_set(err, "%s: no samples", name);
	if (audio_raw_check(data, size, name, err) != 0)
		return -1;
	if (size % block != 0)
		return averr_set(err, "%s: %zu bytes, not a whole number of "
		    "sample frames of %d channel%s of %zu bytes (--raw)", name,
		    size, raw->channels, raw->channels == 1 ? "" : "s", bs);
	if (size / block > AUDIO_MAX_SAMPLES)
		return averr_set(err, "%s: %zu samples, more than the %zu avanim "
		    "reads", name, size / block, AUDIO_MAX_SAMPLES);
	/* a WAV's sizes are 32 bits */
	if (size > UINT32_MAX - HEAD)
		return averr_set(err, "%s: %zu bytes, more than a WAV holds",
		    name, size);
	if ((w = malloc(HEAD + size)) == NULL)
		return averr_set(err, "%s: out of memory", name);
	memcpy(w, "RIFF", 4);
	put_le(w + 4, (uint32_t)(HEAD - 8 + size), 4);
	memcpy(w + 8, "WAVEfmt ", 8);
	put_le(w + 16, 16, 4);
	put_le(w + 20, is_float ? 3 : 1, 2);	/* IEEE float or PCM */
	put_le(w + 22, (uint32_t)raw->channels, 2);
	put_le(w + 24, (uint32_t)raw->rate, 4);
	put_le(w + 28, (uint32_t)(raw->rate * (double)block), 4);
	put_le(w + 32, (uint32_t)block, 2);
	put_le(w + 34, (uint32_t)(8 * bs), 2);
	memcpy(w + 36, "data", 4);
	put_le(w + 40, (uint32_t)size, 4);
	memcpy(w + HEAD, data, size);
	*wav = w;
	*wav_size = HEAD + size;
	return 0;
}

int
audio_load_as(const char *path, const struct audio_raw *raw,
    struct audio_signal *out, struct averr *err)
{
	struct filebuf fb = { 0 };
	unsigned char *wav;
	size_t n;
	int rc;

	if (raw == NULL)
		return audio_load(path, out, err);
	memset(out, 0, sizeof *out);
	if (filebuf_read(&fb, path, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = audio_raw_wav(fb.data, fb.size, raw, path, &wav, &n, err);
	filebuf_free(&fb);
	if (rc != 0)
		return -1;
	rc = audio_decode(wav, n, path, out, err);
	free(wav);
	return rc;
}

int
audio_save_wav(const char *path, const struct audio_signal *s,
    const struct outguard *guard, struct averr *err)
{
	struct outfile f;
	SF_INFO info;
	SNDFILE *sf;
	sf_count_t n;

	memset(&info, 0, sizeof info);
	info.samplerate = (int)s->rate;
	info.channels = 1;
	info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
	if (libload_sndfile(err) != 0 || outfile_open(&f, path, guard,
	    err) != 0)
		return -1;
	/* libsndfile writes the descriptor; nothing goes through f.fp's
	 * buffer, which outfile_commit flushes and closes */
	sf = sf_open_fd(fileno(f.fp), SFM_WRITE, &info, SF_FALSE);
	if (sf == NULL) {
		outfile_abandon(&f);
		return averr_set(err, "%s: cannot write: %s", path,
		    sf_strerror(NULL));
	}
	sf_command(sf, SFC_SET_CLIPPING, NULL, SF_TRUE);
	n = sf_write_double(sf, s->x, (sf_count_t)s->n);
	if (n != (sf_count_t)s->n) {
		averr_set(err, "%s: cannot write: %s", path, sf_strerror(sf));
		sf_close(sf);
		outfile_abandon(&f);
		return -1;
	}
	if (sf_close(sf) != 0) {
		outfile_abandon(&f);
		return averr_set(err, "%s: cannot write", path);
	}
	return outfile_commit(&f, 0, err);
}

void
audio_analysis_free(struct audio_analysis *a)
{
	if (a->fwd != NULL)
		fftw_destroy_plan(a->fwd);
	if (a->inv != NULL)
		fftw_destroy_plan(a->inv);
	free(a->win);
	fftw_free(a->in);
	fftw_free(a->cep);
	fftw_free(a->spec);
	memset(a, 0, sizeof *a);
}

int
audio_analysis_init(struct audio_analysis *a, const struct audio_opts *o,
    double rate, struct averr *err)
{
	memset(a, 0, sizeof *a);
	if (libload_fftw(err) != 0)
		return -1;
	a->hop = rate / o->fps;
	a->ncoeffs = (size_t)o->coeffs;
	a->len = audio_window_length(o, rate);
	a->nbins = a->len / 2 + 1;
	a->win = malloc(a->len * sizeof *a->win);
	a->in = fftw_malloc(a->len * sizeof *a->in);
	a->cep = fftw_malloc(a->len * sizeof *a->cep);
	a->spec = fftw_malloc(a->nbins * sizeof *a->spec);
	if (a->win == NULL || a->in == NULL || a->cep == NULL ||
	    a->spec == NULL) {
		audio_analysis_free(a);
		return averr_set(err, "out of memory for a window of %zu "
		    "samples", a->len);
	}
	/* FFTW_ESTIMATE plans without timing runs: the same plan, and so
	 * the same bits, on every run. */
	a->fwd = fftw_plan_dft_r2c_1d((int)a->len, a->in, a->spec,
	    FFTW_ESTIMATE);
	a->inv = fftw_plan_dft_c2r_1d((int)a->len, a->spec, a->cep,
	    FFTW_ESTIMATE);
	if (a->fwd == NULL || a->inv == NULL) {
		audio_analysis_free(a);
		return averr_set(err, "cannot plan an FFT of %zu samples",
		    a->len);
	}
	for (size_t i = 0; i < a->len; i++) {
		a->win[i] = 0.54 - 0.46 * cos(TWO_PI * (double)i /
		    (double)(a->len - 1));
		a->wsum2 += a->win[i] * a->win[i];
	}
	return 0;
}

long long
audio_analysis_start(const struct audio_analysis *a, size_t t)
{
	return llround(((double)t + 0.5) * a->hop) - (long long)(a->len / 2);
}

void
audio_analysis_frame(struct audio_analysis *a, const double *x,
    size_t first, size_t n, size_t t, double *cep, double *energy)
{
	long long start = audio_analysis_start(a, t);
	double sum2 = 0;

	for (size_t i = 0; i < a->len; i++) {
		long long k = start + (long long)i;

		a->in[i] = k >= (long long)first && (size_t)k < n ?
		    x[(size_t)k - first] * a->win[i] : 0;
		sum2 += a->in[i] * a->in[i];
	}
	if (energy != NULL)
		*energy = sum2 > 1e-20 * a->wsum2 ?
		    10 * log10(sum2 / a->wsum2) : -200;
	fftw_execute(a->fwd);
	for (size_t k = 0; k < a->nbins; k++) {
		double mag = hypot(a->spec[k][0], a->spec[k][1]);

		a->spec[k][0] = log(mag > AUDIO_LOG_FLOOR ? mag :
		    AUDIO_LOG_FLOOR);
		a->spec[k][1] = 0;
	}
	/* The c2r transform of the half spectrum is the unscaled inverse
	 * DFT of the whole (even) log spectrum. */
	fftw_execute(a->inv);
	for (size_t c = 0; c < a->ncoeffs; c++)
		cep[c] = a->cep[c] / (double)a->len;
}

/* Frames between two questions to a stop callback. */
#define STOP_EVERY 4096
#define STOPPED_MSG "stopped by a signal while its features were made; " \
	"nothing was stored"

/* Whether stop (may be NULL) says to give up, done of total made. */
static int
stop_asked(const struct audio_stop *stop, double done, double total)
{
	return stop != NULL && stop->fn != NULL &&
	    stop->fn(stop->ctx, done, total, "features") != 0;
}

static int resample_until(const struct audio_signal *s, double rate,
    const struct audio_stop *stop, struct audio_signal *out,
    struct averr *err);

/* frames frames of the cepstra of x (n samples at rate Hz); stop, when
 * not NULL, is asked now and then whether to give up. */
static int
cepstra_frames(const double *x, size_t n, double rate, size_t frames,
    const struct audio_opts *o, const struct audio_stop *stop,
    struct matrix *out, double *energy, struct averr *err)
{
	struct audio_analysis a;

	if (frames == 0)
		return averr_set(err, "no samples");
	if (matrix_init(out, frames, (size_t)o->coeffs, err) != 0)
		return -1;
	if (audio_analysis_init(&a, o, rate, err) != 0) {
		matrix_free(out);
		return -1;
	}
	for (size_t t = 0; t < frames; t++) {
		/* an hour is some 100,000 frames and a few seconds' work:
		 * a stop is asked for every few hundred milliseconds */
		if (t % STOP_EVERY == 0 && stop_asked(stop, (double)t,
		    (double)frames)) {
			audio_analysis_free(&a);
			matrix_free(out);
			return averr_set(err, STOPPED_MSG);
		}
		audio_analysis_frame(&a, x, 0, n, t, &MATRIX_AT(out, t, 0),
		    energy != NULL ? &energy[t] : NULL);
	}
	audio_analysis_free(&a);
	return 0;
}

int
audio_cepstra(const struct audio_signal *s, const struct audio_opts *o,
    struct matrix *out, struct averr *err)
{
	struct audio_opts own = *o;

	memset(out, 0, sizeof *out);
	own.rate = 0;
	if (audio_opts_check(&own, s->rate, "signal", err) != 0)
		return -1;
	return cepstra_frames(s->x, s->n, s->rate, audio_frame_count(s->n,
	    s->rate, o->fps), &own, NULL, out, NULL, err);
}

/* Input samples handed to the resampler at a time: soxr's buffers then
 * stay the size of a block, where one call on a whole recording grows
 * them by reallocation to the recording's length (quadratic under a
 * memory checker, an hour taking many minutes). */
#define RESAMPLE_BLOCK 65536

int
audio_resample(const struct audio_signal *s, double rate,
    struct audio_signal *out, struct averr *err)
{
	return resample_until(s, rate, NULL, out, err);
}

/* audio_resample, asking stop (may be NULL) between blocks. */
static int
resample_until(const struct audio_signal *s, double rate,
    const struct audio_stop *stop, struct audio_signal *out,
    struct averr *err)
{
	soxr_io_spec_t io;
	soxr_quality_spec_t q;
	soxr_runtime_spec_t rt;
	soxr_t rs;
	size_t want = (size_t)llround((double)s->n * rate / s->rate);
	size_t used = 0, made = 0;
	soxr_error_t e = NULL;

	memset(out, 0, sizeof *out);
	if (want == 0)
		want = 1;
	out->x = calloc(want, sizeof *out->x);
	if (out->x == NULL)
		return averr_set(err, "out of memory for %zu samples", want);
	out->rate = rate;
	out->n = want;
	if (s->rate == rate) {
		memcpy(out->x, s->x, (s->n < want ? s->n : want) *
		    sizeof *s->x);
		return 0;
	}
	if (libload_soxr(err) != 0) {
		audio_signal_free(out);
		return -1;
	}
	io = soxr_io_spec(SOXR_FLOAT64_I, SOXR_FLOAT64_I);
	q = soxr_quality_spec(SOXR_VHQ, 0);
	/* One thread, so that the result never depends on the machine. */
	rt = soxr_runtime_spec(1);
	rs = soxr_create(s->rate, rate, 1, &e, &io, &q, &rt);
	/* Blocks in, then no input (the flush) until the last sample is out
	 * or the resampler has no more; the rest stays zero, as the
	 * one-shot call left it. */
	while (e == NULL && made < want) {
		size_t n = s->n - used < RESAMPLE_BLOCK ? s->n - used :
		    RESAMPLE_BLOCK, in_done = 0, out_done = 0;

		if (stop_asked(stop, (double)used, (double)s->n)) {
			soxr_delete(rs);
			audio_signal_free(out);
			return averr_set(err, STOPPED_MSG);
		}

		e = soxr_process(rs, used < s->n ? s->x + used : NULL, n,
		    &in_done, out->x + made, want - made, &out_done);
		used += in_done;
		made += out_done;
		if (used >= s->n && out_done == 0)
			break;
	}
	if (rs != NULL)
		soxr_delete(rs);
	if (e != NULL) {
		audio_signal_free(out);
		return averr_set(err, "cannot resample %g Hz to %g Hz: %s",
		    s->rate, rate, soxr_strerror(e));
	}
	return 0;
}

/* Subtract from each column its mean over the rows whose energy is
 * above floor (over every row when none is). */
static void
subtract_means(struct matrix *m, const double *energy, double floor)
{
	size_t n = 0;

	for (size_t t = 0; t < m->rows; t++)
		n += energy[t] > floor;
	for (size_t c = 0; c < m->cols; c++) {
		double sum = 0, mean;

		for (size_t t = 0; t < m->rows; t++)
			if (n == 0 || energy[t] > floor)
				sum += MATRIX_AT(m, t, c);
		mean = sum / (double)(n > 0 ? n : m->rows);
		for (size_t t = 0; t < m->rows; t++)
			MATRIX_AT(m, t, c) -= mean;
	}
}

void
audio_cmn_init(struct audio_cmn *c, const struct audio_opts *o)
{
	memset(c, 0, sizeof *c);
	c->coeffs = (size_t)o->coeffs;
	c->decay = exp(-1 / (o->fps * o->cmn_tau));
	c->floor = o->floor;
}

void
audio_cmn_frame(struct audio_cmn *c, double *cep, double energy)
{
	int speech = energy > c->floor;

	c->all_w = c->decay * c->all_w + 1;
	if (speech)
		c->speech_w = c->decay * c->speech_w + 1;
	else
		c->speech_w *= c->decay;
	for (size_t k = 0; k < c->coeffs; k++) {
		c->all[k] = c->decay * c->all[k] + cep[k];
		c->speech[k] = c->decay * c->speech[k] + (speech ? cep[k] : 0);
	}
	/* Once a frame was above the floor the mean is over such frames
	 * alone; its weight decays but never reaches 0. */
	for (size_t k = 0; k < c->coeffs; k++)
		cep[k] -= c->speech_w > 0 ? c->speech[k] / c->speech_w :
		    c->all[k] / c->all_w;
}

/* Causal normalisation of the frames of m in order. */
static void
subtract_running_means(struct matrix *m, const double *energy,
    const struct audio_opts *o)
{
	struct audio_cmn c;

	audio_cmn_init(&c, o);
	for (size_t t = 0; t < m->rows; t++)
		audio_cmn_frame(&c, &MATRIX_AT(m, t, 0), energy[t]);
}

static int
analyse_until(const struct audio_signal *s, const struct audio_opts *o,
    const struct audio_stop *stop, struct matrix *ceps,
    struct matrix *energy, struct averr *err)
{
	struct audio_signal at = { 0, 0, NULL };
	const struct audio_signal *x = s;
	struct matrix own = { 0, 0, NULL };
	size_t frames;
	int rc;

	memset(ceps, 0, sizeof *ceps);
	if (energy == NULL)
		energy = &own;
	memset(energy, 0, sizeof *energy);
	if (audio_opts_check(o, s->rate, "signal", err) != 0)
		return -1;
	frames = audio_frame_count(s->n, s->rate, o->fps);
	if (frames == 0)
		return averr_set(err, "no samples");
	if (o->rate > 0 && o->rate != s->rate) {
		if (resample_until(s, o->rate, stop, &at, err) != 0)
			return -1;
		x = &at;
	}
	if (matrix_init(energy, frames, 1, err) != 0) {
		audio_signal_free(&at);
		return -1;
	}
	rc = cepstra_frames(x->x, x->n, x->rate, frames, o, stop, ceps,
	    energy->data, err);
	audio_signal_free(&at);
	if (rc == 0 && o->cmn == FRONTEND_CMN_RECORDING)
		subtract_means(ceps, energy->data, o->floor);
	if (rc == 0 && o->cmn == FRONTEND_CMN_CAUSAL)
		subtract_running_means(ceps, energy->data, o);
	if (rc != 0 || energy == &own)
		matrix_free(energy);
	return rc;
}

int
audio_analyse(const struct audio_signal *s, const struct audio_opts *o,
    struct matrix *ceps, struct matrix *energy, struct averr *err)
{
	return analyse_until(s, o, NULL, ceps, energy, err);
}

int
audio_stack_context(const struct matrix *ceps, int context,
    struct matrix *out, struct averr *err)
{
	size_t nc = ceps->cols, width = (size_t)(2 * context + 1);

	if (matrix_init(out, ceps->rows, nc * width, err) != 0)
		return -1;
	for (size_t t = 0; t < ceps->rows; t++) {
		for (size_t j = 0; j < width; j++) {
			long long src = (long long)t - context + (long long)j;

			if (src < 0)
				src = 0;
			if ((size_t)src >= ceps->rows)
				src = (long long)ceps->rows - 1;
			memcpy(&MATRIX_AT(out, t, j * nc),
			    &MATRIX_AT(ceps, src, 0), nc * sizeof(double));
		}
	}
	return 0;
}

int
audio_features(const struct audio_signal *s, const struct audio_opts *o,
    struct matrix *out, struct averr *err)
{
	struct matrix ceps;
	int rc;

	if (audio_analyse(s, o, &ceps, NULL, err) != 0)
		return -1;
	rc = audio_stack_context(&ceps, o->context, out, err);
	matrix_free(&ceps);
	return rc;
}

int
audio_features_concat(const struct audio_signal *s, size_t n,
    const struct audio_opts *o, struct matrix *out, size_t *counts,
    struct matrix *energy, struct averr *err)
{
	return audio_features_until(s, n, o, NULL, out, counts, energy, err);
}

int
audio_features_until(const struct audio_signal *s, size_t n,
    const struct audio_opts *o, const struct audio_stop *stop,
    struct matrix *out, size_t *counts, struct matrix *energy,
    struct averr *err)
{
	size_t rows = 0, at = 0, dims = audio_feature_dims(o);

	memset(out, 0, sizeof *out);
	if (energy != NULL)
		memset(energy, 0, sizeof *energy);
	for (size_t k = 0; k < n; k++) {
		if (audio_opts_check(o, s[k].rate, "signal", err) != 0)
			return -1;
		rows += audio_frame_count(s[k].n, s[k].rate, o->fps);
	}
	if (rows == 0)
		return averr_set(err, "no samples");
	if (matrix_init(out, rows, dims, err) != 0)
		return -1;
	if (energy != NULL && matrix_init(energy, rows, 1, err) != 0) {
		matrix_free(out);
		return -1;
	}
	for (size_t k = 0; k < n; k++) {
		struct matrix c, e, f;

		if (analyse_until(&s[k], o, stop, &c, &e, err) != 0)
			goto fail;
		if (audio_stack_context(&c, o->context, &f, err) != 0) {
			matrix_free(&c);
			matrix_free(&e);
			goto fail;
		}
		memcpy(&MATRIX_AT(out, at, 0), f.data,
		    f.rows * dims * sizeof(double));
		if (energy != NULL)
			memcpy(&energy->data[at], e.data,
			    e.rows * sizeof(double));
		at += f.rows;
		if (counts != NULL)
			counts[k] = f.rows;
		matrix_free(&c);
		matrix_free(&e);
		matrix_free(&f);
	}
	return 0;
fail:
	matrix_free(out);
	if (energy != NULL)
		matrix_free(energy);
	return -1;
}

/* Otsu's threshold on the values v[0..n-1] (n > 0, lo < hi). */
static double
otsu_threshold(const double *v, size_t n, double lo, double hi)
{
	enum { BINS = 256 };
	double hist[BINS] = { 0 };
	double total = 0, sum_all = 0, sum0 = 0, w0 = 0, best = -1;
	double width = (hi - lo) / BINS, t = lo;

	for (size_t i = 0; i < n; i++) {
		int b = (int)((v[i] - lo) / width);

		hist[b < 0 ? 0 : b >= BINS ? BINS - 1 : b] += 1;
	}
	for (int b = 0; b < BINS; b++) {
		total += hist[b];
		sum_all += hist[b] * (b + 0.5);
	}
	for (int b = 0; b < BINS - 1; b++) {
		double w1, m0, m1, between;

		w0 += hist[b];
		sum0 += hist[b] * (b + 0.5);
		w1 = total - w0;
		if (w0 == 0 || w1 == 0)
			continue;
		m0 = sum0 / w0;
		m1 = (sum_all - sum0) / w1;
		between = w0 * w1 * (m0 - m1) * (m0 - m1);
		if (between > best) {
			best = between;
			t = lo + (b + 1) * width;
		}
	}
	return t;
}

int
audio_silence_estimate(const struct matrix *f, double out[2],
    struct averr *err)
{
	double lo, hi, otsu, *v;
	size_t m = 0;

	if (f->rows == 0 || f->cols < 2)
		return averr_set(err, "a silence model needs frames of at least "
		    "2 values");
	v = malloc(f->rows * sizeof *v);
	if (v == NULL)
		return averr_set(err, "out of memory");
	lo = hi = MATRIX_AT(f, 0, 0);
	for (size_t t = 0; t < f->rows; t++) {
		v[t] = MATRIX_AT(f, t, 0);
		lo = v[t] < lo ? v[t] : lo;
		hi = v[t] > hi ? v[t] : hi;
	}
	if (hi - lo <= 1e-9 * (fabs(hi) > 1 ? fabs(hi) : 1)) {
		out[0] = hi;
		out[1] = MATRIX_AT(f, 0, 1);
		free(v);
		return 0;
	}
	/* Otsu splits silence from speech; the threshold then sits a
	 * quarter of the way from the silent group's median to the speech
	 * group's, close to the silence, which is narrow, so that the quiet
	 * edges of speech count as speech. */
	otsu = otsu_threshold(v, f->rows, lo, hi);
	qsort(v, f->rows, sizeof *v, vec_cmp_double);
	while (m < f->rows && v[m] < otsu)
		m++;
	if (m == 0 || m == f->rows) {
		out[0] = otsu;
	} else {
		double low = v[m / 2], high = v[m + (f->rows - m) / 2];

		out[0] = low + 0.25 * (high - low);
	}
	m = 0;
	for (size_t t = 0; t < f->rows; t++)
		if (MATRIX_AT(f, t, 0) > out[0])
			v[m++] = MATRIX_AT(f, t, 1);
	qsort(v, m, sizeof *v, vec_cmp_double);
	/* Just under the 1st percentile, so that frame itself is speech. */
	out[1] = m > 0 ? v[(size_t)(0.01 * (double)(m - 1))] : 0;
	out[1] -= 1e-9 * (fabs(out[1]) > 1 ? fabs(out[1]) : 1);
	free(v);
	return 0;
}
