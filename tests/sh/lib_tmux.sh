# Helpers for tests that drive the real prompt in a pseudo-terminal (tmux),
# sourced after tests/sh/lib.sh by a caller that has made its private
# directory $tmp.  Without tmux the test is one failure; with it, the tmux
# server is stopped and $tmp removed at exit.  The helpers poll with a
# timeout instead of sleeping a fixed time.
if ! command -v tmux >/dev/null 2>&1; then
    rm -rf "$tmp"
    echo "tmux is not installed (apt-get install tmux)"; echo "0 passed, 1 failed"; exit 1
fi
sock=$tmp/tmux.sock
tm() { tmux -S "$sock" -f /dev/null "$@"; }
trap 'tm kill-server >/dev/null 2>&1; rm -rf "$tmp"' EXIT

bad() {
    fail=$((fail + 1)); echo "not ok: $*"
    tm capture-pane -p -t t 2>/dev/null | sed '/^$/d; s/^/  | /' | tail -15
}

# start ENV...: flange at the prompt in a 100x30 terminal
start() {
    tm kill-server >/dev/null 2>&1
    tm new-session -d -s t -x 100 -y 30 "env -u XDG_STATE_HOME $* '$FLANGE'" || bad "tmux new-session"
}
# wait_for DESCRIPTION GREP-PATTERN [SECONDS]: poll the screen (default 5 s)
wait_for() {
    i=0 n=$((${3:-5} * 20))
    while [ $i -lt $n ]; do
        if tm capture-pane -p -t t 2>/dev/null | grep -q -e "$2"; then ok; return 0; fi
        sleep 0.05; i=$((i + 1))
    done
    bad "$1 (no '$2' on the screen)"; return 1
}
# wait_exit DESCRIPTION [SECONDS]: the program ended, so the session is gone
wait_exit() {
    i=0 n=$((${2:-5} * 20))
    while [ $i -lt $n ]; do
        tm has-session -t t 2>/dev/null || { ok; return 0; }
        sleep 0.05; i=$((i + 1))
    done
    bad "$1 (flange still running)"; return 1
}
keys() { tm send-keys -t t "$@"; }
screen() { tm capture-pane -p -t t; }
