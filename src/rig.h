/* rig.h: how the visual parameters (w, h1, h2) move the vertices of a mesh. */
#ifndef AVANIM_RIG_H
#define AVANIM_RIG_H

#include <stddef.h>

#include "error.h"
#include "matrix.h"
#include "mesh.h"

/* The visual parameters a rig reads: w, h1, h2 (pixels). */
#define RIG_PARAMS 3

/* The most vertices an inner-lip contour may name. */
#define RIG_INNER_MAX 64

enum rig_kind {
	RIG_ECE417,	/* the ECE417 course rule (DATA.md), 33 vertices */
	RIG_LINEAR	/* a rig file: a displacement per vertex per parameter */
};

/*
 * A rig. Parameters p are first clamped (when the rig has a clamp for
 * them), then taken relative to neutral and scaled: d = (p - neutral) *
 * scale. The ece417 rig moves the lip vertices by the course rule; the
 * linear rig moves vertex v by the sum over parameters k of d_k *
 * disp[(k * nverts + v) * 2 + {0, 1}] pixels. The struct owns disp.
 */
struct rig {
	enum rig_kind kind;
	int nverts;			/* the vertex count it animates */
	double scale;			/* fScale; 1 unless told */
	double neutral[RIG_PARAMS];	/* parameters of the neutral image */
	int has_clamp[RIG_PARAMS];
	double clamp_lo[RIG_PARAMS], clamp_hi[RIG_PARAMS];
	double *disp;			/* RIG_LINEAR: 3 x nverts x 2 */
	int ninner;			/* vertices of the inner-lip contour */
	int inner[RIG_INNER_MAX];	/* 0-based, in order round the
					 * mouth opening; 0 when not named */
};

/* The parameter names, "w", "h1", "h2". */
extern const char *const rig_param_names[RIG_PARAMS];

/* The ece417 rig: 33 vertices, scale 1, neutral (0, 0, 0), no clamps,
 * the inner-lip contour 1, 24-28, 7, 33-29 (1-based). */
void rig_ece417(struct rig *r);

/*
 * Parse a rig file (the format is in avanim-render(1)): "avanim-rig 1",
 * "vertices N", optional "neutral W H1 H2" and "clamp NAME LO HI"
 * lines, then for each parameter a "param NAME" line followed by
 * "VERTEX DX DY" lines (1-based vertex numbers, pixels per unit of the
 * parameter; vertices not listed do not move). An optional "inner V
 * V V ..." line names the inner-lip contour (at least 3 vertices, in
 * order round the opening). '#' starts a comment.
 * Strict: unknown words, repeated vertices or parameters, numbers out of
 * range and missing lines are errors naming name and the line.
 */
int rig_parse(struct rig *r, const char *text, size_t size, const char *name,
    struct averr *err);

/*
 * What vertex v (0-based) is for the rig, for people: for the ece417
 * rig "left mouth corner", "outer upper lip", "outer lower lip", "fixed
 * outer point", "inner upper lip", "inner lower lip" or "right mouth
 * corner" (with "middle" for 4, 26 and 31); for a rig file "inner lip"
 * (on its contour), "moved by the rig" or "fixed". A static string.
 */
const char *rig_vertex_role(const struct rig *r, int v);

/* The rig a face stores: "ece417" or the text of a rig file (name is for
 * messages). */
int rig_from_text(struct rig *r, const char *text, const char *name,
    struct averr *err);

/*
 * Check that the rig can animate the mesh: the vertex counts agree and,
 * for the ece417 rig, the ratios of the rule are defined (the corners
 * and the middles have different x). name is for messages.
 */
int rig_check_mesh(const struct rig *r, const struct mesh *m, const char *name,
    struct averr *err);

/*
 * The deformed vertices for the parameters p[RIG_PARAMS] (w, h1, h2):
 * out (nverts x 2, 0-based pixels, owned by the caller) from the neutral
 * vertices xy. The rule is translation-invariant, so 0-based and 1-based
 * coordinates give the same displacements. rig_check_mesh must have
 * passed for this mesh.
 */
void rig_deform(const struct rig *r, const double *xy, int nverts,
    const double *p, double *out);

/*
 * The triangles of m that the deformed vertices xy flip (their signed
 * area changes sign against the neutral mesh) or make degenerate (twice
 * the area under 2e-6 square pixels): their count.
 */
int rig_bad_triangles(const struct mesh *m, const double *xy);

/*
 * Deform the mesh for every frame of track (frames x RIG_PARAMS) and
 * list the frames (0-based) with flipped or degenerate triangles:
 * *frames is malloc'd (owned by the caller, NULL when none), *nbad their
 * count.
 */
int rig_check_track(const struct rig *r, const struct mesh *m,
    const struct matrix *track, int **frames, size_t *nbad,
    struct averr *err);

/* Free disp; safe on a rig that was never set up. */
void rig_free(struct rig *r);

#endif
