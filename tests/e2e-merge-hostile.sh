#!/bin/sh
# merge as a careless hand or a shared cluster gives it shards: the store
# itself (by its path, another path to it, a symlink), the same shard
# twice, a shard whose run is still running there (left out, and said
# so), files that are no shard (empty, a folder, not SQLite, a newer
# schema), and a store another process keeps locked: each ends as merge
# promises, with one line naming the file and what is wrong when it is
# refused, and the store as it was.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"

ridge_eval_store

# --- the store itself --------------------------------------------------------
ln -s "$DB" "$TMP/link.db"
mkdir "$TMP/sub"
store_dump "$TMP/self.before"
for shard in "$DB" "$TMP/link.db" "$TMP/sub/../store.db"; do
	av merge "$shard"
	expect_rc 0 "merge the store into itself as $shard"
	expect_out "0 sets, 0 runs, 0 evaluations, 0 exports added" \
		"$shard: nothing is added"
done
store_dump "$TMP/self.after"
cmp -s "$TMP/self.before" "$TMP/self.after" &&
	pass "merging the store into itself leaves it as it was" ||
	fail "merging the store into itself changed it"
av check
expect_rc 0 "check passes after merging the store into itself"

# --- the same shard twice ---------------------------------------------------
cp "$DB" "$TMP/shard.db"
"$AVANIM" -d "$TMP/fresh.db" init >/dev/null
"$AVANIM" -d "$TMP/fresh.db" merge "$TMP/shard.db" "$TMP/shard.db" \
	>"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "merge one shard named twice"
expect_out "3 sets, 1 run, 1 evaluation, 0 exports added" "it is merged once"
[ "$("$AVANIM" -d "$TMP/fresh.db" list runs --json | grep -c '"name": "r1"')" -eq 1 ] &&
	pass "the run is there once" || fail "runs: $("$AVANIM" -d "$TMP/fresh.db" list runs)"

# --- a run still running in its shard -----------------------------------------
# (on another host, so that nothing here takes it for dead)
cp "$DB" "$TMP/running.db"
sqlite3 "$TMP/running.db" "UPDATE run SET status = 'running', pid = $$,
    host = 'elsewhere' WHERE name = 'r1'; DELETE FROM evaluation"
"$AVANIM" -d "$TMP/fresh2.db" init >/dev/null
"$AVANIM" -d "$TMP/fresh2.db" merge "$TMP/running.db" >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "merge a shard whose run is running"
expect_out "3 sets, 0 runs" "the running run is not merged"
expect_out "^left out 1 run that is still running in its shard: merge again once it has finished$" \
	"merge says it left the running run out"
# delete in the shard refuses the run, naming where it trains
"$AVANIM" -d "$TMP/running.db" delete r1 >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "delete a run that trains on another host"
expect_err_line "run 'r1' is training \(pid [0-9]+ on elsewhere\)" \
	"delete names the host the run trains on"
sqlite3 "$TMP/running.db" "UPDATE run SET status = 'done' WHERE name = 'r1'"
"$AVANIM" -d "$TMP/fresh2.db" merge "$TMP/running.db" >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "merge it again once the run is done"
expect_out "0 sets, 1 run, 0 evaluations" "the run is merged then"
grep -q "left out" "$TMP/out" && fail "merge still says it left a run out" ||
	pass "nothing is left out then"

# --- files that are no shard ------------------------------------------------
: >"$TMP/empty.db"
mkdir "$TMP/folder.db"
printf 'not a store, only text\n' >"$TMP/text.db"
cp "$DB" "$TMP/newer.db"
sqlite3 "$TMP/newer.db" "PRAGMA user_version = 99"
expect_refused "merge: .*empty.db: an empty file, not a store" \
	"merge an empty file" merge "$TMP/empty.db"
expect_refused "merge: .*folder.db: not a regular file \(a directory\)" \
	"merge a folder" merge "$TMP/folder.db"
expect_refused "merge: .*text.db: not an avanim store" \
	"merge a text file" merge "$TMP/text.db"
expect_refused "merge: .*newer.db: store has schema version 99, newer" \
	"merge a shard of a newer schema" merge "$TMP/newer.db"
# a good shard before a bad one adds nothing either
cp "$DB" "$TMP/more.db"
"$AVANIM" -d "$TMP/more.db" train --train mp5/validate --valid mp5/validate \
	--algo ridge --name r2 >/dev/null 2>&1 || fail "a run more in a shard"
expect_refused "merge: .*text.db: not an avanim store" \
	"merge a good shard and a bad one" merge "$TMP/more.db" "$TMP/text.db"
av merge "$TMP/more.db"
expect_out "0 sets, 1 run, 0 evaluations" "the good shard alone is merged"

# --- a store another process is writing to ----------------------------------
# (SQLite's busy answer once its wait is over, from the fault points of
# --enable-fault-injection: the wait itself is 30 s)
if [ "${AVANIM_FAULTS:-no}" = yes ]; then
	store_dump "$TMP/busy.before"
	AVANIM_FAULT=busy:3 "$AVANIM" -d "$DB" merge "$TMP/more.db" \
		>"$TMP/out" 2>"$TMP/err"
	rc=$?
	expect_rc 1 "merge into a store that stays locked"
	expect_err_line "^avanim: merge: .*store.db: .*database is locked \(another process is writing to it: try again when it is done\)$" \
		"the message says another process is writing to the store"
	store_dump "$TMP/busy.after"
	cmp -s "$TMP/busy.before" "$TMP/busy.after" &&
		pass "the locked store is as it was" || fail "the locked store changed"
else
	skip_part "a locked store (built without --enable-fault-injection)"
fi
finish
