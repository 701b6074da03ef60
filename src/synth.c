/* synth.c: speech synthesis with libespeak-ng, with the phonemes it reports. */
#include "config.h"

#include "synth.h"
#include "libload.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <espeak-ng/speak_lib.h>

#include "vec.h"
#include "fileio.h"

/* The most a child may send for one text: samples (128 Mi, 101 minutes
 * at eSpeak NG's 22050 Hz: the transcript of the longest sound file
 * import reads, said at 175 words a minute) and phonemes. */
#define SYNTH_MAX_SAMPLES ((uint64_t)128 * 1024 * 1024)
#define SYNTH_MAX_PHONEMES ((uint64_t)1024 * 1024)

static int synth_started;
static double synth_rate;

/* What the callback collects for one synth_speak call. */
struct collect {
	struct synth_speech *out;
	size_t cap, phcap, wcap;
	int failed;
};

/* The call being collected: eSpeak's synchronous mode calls back on the
 * caller's thread before espeak_Synchronize returns. */
static struct collect *synth_current;

static int
collect_samples(short *wav, int n, espeak_EVENT *ev)
{
	struct collect *c = synth_current;

	if (c == NULL || c->failed)
		return 0;
	for (espeak_EVENT *e = ev; e != NULL && e->type !=
	    espeakEVENT_LIST_TERMINATED; e++) {
		if (e->type == espeakEVENT_WORD) {
			struct synth_word *w;

			if (VEC_GROW_FROM(c->out->words, c->out->nwords + 1,
			    c->wcap, 16) != 0) {
				c->failed = 1;
				continue;
			}
			w = &c->out->words[c->out->nwords++];
			w->text_pos = e->text_position > 0 ?
			    (size_t)e->text_position : 0;
			w->length = e->length > 0 ? (size_t)e->length : 0;
			w->start = (size_t)((double)e->audio_position *
			    synth_rate / 1000.0 + 0.5);
			continue;
		}
		/* "(en)": eSpeak NG says what follows in another language,
		 * a switch and no sound. */
		if (e->type != espeakEVENT_PHONEME)
			continue;
		if (e->id.string[0] == '(') {
			if (c->out->switches++ == 0) {
				char *l = c->out->switch_lang;
				size_t len = 0;

				while (len + 2 < sizeof e->id.string &&
				    e->id.string[len + 1] != '\0' &&
				    e->id.string[len + 1] != ')')
					len++;
				memcpy(l, e->id.string + 1, len);
				l[len] = '\0';
			}
			continue;
		}
		if (c->out->switches == 0 && e->id.string[0] != '_')
			c->out->switch_sounds++;
		if (VEC_GROW_FROM(c->out->ph, c->out->nph + 1, c->phcap,
		    32) != 0) {
			c->failed = 1;
			continue;
		}
		struct synth_phoneme *p = &c->out->ph[c->out->nph++];

		/* The name ends at its NUL or after 8 bytes; what follows the
		 * NUL in eSpeak's buffer is not set. */
		memset(p->name, 0, sizeof p->name);
		memcpy(p->name, e->id.string, strnlen(e->id.string,
		    sizeof e->id.string < sizeof p->name ?
		    sizeof e->id.string : sizeof p->name - 1));
		/* audio_position is in ms from the start of the text. */
		p->start = (size_t)((double)e->audio_position * synth_rate /
		    1000.0 + 0.5);
	}
	if (c->failed || wav == NULL || n <= 0)
		return 0;
	if (VEC_GROW_FROM(c->out->x, c->out->n + (size_t)n, c->cap,
	    65536) != 0) {
		c->failed = 1;
		return 0;
	}
	for (int i = 0; i < n; i++)
		c->out->x[c->out->n++] = wav[i] / 32768.0;
	return 0;
}

static int
synth_open(double *rate, struct averr *err)
{
	int r;

	if (!synth_started) {
		if (libload_espeak(err) != 0)
			return -1;
		r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, NULL,
		    espeakINITIALIZE_PHONEME_EVENTS |
		    espeakINITIALIZE_DONT_EXIT);
		if (r <= 0)
			return averr_set(err, "the speech synthesizer (eSpeak "
			    "NG) cannot start: is espeak-ng-data installed?");
		espeak_SetSynthCallback(collect_samples);
		synth_rate = r;
		synth_started = 1;
	}
	*rate = synth_rate;
	return 0;
}

static void
synth_close(void)
{
	if (synth_started)
		espeak_Terminate();
	synth_started = 0;
}

void
synth_speech_free(struct synth_speech *s)
{
	free(s->x);
	free(s->ph);
	free(s->words);
	memset(s, 0, sizeof *s);
}

/* Whether a, up to its NUL or a '+', is b, case aside. */
static int
same_code(const char *a, size_t n, const char *b)
{
	return strlen(b) == n && strncasecmp(a, b, n) == 0;
}

/* Select the voice that speaks language code (its n bytes) with the
 * variant plus ("+f3", or NULL). */
static int
set_language(const char *code, size_t n, const char *plus)
{
	const espeak_VOICE **v = espeak_ListVoices(NULL);
	char buf[160];

	for (size_t k = 0; v != NULL && v[k] != NULL; k++) {
		/* languages: pairs of a priority byte and a string, to an
		 * empty string */
		for (const char *l = v[k]->languages; l != NULL &&
		    l[0] != '\0' && l[1] != '\0'; l += strlen(l + 1) + 2) {
			if (!same_code(code, n, l + 1))
				continue;
			if (snprintf(buf, sizeof buf, "%s%s", v[k]->identifier,
			    plus != NULL ? plus : "") >= (int)sizeof buf)
				return -1;
			return espeak_SetVoiceByName(buf) == EE_OK ? 0 : -1;
		}
	}
	return -1;
}

/*
 * Select voice name ("de", "de+f3", "German", "gmw/de"): a voice's name
 * or file, or else a language one of the voices speaks ("fr-fr",
 * "en-gb", as 'espeak-ng --voices' lists them, which eSpeak NG's
 * espeak_SetVoiceByName does not take), or else the language without
 * its region ("es-ES" is "es", "ja-JP" "ja"), with the variant kept.
 */
static int
set_voice(const char *name)
{
	const char *plus = strchr(name, '+');
	size_t n = plus != NULL ? (size_t)(plus - name) : strlen(name);
	const char *dash = memchr(name, '-', n);

	if (espeak_SetVoiceByName(name) == EE_OK)
		return 0;
	if (set_language(name, n, plus) == 0)
		return 0;
	return dash != NULL && dash > name ? set_language(name,
	    (size_t)(dash - name), plus) : -1;
}

static int
synth_speak(const struct synth_voice *voice, const char *text,
    struct synth_speech *out, struct averr *err)
{
	struct collect c;

	memset(out, 0, sizeof *out);
	if (!synth_started)
		return averr_set(err, "the speech synthesizer is not started");
	if (set_voice(voice->name) != 0)
		return averr_set(err, "eSpeak NG has no voice '%s' "
		    "('espeak-ng --voices' lists them)", voice->name);
	espeak_SetParameter(espeakRATE, voice->rate_wpm, 0);
	espeak_SetParameter(espeakPITCH, voice->pitch, 0);
	/* Every line ends a clause, as a line shorter than this does:
	 * eSpeak NG pauses at the end of a line as at a point. */
	espeak_SetParameter(espeakLINELENGTH, INT_MAX, 0);
	memset(&c, 0, sizeof c);
	c.out = out;
	out->rate = synth_rate;
	synth_current = &c;
	if (espeak_Synth(text, strlen(text) + 1, 0, POS_CHARACTER, 0,
	    espeakCHARS_UTF8, NULL, NULL) != EE_OK ||
	    espeak_Synchronize() != EE_OK) {
		synth_current = NULL;
		synth_speech_free(out);
		return averr_set(err, "eSpeak NG failed to speak '%s'", text);
	}
	synth_current = NULL;
	if (c.failed) {
		synth_speech_free(out);
		return averr_set(err, "out of memory for synthesized speech");
	}
	/* Phoneme times past the end of the samples are clamped to it. */
	for (size_t k = 0; k < out->nph; k++)
		if (out->ph[k].start > out->n)
			out->ph[k].start = out->n;
	for (size_t k = 0; k < out->nwords; k++)
		if (out->words[k].start > out->n)
			out->words[k].start = out->n;
	return 0;
}

/* --- the child that speaks, and the pipe back -------------------------- */

/* In the child: speak every request and send each result as a status
 * (0, or -1 followed by a message length and text), the rate, the sample
 * and phoneme counts, the samples and the phonemes. */
static int
child_speak(int fd, const struct synth_request *req, size_t n)
{
	struct averr err;
	double rate;

	/* eSpeak NG 1.51 draws its noise sources from rand(): start it where
	 * a fresh process does, whatever the parent did before the fork. */
	srand(1);
	for (size_t k = 0; k < n; k++) {
		struct synth_speech sp;
		int32_t status = 0;
		uint64_t head[5];

		if ((k == 0 && synth_open(&rate, &err) != 0) ||
		    synth_speak(&req[k].voice, req[k].text, &sp, &err) != 0) {
			uint32_t len = (uint32_t)strlen(err.msg);

			status = -1;
			fd_write_all(fd, &status, sizeof status);
			fd_write_all(fd, &len, sizeof len);
			fd_write_all(fd, err.msg, len);
			return -1;
		}
		head[0] = sp.n;
		head[1] = sp.nph;
		head[2] = sp.nwords;
		head[3] = sp.switches;
		head[4] = sp.switch_sounds;
		if (fd_write_all(fd, &status, sizeof status) != 0 ||
		    fd_write_all(fd, &rate, sizeof rate) != 0 ||
		    fd_write_all(fd, head, sizeof head) != 0 ||
		    fd_write_all(fd, sp.switch_lang,
		    sizeof sp.switch_lang) != 0 ||
		    fd_write_all(fd, sp.x, sp.n * sizeof *sp.x) != 0 ||
		    fd_write_all(fd, sp.ph, sp.nph * sizeof *sp.ph) != 0 ||
		    fd_write_all(fd, sp.words, sp.nwords *
		    sizeof *sp.words) != 0) {
			synth_speech_free(&sp);
			return -1;
		}
		synth_speech_free(&sp);
	}
	synth_close();
	return 0;
}

/* In the parent: read one result. */
static int
read_result(int fd, struct synth_speech *out, struct averr *err)
{
	int32_t status;
	uint64_t head[5];

	memset(out, 0, sizeof *out);
	if (fd_read_all(fd, &status, sizeof status) != 0)
		return averr_set(err, "the speech synthesizer stopped");
	if (status != 0) {
		uint32_t len;
		char msg[AVERR_MAX];

		if (fd_read_all(fd, &len, sizeof len) != 0 || len >= sizeof msg ||
		    fd_read_all(fd, msg, len) != 0)
			return averr_set(err, "the speech synthesizer failed");
		msg[len] = '\0';
		return averr_set(err, "%s", msg);
	}
	if (fd_read_all(fd, &out->rate, sizeof out->rate) != 0 ||
	    fd_read_all(fd, head, sizeof head) != 0 ||
	    fd_read_all(fd, out->switch_lang, sizeof out->switch_lang) != 0)
		return averr_set(err, "the speech synthesizer stopped");
	if (head[0] > SYNTH_MAX_SAMPLES && out->rate > 0)
		return averr_set(err, "the text is too long to speak: eSpeak NG "
		    "says it in more than %.0f minutes", (double)
		    SYNTH_MAX_SAMPLES / out->rate / 60);
	if (head[0] > SYNTH_MAX_SAMPLES || head[1] > SYNTH_MAX_PHONEMES ||
	    head[2] > SYNTH_MAX_PHONEMES)
		return averr_set(err, "the speech synthesizer sent too much");
	out->n = (size_t)head[0];
	out->nph = (size_t)head[1];
	out->nwords = (size_t)head[2];
	out->switches = (size_t)head[3];
	out->switch_sounds = (size_t)head[4];
	out->switch_lang[sizeof out->switch_lang - 1] = '\0';
	out->x = malloc((out->n ? out->n : 1) * sizeof *out->x);
	out->ph = malloc((out->nph ? out->nph : 1) * sizeof *out->ph);
	out->words = malloc((out->nwords ? out->nwords : 1) *
	    sizeof *out->words);
	if (out->x == NULL || out->ph == NULL || out->words == NULL) {
		synth_speech_free(out);
		return averr_set(err, "out of memory for synthesized speech");
	}
	if (fd_read_all(fd, out->x, out->n * sizeof *out->x) != 0 ||
	    fd_read_all(fd, out->ph, out->nph * sizeof *out->ph) != 0 ||
	    fd_read_all(fd, out->words, out->nwords *
	    sizeof *out->words) != 0) {
		synth_speech_free(out);
		return averr_set(err, "the speech synthesizer stopped");
	}
	return 0;
}

int
synth_batch(const struct synth_request *req, size_t n,
    struct synth_speech *out, struct averr *err)
{
	int fd[2], status, rc = 0;
	size_t got = 0;
	pid_t pid;

	for (size_t k = 0; k < n; k++)
		memset(&out[k], 0, sizeof out[k]);
	if (n == 0)
		return 0;
	if (pipe(fd) != 0)
		return averr_set(err, "cannot start the speech synthesizer: %s",
		    strerror(errno));
	fflush(NULL);
	pid = fork();
	if (pid < 0) {
		close(fd[0]);
		close(fd[1]);
		return averr_set(err, "cannot start the speech synthesizer: %s",
		    strerror(errno));
	}
	if (pid == 0) {
		close(fd[0]);
		_exit(child_speak(fd[1], req, n) == 0 ? 0 : 1);
	}
	close(fd[1]);
	for (got = 0; got < n; got++)
		if ((rc = read_result(fd[0], &out[got], err)) != 0)
			break;
	if (rc != 0)
		kill(pid, SIGKILL);	/* it may be blocked writing */
	close(fd[0]);
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	if (rc == 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
		rc = averr_set(err, "the speech synthesizer failed");
	if (rc != 0)
		for (size_t k = 0; k < n; k++)
			synth_speech_free(&out[k]);
	return rc;
}
