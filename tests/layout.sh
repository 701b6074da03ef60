#!/bin/sh
# The folders are the architecture: src/ and db/ never include curses,
# only db/ speaks SQL, nothing but main's table reaches into tui/, and
# every command is in the table.
. "$top_srcdir/tests/lib.sh"
cd "$top_srcdir" || exit 1

if grep -ln '#include *[<"]\(n\?curses\|ncursesw/\|term\.h\|panel\.h\)' src/*.[ch] db/*.[ch] 2>/dev/null | grep .; then
	fail "curses is included outside tui/"
else
	pass "no curses outside tui/"
fi
if grep -ln 'sqlite3\|#include *<sqlite' src/*.[ch] tui/*.[ch] 2>/dev/null | grep .; then
	fail "SQLite is used outside db/"
else
	pass "no SQLite outside db/"
fi
if grep -lnE '"(SELECT|INSERT|UPDATE|DELETE FROM|CREATE TABLE|PRAGMA) ' src/*.c tui/*.c 2>/dev/null | grep .; then
	fail "SQL text outside db/"
else
	pass "no SQL text outside db/"
fi
if grep -ln '#include *"tui' src/*.[ch] db/*.[ch] 2>/dev/null | grep -v 'src/cmd-tui.c' | grep .; then
	fail "something outside tui/ includes the workbench's headers"
else
	pass "only the tui command reaches the workbench"
fi
if grep -ln '#include *"store' src/*.c 2>/dev/null | grep -v '^src/cmd' | grep .; then
	fail "a core module in src/ uses the store"
else
	pass "core modules know nothing of the store"
fi
for f in src/cmd-*.c; do
	base=$(basename "$f" .c)
	name=$(echo "${base#cmd-}" | tr - _)
	grep -q "^const struct cmd_entry cmd_${name}_entry" "$f" || continue
	grep -q "&cmd_${name}_entry" src/cmd.c || fail "$f: cmd_${name}_entry not in the command table"
done
pass "every command entry is in the table"
if grep -n '\bexit *(' src/*.c db/*.c tui/*.c 2>/dev/null | grep -v '^src/main.c' | grep -v '_exit *(' | grep .; then
	fail "exit() below main"
else
	pass "no exit() below main"
fi
finish
