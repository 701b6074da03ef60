/* cue-opts.c: how mouth cues are timed, the options render and animate share. */
#include "config.h"

#include "cue-opts.h"

#include <string.h>
#include <strings.h>
#include <sys/stat.h>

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

/* Whether path is a folder already (which keeps its meaning, whatever
 * its name ends in). */
static int
is_folder(const char *path)
{
	struct stat sb;

	return stat(path, &sb) == 0 && S_ISDIR(sb.st_mode);
}

/* -o naming a file of cues (take.dat, take.tsv): 1 with c->cues the
 * format, 0 when out is no such file, -1 (a usage error) when the
 * format given writes no file of that name. */
static int
cue_output_file(struct cue_format_choice *c, const char *out,
    struct averr *err)
{
	enum cue_format told;

	if (!cue_file_ext(out) || is_folder(out))
		return 0;
	if (c->given && c->cues == CUE_NONE)
		return 0;
	if (c->given) {
		if (cue_file_part(c->cues, out, NULL) != NULL)
			return 1;
		return averr_set(err, "-o %s: --format %s writes %s files, "
		    "not this kind: give -o one of those or a folder", out,
		    cue_format_name(c->cues), c->cues == CUE_RHUBARB ?
		    ".tsv or .json" : c->cues == CUE_MOHO ? ".dat" :
		    c->cues == CUE_VISEMES ? ".csv or .json" :
		    c->cues == CUE_ARKIT ? ".csv" : ".json");
	}
	cue_file_part(CUE_NONE, out, &told);
	if (told == CUE_NONE)
		return averr_set(err, "-o %s: a CSV of visemes or of ARKit's "
		    "blendshapes: give --format visemes or arkit", out);
	c->cues = told;
	return 1;
}

/*
 * A usage error when out, not a folder, is named as a video file of a
 * kind avanim does not write (talk.mov, take.mkv): made a folder, it
 * would be a folder of that name holding video.mp4. (A folder named
 * frames.png is a folder, as ever.)
 */
static int
foreign_video_name(const char *out, struct averr *err)
{
	static const char *const ext[] = { ".mov", ".mkv", ".webm", ".avi",
	    ".m4v", ".gif", ".wmv", ".ogv", ".mpg", ".mpeg", ".flv" };
	const char *dot = strrchr(out, '.');
	struct stat sb;

	if (dot == NULL || strchr(dot, '/') != NULL ||
	    (stat(out, &sb) == 0 && S_ISDIR(sb.st_mode)))
		return 0;
	for (size_t k = 0; k < sizeof ext / sizeof ext[0]; k++)
		if (strcasecmp(dot, ext[k]) == 0)
			return averr_set(err, "-o %s: avanim writes a video as "
			    ".mp4 or .y4m, or frames and cues into a folder: "
			    "name the file .mp4, or give a folder", out);
	return 0;
}

int
cue_format_for_output(struct cue_format_choice *c, const char *out,
    struct averr *err)
{
	enum render_format f;
	int rc;

	if (out == NULL)
		return 0;
	if (foreign_video_name(out, err) != 0)
		return -1;
	rc = cue_output_file(c, out, err);
	if (rc != 0)
		return rc;
	if (!render_output_file(out, &f))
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
	/* a file of cues (take.dat) holds them, and no sheet */
	if (to_file && cues && cue_file_ext(out)) {
		if (sheet)
			return averr_set(err, "%s: one file of cues holds no "
			    "contact sheet; give -o a folder", out);
		return 0;
	}
	if (to_file && (cues || sheet || format == RENDER_PNG))
		return averr_set(err, "%s: one video file holds no %s; give "
		    "-o a folder", out, cues ? "mouth cues" : sheet ?
		    "contact sheet" : "PNG frames");
	return 0;
}
