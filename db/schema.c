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

	/*
	 * 1 -> 2: matrices and images move out of the rows that describe
	 * them into a table of their own, each with the SHA-256 of its bytes
	 * beside it, so that listing sets and faces reads no BLOB and a
	 * changed byte is found. Old BLOBs get ids 5 * owner id + slot
	 * (sets 0-1, faces 2-4), which are unique; later ones follow the
	 * largest. The tables are rebuilt with foreign keys off (migrate()
	 * checks them before it commits). The weights text of a run gets its
	 * checksum beside it. avanim_sha256() is registered by store_open().
	 */
	"CREATE TABLE blob ("
	"  id INTEGER PRIMARY KEY,"
	"  bytes INTEGER NOT NULL,"
	"  sha256 TEXT NOT NULL CHECK (length(sha256) = 64),"
	"  data BLOB NOT NULL"
	");"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT 5 * id, length(audio), avanim_sha256(audio), audio "
	"  FROM featureset;"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT 5 * id + 1, length(visual), avanim_sha256(visual), visual "
	"  FROM featureset WHERE visual IS NOT NULL;"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT 5 * id + 2, length(pixels), avanim_sha256(pixels), pixels "
	"  FROM face;"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT 5 * id + 3, length(mesh_xy), avanim_sha256(mesh_xy), mesh_xy "
	"  FROM face;"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT 5 * id + 4, length(mesh_tri), avanim_sha256(mesh_tri), "
	"  mesh_tri FROM face;"
	"CREATE TABLE featureset2 ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  frames INTEGER NOT NULL,"
	"  audio_rows INTEGER NOT NULL,"
	"  audio_cols INTEGER NOT NULL,"
	"  audio_blob INTEGER NOT NULL REFERENCES blob(id),"
	"  visual_rows INTEGER NOT NULL DEFAULT 0,"
	"  visual_cols INTEGER NOT NULL DEFAULT 0,"
	"  visual_blob INTEGER REFERENCES blob(id),"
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
	"  CHECK (visual_rows = 0 OR visual_rows = frames)"
	");"
	"INSERT INTO featureset2 SELECT id, name, frames, audio_rows, "
	"  audio_cols, 5 * id, visual_rows, visual_cols, "
	"  CASE WHEN visual IS NULL THEN NULL ELSE 5 * id + 1 END, fps, "
	"  silence_t1, silence_t2, speech_frames, source, sha256, parent_id, "
	"  provenance, created FROM featureset;"
	"DROP TABLE featureset;"
	"ALTER TABLE featureset2 RENAME TO featureset;"
	"CREATE TABLE face2 ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  width INTEGER NOT NULL,"
	"  height INTEGER NOT NULL,"
	"  channels INTEGER NOT NULL CHECK (channels IN (1, 3)),"
	"  pixels_blob INTEGER NOT NULL REFERENCES blob(id),"
	"  vertices INTEGER NOT NULL,"
	"  triangles INTEGER NOT NULL,"
	"  mesh_xy_blob INTEGER NOT NULL REFERENCES blob(id),"
	"  mesh_tri_blob INTEGER NOT NULL REFERENCES blob(id),"
	"  rig TEXT NOT NULL,"
	"  source TEXT,"
	"  sha256 TEXT,"
	"  mesh_source TEXT,"
	"  mesh_sha256 TEXT,"
	"  created TEXT NOT NULL DEFAULT (datetime('now'))"
	");"
	"INSERT INTO face2 SELECT id, name, width, height, channels, 5 * id + 2,"
	"  vertices, triangles, 5 * id + 3, 5 * id + 4, rig, source, sha256, "
	"  mesh_source, mesh_sha256, created FROM face;"
	"DROP TABLE face;"
	"ALTER TABLE face2 RENAME TO face;"
	"CREATE TRIGGER featureset_blobs AFTER DELETE ON featureset BEGIN"
	"  DELETE FROM blob WHERE id IN (old.audio_blob, old.visual_blob);"
	"END;"
	"CREATE TRIGGER face_blobs AFTER DELETE ON face BEGIN"
	"  DELETE FROM blob WHERE id IN (old.pixels_blob, old.mesh_xy_blob, "
	"  old.mesh_tri_blob);"
	"END;"
	"ALTER TABLE run ADD COLUMN weights_sha256 TEXT;"
	"UPDATE run SET weights_sha256 = avanim_sha256(weights) "
	"  WHERE weights IS NOT NULL;"
	/* An export whose files a later render into its folder removed is
	 * 'replaced' (replaced_by names that export). */
	"CREATE TABLE export2 ("
	"  id INTEGER PRIMARY KEY,"
	"  run_id INTEGER REFERENCES run(id) ON DELETE SET NULL,"
	"  set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,"
	"  face_id INTEGER REFERENCES face(id) ON DELETE SET NULL,"
	"  track TEXT NOT NULL,"
	"  face_name TEXT,"
	"  path TEXT NOT NULL,"
	"  format TEXT NOT NULL,"
	"  frames INTEGER NOT NULL DEFAULT 0,"
	"  width INTEGER,"
	"  height INTEGER,"
	"  fps REAL,"
	"  status TEXT NOT NULL"
	"    CHECK (status IN ('running', 'done', 'incomplete', 'replaced')),"
	"  pid INTEGER,"
	"  host TEXT,"
	"  created TEXT NOT NULL DEFAULT (datetime('now')),"
	"  finished TEXT,"
	"  replaced_by INTEGER"
	");"
	"INSERT INTO export2 SELECT *, NULL FROM export;"
	"DROP TABLE export;"
	"ALTER TABLE export2 RENAME TO export;",

	/* a face's own scale: its mouth width relative to the data's */
	"ALTER TABLE face ADD COLUMN scale REAL NOT NULL DEFAULT 1"
	"  CHECK (scale > 0);",

	/* the front end of a set's and a run's features (NULL: external),
	 * each frame's energy in dBFS, and the sound a set was made from */
	"ALTER TABLE featureset ADD COLUMN frontend TEXT;"
	"ALTER TABLE featureset ADD COLUMN energy BLOB;"	/* frames doubles */
	"ALTER TABLE featureset ADD COLUMN sound_set_id INTEGER"
	"  REFERENCES featureset(id) ON DELETE SET NULL;"
	"ALTER TABLE featureset ADD COLUMN sound_frame INTEGER NOT NULL"
	"  DEFAULT 0;"
	"ALTER TABLE run ADD COLUMN frontend TEXT;"
	"CREATE TABLE sound ("
	"  set_id INTEGER NOT NULL REFERENCES featureset(id) ON DELETE CASCADE,"
	"  idx INTEGER NOT NULL,"
	"  name TEXT NOT NULL,"		/* the file as it was given */
	"  sha256 TEXT NOT NULL,"
	"  frames INTEGER NOT NULL,"	/* the set's frames it makes */
	"  data BLOB NOT NULL,"		/* the file's bytes */
	"  PRIMARY KEY (set_id, idx)"
	");",

	/* A set's visual track derived from its sound (the phonetic track):
	 * how, with what settings, from which phones. */
	"CREATE TABLE visual_derivation ("
	"  set_id INTEGER PRIMARY KEY REFERENCES featureset(id) ON DELETE CASCADE,"
	"  kind TEXT NOT NULL CHECK (kind IN ('phonetic')),"
	"  settings TEXT NOT NULL,"	/* JSON object: the recogniser's */
	"  phones TEXT NOT NULL"	/* JSON array: phone, start, end, word */
	");",

	/* the SHA-256 of a set's energies, kept inline, as the blob table
	 * keeps one for the matrices */
	"ALTER TABLE featureset ADD COLUMN energy_sha256 TEXT;"
	"UPDATE featureset SET energy_sha256 = avanim_sha256(energy)"
	"  WHERE energy IS NOT NULL;",

	/* An evaluation may be a sync score ("eval --sync"): the table is
	 * rebuilt with the wider check, rows and ids kept. */
	"CREATE TABLE evaluation2 ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT UNIQUE,"
	"  kind TEXT NOT NULL CHECK (kind IN ('eval', 'cv', 'sync')),"
	"  run_id INTEGER REFERENCES run(id) ON DELETE CASCADE,"
	"  set_id INTEGER REFERENCES featureset(id) ON DELETE CASCADE,"
	"  run_name TEXT,"
	"  set_name TEXT,"
	"  frames INTEGER,"
	"  rmse_w REAL,"
	"  rmse_h1 REAL,"
	"  rmse_h2 REAL,"
	"  rmse REAL,"
	"  result TEXT NOT NULL,"
	"  created TEXT NOT NULL DEFAULT (datetime('now'))"
	");"
	"INSERT INTO evaluation2 SELECT id, name, kind, run_id, set_id, "
	"  run_name, set_name, frames, rmse_w, rmse_h1, rmse_h2, rmse, result, "
	"  created FROM evaluation;"
	"DROP TABLE evaluation;"
	"ALTER TABLE evaluation2 RENAME TO evaluation;"
	"CREATE INDEX evaluation_run ON evaluation(run_id);",

	/* when the trainer that wrote a run's pid started (clock ticks after
	 * boot, /proc/PID/stat field 22): a pid alone may name another
	 * process by the time somebody reads it */
	"ALTER TABLE run ADD COLUMN pid_start INTEGER;",

	/*
	 * A run's weights text becomes the last column of its row, after
	 * every column a listing reads: a row's values are stored in column
	 * order and the weights (megabytes) overflow into pages of their
	 * own, so a column after them could only be reached by reading
	 * through them. Listing runs then reads the runs' first pages
	 * alone, and whether a run has weights is in the row's header. The
	 * table is rebuilt with foreign keys off (migrate() checks them
	 * before it commits).
	 */
	"CREATE TABLE run2 ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  status TEXT NOT NULL"
	"    CHECK (status IN ('running', 'done', 'stopped', 'failed')),"
	"  algo TEXT NOT NULL,"
	"  hidden TEXT,"
	"  nets INTEGER NOT NULL DEFAULT 1,"
	"  config TEXT NOT NULL,"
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
	"  weights_sha256 TEXT,"
	"  frontend TEXT,"
	"  pid_start INTEGER,"
	"  weights TEXT"		/* the weights file text; NULL until set */
	");"
	"INSERT INTO run2 SELECT id, name, status, algo, hidden, nets, config, "
	"  train_set_id, valid_set_id, train_set, valid_set, seed, pid, host, "
	"  started, updated, finished, epochs, max_epochs, elapsed_s, "
	"  best_epoch, best_valid_mse, stop_reason, weights_sha256, frontend, "
	"  pid_start, weights FROM run;"
	"DROP TABLE run;"
	"ALTER TABLE run2 RENAME TO run;"
	"CREATE INDEX run_status ON run(status);",

	/*
	 * A run's weights move out of its row into the blob table, as the
	 * matrices and images did: the row keeps the BLOB's id
	 * (weights_blob), the BLOB the text's bytes and their SHA-256 (the
	 * one the row kept, so that weights damaged before stay found
	 * damaged). Listing runs then reads rows of a few hundred bytes.
	 * The new BLOBs' ids follow the largest (the largest + the run's
	 * id). Every insert and update of a run stamps its row's changed
	 * column with the next value of the counter in change_counter, and
	 * a delete moves the counter too: a reader that saw the counter at
	 * n rereads only the rows changed after n (index run_changed), and
	 * knows from the counter alone whether any run changed. The table
	 * is rebuilt with foreign keys off (migrate() checks them before
	 * it commits).
	 */
	"CREATE TEMP TABLE run_weights_blob ("
	"  run_id INTEGER PRIMARY KEY,"
	"  blob_id INTEGER NOT NULL"
	");"
	"INSERT INTO temp.run_weights_blob SELECT id, "
	"  (SELECT coalesce(max(id), 0) FROM blob) + id FROM run "
	"  WHERE weights IS NOT NULL;"
	"INSERT INTO blob (id, bytes, sha256, data) "
	"  SELECT w.blob_id, length(CAST(r.weights AS BLOB)), "
	"  CASE WHEN length(r.weights_sha256) = 64 THEN r.weights_sha256 "
	"  ELSE avanim_sha256(r.weights) END, CAST(r.weights AS BLOB) "
	"  FROM run r JOIN temp.run_weights_blob w ON w.run_id = r.id;"
	"CREATE TABLE run2 ("
	"  id INTEGER PRIMARY KEY,"
	"  name TEXT NOT NULL UNIQUE,"
	"  status TEXT NOT NULL"
	"    CHECK (status IN ('running', 'done', 'stopped', 'failed')),"
	"  algo TEXT NOT NULL,"
	"  hidden TEXT,"
	"  nets INTEGER NOT NULL DEFAULT 1,"
	"  config TEXT NOT NULL,"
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
	"  frontend TEXT,"
	"  pid_start INTEGER,"
	"  weights_blob INTEGER REFERENCES blob(id),"	/* NULL until set */
	"  changed INTEGER NOT NULL DEFAULT 0"
	");"
	"INSERT INTO run2 SELECT id, name, status, algo, hidden, nets, config, "
	"  train_set_id, valid_set_id, train_set, valid_set, seed, pid, host, "
	"  started, updated, finished, epochs, max_epochs, elapsed_s, "
	"  best_epoch, best_valid_mse, stop_reason, frontend, pid_start, "
	"  (SELECT blob_id FROM temp.run_weights_blob WHERE run_id = run.id), "
	"  id FROM run;"
	"DROP TABLE temp.run_weights_blob;"
	"DROP TABLE run;"
	"ALTER TABLE run2 RENAME TO run;"
	"CREATE INDEX run_status ON run(status);"
	"CREATE INDEX run_changed ON run(changed);"
	"CREATE TABLE change_counter ("
	"  name TEXT PRIMARY KEY,"
	"  n INTEGER NOT NULL"
	");"
	"INSERT INTO change_counter VALUES ('run', "
	"  (SELECT coalesce(max(id), 0) FROM run));"
	"CREATE TRIGGER run_insert_changed AFTER INSERT ON run BEGIN"
	"  UPDATE change_counter SET n = n + 1 WHERE name = 'run';"
	"  UPDATE run SET changed = (SELECT n FROM change_counter WHERE "
	"  name = 'run') WHERE id = new.id;"
	"END;"
	/* the stamp's own update passes (recursive triggers are off, and
	 * it changes changed) */
	"CREATE TRIGGER run_update_changed AFTER UPDATE ON run "
	"  WHEN new.changed IS old.changed BEGIN"
	"  UPDATE change_counter SET n = n + 1 WHERE name = 'run';"
	"  UPDATE run SET changed = (SELECT n FROM change_counter WHERE "
	"  name = 'run') WHERE id = new.id;"
	"END;"
	"CREATE TRIGGER run_weights_replaced AFTER UPDATE OF weights_blob ON "
	"  run WHEN old.weights_blob IS NOT new.weights_blob BEGIN"
	"  DELETE FROM blob WHERE id = old.weights_blob;"
	"END;"
	"CREATE TRIGGER run_deleted AFTER DELETE ON run BEGIN"
	"  DELETE FROM blob WHERE id = old.weights_blob;"
	"  UPDATE change_counter SET n = n + 1 WHERE name = 'run';"
	"END;",
};

const int store_migration_count =
    (int)(sizeof store_migrations / sizeof store_migrations[0]);
