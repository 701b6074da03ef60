/* face.c: a face: a neutral image, a mesh over it and a rig. */
#include "config.h"

#include "face.h"

#include <stdlib.h>
#include <string.h>

void
face_init(struct face *f)
{
	memset(f, 0, sizeof *f);
	f->scale = 1;
}

void
face_free(struct face *f)
{
	free(f->name);
	image_free(&f->image);
	mesh_free(&f->mesh);
	free(f->rig);
	free(f->source);
	free(f->mesh_source);
	face_init(f);
}

int
face_rig(const struct face *f, const char *what, struct rig *rig,
    struct averr *err)
{
	if (rig_from_text(rig, f->rig, what, err) != 0 ||
	    rig_check_mesh(rig, &f->mesh, what, err) != 0)
		return -1;
	return 0;
}

const char *
face_rig_kind(const struct face *f)
{
	if (f->rig == NULL)
		return "none";
	return strcmp(f->rig, "ece417") == 0 ? "ece417" : "file";
}
