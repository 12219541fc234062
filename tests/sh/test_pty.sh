#!/bin/sh
# The real prompt in a pseudo-terminal (tmux): a two-line function, its
# value, Tab completion, Ctrl-C in a busy loop and at the prompt, Ctrl-D,
# and the history file across runs.  Polls with a timeout, no fixed sleeps.
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d) || exit 1
. "$(dirname "$0")/lib_tmux.sh"

version=$("$FLANGE" -e 'io.write(flange.version)')
hist=$tmp/state/hist
mkdir -p "$tmp/home"
start HOME="$tmp/home" FLANGE_HISTORY="$hist"
wait_for "banner" "help() lists the topics"
wait_for "prompt" "^> *$"

# a function over two lines: continuation prompt, then its value
keys 'function twice(x)' Enter
wait_for "continuation prompt" "^>> *$"
keys '  return 2 * x end' Enter
keys 'twice(21)' Enter
wait_for "value of the call" "^42$"

# Tab completes a field and a method
keys 'flange.vers' Tab
wait_for "field completed" "^> flange.version *$"
keys Enter
wait_for "completed field's value" "^$version$"
keys 's = "abc"' Enter 's:upp' Tab
wait_for "method completed" "^> s:upper($"
keys ')' Enter
wait_for "completed method's value" "^ABC$"

# Ctrl-C stops a busy loop and the prompt stays
keys 'print("looping") while true do end' Enter
wait_for "loop started" "^looping$"
keys C-c
wait_for "loop interrupted" "interrupted!"
keys 'print("alive")' Enter
wait_for "prompt after Ctrl-C" "^alive$"

# Ctrl-C at the prompt drops the line, also an unfinished chunk
keys 'this is not lua'
wait_for "typed line shown" "^> this is not lua$"
# (the terminal drops typed-ahead keys on ^C: wait for the new prompt)
keys C-c
wait_for "line dropped" "^> this is not lua^C$"
wait_for "fresh prompt" "^> *$"
keys 'for i = 1, 2 do' Enter
wait_for "continuation" "^>> *$"
keys C-c
wait_for "chunk dropped" "^>> ^C$"
wait_for "primary prompt again" "^> *$"
keys 'print("dropped" .. "!")' Enter
wait_for "line and chunk dropped" "^dropped!$"
if screen | grep -q "syntax error"; then bad "a dropped line was run"; else ok; fi

keys 'help()' Enter
wait_for "help lists topics" "Topics"

# Ctrl-D leaves, and the history is in the file
keys C-d
wait_exit "Ctrl-D"
if [ -f "$hist" ]; then ok; else bad "no history file $hist"; fi
grep -q '^twice(21)$' "$hist" && ok || bad "history lacks twice(21)"
# the two lines of the function are one entry: a timestamp, then both
if awk '/^#[0-9]+$/ { ts = NR } /^function twice\(x\)$/ { f = NR; fts = ts }
        /^  return 2 \* x end$/ { r = NR }
        END { exit !(f && f == fts + 1 && r == f + 1) }' "$hist"; then ok
else bad "the function is not one history entry"; fi
grep -q 'this is not lua' "$hist" && bad "a dropped line is in the history" || ok

# the next run recalls it with Up
start HOME="$tmp/home" FLANGE_HISTORY="$hist"
wait_for "second run" "^> *$"
keys Up
wait_for "history recalled" "^> help()$"
keys C-u C-d
wait_exit "second run ends"

# the default place under HOME, directories made
start HOME="$tmp/home2"
wait_for "default history run" "^> *$"
keys 'x = 1' Enter C-d
wait_exit "default history run ends"
grep -q '^x = 1$' "$tmp/home2/.local/state/flange/history" && ok ||
    bad "no history in HOME/.local/state/flange/history"

# a history file that cannot be made: one warning, the prompt works
: >"$tmp/plain"
start HOME="$tmp/home" FLANGE_HISTORY="$tmp/plain/sub/hist"
wait_for "warning" "flange: history: cannot"
keys 'print(6 * 7)' Enter 'print(7 * 7)' Enter
wait_for "works without history" "^49$"
n=$(screen | grep -c "flange: history:")
[ "$n" -eq 1 ] && ok || bad "warned $n times"
keys C-d
wait_exit "unwritable history run ends"

finish
