# honest-split.sh: the honest split of DATA.md, made with "avanim split".
# Source it after lib.sh; needs $AVANIM and $MAT.
#
# honest_split DB: import the MAT-file as mp5 into DB, then make sets
# hs/train (utterances 0-59 of mp5/train), hs/valid (60-69) and hs/test
# (70-79). Utterance k runs from its first speech frame to the frame
# before utterance k+1 begins (the last one to the end of the set).
# Prints one line "NAME FIRST LAST" per set (frames of mp5/train);
# returns non-zero when something fails.
honest_split() {
	_db=$1
	"$AVANIM" -d "$_db" init >/dev/null || return 1
	"$AVANIM" -d "$_db" import mat "$MAT" --name mp5 >/dev/null || return 1
	"$AVANIM" -d "$_db" split mp5/train --train 0-59 --valid 60-69 \
	    --test 70-79 --name hs >/dev/null || return 1
	"$AVANIM" -d "$_db" show mp5/train --json >"$(dirname "$_db")/mp5.json" ||
		return 1
	_first() { jq ".segments[$1].first" "$(dirname "$_db")/mp5.json"; }
	_n=$(jq .frames "$(dirname "$_db")/mp5.json")
	echo "train $(_first 0) $(($(_first 60) - 1))"
	echo "valid $(_first 60) $(($(_first 70) - 1))"
	echo "test $(_first 70) $((_n - 1))"
}
