# lib.sh: what the benchmarks share; source it after the check of
# $AVANIM.

# bench_need_ece417: set MAT to the ECE417 MAT-file, or say the benchmark
# is skipped and exit 0 when it is not there.
bench_need_ece417() {
	MAT="${ECE417_DIR:-}/ECE417_MP5_AV_Data.mat"
	if [ ! -f "$MAT" ]; then
		echo "skipped: the ECE417 data is not at ${ECE417_DIR:-(unset)}"
		exit 0
	fi
}

# bench_tmp: a temporary folder in TMP, removed when the benchmark ends.
bench_tmp() {
	TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
	trap 'rm -rf "$TMP"' EXIT
}

# bench_course_store DB: a store DB with the MAT-file imported as mp5 and
# mp5/train's utterances labelled with the digits, or say that it could
# not be made and exit 0.
bench_course_store() {
	"$AVANIM" -d "$1" init >/dev/null &&
	"$AVANIM" -d "$1" import mat "$MAT" --name mp5 >/dev/null &&
	"$AVANIM" -d "$1" segment mp5/train --labels 1234567890 >/dev/null || {
		echo "could not set up the store"; exit 0; }
}
