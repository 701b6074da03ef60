#!/bin/sh
# A full disk is named as the reason: train whose store's disk fills is
# listed as failed with the store's error, not "process died"; sweep with
# a full TMPDIR says so in one line before any cross-validation runs;
# list, split and delete of a store on a disk already full say the disk
# is full, and leave the store as it was.
# The full disks are small tmpfs mounts in a user namespace of the test's
# own (unshare -rm), so the test needs no privilege.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null 2>&1 || skip "sqlite3 is needed to read the run"
command -v unshare >/dev/null 2>&1 || skip "unshare (util-linux) is needed"
mkdir -p "$TMP/mnt"
unshare -rm sh -c "mount -t tmpfs -o size=64k tmpfs '$TMP/mnt'" 2>/dev/null ||
	skip "cannot mount a tmpfs in a user namespace here"
course_store

# In the namespace: a tmpfs of 16 MB holds a copy of the store; train
# runs there until it has epochs stored, then the disk is filled.
cat >"$TMP/full-train.sh" <<'EOS'
mnt=$1 db=$1/store.db
mount -t tmpfs -o size=16m tmpfs "$mnt" || exit 90
cp "$2" "$db" || exit 91
"$AVANIM" -d "$db" train --train mp5/train --valid mp5/validate \
    --name full --algo lm --hidden 2 --committee 1 --check-every 1 \
    --epochs 100000 --goal 0 >"$3.out" 2>"$3.err" &
pid=$!
end=$(($(date +%s) + 60))
while [ "$(date +%s)" -lt "$end" ]; do
	n=$(sqlite3 "$db" "SELECT epochs FROM run WHERE name = 'full'" 2>/dev/null)
	[ "${n:-0}" -ge 2 ] && break
	sleep 0.1
done
dd if=/dev/zero of="$mnt/fill" bs=64k 2>/dev/null
end=$(($(date +%s) + 60))
while [ "$(date +%s)" -lt "$end" ]; do
	case $(ps -o stat= -p "$pid" 2>/dev/null) in
	''|Z*) break ;;
	esac
	sleep 0.1
done
kill -9 "$pid" 2>/dev/null
wait "$pid"
echo "exit $?" >"$3.rc"
sqlite3 "$db" "SELECT status, stop_reason FROM run WHERE name = 'full'" >"$3.run"
"$AVANIM" -d "$db" list runs --json >"$3.list" 2>&1
EOS
AVANIM="$AVANIM" unshare -rm sh "$TMP/full-train.sh" "$TMP/mnt" "$DB" "$TMP/train"
echo "train: $(cat "$TMP/train.rc"); run: $(cat "$TMP/train.run")"
grep -q "exit 1" "$TMP/train.rc" && pass "train on a full disk exits 1" ||
	fail "train: $(cat "$TMP/train.rc")"
if grep -Eq "^failed\|error: .*(full|space)" "$TMP/train.run"; then
	pass "the run is failed with the real reason"
else
	fail "the run: $(cat "$TMP/train.run")"
fi
grep -q "process died" "$TMP/train.list" && fail "list says the process died" ||
	pass "list does not say the process died"
[ "$(wc -l <"$TMP/train.err")" -eq 1 ] && grep -Eq "full|space" "$TMP/train.err" &&
	pass "train says why in one line" || fail "train said: $(cat "$TMP/train.err")"

# sweep with TMPDIR on a full tmpfs: one line naming it, nothing stored.
store_dump "$TMP/before"
cat >"$TMP/full-sweep.sh" <<'EOS'
mount -t tmpfs -o size=64k tmpfs "$1" || exit 90
dd if=/dev/zero of="$1/fill" bs=4k 2>/dev/null
TMPDIR=$1 "$AVANIM" -d "$2" sweep --on mp5/train --grid 'noise=0,1' \
    --reps 4 >"$3.out" 2>"$3.err"
echo "$?" >"$3.rc"
EOS
AVANIM="$AVANIM" unshare -rm sh "$TMP/full-sweep.sh" "$TMP/mnt" "$DB" "$TMP/sweep"
[ "$(cat "$TMP/sweep.rc")" = 1 ] && pass "sweep with a full TMPDIR exits 1" ||
	fail "sweep exit $(cat "$TMP/sweep.rc")"
if [ "$(wc -l <"$TMP/sweep.err")" -eq 1 ] &&
    grep -q "TMPDIR $TMP/mnt: No space left on device" "$TMP/sweep.err"; then
	pass "sweep names the full TMPDIR"
else
	fail "sweep said: $(cat "$TMP/sweep.err")"
fi
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "sweep stored nothing" ||
	fail "sweep changed the store"

# A store on a disk that is full before the command: SQLite cannot make
# its -shm file, even to read. Every command says the disk is full in
# one line; with room made again the store is as it was.
cat >"$TMP/full-store.sh" <<'EOS'
mount -t tmpfs -o size=3m tmpfs "$1" || exit 90
cp "$2" "$1/store.db" || exit 91
dd if=/dev/zero of="$1/fill" bs=4k 2>/dev/null
for c in "list" "split mp5/train --train 0-9 --name cut" "delete mp5/test"; do
	# shellcheck disable=SC2086
	"$AVANIM" -d "$1/store.db" $c >"$3.out" 2>"$3.err"
	echo "$c: exit $? lines $(wc -l <"$3.err"): $(head -c 300 "$3.err")"
done
rm -f "$1/fill"
"$AVANIM" -d "$1/store.db" check --quiet >"$3.out" 2>&1
echo "check: exit $?"
sqlite3 "$1/store.db" .dump >"$3.dump"
EOS
AVANIM="$AVANIM" unshare -rm sh "$TMP/full-store.sh" "$TMP/mnt" "$DB" "$TMP/store" \
	>"$TMP/store.log" 2>&1
for c in "list" "split" "delete"; do
	if grep -Eq "^$c[^:]*: exit 1 lines 1: avanim: $c: .*store.db: .*the disk is full" "$TMP/store.log"; then
		pass "$c on a full disk says the disk is full in one line"
	else
		fail "$c on a full disk: $(grep "^$c" "$TMP/store.log")"
	fi
done
grep -q "^check: exit 0" "$TMP/store.log" && pass "with room again, check passes" ||
	fail "check after the full disk: $(cat "$TMP/store.log")"
store_dump "$TMP/before"
cmp -s "$TMP/before" "$TMP/store.dump" && pass "the store on the full disk is as it was" ||
	fail "the store on the full disk changed"
finish
