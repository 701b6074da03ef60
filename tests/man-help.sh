#!/bin/sh
# Every command has its man page, and "avanim help COMMAND" and the page
# name the same long options.
. "$top_srcdir/tests/lib.sh"

# help_lines HELP: the options of a command's help, one a line with its
# whole text (the help wraps it over several).
help_lines() {
	help_rows "$1"
}

# help_options HELP: the options of a command's help, one a line: "-o V",
# "--output V" (V: it takes a value) or "--json". The option words end
# at the first two spaces.
help_options() {
	help_lines "$1" | sed 's/^  //; s/  .*//' |
		awk '{ v = $NF !~ /^-/ ? " V" : ""
		       for (i = 1; i <= NF; i++) if ($i ~ /^-/) { sub(/,$/, "", $i); print $i v } }' |
		sort -u
}

# man_options PAGE: the options of the page's OPTIONS list, as
# help_options prints them (.It Fl o Ar FILE , Fl \-output Ar FILE).
man_options() {
	awk '/^\.Sh / { s = $2 } s == "OPTIONS" && /^\.It Fl/' "$1" |
		awk '{ for (i = 2; i <= NF; i++) if ($i == "Fl") {
			n = $(i + 1); sub(/^\\-/, "--", n); if (n !~ /^--/) n = "-" n
			v = ($(i + 2) == "Ar" || $(i + 2) == "Cm") ? " V" : ""
			print n v } }' |
		sort -u
}

# man_entry PAGE OPTION: the text of OPTION's entry in the page's
# OPTIONS list (".It Fl \-OPTION ..." to the next .It), on one line.
man_entry() {
	awk -v o="$2" '/^\.Sh / { s = $2 } s != "OPTIONS" { next }
		/^\.It / { on = 0
			for (i = 2; i <= NF; i++) if ($i == "\\-" o) on = 1
			next }
		/^\.El/ { on = 0 } on' "$1" | tr '\n' ' '
}

# check_defaults COMMAND PAGE HELP: every number help calls an option's
# default is in the page's entry for the option, when the entry speaks of
# a default at all.
check_defaults() {
	n=0
	bad=""
	help_lines "$3" >"$TMP/lines"
	while IFS= read -r line; do
		def=$(echo "$line" | sed -n 's/.*(default \([0-9][0-9.]*\)[;,)].*/\1/p')
		[ -n "$def" ] || continue
		o=$(echo "$line" | grep -o -- '--[a-z][a-z0-9-]*' | head -1)
		man_entry "$2" "${o#--}" >"$TMP/entry"
		grep -qi default "$TMP/entry" || continue
		n=$((n + 1))
		grep -qw -- "$def" "$TMP/entry" || bad="$bad $o (help: $def)"
	done <"$TMP/lines"
	[ -z "$bad" ] && pass "$1: the page and help agree on the defaults ($n compared)" ||
		fail "$1: the page's default differs from help's:$bad"
}

"$AVANIM" help >"$TMP/help" || fail "avanim help exits non-zero"
# The list of commands fits an 80-column terminal, each summary wrapped
# under its column.
expect_narrow "avanim help" "$TMP/help"
cmds=$(sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' "$TMP/help")
[ -n "$cmds" ] || fail "avanim help lists no commands"
[ -f "$top_srcdir/man/avanim.1" ] || fail "man/avanim.1 is missing"
for c in $cmds; do
	page="$top_srcdir/man/avanim-$c.1"
	if [ ! -f "$page" ]; then
		fail "$c: no man page man/avanim-$c.1"
		continue
	fi
	"$AVANIM" help "$c" >"$TMP/h.$c" || fail "$c: avanim help $c fails"
	expect_narrow "avanim help $c" "$TMP/h.$c"
	# The list's summary, its lines joined, is the paragraph under the
	# command's usage.
	listed=$(awk -v c="$c" '/^$/ { on = 0; next } /^  [a-z]/ { on = $1 == c }
		on { sub(/^  [a-z-]* */, ""); sub(/^ */, ""); s = s (s == "" ? "" : " ") $0 }
		END { print s }' "$TMP/help")
	own=$(awk '/^$/ { b++; next } b == 1 { s = s (s == "" ? "" : " ") $0 } END { print s }' "$TMP/h.$c")
	[ -n "$own" ] && [ "$listed" = "$own" ] &&
		pass "$c: avanim help lists the summary its help has" ||
		fail "$c: avanim help lists '$listed', its help says '$own'"
	# Long options in help ("--name") and in the page (".Fl \-name").
	grep -o -- '--[a-z][a-z0-9-]*' "$TMP/h.$c" | sort -u >"$TMP/ho"
	grep -o 'Fl \\\?-[a-z][a-z0-9-]*' "$page" | sed 's/Fl \\\?-/--/' |
		sort -u >"$TMP/mo"
	if cmp -s "$TMP/ho" "$TMP/mo"; then
		pass "$c: help and man page agree on options"
	else
		fail "$c: help and man page differ: $(diff "$TMP/ho" "$TMP/mo" | grep '^[<>]' | tr '\n' ' ')"
	fi
	# Every option of the command's table (its help) is in the page's
	# OPTIONS, and every option there is in the table: the long name,
	# the short letter and whether it takes a value.
	help_options "$TMP/h.$c" >"$TMP/hopts"
	man_options "$page" >"$TMP/mopts"
	if cmp -s "$TMP/hopts" "$TMP/mopts"; then
		pass "$c: the option table and the page's OPTIONS agree"
	else
		fail "$c: option table (<) and OPTIONS (>) differ: $(diff "$TMP/hopts" "$TMP/mopts" | grep '^[<>]' | tr '\n' ' ')"
	fi
	check_defaults "$c" "$page" "$TMP/h.$c"
	# The usage is made from the option table: the options it names
	# are the help's, in the table's order.
	sed -n '1,/^$/p' "$TMP/h.$c" | grep -o -- '\[\?--\?[a-z][a-z0-9-]*' |
		sed 's/^\[//' >"$TMP/uo"
	help_lines "$TMP/h.$c" | sed 's/^  //; s/  .*//' |
		awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^-/) { sub(/,$/, "", $i); print $i; next } }' >"$TMP/ro"
	if cmp -s "$TMP/uo" "$TMP/ro"; then
		pass "$c: the usage names the table's options in order"
	else
		fail "$c: usage (<) and option table (>) differ: $(diff "$TMP/uo" "$TMP/ro" | grep '^[<>]' | tr '\n' ' ')"
	fi
	grep -q "^\.Nm avanim-$c\$\|^\.Nm avanim $c\|^\.Dt AVANIM-$(echo "$c" | tr a-z A-Z) 1" "$page" ||
		fail "$c: the page does not name avanim-$c"
	# The page's synopsis names the command.
	grep -q "$c" "$page" || fail "$c: page does not mention the command"
done
# No command writes its usage by hand: the entries name their operands
# only, never an option.
bad=$(grep -n '^[[:space:]]*\.usage *=' "$top_srcdir"/cli/cmd-*.c; grep -n '\.operands *= *"[^"]*--' "$top_srcdir"/cli/cmd-*.c)
[ -z "$bad" ] && pass "every command's usage is made from its option table" ||
	fail "a hand-written usage: $bad"
# Every option row names its parser and destination (the OPT_* macros).
bad=$(awk '/struct optdef [a-z_]*\[\] = \{/ { on = 1; next } on && /^};/ { on = 0 }
	on && /^[[:space:]]*\{ *"/ { print FILENAME ":" FNR ": " $0 }' \
	"$top_srcdir"/cli/cmd-*.c "$top_srcdir"/app/*.c)
[ -z "$bad" ] && pass "every option row is made with an OPT_* macro" ||
	fail "an option row without a parser: $bad"
# The man pages are well-formed mdoc when mandoc or man is there.
if command -v mandoc >/dev/null 2>&1; then
	for p in "$top_srcdir"/man/*.[15]; do
		mandoc -Tlint -Wwarning "$p" >"$TMP/lint" 2>&1 ||
			fail "$(basename "$p"): mandoc -Tlint: $(head -3 "$TMP/lint")"
	done
fi
finish
