# old-store.sh: stores of older schemas, made from today's, for the tests
# of upgrades; source it after lib.sh.

# store_to_v9 DB: the store DB (this schema) as schema version 9 had it:
# each run's weights text back in its row (weights, last) with its
# SHA-256 beside it (weights_sha256), no weights in the blob table, no
# change counter.
store_to_v9() {
	sqlite3 "$1" "PRAGMA foreign_keys = OFF;
	BEGIN;
	DROP TRIGGER run_insert_changed;
	DROP TRIGGER run_update_changed;
	DROP TRIGGER run_weights_replaced;
	DROP TRIGGER run_deleted;
	DROP TABLE change_counter;
	CREATE TABLE run9 (
	  id INTEGER PRIMARY KEY,
	  name TEXT NOT NULL UNIQUE,
	  status TEXT NOT NULL
	    CHECK (status IN ('running', 'done', 'stopped', 'failed')),
	  algo TEXT NOT NULL,
	  hidden TEXT,
	  nets INTEGER NOT NULL DEFAULT 1,
	  config TEXT NOT NULL,
	  train_set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,
	  valid_set_id INTEGER REFERENCES featureset(id) ON DELETE SET NULL,
	  train_set TEXT,
	  valid_set TEXT,
	  seed INTEGER,
	  pid INTEGER,
	  host TEXT,
	  started TEXT NOT NULL DEFAULT (datetime('now')),
	  updated TEXT,
	  finished TEXT,
	  epochs INTEGER NOT NULL DEFAULT 0,
	  max_epochs INTEGER,
	  elapsed_s REAL,
	  best_epoch INTEGER,
	  best_valid_mse REAL,
	  stop_reason TEXT,
	  weights_sha256 TEXT,
	  frontend TEXT,
	  pid_start INTEGER,
	  weights TEXT
	);
	INSERT INTO run9 SELECT r.id, name, status, algo, hidden, nets, config,
	  train_set_id, valid_set_id, train_set, valid_set, seed, pid, host,
	  started, updated, finished, epochs, max_epochs, elapsed_s,
	  best_epoch, best_valid_mse, stop_reason, b.sha256, frontend,
	  pid_start, CAST(b.data AS TEXT)
	  FROM run r LEFT JOIN blob b ON b.id = r.weights_blob;
	DELETE FROM blob WHERE id IN (SELECT weights_blob FROM run);
	DROP TABLE run;
	ALTER TABLE run9 RENAME TO run;
	CREATE INDEX run_status ON run(status);
	PRAGMA user_version = 9;
	COMMIT;"
}
