#!/bin/sh
# Runs every suite and ends with one line "N passed, N failed".
#   cmocka binaries given as arguments; tests/lua/test_*.lua run by $FLANGE;
#   tests/sh/test_*.sh run by sh.  Each suite's own output is kept in
#   $BUILD/test-logs (named with the extension, so test_cli and
#   test_cli.sh do not share a log); a failing suite's log is shown.
: "${FLANGE:=build/flange}" "${BUILD:=build}"
FLANGE=$(cd "$(dirname "$FLANGE")" && pwd)/$(basename "$FLANGE")
export FLANGE
logs=$BUILD/test-logs
mkdir -p "$logs"
pass=0 fail=0

count() { # log status: add the log's counts (or 1 for the suite)
    p=$(sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test.*/\1/p; s/^\([a-z]*: \)\{0,1\}\([0-9][0-9]*\) passed, [0-9][0-9]* failed.*/\2/p' "$1" | tail -1)
    f=$(sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test.*/\1/p; s/^\([a-z]*: \)\{0,1\}[0-9][0-9]* passed, \([0-9][0-9]*\) failed.*/\2/p' "$1" | tail -1)
    [ -n "$p" ] || p=0
    [ -n "$f" ] || f=0
    if [ "$2" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    [ "$p" -eq 0 ] && [ "$f" -eq 0 ] && { if [ "$2" -eq 0 ]; then p=1; else f=1; fi; }
    pass=$((pass + p)); fail=$((fail + f))
    if [ "$f" -ne 0 ]; then
        echo "FAIL $3 ($p passed, $f failed):"; sed 's/^/    /' "$1" | tail -40
    else
        echo "ok   $3 ($p passed)"
    fi
}

for t in "$@"; do
    n=$(basename "$t"); log=$logs/$n.log
    "$t" >"$log" 2>&1; count "$log" $? "$n"
done
for t in tests/lua/test_*.lua; do
    [ -f "$t" ] || continue
    n=$(basename "$t"); log=$logs/$n.log
    FLANGE_PATH="tests/lua/?.lua" "$FLANGE" "$t" >"$log" 2>&1 </dev/null; count "$log" $? "$n"
done
for t in tests/sh/test_*.sh; do
    [ -f "$t" ] || continue
    n=$(basename "$t"); log=$logs/$n.log
    sh "$t" >"$log" 2>&1 </dev/null; count "$log" $? "$n"
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
