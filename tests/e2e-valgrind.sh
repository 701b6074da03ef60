#!/bin/sh
# The command-line paths under valgrind: no invalid access, no leak
# (definite or indirect) attributable to avanim.
. "$top_srcdir/tests/lib.sh"
need_ece417
command -v valgrind >/dev/null || skip "valgrind is not installed"
[ "${AVANIM_SANITIZED:-no}" = no ] || skip "this build uses the sanitizers, which valgrind cannot run with"
MKDATA="$(dirname "$AVANIM")/tests/mkdata"

# vg WHAT ARGS...: run avanim ARGS under valgrind; any error fails.
vg() {
	what=$1
	shift
	valgrind -q --error-exitcode=99 --leak-check=full \
	    --show-leak-kinds=definite,indirect \
	    --errors-for-leak-kinds=definite,indirect \
	    --suppressions="$top_srcdir/tests/valgrind.supp" \
	    "$AVANIM" -d "$DB" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	if [ $rc -eq 99 ]; then
		fail "$what: valgrind found errors: $(grep '==' "$TMP/err" | head -20)"
	else
		pass "$what (exit $rc)"
	fi
}

vg "init" init
vg "import mat" import mat "$MAT" --name mp5
vg "import face" import face --image "$ECE417_DIR/mouth.jpg" --mesh "$ECE417_DIR/mesh.txt" --name mouth
vg "import face from PNG" import face --image "$ECE417_DIR/mouth.png" --mesh "$ECE417_DIR/mesh.txt" --name mouth2
printf 'a,b\n1,2\n3,4\n' >"$TMP/a.csv"
vg "import csv" import csv --audio "$TMP/a.csv" --name small --silence 0,0
vg "list" list
vg "list --json" list --json
vg "show set" show mp5/train
vg "show set --json" show mp5/train --json
vg "show face --json" show mouth --json
vg "check" check
vg "delete" delete small
vg "refused: duplicate import" import mat "$MAT" --name mp5
vg "refused: bad CSV" import csv --audio "$TMP/nothing.csv" --name x
if [ -x "$MKDATA" ]; then
	"$MKDATA" mat test-nan "$TMP/nan.mat"
	vg "refused: MAT with NaN" import mat "$TMP/nan.mat" --name x
	"$MKDATA" mat zlib "$TMP/z.mat"
	vg "import compressed mat" import mat "$TMP/z.mat" --name z
fi
head -c 3000 "$ECE417_DIR/mouth.jpg" >"$TMP/cut.jpg"
vg "refused: truncated JPEG" import face --image "$TMP/cut.jpg" --mesh "$ECE417_DIR/mesh.txt" --name x
# --- more valgrind paths ---
finish
