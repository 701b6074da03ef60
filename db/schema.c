/* schema.c: the store's schema, as forward migrations. */
#include "config.h"

#include "store-internal.h"

/*
 * migration[k] takes a store from user_version k to k+1. Never edit a
 * migration that has shipped: add the next one. Matrices are BLOBs of
 * little-endian doubles, row-major, with their shape in the _rows and _cols columns.
 * Names of the sets a run or evaluation used are kept as text too, so
 * that the record still reads after the set is deleted.
 */
const char *const store_migrations[] = {
	/* 0 -> 1: the first schema */
	"CREATE TABLE featureset ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  frames INTEGER NOT NULL,"
	"  audio_rows INTEGER NOT NULL,"
	"  audio_cols INTEGER NOT NULL,"
	"  audio BLOB NOT NULL,"
	"  visual_rows INTEGER NOT NULL DEFAULT 0,"
	"  visual_cols INTEGER NOT NULL DEFAULT 0,"
	"  visual BLOB,"
	"  fps REAL NOT NULL,"
	"  silence_t1 REAL,"
	"  silence_t2 REAL,"
	"  speech_frames INTEGER NOT NULL,"
	"  source TEXT,"
	"  sha256 TEXT,"
	"  parent_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,"
	"  provenance TEXT,"
	"  created TEXT NOT NULL DEFAULT (datetime('now')),"
	"  CHECK (frames = audio_rows),"
	"  CHECK (visual_rows = 0 OR visual_rows = frames),"
	"  CHECK (length(audio) = 8 * audio_rows * audio_cols)"
	");"
	"CREATE TABLE segment ("
	"  set_id INTEGER NOT NULL REFERENCES featureset(id) ON DELETE CASCADE,"
	"  idx INTEGER NOT NULL,"
	"  first_frame INTEGER NOT NULL,"
	"  last_frame INTEGER NOT NULL,"
	"  label TEXT,"
	"  PRIMARY KEY (set_id, idx),"
	"  CHECK (first_frame <= last_frame)"
	");"
	"CREATE TABLE face ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  width INTEGER NOT NULL,"
	"  height INTEGER NOT NULL,"
	"  channels INTEGER NOT NULL CHECK (channels IN (1, 3)),"
	"  pixels BLOB NOT NULL,"
	"  vertices INTEGER NOT NULL,"
	"  triangles INTEGER NOT NULL,"
	"  mesh_xy BLOB NOT NULL,"	/* vertices x 2 doubles, 0-based px */
	"  mesh_tri BLOB NOT NULL,"	/* triangles x 3 int32 LE, 0-based */
	"  rig TEXT NOT NULL,"		/* 'ece417' or a rig file's text */
	"  source TEXT,"
	"  sha256 TEXT,"
	"  mesh_source TEXT,"
	"  mesh_sha256 TEXT,"
	"  created TEXT NOT NULL DEFAULT (datetime('now')),"
	"  CHECK (length(pixels) = width * height * channels)"
	");"
	"CREATE TABLE run ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  status TEXT NOT NULL"
	"    CHECK (status IN ('running', 'done', 'stopped', 'failed')),"
	"  algo TEXT NOT NULL,"
	"  hidden TEXT,"		/* '20' or '20,10'; NULL for ridge */
	"  nets INTEGER NOT NULL DEFAULT 1,"
	"  config TEXT NOT NULL,"	/* JSON: every training option */
	"  train_set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,"
	"  valid_set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,"
	"  train_set TEXT,"
	"  valid_set TEXT,"
	"  seed INTEGER,"
	"  pid INTEGER,"
	"  host TEXT,"
	"  started TEXT NOT NULL DEFAULT (datetime('now')),"
	"  updated TEXT,"
	"  finished TEXT,"
	"  epochs INTEGER NOT NULL DEFAULT 0,"
	"  max_epochs INTEGER,"
	"  elapsed_s REAL,"
	"  best_epoch INTEGER,"
	"  best_valid_mse REAL,"
	"  stop_reason TEXT,"
	"  weights TEXT"		/* the weights file text; NULL until set */
	");"
	"CREATE TABLE run_epoch ("
	"  run_id INTEGER NOT NULL REFERENCES run(id) ON DELETE CASCADE,"
	"  net INTEGER NOT NULL,"
	"  epoch INTEGER NOT NULL,"
	"  train_mse REAL,"
	"  valid_mse REAL,"
	"  mu REAL,"
	"  grad_norm REAL,"
	"  elapsed_s REAL,"
	"  PRIMARY KEY (run_id, net, epoch)"
	");"
	"CREATE TABLE evaluation ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT UNIQUE,"
	"  kind TEXT NOT NULL CHECK (kind IN ('eval', 'cv')),"
	"  run_id INTEGER REFERENCES run(id) ON DELETE CASCADE,"
	"  set_id INTEGER REFERENCES featureset(id) ON DELETE CASCADE,"
	"  run_name TEXT,"
	"  set_name TEXT,"
	"  frames INTEGER,"
	"  rmse_w REAL,"
	"  rmse_h1 REAL,"
	"  rmse_h2 REAL,"
	"  rmse REAL,"
	"  result TEXT NOT NULL,"	/* JSON, as "eval --json" prints it */
	"  created TEXT NOT NULL DEFAULT (datetime('now'))"
	");"
	"CREATE TABLE export ("
	"  id INTEGER PRIMARY KEY,"
	"  run_id INTEGER REFERENCES run(id) ON DELETE SET NULL,"
	"  set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,"
	"  face_id INTEGER REFERENCES face(id) ON DELETE SET NULL,"
	"  track TEXT NOT NULL,"	/* 'RUN on SET' or the track file */
	"  face_name TEXT,"
	"  path TEXT NOT NULL,"
	"  format TEXT NOT NULL,"
	"  frames INTEGER NOT NULL DEFAULT 0,"
	"  width INTEGER,"
	"  height INTEGER,"
	"  fps REAL,"
	"  status TEXT NOT NULL"
	"    CHECK (status IN ('running', 'done', 'incomplete')),"
	"  pid INTEGER,"
	"  host TEXT,"
	"  created TEXT NOT NULL DEFAULT (datetime('now')),"
	"  finished TEXT"
	");"
	"CREATE INDEX run_status ON run(status);"
	"CREATE INDEX evaluation_run ON evaluation(run_id);",
	/* A set's visual track derived from its sound (the phonetic track):
	 * how, with what settings, from which phones. */
	"CREATE TABLE visual_derivation ("
	"  set_id INTEGER PRIMARY KEY REFERENCES featureset(id) ON DELETE CASCADE,"
	"  kind TEXT NOT NULL CHECK (kind IN ('phonetic')),"
	"  settings TEXT NOT NULL,"	/* JSON object: the recogniser's */
	"  phones TEXT NOT NULL"	/* JSON array: phone, start, end, word */
	");",
};

const int store_migration_count =
    (int)(sizeof store_migrations / sizeof store_migrations[0]);
