#!/bin/sh
# import --replace of a set by the same frames keeps the set's
# evaluations (linked to the new set: delete takes them along); a set
# replaced by other frames takes its evaluations with it, as delete
# does. check passes after either.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"

ridge_eval_store
evals() { sqlite3 "$DB" "SELECT count(*) FROM evaluation e JOIN featureset s ON s.id = e.set_id WHERE s.name = 'mp5/validate'"; }

av import mat "$MAT" --name mp5 --replace
expect_rc 0 "import the same MAT-file again with --replace"
[ "$(evals)" = 1 ] && pass "the evaluation of the same frames is kept, on the new set" ||
	fail "evaluations of mp5/validate after the replace: $(evals)"
av show eval-1
expect_out "^set +mp5/validate" "show gives the evaluation as before"
av check
expect_rc 0 "check passes after the replace"

# Other frames under the name: the evaluation measured the old ones.
awk 'BEGIN { for (t = 0; t < 40; t++) { for (c = 0; c < 60; c++) printf "%s%.6f", c ? "," : "", sin(t / (c + 2)); print "" } }' >"$TMP/a.csv"
av import csv --audio "$TMP/a.csv" --name mp5/validate --replace
expect_rc 0 "replace mp5/validate by other frames"
[ "$(sqlite3 "$DB" 'SELECT count(*) FROM evaluation')" = 0 ] &&
	pass "the evaluation of the old frames went with them" ||
	fail "evaluations left: $(sqlite3 "$DB" 'SELECT id, set_id, set_name FROM evaluation')"
av check
expect_rc 0 "check passes after the replace by other frames"
finish
