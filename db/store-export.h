/* store-export.h: exports (rendered frame sequences and videos) in the
 * store. */
#ifndef AVANIM_STORE_EXPORT_H
#define AVANIM_STORE_EXPORT_H

#include <stddef.h>
#include <stdint.h>

#include "store.h"

/*
 * One export. Ids are 0 when there is none (or it was deleted since);
 * track says what was rendered ("RUN on SET" or the track file); status
 * is "running", "done", "incomplete" (the process died or failed) or
 * "replaced" (a later render into its folder removed its files). Paths
 * are absolute.
 * Strings owned (free with store_export_free).
 */
struct export_record {
	int64_t id;
	int64_t run_id, set_id, face_id;
	char *track;
	char *face_name;
	char *path;		/* the video file, or the frames' folder */
	const char *folder;	/* store_export_begin: the folder (not
				 * stored, not owned) */
	char format[8];		/* "png", "y4m", "mp4" */
	int64_t frames;
	int width, height;
	double fps;
	char status[16];
	int64_t pid;
	char *host;
	char created[32];
	char finished[32];	/* "" while running */
};

/* Record e as running, by this process on this host, before any file is
 * written; sets e->id. Call inside a transaction. */
int store_export_begin(struct store *st, struct export_record *e,
    struct averr *err);

/* Name the set an export was made from (set_id 0: none); inside the
 * caller's transaction. */
int store_export_set_source(struct store *st, int64_t id, int64_t set_id,
    struct averr *err);

/* Mark export id done with what was made. Inside a transaction. */
int store_export_finish(struct store *st, int64_t id, int64_t frames,
    int width, int height, double fps, struct averr *err);

/* Mark export id incomplete after frames frames (a failed render). */
int store_export_abandon(struct store *st, int64_t id, int64_t frames,
    struct averr *err);

/* Remove the record of export id: a failed render that removed every
 * file it wrote leaves nothing to describe. Inside a transaction. */
int store_export_forget(struct store *st, int64_t id, struct averr *err);

/* One export by id. */
int store_export_get(struct store *st, int64_t id, struct export_record *e,
    struct averr *err);

/* Every export, newest first; *out owned by the caller. */
int store_export_list(struct store *st, struct export_record **out,
    size_t *n, struct averr *err);

/*
 * The exports (not replaced) whose files are in the folder dir (an
 * absolute path): their count; the first one's id and "FORMAT, STATUS, N
 * frames" in what (size n).
 */
int store_export_in_folder(struct store *st, const char *dir, int64_t *first,
    char *what, size_t n, struct averr *err);

/* Mark every export in the folder dir but export by as replaced by it
 * (render --replace removed their files). Inside a transaction. */
int store_export_mark_replaced(struct store *st, const char *dir, int64_t by,
    struct averr *err);

/*
 * Add a copy of e, an export of another store, with its ids as given
 * (the caller translates them to this store's; 0 for none) and a
 * "running" one as incomplete; *added is 0 when an export of the same
 * path, format, track and creation time is here already. Inside a
 * transaction.
 */
int store_export_copy(struct store *st, const struct export_record *e,
    int *added, struct averr *err);

void store_export_free(struct export_record *e);
void store_export_list_free(struct export_record *list, size_t n);

#endif
