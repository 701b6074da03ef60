#!/bin/sh
# The store refuses a file that is not an avanim store before writing a
# byte (a foreign SQLite database, an empty file, a schema version avanim
# never wrote, a file that is not SQLite), and check finds damage inside
# the stored matrices: 40 byte flips at random offsets with a fixed seed,
# and a text where a number belongs; a store where there is no folder
# for it is refused naming the folder.
. "$top_srcdir/tests/lib.sh"
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"

# bytes_same WHAT FILE BEFORE: the file has exactly the bytes it had.
bytes_same() {
	if cmp -s "$2" "$3"; then pass "$1: file unchanged"
	else fail "$1: the file changed"; fi
	if [ -e "$2-wal" ] || [ -e "$2-journal" ]; then
		fail "$1: a journal was made beside it"
	else pass "$1: no journal beside it"; fi
}

# refused_file WHAT PATTERN FILE ARGS...: avanim -d FILE ARGS exits 1
# with one line matching PATTERN, and FILE is byte for byte as it was.
refused_file() {
	_what=$1 _pat=$2 _f=$3
	shift 3
	cp "$_f" "$TMP/file.before"
	"$AVANIM" -d "$_f" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	expect_rc 1 "$_what"
	expect_err_line "$_pat" "$_what: message"
	bytes_same "$_what" "$_f" "$TMP/file.before"
}

# --- a foreign SQLite file --------------------------------------------------
F="$TMP/other.db"
sqlite3 "$F" "CREATE TABLE notes (t TEXT); INSERT INTO notes VALUES ('mine');
    PRAGMA user_version = 1"
for cmd in list check "show x" "delete x" init; do
	# shellcheck disable=SC2086
	refused_file "$cmd on a foreign SQLite file" "other.db: not an avanim store" "$F" $cmd
done
[ "$(sqlite3 "$F" 'PRAGMA journal_mode')" = delete ] &&
	pass "the foreign file's journal mode is untouched" ||
	fail "the foreign file was switched to another journal mode"
sqlite3 "$F" "CREATE TABLE featureset (x)"
refused_file "a foreign file with a table named like avanim's" "not an avanim store" "$F" list
"$AVANIM" -d "$TMP/plain.db" init >/dev/null
sqlite3 "$TMP/plain.db" "PRAGMA application_id = 1234"
refused_file "another program's application_id" "application_id 1234" "$TMP/plain.db" list

# --- init where there is no folder for the store ------------------------
"$AVANIM" -d "$TMP/no such folder/s.db" init >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "init in a folder that does not exist"
expect_err_line "cannot open the store: there is no folder .*/no such folder$" \
	"init names the missing folder"
: >"$TMP/plainfile"
"$AVANIM" -d "$TMP/plainfile/s.db" init >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "init under a file"
expect_err_line "plainfile is not a folder$" "init says the file is no folder"
# A path that ends in a slash names a folder, not the store's file:
# refused, and no file made of the folder's name.
"$AVANIM" -d "$TMP/newdir/" init >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "init of a path that ends in a slash"
expect_err_line "newdir/: not a file name \(the store is a file: name it, as DIR/avanim.db\)$" \
	"init says the store needs a file name"
[ ! -e "$TMP/newdir" ] && pass "no file is made of the folder's name" ||
	fail "init of DIR/ made $(ls -ld "$TMP/newdir")"
"$AVANIM" -d "" list >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "list of an empty store path"
expect_err_line "^avanim: list: : not a file name" "an empty path is no file name"

# --- an empty file, a file that is not SQLite -----------------------------
: >"$TMP/empty.db"
for cmd in list check; do
	refused_file "$cmd on an empty file" "empty.db: an empty file, not a store.*avanim init" "$TMP/empty.db" $cmd
done
"$AVANIM" -d "$TMP/empty.db" init >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "init makes a store of an empty file"
printf 'SQLite format 3\000 but not really, just a text file.\n' >"$TMP/text.db"
refused_file "a file that only looks like SQLite" "text.db: not an avanim store" "$TMP/text.db" list
head -c 8192 /dev/zero | tr '\000' 'x' >"$TMP/x.db"
refused_file "a file of x" "x.db: not an avanim store" "$TMP/x.db" init

# init --force adds a store to an SQLite database of another program and
# keeps what it held; it never takes a file that is not SQLite.
sqlite3 "$TMP/take.db" "CREATE TABLE notes (t TEXT); INSERT INTO notes VALUES ('kept')"
"$AVANIM" -d "$TMP/take.db" init --force >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "init --force on a foreign SQLite database"
[ "$(sqlite3 "$TMP/take.db" 'SELECT t FROM notes')" = kept ] &&
	pass "init --force kept the other program's table" ||
	fail "init --force lost the other program's rows"
"$AVANIM" -d "$TMP/take.db" list >/dev/null 2>&1 && pass "then it is a store" ||
	fail "after init --force it is still not a store"
expect_out "^added a store's tables to .*take.db" "init --force says it added the tables, not that a store was there"
"$AVANIM" -d "$TMP/take.db" init --force >"$TMP/out" 2>"$TMP/err"
expect_out "^opened existing store .*take.db" "init --force again opens the store it made"
refused_file "init --force on a file that is not SQLite" "not an SQLite file" "$TMP/x.db" init --force

# --- schema versions avanim never wrote, both ways -------------------------
av init
awk 'BEGIN { for (t = 0; t < 200; t++) { for (c = 0; c < 10; c++) printf "%s%.9f", c ? "," : "", sin(t / (c + 3)) * (c + 1); print "" } }' >"$TMP/a.csv"
awk 'BEGIN { for (t = 0; t < 200; t++) printf "%.9f,%.9f,%.9f\n", 2 * sin(t / 5), -cos(t / 7), (t % 3) / 3 }' >"$TMP/v.csv"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name s
expect_rc 0 "a set of 200 frames"
for v in -1 -4 -20 -37 -57 -100 -2147483648 0 9999 2147483647; do
	cp "$DB" "$TMP/v.db"
	sqlite3 "$TMP/v.db" "PRAGMA user_version = $v"
	for cmd in list init check; do
		refused_file "user_version $v, $cmd" "v.db: (damaged store: schema version|store has schema version)" "$TMP/v.db" $cmd
	done
done

# --- check finds 40 of 40 byte flips inside the matrices -------------------
# split_refuses SET TEXT: split of SET in $TMP/flip.db exits 1 with one
# line holding TEXT and leaves the store as it was (rc holds the exit).
split_refuses() {
	sqlite3 "$TMP/flip.db" .dump >"$TMP/flip.before"
	"$AVANIM" -d "$TMP/flip.db" split "$1" --train 0-0 --name cut \
	    >"$TMP/out" 2>"$TMP/err"
	rc=$?
	sqlite3 "$TMP/flip.db" .dump >"$TMP/flip.after"
	[ "$rc" -eq 1 ] && [ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	    grep -q "$2" "$TMP/err" &&
	    cmp -s "$TMP/flip.before" "$TMP/flip.after"
}
av check
expect_rc 0 "check passes on the sound store"
audio=$(sqlite3 "$DB" "SELECT audio_blob FROM featureset WHERE name = 's'")
visual=$(sqlite3 "$DB" "SELECT visual_blob FROM featureset WHERE name = 's'")
alen=$(sqlite3 "$DB" "SELECT length(data) FROM blob WHERE id = $audio")
vlen=$(sqlite3 "$DB" "SELECT length(data) FROM blob WHERE id = $visual")
awk -v a="$alen" -v v="$vlen" 'BEGIN { srand(417)
	for (i = 0; i < 40; i++) { w = int(rand() * 2); printf "%d %d %d\n", w,
	    int(rand() * (w ? v : a)), int(rand() * 8) } }' >"$TMP/flips"
found=0 i=0
while read -r which off bit; do
	i=$((i + 1))
	[ "$which" = 1 ] && id=$visual || id=$audio
	cp "$DB" "$TMP/flip.db"
	old=$(sqlite3 "$TMP/flip.db" "SELECT hex(substr(data, $off + 1, 1)) FROM blob WHERE id = $id")
	new=$(printf '%02X' $((0x$old ^ (1 << bit))))
	sqlite3 "$TMP/flip.db" "UPDATE blob SET data = CAST(substr(data, 1, $off) ||
	    x'$new' || substr(data, $off + 2) AS BLOB) WHERE id = $id"
	[ "$(sqlite3 "$TMP/flip.db" "SELECT length(data), hex(substr(data, $off + 1, 1)) FROM blob WHERE id = $id")" = "$( [ "$which" = 1 ] && echo "$vlen" || echo "$alen")|$new" ] ||
		fail "flip $i: the byte was not flipped"
	"$AVANIM" -d "$TMP/flip.db" check --quiet >"$TMP/out" 2>"$TMP/err"
	rc=$?
	what=$( [ "$which" = 1 ] && echo visual || echo audio)
	if [ "$rc" -eq 1 ] && grep -q "set 's': the $what matrix is damaged" "$TMP/out"; then
		found=$((found + 1))
	else
		fail "flip $i (byte $off of the $what matrix, bit $bit) not found: $(cat "$TMP/out")"
	fi
	# A command that uses the frames refuses them, in one line, and
	# writes nothing (show describes a set without reading its frames).
	split_refuses s "the $what matrix" ||
		fail "flip $i: split used the damaged matrix (exit $rc: $(cat "$TMP/err"))"
done <"$TMP/flips"
[ "$found" -eq 40 ] && pass "check found 40 of 40 byte flips" ||
	fail "check found $found of 40 byte flips"

# The energies, kept in the set's row, have their own SHA-256: a byte
# flipped there is found, and split refuses the set in one line.
test_wav "$TMP/e.wav" 32000 16000
av import wav "$TMP/e.wav" --name snd
expect_rc 0 "import a recording made here"
elen=$(sqlite3 "$DB" "SELECT length(energy) FROM featureset WHERE name = 'snd'")
[ "${elen:-0}" -gt 0 ] && pass "the sound's set has its energies ($elen bytes)" ||
	fail "the sound's set has no energies"
cp "$DB" "$TMP/flip.db"
sqlite3 "$TMP/flip.db" "UPDATE featureset SET energy = CAST(substr(energy, 1, 9) ||
    (CASE hex(substr(energy, 10, 1)) WHEN '00' THEN x'01' ELSE x'00' END) ||
    substr(energy, 11) AS BLOB) WHERE name = 'snd'"
"$AVANIM" -d "$TMP/flip.db" check --quiet >"$TMP/out" 2>"$TMP/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "set 'snd'.*energies are damaged" "$TMP/out" &&
	pass "check finds a flipped byte of the energies" ||
	fail "a flipped energy byte (exit $rc): $(cat "$TMP/out" "$TMP/err")"
split_refuses snd "energies are damaged" &&
	pass "split refuses the damaged energies in one line, the store as it was" ||
	fail "split with damaged energies (exit $rc): $(cat "$TMP/err")"

# A text where a silence threshold belongs, a shape that lies.
cp "$DB" "$TMP/typed.db"
sqlite3 "$TMP/typed.db" "UPDATE featureset SET silence_t1 = 'x'"
"$AVANIM" -d "$TMP/typed.db" check --quiet >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "check on a text silence threshold"
expect_out "featureset 's'.*silence_t1 holds text where REAL belongs" "check names the column"
# A weights text changed by one byte.
av train --train s --valid s --hidden 3 --epochs 5 --name r
expect_rc 0 "a small run"
cp "$DB" "$TMP/w.db"
sqlite3 "$TMP/w.db" "UPDATE blob SET data = CAST(replace(CAST(data AS TEXT), '0', '1') AS BLOB)
    WHERE id = (SELECT weights_blob FROM run WHERE name = 'r')"
"$AVANIM" -d "$TMP/w.db" check --quiet >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "check on changed weights"
expect_out "run 'r': the weights are damaged" "check names the run"
"$AVANIM" -d "$TMP/w.db" weights export r -o "$TMP/w.txt" >/dev/null 2>"$TMP/err"
rc=$?
expect_rc 1 "weights export of damaged weights"
expect_err_line "run 'r': the weights are damaged" "one line"

# --- a store in a folder we cannot write ------------------------------------
# SQLite needs its -shm file beside a WAL store: the message says so
# instead of "not a store". As root, the command runs as nobody.
mkdir "$TMP/ro"
cp "$DB" "$TMP/ro/store.db"
chmod 755 "$TMP"
chmod 644 "$TMP/ro/store.db"
chmod 555 "$TMP/ro"
as_user=""
[ "$(id -u)" = 0 ] && command -v setpriv >/dev/null && as_user="setpriv --reuid=65534 --regid=65534 --clear-groups"
if [ "$(id -u)" != 0 ] || [ -n "$as_user" ]; then
	cp "$TMP/ro/store.db" "$TMP/ro.before"
	$as_user "$AVANIM" -d "$TMP/ro/store.db" list >"$TMP/out" 2>"$TMP/err"
	rc=$?
	if [ "$rc" -eq 0 ]; then
		pass "list in a read-only folder works"
	else
		expect_rc 1 "list in a read-only folder"
		expect_err_line "store.db: cannot read the store: its folder is not writable" "the message says why"
	fi
	bytes_same "a store in a read-only folder" "$TMP/ro/store.db" "$TMP/ro.before"
fi
chmod 755 "$TMP/ro"
finish
