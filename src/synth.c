/* synth.c: speech synthesis with libespeak-ng, with the phonemes it reports. */
#include "config.h"

#include "synth.h"

#include <stdlib.h>
#include <string.h>

#include <espeak-ng/speak_lib.h>

static int synth_started;
static double synth_rate;

/* What the callback collects for one synth_speak call. */
struct collect {
	struct synth_speech *out;
	size_t cap, phcap;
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
		if (e->type != espeakEVENT_PHONEME)
			continue;
		if (c->out->nph == c->phcap) {
			size_t ncap = c->phcap ? c->phcap * 2 : 32;
			struct synth_phoneme *p = realloc(c->out->ph,
			    ncap * sizeof *p);

			if (p == NULL) {
				c->failed = 1;
				continue;
			}
			c->out->ph = p;
			c->phcap = ncap;
		}
		struct synth_phoneme *p = &c->out->ph[c->out->nph++];

		memset(p->name, 0, sizeof p->name);
		memcpy(p->name, e->id.string, sizeof e->id.string <
		    sizeof p->name ? sizeof e->id.string : sizeof p->name - 1);
		p->name[sizeof p->name - 1] = '\0';
		/* audio_position is in ms from the start of the text. */
		p->start = (size_t)((double)e->audio_position * synth_rate /
		    1000.0 + 0.5);
	}
	if (c->failed || wav == NULL || n <= 0)
		return 0;
	if (c->out->n + (size_t)n > c->cap) {
		size_t ncap = c->cap ? c->cap * 2 : 65536;
		double *x;

		while (ncap < c->out->n + (size_t)n)
			ncap *= 2;
		x = realloc(c->out->x, ncap * sizeof *x);
		if (x == NULL) {
			c->failed = 1;
			return 0;
		}
		c->out->x = x;
		c->cap = ncap;
	}
	for (int i = 0; i < n; i++)
		c->out->x[c->out->n++] = wav[i] / 32768.0;
	return 0;
}

int
synth_open(double *rate, struct averr *err)
{
	int r;

	if (!synth_started) {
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

void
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
	memset(s, 0, sizeof *s);
}

int
synth_speak(const struct synth_voice *voice, const char *text,
    struct synth_speech *out, struct averr *err)
{
	struct collect c;

	memset(out, 0, sizeof *out);
	if (!synth_started)
		return averr_set(err, "the speech synthesizer is not started");
	if (espeak_SetVoiceByName(voice->name) != EE_OK)
		return averr_set(err, "eSpeak NG has no voice '%s'",
		    voice->name);
	espeak_SetParameter(espeakRATE, voice->rate_wpm, 0);
	espeak_SetParameter(espeakPITCH, voice->pitch, 0);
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
	return 0;
}
