/* cmd-live.c: avanim live --model RUN: the mouth while someone speaks. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "live.h"
#include "livein.h"

static int cmd_live_exec(struct cmd_ctx *, int, char **);

enum {
	OPT_INPUT = OPTDEF_LONG_ONLY, OPT_RAW, OPT_PACE, OPT_MODEL, OPT_OUT,
	OPT_FACE, OPT_RECORD, OPT_MAX_LATENCY, OPT_SECONDS
};

static const struct optdef live_options[] = {
	{ "input", OPT_INPUT, "SOURCE", "- (a WAV stream or, with --raw, raw "
	    "PCM on standard input), FILE (with --pace) or alsa[:DEVICE] "
	    "(default alsa:default)" },
	{ "raw", OPT_RAW, "RATE,FORMAT,CHANNELS", "standard input is raw PCM, "
	    "little-endian: FORMAT u8, s16, s24, s32, f32 or f64" },
	{ "pace", OPT_PACE, NULL, "feed FILE at the pace it would be spoken" },
	{ "model", OPT_MODEL, "RUN", "the run to apply, trained for live use "
	    "(required)" },
	{ "out", OPT_OUT, "KIND", "json (a line per video frame), y4m (raw "
	    "video), term (the mouth in the terminal) or none (default term "
	    "when standard output is a terminal, else json)" },
	{ "face", OPT_FACE, "FACE", "the face y4m and term draw (default the "
	    "drawn mouth)" },
	{ "record", OPT_RECORD, "NAME", "keep the take in the store as the set "
	    "NAME, its sound and live track" },
	{ "max-latency", OPT_MAX_LATENCY, "MS", "refuse a run whose lookahead, "
	    "window and computation pass this (default 100)" },
	{ "seconds", OPT_SECONDS, "S", "stop after S seconds of sound "
	    "(default: when it ends)" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_live_entry = {
	.name = "live",
	.usage = "--model RUN [--input -|FILE|alsa[:DEVICE]] "
	    "[--raw RATE,FORMAT,CHANNELS] [--pace] [--out json|y4m|term|none] "
	    "[--face FACE] [--record NAME] [--max-latency MS] [--seconds S]",
	.summary = "Animate the mouth while someone speaks: from a microphone, "
	    "a stream or a file at its pace, to JSON lines, Y4M video or the "
	    "terminal.",
	.options = live_options,
	.exec = cmd_live_exec,
};

/* --input: "-", "alsa" or "alsa:DEVICE", else a file. */
static void
parse_input(const char *arg, struct live_opts *o)
{
	if (strcmp(arg, "-") == 0) {
		o->source = LIVE_STDIN;
	} else if (strcmp(arg, "alsa") == 0) {
		o->source = LIVE_ALSA;
		o->device = NULL;
	} else if (strncmp(arg, "alsa:", 5) == 0) {
		o->source = LIVE_ALSA;
		o->device = arg + 5;
	} else {
		o->source = LIVE_FILE;
		o->file = arg;
	}
}

static int
parse_out(const char *arg, struct live_opts *o)
{
	static const char *const words[] = { "json", "y4m", "term", "none" };

	for (int k = 0; k < 4; k++)
		if (strcmp(arg, words[k]) == 0) {
			o->out = (enum live_out)k;
			return 0;
		}
	return -1;
}

/* Options into o; CMD_OK or the usage status. */
static int
parse(struct cmd_parse *p, struct live_opts *o, struct livein_raw *raw,
    int *pace)
{
	const struct cmd_entry *cmd = &cmd_live_entry;
	struct averr err;
	int c, have_out = 0;

	while ((c = cmd_getopt(p)) != -1) {
		switch (c) {
		case OPT_INPUT:
			parse_input(p->arg, o);
			break;
		case OPT_RAW:
			if (livein_raw_parse(p->arg, raw, &err) != 0)
				return cmd_usage(cmd, err.msg);
			o->raw = raw;
			break;
		case OPT_PACE:
			*pace = 1;
			break;
		case OPT_MODEL:
			o->run = p->arg;
			break;
		case OPT_OUT:
			if (parse_out(p->arg, o) != 0)
				return cmd_usage(cmd, "--out is json, y4m, term "
				    "or none");
			have_out = 1;
			break;
		case OPT_FACE:
			o->face = p->arg;
			break;
		case OPT_RECORD:
			o->record = p->arg;
			break;
		case OPT_MAX_LATENCY:
			if (cmd_parse_double(cmd, "--max-latency", p->arg,
			    &o->max_latency_ms) != 0)
				return CMD_USAGE;
			break;
		case OPT_SECONDS:
			if (cmd_parse_double(cmd, "--seconds", p->arg,
			    &o->seconds) != 0)
				return CMD_USAGE;
			break;
		default:
			return CMD_USAGE;
		}
	}
	if (p->nargs != 0)
		return cmd_usage(cmd, "live takes no operands");
	if (o->run == NULL)
		return cmd_usage(cmd, "--model RUN is required");
	if (o->source == LIVE_FILE && !*pace)
		return cmd_usage(cmd, "a file is fed with --pace (for a stream "
		    "on standard input give --input -)");
	if (*pace && o->source != LIVE_FILE)
		return cmd_usage(cmd, "--pace is for --input FILE");
	if (o->raw != NULL && o->source != LIVE_STDIN)
		return cmd_usage(cmd, "--raw is for --input -");
	if (!(o->max_latency_ms > 0) || o->seconds < 0)
		return cmd_usage(cmd, "--max-latency must be above 0 and "
		    "--seconds at least 0");
	if (!have_out)
		o->out = isatty(STDOUT_FILENO) ? LIVE_OUT_TERM : LIVE_OUT_JSON;
	return CMD_OK;
}

static const char *
signal_name(int sig)
{
	return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

static int
cmd_live_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	const struct cmd_entry *cmd = &cmd_live_entry;
	struct cmd_parse p;
	struct live_opts o;
	struct livein_raw raw;
	struct live_result res;
	struct cmd_stop stop;
	struct averr err;
	int pace = 0, rc;

	memset(&o, 0, sizeof o);
	o.source = LIVE_ALSA;
	o.max_latency_ms = LIVE_MAX_LATENCY_MS;
	cmd_parse_init(&p, cmd, argc, argv);
	if ((rc = parse(&p, &o, &raw, &pace)) != CMD_OK)
		return rc;
	o.stopped = cmd_stopped;
	/* a reader that goes away is an EPIPE to end on, not a signal */
	signal(SIGPIPE, SIG_IGN);
	cmd_stop_begin(&stop);
	rc = app_live(ctx->db_path, &o, &res, &err);
	cmd_stop_end(&stop);
	if (res.note[0] != '\0')
		fprintf(stderr, "avanim: live: %s\n", res.note);
	if (rc != 0)
		return cmd_error(cmd, &err);
	switch (res.end) {
	case LIVE_END_PIPE:
		return CMD_OK;
	case LIVE_END_SIGNAL:
		fprintf(stderr, "avanim: live: stopped by %s after %zu frames "
		    "(%.1f s)%s\n", signal_name(res.signal), res.frames,
		    res.seconds, o.record != NULL ? "; the take is kept" : "");
		return CMD_FAIL;
	default:
		fprintf(stderr, "avanim: live: %s after %zu frames (%.1f s): "
		    "latency median %.1f ms, 95%% %.1f ms (lookahead %.0f ms), "
		    "%zu dropped\n", res.end == LIVE_END_QUIT ? "quit" :
		    "the sound ended", res.frames, res.seconds, res.median_ms,
		    res.p95_ms, res.lookahead_ms, res.dropped);
		return CMD_OK;
	}
}
