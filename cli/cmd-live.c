/* cmd-live.c: avanim live --model RUN | --phones: the mouth while someone
 * speaks. */
#include "config.h"

#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "live.h"
#include "livein.h"
#include "text.h"
#include "vmc.h"

static int cmd_live_run(struct cmd_ctx *, void *, int, char **);

/* What live is asked: the app's request, and what goes into it. */
struct live_cmd {
	struct live_opts o;
	struct audio_raw raw;
	int raw_given;
	int pace;
	int out;		/* index in outs, an enum live_out */
	int out_given;
	int names;		/* index in vmc_names_words */
	int names_given;
};

/* In the order of enum live_out. */
static const char *const outs[] = { "json", "y4m", "term", "none", "vmc",
	NULL };

/* --input: "-", "alsa" or "alsa:DEVICE", else a file (dest is the
 * struct live_opts). */
static int
input_option(void *dest, const struct optdef *row, const char *arg,
    struct averr *err)
{
	struct live_opts *o = dest;

	(void)row;
	(void)err;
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
	return 0;
}

/* --raw RATE,FORMAT,CHANNELS into the struct audio_raw. */
static int
raw_option(void *dest, const struct optdef *row, const char *arg,
    struct averr *err)
{
	(void)row;
	return audio_raw_parse(arg, dest, err);
}

/* --to HOST[:PORT]: its form checked now, resolved by app_live before
 * the take (dest is the const char *). */
static int
to_option(void *dest, const struct optdef *row, const char *arg,
    struct averr *err)
{
	char host[VMC_HOST_MAX], port[VMC_PORT_MAX];

	(void)row;
	if (vmc_dest_parse(arg, host, port, err) != 0)
		return -1;
	*(const char **)dest = arg;
	return 0;
}

static const struct optdef live_options[] = {
	OPT_CALLBACK(0, "input", "SOURCE", struct live_cmd, o, input_option, 0,
	    "- (a WAV stream or, with --raw, raw PCM on standard input), FILE "
	    "(with --pace) or alsa[:DEVICE] (default alsa:default)"),
	OPT_CALLBACK(0, "raw", "RATE,FORMAT,CHANNELS", struct live_cmd, raw,
	    raw_option, 0, "standard input is raw PCM, little-endian: FORMAT "
	    "u8, s16, s24, s32, f32 or f64",
	    .seen = 1 + offsetof(struct live_cmd, raw_given)),
	OPT_FLAG(0, "pace", struct live_cmd, pace, "feed FILE at the pace it "
	    "would be spoken"),
	OPT_STRING(0, "model", "RUN", struct live_cmd, o.run, "the run to "
	    "apply, trained for live use (this or --phones)"),
	OPT_FLAG(0, "phones", struct live_cmd, o.phones, "the phones "
	    "PocketSphinx recognises as the sound comes, through the viseme "
	    "table (no run needed)"),
	OPT_NUMBER(0, "lookahead", "MS", struct live_cmd, o.lookahead_ms, 0,
	    10000, "with --phones: the sound heard past a frame before it is "
	    "made (default --max-latency less 20)", .flags = OPTDEF_FROM_LO),
	OPT_STRING(0, "ps-model", "DIR", struct live_cmd, o.ps_model, "with "
	    "--phones: the PocketSphinx en-us model (default the Debian "
	    "package's)"),
	OPT_WORDS(0, "out", "KIND", struct live_cmd, out, outs, "json (a line "
	    "per video frame), y4m (raw video), term (the mouth in the "
	    "terminal), none, or vmc (a VRM avatar's mouth blendshapes over "
	    "UDP to --to); default term when standard output is a terminal, "
	    "else json",
	    .seen = 1 + offsetof(struct live_cmd, out_given)),
	OPT_CALLBACK(0, "to", "HOST[:PORT]", struct live_cmd, o.vmc_to,
	    to_option, 0, "with --out vmc: the VMC receiver (default "
	    "127.0.0.1:" VMC_PORT ", the VMC protocol's usual port)"),
	OPT_WORDS(0, "vmc-names", "NAMES", struct live_cmd, names,
	    vmc_names_words, "with --out vmc: the blendshapes, vrm0 (A I U "
	    "E O, the default), vrm1 (aa ih ou ee oh) or arkit (ARKit's "
	    "mouth by perfect sync's names: JawOpen, MouthFunnel, ...)",
	    .seen = 1 + offsetof(struct live_cmd, names_given)),
	OPT_STRING(0, "face", "FACE", struct live_cmd, o.face, "the face y4m "
	    "and term draw (default the drawn mouth), and the scale of the "
	    "cue and json's visemes"),
	OPT_STRING(0, "record", "NAME", struct live_cmd, o.record, "keep the "
	    "take in the store as the set NAME, its sound and live track"),
	OPT_NUMBER(0, "max-latency", "MS", struct live_cmd, o.max_latency_ms,
	    0, 3600000, "refuse a run whose lookahead, window and "
	    "computation pass this (default 100)"),
	OPT_NUMBER(0, "seconds", "S", struct live_cmd, o.seconds, 0,
	    31536000, "stop after S seconds of sound (default, or 0: when it ends)",
	    .flags = OPTDEF_FROM_LO),
	OPT_END
};

static void
live_init(void *request)
{
	struct live_cmd *c = request;

	c->o.source = LIVE_ALSA;
	c->o.max_latency_ms = LIVE_MAX_LATENCY_MS;
	c->o.lookahead_ms = -1;
}

const struct cmd_entry cmd_live_entry = {
	.name = "live",
	.summary = "Animate the mouth while someone speaks: from a microphone, "
	    "a stream or a file at its pace, to JSON lines, Y4M video, the "
	    "terminal or a VRM avatar over VMC.",
	.options = live_options,
	.request_size = sizeof(struct live_cmd),
	.request_init = live_init,
	.run = cmd_live_run,
};

/* Whether the request goes together; the raw format and the output into
 * it. CMD_OK or the usage status. */
static int
check_request(struct live_cmd *c, int nargs)
{
	const struct cmd_entry *cmd = &cmd_live_entry;
	struct live_opts *o = &c->o;
	struct averr err;

	if (nargs != 0)
		return cmd_usage(cmd, "live takes no operands");
	if (o->run != NULL && o->phones)
		return cmd_usage(cmd, "--model and --phones: give one of them, "
		    "not both");
	if (o->run == NULL && !o->phones)
		return cmd_usage(cmd, "give --model RUN or --phones");
	if (!o->phones && (o->lookahead_ms >= 0 || o->ps_model != NULL))
		return cmd_usage(cmd, "--lookahead and --ps-model go with "
		    "--phones");
	if (live_input_check(o, &err) != 0)
		return cmd_usage(cmd, err.msg);
	if (o->source == LIVE_FILE && !c->pace)
		return cmd_usage(cmd, "a file is fed with --pace (for a stream "
		    "on standard input give --input -)");
	if (c->pace && o->source != LIVE_FILE)
		return cmd_usage(cmd, "--pace is for --input FILE");
	if (c->raw_given && o->source != LIVE_STDIN)
		return cmd_usage(cmd, "--raw is for --input -");
	/* before any sound: a name the store refuses would lose the take */
	if (o->record != NULL && name_check(o->record, "--record", &err) != 0)
		return cmd_usage(cmd, err.msg);
	o->raw = c->raw_given ? &c->raw : NULL;
	o->out = c->out_given ? (enum live_out)c->out :
	    isatty(STDOUT_FILENO) ? LIVE_OUT_TERM : LIVE_OUT_JSON;
	if (o->out != LIVE_OUT_VMC && (o->vmc_to != NULL || c->names_given))
		return cmd_usage(cmd, "--to and --vmc-names go with --out vmc");
	o->vmc_names = (enum vmc_names)c->names;
	return CMD_OK;
}

static const char *
signal_name(int sig)
{
	return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

/* With --out vmc, the end of the summary line: where the frames went,
 * and how many no one took. */
static void
vmc_summary(const struct live_result *res)
{
	fprintf(stderr, "; sent to %s", res->vmc_dest);
	if (res->refused > 0)
		fprintf(stderr, ", %zu refused (is a receiver listening "
		    "there?)", res->refused);
}

static int
cmd_live_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct cmd_entry *cmd = &cmd_live_entry;
	struct live_cmd *c = request;
	struct live_opts *o = &c->o;
	struct live_result res;
	struct cmd_stop stop;
	struct averr err;
	char line[AVERR_MAX];
	int rc;

	(void)args;
	if ((rc = check_request(c, nargs)) != CMD_OK)
		return rc;
	o->stopped = cmd_stopped;
	o->stops = cmd_stop_count;
	/* a reader that goes away is an EPIPE to end on, not a signal */
	signal(SIGPIPE, SIG_IGN);
	cmd_stop_begin(&stop);
	rc = app_live(ctx->db_path, o, &res, &err);
	cmd_stop_end(&stop);
	if (res.note[0] != '\0')
		fprintf(stderr, "avanim: live: %s\n", res.note);
	if (rc != 0)
		return cmd_error(cmd, &err);
	switch (res.end) {
	case LIVE_END_PIPE:
		return CMD_OK;
	case LIVE_END_SIGNAL:
		fprintf(stderr, "avanim: live: stopped by %s after %zu frame%s "
		    "(%.1f s)%s\n", signal_name(res.signal), res.frames,
		    text_plural((long long)res.frames), res.seconds, o->record == NULL ?
		    "" : res.kept > 0 ? "; the take is kept" :
		    "; no take kept: no frame was made");
		return CMD_FAIL;
	default:
		live_end_line(o, &res, "quit", line, sizeof line);
		fprintf(stderr, "avanim: live: %s", line);
		if (o->out == LIVE_OUT_VMC)
			vmc_summary(&res);
		fputc('\n', stderr);
		return CMD_OK;
	}
}
