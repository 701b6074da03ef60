#!/bin/sh
# A store of schema version 9 (each run's weights text in its row) is
# upgraded: the weights move to the blob table byte for byte (weights
# export before and after are the same file), weights damaged before are
# still found damaged, a run without weights still has none, check
# passes, a deleted run takes its weights with it, a run trained after
# gets weights of its own, and merge brings a run's weights along. The
# run change count moves with every insert, update and delete of a run.
. "$top_srcdir/tests/lib.sh"
. "$top_srcdir/tests/old-store.sh"
need_course
command -v sqlite3 >/dev/null 2>&1 || skip "the sqlite3 program is missing"

course_store
av train --train mp5/train --valid mp5/validate --algo ridge --name r
expect_rc 0 "a ridge run"
av train --train mp5/train --valid mp5/validate --algo adam --hidden 3 \
    --epochs 5 --committee 2 --name a
expect_rc 0 "a small network run"
av train --train mp5/train --valid mp5/validate --algo ridge --name gone
expect_rc 0 "a run to take the weights from"
for k in r a; do
	av weights export $k -o "$TMP/$k.before"
	expect_rc 0 "weights export $k"
done

cp "$DB" "$TMP/new.db"
store_to_v9 "$DB"
sqlite3 "$DB" "UPDATE run SET status = 'failed', weights = NULL, weights_sha256 = NULL
    WHERE name = 'gone'"
[ "$(sqlite3 "$DB" "PRAGMA user_version")" = 9 ] &&
    [ "$(sqlite3 "$DB" "SELECT count(*) FROM run WHERE length(weights) > 1000")" = 2 ] &&
	pass "a store of schema 9 with the weights in the runs' rows" ||
	fail "could not make the schema 9 store"
cp "$DB" "$TMP/old.db"

av list runs
expect_rc 0 "list on the old store"
expect_err_line "upgraded the store from schema version 9 to" "list says it upgraded"
cols=$(sqlite3 "$DB" "SELECT group_concat(name) FROM pragma_table_info('run') WHERE name LIKE 'weights%'")
[ "$cols" = weights_blob ] && pass "the run rows hold a blob id, no weights" ||
	fail "the run's weights columns are: $cols"
for k in r a; do
	av weights export $k -o "$TMP/$k.after"
	expect_rc 0 "weights export $k after the upgrade"
	cmp -s "$TMP/$k.before" "$TMP/$k.after" &&
		pass "$k: the weights are the same bytes" ||
		fail "$k: the weights changed in the upgrade"
done
av show gone --json
expect_out '"has_weights": *false' "the run without weights has none"
av check --quiet
expect_rc 0 "check passes on the upgraded store"

# weights damaged before the upgrade are found damaged after
cp "$TMP/old.db" "$TMP/bad.db"
sqlite3 "$TMP/bad.db" "UPDATE run SET weights = replace(weights, '0', '1') WHERE name = 'r'"
"$AVANIM" -d "$TMP/bad.db" weights export r -o "$TMP/bad.txt" >/dev/null 2>"$TMP/err"
rc=$?
expect_rc 1 "weights export of weights damaged before the upgrade"
grep -q "upgraded the store" "$TMP/err" && sed -i '/upgraded the store/d' "$TMP/err"
expect_err_line "run 'r': the weights are damaged" "one line names the run"
"$AVANIM" -d "$TMP/bad.db" check --quiet >"$TMP/out" 2>&1
rc=$?
expect_rc 1 "check on the damaged weights"
expect_out "run 'r': the weights are damaged" "check names the run"

# the change count moves with each insert, update and delete of a run
count() { sqlite3 "$DB" "SELECT n FROM change_counter WHERE name = 'run'"; }
c0=$(count)
blobs0=$(sqlite3 "$DB" "SELECT count(*) FROM blob")
av train --train mp5/train --valid mp5/validate --algo ridge --name later
expect_rc 0 "a run after the upgrade"
c1=$(count)
later=$(sqlite3 "$DB" "SELECT changed FROM run WHERE name = 'later'")
[ "$c1" -gt "$c0" ] && [ "$later" = "$c1" ] &&
    [ "$(sqlite3 "$DB" "SELECT count(*) FROM run WHERE changed > $c0")" = 1 ] &&
	pass "the new run is the one run changed after count $c0" ||
	fail "change count $c0 -> $c1, the new run's $later"
av weights export later -o "$TMP/later.txt"
expect_rc 0 "the later run has weights"
av delete r
expect_rc 0 "delete r"
[ "$(count)" -gt "$c1" ] && pass "a delete moves the change count" ||
	fail "the change count stayed at $c1 after a delete"
[ "$(sqlite3 "$DB" "SELECT count(*) FROM blob")" = "$blobs0" ] &&
	pass "the deleted run's weights went with it (one BLOB in, one out)" ||
	fail "blobs: $blobs0 before, $(sqlite3 "$DB" "SELECT count(*) FROM blob") after"
av check --quiet
expect_rc 0 "check passes after the delete (no weights left behind)"
cmp -s "$TMP/a.before" "$TMP/a.after" && av weights export a -o "$TMP/a.again" &&
    cmp -s "$TMP/a.before" "$TMP/a.again" &&
	pass "the other run's weights are untouched" ||
	fail "a's weights changed after the delete"

# merge brings a run's weights along, into a store whose blob ids differ
DB2="$TMP/into.db"
"$AVANIM" -d "$DB2" init >/dev/null &&
"$AVANIM" -d "$DB2" import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name m2 >/dev/null &&
"$AVANIM" -d "$DB2" import mat "$MAT" --name mp5 >/dev/null ||
	fail "could not make the store to merge into"
"$AVANIM" -d "$DB2" merge "$DB" >"$TMP/out" 2>"$TMP/err" ||
	fail "merge: $(cat "$TMP/err")"
"$AVANIM" -d "$DB2" weights export a -o "$TMP/a.merged" 2>"$TMP/err" &&
    cmp -s "$TMP/a.before" "$TMP/a.merged" &&
	pass "the merged run's weights are the same bytes" ||
	fail "merged weights: $(cat "$TMP/err")"
"$AVANIM" -d "$DB2" check --quiet >"$TMP/out" 2>&1 &&
	pass "check passes on the merged store" || fail "check after merge: $(cat "$TMP/out")"
finish
