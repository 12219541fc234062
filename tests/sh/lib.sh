# Counting for the shell tests, sourced by tests/sh/test_*.sh first thing:
# each check calls ok or no (or check, which runs a command), and the test
# ends with finish, which prints the "N passed, N failed" line that
# tests/run.sh adds up and exits non-zero on any failure.
: "${FLANGE:=build/flange}"
pass=0 fail=0
ok() { pass=$((pass + 1)); }
no() { fail=$((fail + 1)); echo "not ok: $*"; }
check() { # description, then a command that must succeed
    d=$1; shift
    if "$@"; then ok; else no "$d"; fi
}
# has FILE STRING: the file holds the fixed string
has() { grep -F -e "$2" "$1" >/dev/null; }
finish() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
