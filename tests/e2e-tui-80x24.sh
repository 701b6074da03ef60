#!/bin/sh
# Every screen of the workbench and every help overlay at 80x24, on a
# store with sets, a face, a run, an evaluation and an export: no line
# ends in a cut word, and the help shows every key's text whole (wrapped,
# not cut). The test knows the full strings: the key tables (tui --keys),
# the workbench's own texts (the string literals of tui/) and the
# store's names, paths and configurations (the JSON of list and show).
. "$top_srcdir/tests/lib.sh"
need_course
command -v jq >/dev/null 2>&1 || skip "jq is not installed"

# A long store path, as people have.
DB="$TMP/a-store-in-a-folder-with-a-long-name/workbench-store.db"
mkdir -p "$(dirname "$DB")"
course_store
av segment mp5/validate --labels 1234567890
expect_rc 0 "label the validation set"
av train --train mp5/train --valid mp5/validate --algo ridge --name rr
expect_rc 0 "train a ridge run"
av eval rr --on mp5/validate
expect_rc 0 "evaluate it"
av render rr --on mp5/validate --face mouth -o "$TMP/frames"
expect_rc 0 "render it"

# The vocabulary: every word the workbench may show whole.
"$AVANIM" tui --keys >"$TMP/keys"
{
	cut -f2,3 "$TMP/keys"
	# Without printf's conversions ("%zu set%s" holds "set", not "zu").
	cat "$top_srcdir"/tui/*.c | grep -o '"[^"]*"' |
	    sed 's/%[-+ #0-9.*]*[hlzjt]*[diouxXeEfgGcsp]/ /g'
	for what in sets faces runs evals exports; do
		"$AVANIM" -d "$DB" list "$what" --json
	done
	"$AVANIM" -d "$DB" show rr --json
	"$AVANIM" -d "$DB" show mp5/validate --json
	echo "$DB"
} | jq -Rr '.' | grep -o '[A-Za-z0-9_]*' | sort -u >"$TMP/vocab"
[ "$(wc -l <"$TMP/vocab")" -gt 300 ] && pass "the vocabulary has $(wc -l <"$TMP/vocab") words" ||
	fail "a small vocabulary: $(wc -l <"$TMP/vocab") words"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"

# check_screen WHAT: no line of the screen ends in a cut word: its last
# word (letters, digits, _) is not a word of the vocabulary but the
# start of one. Numbers and text that ends in an ellipsis are not words.
check_screen() {
	screen >"$TMP/screen"
	awk 'NR == FNR { v[$0] = 1; next }
	{
		line = $0
		sub(/[ \t]+$/, "", line)
		if (line ~ /(\xe2\x80\xa6|~)$/) next
		if (!match(line, /[A-Za-z0-9_]+$/)) next
		w = substr(line, RSTART)
		if (w ~ /^[0-9]+$/ || (w in v)) next
		for (x in v)
			if (length(x) > length(w) && substr(x, 1, length(w)) == w) {
				print FNR ": ..." substr(line, length(line) > 30 ? length(line) - 29 : 1) " (" w " of " x ")"
				break
			}
	}' "$TMP/vocab" "$TMP/screen" >"$TMP/cut"
	if [ -s "$TMP/cut" ]; then
		fail "$1: lines end in a cut word:"
		sed 's/^/  | /' "$TMP/cut"
	else
		pass "$1: no line ends in a cut word"
	fi
}

# check_help SCREEN: open the help, read every page of it, and check each
# page and that every help text of SCREEN and of All is there whole.
check_help() {
	keys '?'
	wait_for "Keys of the $1 screen" "$1: ? opens the help" >/dev/null
	: >"$TMP/helptext"
	n=0
	while [ $n -lt 10 ]; do
		check_screen "$1 help, page $((n + 1))"
		# The help column, from column 29, of the overlay's lines.
		screen | sed -n '5,$p' | cut -c29-76 >>"$TMP/helptext"
		screen | grep -q 'reread the store and redraw' && break
		screen >"$TMP/before"
		keys NPage
		m=0
		while [ $m -lt "$TUI_WAIT" ] && screen | cmp -s - "$TMP/before"; do
			sleep 0.05
			m=$((m + 1))
		done
		n=$((n + 1))
	done
	tr -s ' \n' '  ' <"$TMP/helptext" >"$TMP/helpflat"
	awk -F'\t' -v s="$1" '$1 == s || $1 == "All" { print $3 }' "$TMP/keys" |
	while IFS= read -r h; do
		grep -qF -- "$h" "$TMP/helpflat" || echo "$h"
	done >"$TMP/missing"
	[ -s "$TMP/missing" ] && { fail "$1 help: texts not shown whole:"; sed 's/^/  | /' "$TMP/missing"; } ||
		pass "$1 help: every key's text is there whole"
	keys Escape
	wait_gone "Keys of the $1 screen" "$1: the help closes" >/dev/null
}

wait_for '^ mp5/validate +480 ' "Data lists the sets"
check_screen "Data"
check_help Data
keys j j Enter
wait_for 'mp5/validate +480 frames at 30 fps' "the set's details" >/dev/null
check_screen "Data: a set"
# The status line gives the details' keys, not the list's.
screen | tail -1 | grep -q 'z/Z zoom .*q back' && ! screen | tail -1 | grep -q '/ filter' &&
	pass "a set's details hint at their own keys" ||
	fail "a set's details hint at: $(screen | tail -1)"
keys q G Enter
wait_for 'mouth +130x79 gray' "the face" >/dev/null
check_screen "Data: the face"
keys q

keys 2
wait_for '^ rr +done ' "Runs lists the run"
check_screen "Runs"
check_help Runs
keys Enter
wait_for 'stopped: ' "the run's details" >/dev/null
check_screen "Runs: a run"
keys q n
wait_for 'New run' "the form" >/dev/null
check_screen "Runs: the form"
wait_for 'Enter start' "the status line gives the form's keys while it is open"
screen | tail -1 | grep -q 'Enter curves' &&
	fail "the status line keeps the list's hints while the form is open" ||
	pass "the list's hints are gone while the form is open"
keys Escape

keys 3
wait_for 'RMSE w' "Evaluate shows the table"
check_screen "Evaluate"
check_help Evaluate
keys 4
wait_for 'rr on mp5/' "Preview shows the run"
check_screen "Preview"
check_help Preview
keys 5
wait_for '^ export-1 +done ' "Export lists the export"
check_screen "Export"
check_help Export
# The export's size starts under its heading.
h=$(screen | grep ' EXPORT ' | awk '{ print index($0, " SIZE ") }')
v=$(screen | grep '^ export-1 ' | awk '{ print index($0, " 130x79 ") }')
[ -n "$h" ] && [ "$h" -gt 0 ] && [ "$h" = "$v" ] &&
	pass "the size column lines up with its heading" ||
	fail "the size is at $v, its heading at $h"

keys q
wait_exit "q quits"
finish
