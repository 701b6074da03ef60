/* cue-opts.c: how mouth cues are timed, the options render and animate share. */
#include "config.h"

#include "cue-opts.h"

#include "render.h"

int
cue_args_parse(struct cue_timing *t, int key, const char *arg,
    struct averr *err)
{
	long v;

	switch (key) {
	case CUE_OPT_MIN_HOLD:
		if (optdef_parse_long("--min-hold", arg, 1, CUE_MAX_HOLD, &v,
		    err) != 0)
			return -1;
		t->min_hold = (int)v;
		return 0;
	case CUE_OPT_NO_INBETWEENS:
		t->no_inbetweens = 1;
		return 0;
	case CUE_OPT_FPS:
		if (optdef_parse_double("--fps", arg, &t->fps, err) != 0)
			return -1;
		if (!(t->fps > 0) || t->fps > CUE_MAX_FPS)
			return averr_set(err, "--fps must be above 0 and at "
			    "most %d", CUE_MAX_FPS);
		return 0;
	default:
		return 1;
	}
}

int
cue_timing_check(enum cue_format f, const struct cue_timing *t,
    struct averr *err)
{
	if (f == CUE_NONE || cue_format_has_shapes(f) ||
	    (t->min_hold <= 0 && !t->no_inbetweens))
		return 0;
	return averr_set(err, "--min-hold and --no-inbetweens shape the mouth "
	    "shapes of --format cues, moho and blender; %s writes each "
	    "frame's weights, which they would not change",
	    cue_format_name(f));
}

int
cue_format_arg(const char *arg, enum cue_format *cues,
    enum render_format *format, struct averr *err)
{
	*cues = CUE_NONE;
	if (cue_format_parse(arg, cues) == 0)
		return 0;
	if (render_format_parse(arg, format) == 0)
		return 0;
	return averr_set(err, "--format is mp4, png, y4m, " CUE_FORMAT_WORDS);
}

int
cue_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	int rc = cue_args_parse(dest, o->id, arg, err);

	if (rc > 0)
		return averr_set(err, "--%s is not a cue option", o->name);
	return rc;
}

int
cue_format_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct cue_format_choice *c = dest;

	(void)o;
	c->given = 1;
	return cue_format_arg(arg, &c->cues, &c->format, err);
}

int
cue_format_for_output(struct cue_format_choice *c, const char *out,
    struct averr *err)
{
	enum render_format f;

	if (out == NULL || !render_output_file(out, &f))
		return 0;
	if (c->given && (c->cues != CUE_NONE || c->format != f))
		return averr_set(err, "-o %s is a%s file, --format %s another "
		    "kind: give one of them (a folder -o takes any --format)",
		    out, f == RENDER_MP4 ? "n MP4" : " Y4M",
		    c->cues != CUE_NONE ? cue_format_name(c->cues) :
		    render_format_name(c->format));
	c->cues = CUE_NONE;
	c->format = f;
	return 1;
}

int
cue_output_check(const char *out, int to_file, int cues, int sheet,
    enum render_format format, struct averr *err)
{
	if (to_file && (cues || sheet || format == RENDER_PNG))
		return averr_set(err, "%s: one video file holds no %s; give "
		    "-o a folder", out, cues ? "mouth cues" : sheet ?
		    "contact sheet" : "PNG frames");
	return 0;
}
