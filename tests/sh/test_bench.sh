#!/bin/sh
# bench/run.sh (make bench) with stand-in benchmark programs: one table
# under a header that names the machine, rows of every section, and an
# "n/a" row instead of a failure for a section that fails, a program that
# is killed or one that cannot list its sections; BENCH_RUNS and BENCH_ONLY
# reach the programs.  The real benchmarks are too slow for make check.
root=$(pwd)
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/flange-bench-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
unset BENCH_RUNS BENCH_ONLY

tab=$(printf '\t')

# A stand-in: sections good (two rows, the second n/a), bad (exit 3 with a
# message), crash (killed by SIGSEGV); the arguments it got go in a note.
cat >"$tmp/fake" <<EOF
#!/bin/sh
[ "\$1" = --list ] && { echo good; echo bad; echo crash; exit 0; }
args="\$*"
for a in "\$@"; do sec=\$a; done
case \$sec in
good) printf 'speed of light${tab}2.998e+08${tab}m/s${tab}5${tab}3%%${tab}args: %s\n' "\$args"
      printf 'warp drive${tab}n/a${tab}c${tab}${tab}${tab}(not in this build)\n' ;;
bad) echo "no such thing" >&2; exit 3 ;;
crash) kill -SEGV \$\$ ;;
esac
EOF
cat >"$tmp/nolist" <<'EOF'
#!/bin/sh
echo "cannot start" >&2
exit 1
EOF
chmod +x "$tmp/fake" "$tmp/nolist"

sh "$root/bench/run.sh" "$tmp/fake" "$tmp/nolist" >"$tmp/out" 2>"$tmp/err"
check "run.sh exits 0 although sections fail" [ $? -eq 0 ]
check "nothing on stderr" [ ! -s "$tmp/err" ]
check "header names the architecture" has "$tmp/out" "flange benchmarks: $(uname -m),"
check "header gives the core count" grep -qE '^flange benchmarks: .*, [0-9]+ cores;' "$tmp/out"
check "header explains runs and spread" has "$tmp/out" "median of 'runs' timed runs after one untimed warm-up"
check "column titles" grep -qE '^figure +value +unit +runs +spread +note$' "$tmp/out"
check "a good row, value right-aligned" grep -qE '^speed of light +2\.998e\+08  m/s +5 +3%  args: --section good$' "$tmp/out"
check "an n/a row keeps its reason" grep -qE '^warp drive +n/a  c .*\(not in this build\)$' "$tmp/out"
check "a failing section is an n/a row with its message" \
    grep -qE '^fake: bad +n/a .*\(failed, status 3: no such thing\)$' "$tmp/out"
check "a killed section is an n/a row naming the signal" \
    grep -qE '^fake: crash +n/a .*\(failed, status 139: killed by signal 11(: [A-Za-z ]+)?\)$' "$tmp/out"
check "a program that cannot list is an n/a row" \
    grep -qE '^nolist +n/a .*\(nolist --list failed: cannot start\)$' "$tmp/out"
# every value ends under the end of its title, two spaces before the unit
bad=$(sed -n '/^figure/,$p' "$tmp/out" | awk '
    NR == 1 { pos = index($0, "value") + 4; next }
    /^-/ { next }
    substr($0, pos, 1) == " " || substr($0, pos + 1, 2) != "  " { n++ }
    END { print n + 0 }')
check "values line up under their title" [ "$bad" -eq 0 ]

BENCH_RUNS=2 BENCH_ONLY="speed of" sh "$root/bench/run.sh" "$tmp/fake" >"$tmp/out" 2>&1
check "BENCH_RUNS and BENCH_ONLY (with a space) reach the program" \
    has "$tmp/out" "args: --runs 2 --only speed of --section good"

finish
