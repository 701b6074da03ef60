#!/bin/sh
# The folders are the architecture: the core (src/) knows nothing of the
# store, app/, the commands or curses; only db/ speaks SQL and db/ knows
# nothing of app/; app/ joins the core and the store without curses or
# the commands; the commands (cli/) and the workbench (tui/) call app/,
# never each other; only the tui command reaches into tui/; every
# cli/cmd-*.c is a command in the table.
. "$top_srcdir/tests/lib.sh"
cd "$top_srcdir" || exit 1

# headers DIR: the names of DIR's headers, as a grep -E alternation.
headers() {
	(cd "$1" 2>/dev/null && ls *.h 2>/dev/null) | sed 's/\./\\./g' | paste -sd'|' -
}
# includes FILES...: the files' lines that include one of $1's headers,
# as FILE:LINE:TEXT.
including() {
	pat=$1
	shift
	[ -n "$pat" ] || return 1
	grep -nE "#include *\"($pat)\"" "$@" 2>/dev/null
}
# rule WHAT GREP-OUTPUT: pass when the output is empty, else fail with it.
rule() {
	what=$1
	shift
	if [ -n "$*" ]; then
		echo "$*"
		fail "$what"
	else
		pass "$what: holds"
	fi
}

CURSES='#include *[<"](n?curses|ncursesw/|term\.h|panel\.h)'
core=$(ls src/*.[ch])
db_h=$(headers db)
app_h=$(headers app)

rule "the core includes no store header" "$(including "$db_h" $core)"
rule "cli/ includes no store header" "$(including "$db_h" cli/*.[ch])"
rule "tui/ includes no store header" "$(including "$db_h" tui/*.[ch])"
rule "the core includes no app/ header" "$(including "$app_h" $core)"
rule "no curses outside tui/" "$(grep -nE "$CURSES" src/*.[ch] db/*.[ch] app/*.[ch] cli/*.[ch] 2>/dev/null)"
rule "db/ includes no app/ header" "$(including "$app_h" db/*.[ch])"
rule "app/ includes no command header" "$(grep -nE '#include *"cmd(-[a-z-]*)?\.h"' app/*.[ch] 2>/dev/null)"
rule "tui/ includes no command header" "$(grep -nE '#include *"cmd(-[a-z-]*)?\.h"' tui/*.[ch] 2>/dev/null)"
rule "SQLite is used only in db/" "$(grep -nE 'sqlite3|#include *<sqlite' src/*.[ch] app/*.[ch] tui/*.[ch] cli/*.[ch] 2>/dev/null)"
rule "SQL text is only in db/" "$(grep -nE '"(SELECT|INSERT|UPDATE|DELETE FROM|CREATE TABLE|PRAGMA) ' src/*.c app/*.c tui/*.c cli/*.c 2>/dev/null)"
rule "only the tui command reaches the workbench" "$(grep -n '#include *"tui' src/*.[ch] db/*.[ch] app/*.[ch] cli/*.[ch] 2>/dev/null | grep -v '^cli/cmd-tui.c:')"
rule "the core includes no command header" "$(grep -nE '#include *"cmd(-[a-z-]*)?\.h"' src/*.[ch] db/*.[ch] 2>/dev/null)"
rule "commands include no other command's header" "$(grep -nE '#include *"cmd-[a-z-]*\.h"' cli/*.[ch] 2>/dev/null)"

# Every cli/cmd-NAME.c exports cmd_NAME_entry, which is in the table.
bad=
for f in cli/cmd-*.c; do
	base=$(basename "$f" .c)
	name=$(echo "${base#cmd-}" | tr - _)
	if ! grep -q "^const struct cmd_entry cmd_${name}_entry" "$f"; then
		bad="$bad $f:1: exports no cmd_${name}_entry (not a command; it belongs in app/ or the core)
"
	elif ! grep -q "&cmd_${name}_entry" cli/cmd.c; then
		bad="$bad $f:1: cmd_${name}_entry is not in the table in cli/cmd.c
"
	fi
done
rule "every cli/cmd-*.c is a command in the table" "$bad"

rule "no exit() below main" "$(grep -n '\bexit *(' src/*.c db/*.c app/*.c tui/*.c cli/*.c 2>/dev/null | grep -v '^cli/main.c' | grep -v '_exit *(')"
finish
