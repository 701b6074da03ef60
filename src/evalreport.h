/* evalreport.h: an evaluation's figures as JSON and as a text table. */
#ifndef AVANIM_EVALREPORT_H
#define AVANIM_EVALREPORT_H

#include <stdio.h>

#include "error.h"
#include "json.h"
#include "metrics.h"

/* Width of the bars of the text table, in character cells: with the
 * mark at neutral, no wider than the column's heading, so that the
 * table fits 80 columns. */
#define EVALREPORT_BAR_CELLS 15

/*
 * Write the figures of r as keys of the JSON object being written:
 * "frames", "overall" {frames, rmse {w, h1, h2, all}, corr {w, h1, h2,
 * all}}, "neutral" {rmse {w, h1, h2, all}} and "digits", a list of
 * {label, frames, rmse, corr, neutral_rmse} in the order the labels
 * first appear. Undefined figures are null.
 */
void evalreport_json(struct json *j, const struct metrics_result *r);

/*
 * Read the figures back from a JSON text that evalreport_json wrote
 * into (for showing a stored evaluation). out->digits is malloc'd (free
 * with metrics_result_free). name is for messages.
 */
int evalreport_parse(const char *text, const char *name,
    struct metrics_result *out, struct averr *err);

/*
 * Print r as a table: one row per label with its frames, RMSE of w, h1,
 * h2 and all, the mean correlation, the neutral RMSE and a bar of the
 * RMSE (UTF-8 blocks) with a mark at the neutral RMSE; then the overall
 * row, the neutral row and the correlations of each dimension.
 */
void evalreport_print(FILE *fp, const struct metrics_result *r);

/* A bar of value on a scale of full (EVALREPORT_BAR_CELLS cells) in
 * UTF-8 blocks of eighths, with '|' (a box line) at mark when mark is
 * past the bar's end (mark < 0 for none). out holds at least
 * EVALREPORT_BAR_CELLS * 3 + 8 bytes. */
void evalreport_bar(double value, double mark, double full, char *out,
    size_t size);

#endif
