/* face-load.c: a face with its mesh, rig and scale, ready to animate. */
#include "config.h"

#include "face-load.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mouth.h"
#include "store-face.h"

/* The demo's drawn mouth as a face, with the built-in rig. */
static int
drawn_mouth(struct face *f, struct averr *err)
{
	if (mouth_draw(&f->image, err) != 0 || mouth_mesh(&f->mesh, err) != 0)
		return -1;
	f->name = strdup("demo-mouth");
	f->rig = strdup("ece417");
	if (f->name == NULL || f->rig == NULL)
		return averr_set(err, "out of memory");
	return 0;
}

int
app_face_load(struct store *st, const char *name, double scale,
    struct face *f, struct rig *rig, struct averr *err)
{
	char what[300];
	int rc;

	face_init(f);
	memset(rig, 0, sizeof *rig);
	if (name != NULL)
		rc = store_face_get(st, name, f, err);
	else
		rc = drawn_mouth(f, err);
	if (rc == 0) {
		snprintf(what, sizeof what, "face '%s'", f->name);
		rc = face_rig(f, what, rig, err);
	}
	if (rc != 0) {
		rig_free(rig);
		memset(rig, 0, sizeof *rig);
		face_free(f);
		face_init(f);
		return -1;
	}
	/* The track is in pixels of the data; the rig moves the face's
	 * vertices by the track times the face's mouth size against the
	 * data's, or by what the user asked. */
	rig->scale = scale > 0 ? scale : f->scale;
	return 0;
}

int
app_face_bad_frames(const struct face *f, const struct rig *rig,
    const struct matrix *track, int **frames, size_t *n, struct averr *err)
{
	return rig_check_track(rig, &f->mesh, track, frames, n, err);
}
