#!/bin/sh
# Names with control characters, weights that cannot give finite
# outputs, and deleting a run while it trains: each refused with one line
# and the store exactly as it was; what the store already holds is
# printed safely.
. "$top_srcdir/tests/lib.sh"
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"
command -v python3 >/dev/null || skip "python3 is needed to check JSON"

av init
awk 'BEGIN { for (t = 0; t < 300; t++) { for (c = 0; c < 6; c++) printf "%s%.6f", c ? "," : "", sin(t / (c + 2)); print "" } }' >"$TMP/a.csv"
awk 'BEGIN { for (t = 0; t < 300; t++) printf "%.6f,%.6f,%.6f\n", 2 * sin(t / 5), -cos(t / 7), (t % 3) / 3 }' >"$TMP/v.csv"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name s
expect_rc 0 "a set"
av train --train s --valid s --hidden 3 --epochs 3 --name r
expect_rc 0 "a run"
av weights export r -o "$TMP/w.txt"
expect_rc 0 "its weights"

# --- names -----------------------------------------------------------------
# refused_name WHAT ARGS...: a usage error (exit 2) naming the rule, the
# store unchanged.
refused_name() {
	_what=$1
	shift
	store_dump "$TMP/before"
	av "$@"
	expect_rc 2 "$_what"
	grep -Eq -- "--name (is not valid UTF-8|holds a control character|holds a space|of [0-9]+ bytes is longer)" "$TMP/err" &&
		pass "$_what: the rule is named" || fail "$_what: $(head -c 300 "$TMP/err")"
	if LC_ALL=C grep -q "$(printf '\033')" "$TMP/err"; then fail "$_what: the message echoes an escape"
	else pass "$_what: the message is safe to print"; fi
	store_dump "$TMP/after"
	cmp -s "$TMP/before" "$TMP/after" && pass "$_what: store unchanged" || fail "$_what: the store changed"
}
esc=$(printf 'a\033[2J\033]0;pwned\007b')
for bad in "$esc" "$(printf 'tab\there')" "$(printf 'c1\302\233x')" "$(printf 'bad\377utf8')" \
    "two words" "$(awk 'BEGIN { while (n++ < 201) printf "x" }')"; do
	refused_name "import csv of a bad name" import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name "$bad"
	refused_name "train of a bad name" train --train s --valid s --hidden 3 --epochs 1 --name "$bad"
	refused_name "weights import of a bad name" weights import "$TMP/w.txt" --name "$bad"
	refused_name "split into a bad name" split s --train 0-0 --name "$bad"
done
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name "$(printf 'caf\303\251\342\200\224ok')"
expect_rc 0 "a name of printable UTF-8"
# A name that the store holds already (an older avanim, another client).
sqlite3 "$DB" "UPDATE featureset SET name = CAST(x'41ff1b5b324a1b5d303b7077016e6564074209' AS TEXT) WHERE name = 's'"
av list
expect_rc 0 "list with a hostile name in the store"
if tr -d '\n' <"$TMP/out" | LC_ALL=C grep -q "$(printf '[\001-\011\013-\037\177]')"; then
	fail "list printed a control character"
else
	pass "list prints no control character"
fi
expect_out 'A\\xFF\\x1B\[2J' "list escapes the bytes"
for what in "list --json" "show r --json" "list sets --json"; do
	# shellcheck disable=SC2086
	av $what
	if python3 -c 'import json, sys; json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))' "$TMP/out" 2>/dev/null; then
		pass "$what is valid UTF-8 JSON"
	else
		fail "$what is not valid UTF-8 JSON"
	fi
done

# --- weights that cannot give finite outputs ------------------------------
# (the first value of the first network's line; a joint network has more)
sed '0,/^out_max [^ ]*/s//out_max 1e308/' "$TMP/w.txt" >"$TMP/w308.txt"
sed '0,/^out_min [^ ]*/s//out_min -1e300/' "$TMP/w.txt" >"$TMP/wmin.txt"
sed '0,/^in_max [^ ]*/s//in_max 1e7/' "$TMP/w.txt" >"$TMP/win.txt"
sed '0,/^out_max [^ ]*/s//out_max -5/' "$TMP/w.txt" >"$TMP/wrev.txt"
awk '/^layer 1$/ && !done { print; getline; $1 = "1e200"; done = 1 } { print }' "$TMP/w.txt" >"$TMP/wbig.txt"
for f in w308 wmin win wrev wbig; do
	expect_refused "$f.txt: (line [0-9]+: output 1: minimum above maximum|network 1: .*(beyond|range))" "weights import of $f" weights import "$TMP/$f.txt" --name "$f"
done
av weights import "$TMP/w.txt" --name again
expect_rc 0 "the sound weights still import"
# A stored run whose weights were changed to overflow (with a checksum
# that matches): predict, eval and render refuse it with one line instead
# of writing inf.
python3 - "$DB" <<'PY'
import hashlib, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
(b, w) = db.execute("SELECT b.id, CAST(b.data AS TEXT) FROM run r JOIN blob b "
                    "ON b.id = r.weights_blob WHERE r.name = 'again'").fetchone()
lines = w.split("\n")
i = next(k for k, l in enumerate(lines) if l.startswith("out_max "))
parts = lines[i].split(" ")
parts[1] = "9e307"
lines[i] = " ".join(parts)
w = "\n".join(lines)
db.execute("UPDATE blob SET data = ?, bytes = ?, sha256 = ? WHERE id = ?",
           (w.encode(), len(w.encode()), hashlib.sha256(w.encode()).hexdigest(), b))
db.commit()
PY
ok="$(printf 'caf\303\251\342\200\224ok')"
expect_refused "again: weights: network 1: the range of output 1" "predict with overflowing weights" predict again --on "$ok"
expect_refused "again: .*network 1: the range of output 1" "eval with overflowing weights" eval again --on "$ok"

# --- deleting a run while it trains -----------------------------------------
awk 'BEGIN { for (t = 0; t < 3000; t++) { for (c = 0; c < 6; c++) printf "%s%.6f", c ? "," : "", sin(t / (c + 2)); print "" } }' >"$TMP/big-a.csv"
awk 'BEGIN { for (t = 0; t < 3000; t++) printf "%.6f,%.6f,%.6f\n", 2 * sin(t / 5), -cos(t / 7), (t % 3) / 3 }' >"$TMP/big-v.csv"
av import csv --audio "$TMP/big-a.csv" --visual "$TMP/big-v.csv" --name big
"$AVANIM" -d "$DB" train --train big --valid big --hidden 40 --epochs 100000 --goal 0 --name long >/dev/null 2>"$TMP/long.err" &
pid=$!
i=0
until [ "$(sqlite3 "$DB" "SELECT epochs > 0 FROM run WHERE name = 'long' AND status = 'running'" 2>/dev/null)" = 1 ]; do
	i=$((i + 1))
	[ "$i" -gt 600 ] && break
	sleep 0.1
done
# (the trainer writes its epochs meanwhile, so the store is compared
# without them)
sqlite3 "$DB" "SELECT name FROM featureset UNION ALL SELECT name FROM run ORDER BY 1" >"$TMP/names.before"
av delete r long
expect_rc 1 "delete of a training run"
expect_err_line "run 'long' is training \(pid $pid on [^)]*\).*--force" "delete of a training run: message"
sqlite3 "$DB" "SELECT name FROM featureset UNION ALL SELECT name FROM run ORDER BY 1" >"$TMP/names.after"
cmp -s "$TMP/names.before" "$TMP/names.after" && pass "nothing was deleted" || fail "delete was partial"
av delete --force long
expect_rc 0 "delete --force of a training run"
grep -q "stopping run long (pid $pid)" "$TMP/err" && pass "delete --force says it stops the run" ||
	fail "delete --force did not say so: $(cat "$TMP/err")"
wait "$pid"
rc=$?
[ "$rc" -le 1 ] && pass "the trainer stopped cleanly (exit $rc)" || fail "the trainer died: exit $rc"
grep -q "FOREIGN KEY" "$TMP/long.err" && fail "the trainer hit a missing run: $(cat "$TMP/long.err")" ||
	pass "the trainer never found its run gone"
[ "$(sqlite3 "$DB" "SELECT count(*) FROM run WHERE name = 'long'")" = 0 ] && pass "the run is deleted" ||
	fail "the run is still there"
[ "$(sqlite3 "$DB" 'PRAGMA integrity_check')" = ok ] && pass "integrity" || fail "the store is damaged"
av check --quiet
expect_rc 1 "check on a store with a hostile name"
expect_out "problem: set A.*name is not valid UTF-8" "check names the bad name"
expect_out "problem: run again: .*range of output 1" "check names the overflowing weights"
finish
