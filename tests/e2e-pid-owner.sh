#!/bin/sh
# A recorded pid is signalled only when it is the trainer that wrote it:
# a run left "running" whose pid now belongs to another process (a reused
# pid, or a store copied from a host of the same name) becomes failed
# when the store is opened and on delete --force, and that process lives.
. "$top_srcdir/tests/lib.sh"
command -v sqlite3 >/dev/null 2>&1 || skip "sqlite3 is needed to write a run row"

av init
expect_rc 0 "init"
# The unrelated process that has the pid now.
sleep 300 >/dev/null 2>&1 </dev/null &
OTHER=$!
HOST=$(uname -n)

# ghost NAME: a running run whose recorded trainer started at tick 1
# with $OTHER's pid on this host.
ghost() {
	sqlite3 "$DB" "INSERT INTO run (name, status, algo, config, pid, host, \
pid_start) VALUES ('$1', 'running', 'ridge', '{}', $OTHER, '$HOST', 1)" ||
		fail "cannot write the run row $1"
}

alive() {
	if kill -0 "$OTHER" 2>/dev/null; then pass "$1: the other process lives"
	else fail "$1: the other process was signalled"; fi
}

ghost reused
av list runs
expect_rc 0 "list"
if grep -Eq "^reused +failed" "$TMP/out" ||
    grep -E "reused" "$TMP/out" | grep -q failed; then
	pass "a run whose pid is another process's is failed on open"
else
	fail "list: $(cat "$TMP/out")"
fi
[ "$(sqlite3 "$DB" "SELECT stop_reason FROM run WHERE name = 'reused'")" = \
    "process died" ] && pass "its reason is that the process died" ||
	fail "reason: $(sqlite3 "$DB" "SELECT stop_reason FROM run WHERE name = 'reused'")"
alive "open"

ghost copied
av delete --force copied
expect_rc 0 "delete --force a run whose pid is another process's"
alive "delete --force"
[ "$(sqlite3 "$DB" "SELECT count(*) FROM run WHERE name = 'copied'")" = 0 ] &&
	pass "the run is deleted" || fail "the run is still there"

# (e2e-cli stops a live trainer with delete --force: it is signalled.)
n=$(sqlite3 "$DB" "SELECT count(*) FROM pragma_table_info('run') WHERE name = 'pid_start'")
[ "$n" = 1 ] && pass "runs have a pid_start column" || fail "no pid_start column"
kill "$OTHER"
wait "$OTHER" 2>/dev/null
finish
