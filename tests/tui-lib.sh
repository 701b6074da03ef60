# tui-lib.sh: driving the workbench in tmux. Source it after lib.sh, then
# tui_start COMMAND... to run the workbench in a detached 80x24 pane.
#
# TUI_WAIT is how many 50 ms polls wait_for makes (600: 30 s) before it
# gives up: a wait ends as soon as its condition holds, so the deadline
# costs nothing on a fast machine and saves a slow, busy one. The server
# is killed on exit, even on failure.

command -v tmux >/dev/null 2>&1 || skip "tmux is not installed"
TUI_WAIT=${TUI_WAIT:-600}
SOCK="avanim-test-$$"
T="tmux -L $SOCK -f /dev/null"
trap '$T kill-server 2>/dev/null; rm -rf "$TMP"' EXIT

# tui_start COMMAND...: run the shell command in the test's folder in a
# new 80x24 session, recording the terminal modes before and after and
# the exit status in $TMP/stty.before, $TMP/stty.after and $TMP/exit.
tui_start() {
	cat >"$TMP/pane.sh" <<PANE
cd "$TMP"
stty -g >"$TMP/stty.before"
$*
echo \$? >"$TMP/exit"
stty -g >"$TMP/stty.after"
exec sleep 600
PANE
	$T new-session -d -x 80 -y 24 "env TERM=tmux-256color sh $TMP/pane.sh" ||
		skip "tmux cannot start a session here"
}

screen() { $T capture-pane -p; }
keys() { $T send-keys "$@"; }

# click COL ROW: a click of the left button at 0-based COL, ROW (X10
# reports: ESC [ M, button, column and row, each + 32, 1-based).
click() {
	$T send-keys -H 1b 5b 4d 20 "$(printf %x $(($1 + 33)))" "$(printf %x $(($2 + 33)))"
	$T send-keys -H 1b 5b 4d 23 "$(printf %x $(($1 + 33)))" "$(printf %x $(($2 + 33)))"
}

# click_row PATTERN: click on the first line of the screen that matches.
click_row() {
	click 5 $(($(screen | grep -En -- "$1" | head -1 | cut -d: -f1) - 1))
}

# wait_for PATTERN WHAT: poll the screen until it matches.
wait_for() {
	n=0
	while [ $n -lt "$TUI_WAIT" ]; do
		if screen | grep -Eq -- "$1"; then
			pass "$2"
			return 0
		fi
		sleep 0.05
		n=$((n + 1))
	done
	fail "$2: no /$1/ on the screen:"
	screen | sed 's/^/  | /'
	return 1
}

# wait_gone PATTERN WHAT: poll until the screen no longer matches.
wait_gone() {
	n=0
	while [ $n -lt "$TUI_WAIT" ]; do
		if ! screen | grep -Eq -- "$1"; then
			pass "$2"
			return 0
		fi
		sleep 0.05
		n=$((n + 1))
	done
	fail "$2: /$1/ stays on the screen"
	return 1
}

# settle: wait until the workbench has handled the keys sent so far (the
# help opens, then closes), so that the screen shows their effect.
settle() {
	keys '?'
	wait_for 'Keys of the [A-Za-z]+ screen' "the help opens" >/dev/null
	keys Escape
	wait_gone 'Keys of the [A-Za-z]+ screen' "the help closes" >/dev/null
}

# wait_exit WHAT: the workbench has quit with status 0.
wait_exit() {
	n=0
	while [ ! -s "$TMP/stty.after" ] && [ $n -lt "$TUI_WAIT" ]; do
		sleep 0.05
		n=$((n + 1))
	done
	if [ -s "$TMP/exit" ] && [ "$(cat "$TMP/exit")" = 0 ]; then
		pass "$1 (exit 0)"
	else
		fail "$1: exit status '$(cat "$TMP/exit" 2>/dev/null)'"
	fi
}
