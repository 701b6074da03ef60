/* evalreport.c: an evaluation's figures as JSON and as a text table. */
#include "config.h"

#include "evalreport.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jsonread.h"
#include "table.h"

static const char *const dim_key[METRIC_SLOTS] = { "w", "h1", "h2", "all" };

static void
json_dims(struct json *j, const char *key, const double *v)
{
	json_key(j, key);
	json_object_begin(j);
	for (int d = 0; d < METRIC_SLOTS; d++)
		json_kv_double(j, dim_key[d], v[d]);
	json_object_end(j);
}

void
evalreport_json(struct json *j, const struct metrics_result *r)
{
	json_kv_int(j, "frames", (int64_t)r->overall.frames);
	json_key(j, "overall");
	json_object_begin(j);
	json_kv_int(j, "frames", (int64_t)r->overall.frames);
	json_dims(j, "rmse", r->overall.rmse);
	json_dims(j, "corr", r->overall.corr);
	json_object_end(j);
	json_key(j, "neutral");
	json_object_begin(j);
	json_dims(j, "rmse", r->overall.neutral_rmse);
	json_object_end(j);
	json_key(j, "digits");
	json_array_begin(j);
	for (int k = 0; k < r->ndigits; k++) {
		json_object_begin(j);
		json_kv_string(j, "label", r->digits[k].label);
		json_kv_int(j, "frames", (int64_t)r->digits[k].frames);
		json_dims(j, "rmse", r->digits[k].rmse);
		json_dims(j, "corr", r->digits[k].corr);
		json_dims(j, "neutral_rmse", r->digits[k].neutral_rmse);
		json_object_end(j);
	}
	json_array_end(j);
}

static void
parse_dims(const struct jsonread *v, const char *key, double *out)
{
	const struct jsonread *o = jsonread_get(v, key);

	for (int d = 0; d < METRIC_SLOTS; d++)
		out[d] = jsonread_number(o, dim_key[d]);
}

/* A count of frames read back: 0 for one that is none (missing, negative,
 * or beyond what a double counts exactly). */
static size_t
frame_count(double v)
{
	return v >= 0 && v <= 9007199254740992.0 ? (size_t)v : 0;
}

int
evalreport_parse(const char *text, const char *name,
    struct metrics_result *out, struct averr *err)
{
	struct jsonread doc;
	const struct jsonread *overall, *digits;
	double frames;

	memset(out, 0, sizeof *out);
	if (jsonread_parse(text, name, &doc, err) != 0)
		return -1;
	overall = jsonread_get(&doc, "overall");
	digits = jsonread_get(&doc, "digits");
	if (overall == NULL || digits == NULL || digits->type != JSON_ARRAY) {
		jsonread_free(&doc);
		return averr_set(err, "%s: no overall or digits figures", name);
	}
	frames = jsonread_number(overall, "frames");
	out->overall.frames = frame_count(frames);
	parse_dims(overall, "rmse", out->overall.rmse);
	parse_dims(overall, "corr", out->overall.corr);
	parse_dims(jsonread_get(&doc, "neutral"), "rmse",
	    out->overall.neutral_rmse);
	if (digits->nkids > 0 && (out->digits = calloc(digits->nkids,
	    sizeof *out->digits)) == NULL) {
		jsonread_free(&doc);
		return averr_set(err, "out of memory");
	}
	for (size_t k = 0; k < digits->nkids; k++) {
		const struct jsonread *d = &digits->kids[k];
		const struct jsonread *label = jsonread_get(d, "label");
		struct metrics_row *row = &out->digits[k];

		if (label != NULL && label->type == JSON_STRING)
			snprintf(row->label, sizeof row->label, "%s",
			    label->string);
		frames = jsonread_number(d, "frames");
		row->frames = frame_count(frames);
		parse_dims(d, "rmse", row->rmse);
		parse_dims(d, "corr", row->corr);
		parse_dims(d, "neutral_rmse", row->neutral_rmse);
	}
	out->ndigits = (int)digits->nkids;
	jsonread_free(&doc);
	return 0;
}

void
evalreport_bar(double value, double mark, double full, char *out,
    size_t size)
{
	static const char *const eighth[8] = { "", "\u258f", "\u258e",
	    "\u258d", "\u258c", "\u258b", "\u258a", "\u2589" };
	size_t n = 0;
	int cells = 0, e8;

	out[0] = '\0';
	if (!(full > 0) || !isfinite(value) || value < 0)
		return;
	e8 = (int)lround(value / full * EVALREPORT_BAR_CELLS * 8);
	if (e8 > EVALREPORT_BAR_CELLS * 8)
		e8 = EVALREPORT_BAR_CELLS * 8;
	for (; e8 >= 8 && n + 4 < size; e8 -= 8, cells++)
		n += (size_t)snprintf(out + n, size - n, "\u2588");
	if (e8 > 0 && n + 4 < size) {
		n += (size_t)snprintf(out + n, size - n, "%s", eighth[e8]);
		cells++;
	}
	if (mark >= 0 && isfinite(mark)) {
		int at = (int)lround(mark / full * EVALREPORT_BAR_CELLS);

		if (at > EVALREPORT_BAR_CELLS)
			at = EVALREPORT_BAR_CELLS;
		if (at < cells)
			return;
		for (; cells < at && n + 2 < size; cells++)
			out[n++] = ' ';
		if (n + 4 < size)
			n += (size_t)snprintf(out + n, size - n, "\u2502");
		out[n] = '\0';
	}
}

/* A figure for the table: "-" when undefined. */
static const char *
fig(char *buf, size_t size, double v, int digits)
{
	if (!isfinite(v))
		return "-";
	snprintf(buf, size, "%.*f", digits, v);
	return buf;
}

static void
add_row(struct table *t, const char *label, const struct metrics_row *r,
    double full, int neutral)
{
	char b[6][32], bar[EVALREPORT_BAR_CELLS * 3 + 16];
	const double *v = neutral ? r->neutral_rmse : r->rmse;

	evalreport_bar(v[METRIC_ALL], neutral ? -1 : r->neutral_rmse[METRIC_ALL],
	    full, bar, sizeof bar);
	table_addf(t, "%s\t%zu\t%s\t%s\t%s\t%s\t%s\t%s\t%s", label, r->frames,
	    fig(b[0], 32, v[VIS_W], 3), fig(b[1], 32, v[VIS_H1], 3),
	    fig(b[2], 32, v[VIS_H2], 3), fig(b[3], 32, v[METRIC_ALL], 3),
	    neutral ? "-" : fig(b[4], 32, r->corr[METRIC_ALL], 3),
	    fig(b[5], 32, r->neutral_rmse[METRIC_ALL], 3), bar);
}

void
evalreport_print(FILE *fp, const struct metrics_result *r)
{
	static const char *const head[] = { "DIGIT", ">FRAMES", ">RMSE W",
	    ">H1", ">H2", ">ALL", ">CORR", ">NEUTRAL",
	    "RMSE (\u2502 neutral)" };
	struct table t;
	double full = 0;
	char b[3][32];

	for (int k = 0; k < r->ndigits; k++) {
		if (r->digits[k].rmse[METRIC_ALL] > full)
			full = r->digits[k].rmse[METRIC_ALL];
		if (r->digits[k].neutral_rmse[METRIC_ALL] > full)
			full = r->digits[k].neutral_rmse[METRIC_ALL];
	}
	if (r->overall.rmse[METRIC_ALL] > full)
		full = r->overall.rmse[METRIC_ALL];
	if (r->overall.neutral_rmse[METRIC_ALL] > full)
		full = r->overall.neutral_rmse[METRIC_ALL];
	table_init(&t, 9, head);
	for (int k = 0; k < r->ndigits; k++)
		add_row(&t, r->digits[k].label, &r->digits[k], full, 0);
	add_row(&t, "overall", &r->overall, full, 0);
	add_row(&t, "neutral", &r->overall, full, 1);
	table_print(&t, fp);
	fprintf(fp, "\ncorrelation  w %s  h1 %s  h2 %s (over %zu non-silent "
	    "frames)\n", fig(b[0], 32, r->overall.corr[VIS_W], 3),
	    fig(b[1], 32, r->overall.corr[VIS_H1], 3),
	    fig(b[2], 32, r->overall.corr[VIS_H2], 3), r->overall.frames);
}
