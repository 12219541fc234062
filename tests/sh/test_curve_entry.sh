#!/bin/sh
# examples/curve-entry.lua runs as the README says: text plots by default,
# three PNG files with FLANGE_TERMINAL=png (the -t png default), and a
# report of the largest angle of attack, L/V and adhesion use.
. "$(dirname "$0")/lib.sh"
FLANGE=$(cd "$(dirname "$FLANGE")" && pwd)/$(basename "$FLANGE")
ex=$(pwd)/examples/curve-entry.lua
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

have_gnuplot=0
command -v "${GNUPLOT:-gnuplot}" >/dev/null 2>&1 && have_gnuplot=1

# the report, with the plots drawn nowhere
if FLANGE_TERMINAL=none "$FLANGE" "$ex" >"$tmp/out" 2>"$tmp/err"; then ok; else no "exit status"; cat "$tmp/err"; fi
for w in "angle of attack" "outer wheel L/V" "adhesion use"; do
    if grep "$w" "$tmp/out" | grep -q "at s = .*(segment [0-9], [a-z]*)"; then ok; else no "report line: $w"; fi
done
# the largest L/V is on the curve or a spiral, not on a tangent
if grep "outer wheel L/V" "$tmp/out" | grep -Eq "(curve|spiral)\)"; then ok; else no "L/V peak on the curve"; fi

if [ "$have_gnuplot" = 1 ]; then
    # text plots in the terminal (dumb): three plots with their titles
    COLUMNS=80 LINES=24 "$FLANGE" "$ex" >"$tmp/dumb" 2>&1 || no "dumb run"
    n=$(grep -c -E "Lateral displacement of the axles|Angle of attack of the axles|L/V of the outer wheels" "$tmp/dumb")
    if [ "$n" -eq 3 ]; then ok; else no "three text plots (found $n titles)"; fi
    # PNG files in the current directory
    (cd "$tmp" && FLANGE_TERMINAL=png "$FLANGE" "$ex" >png.out 2>&1) || no "png run"
    for f in y psi LV; do
        if [ -s "$tmp/curve-entry-$f.png" ] && head -c 8 "$tmp/curve-entry-$f.png" | grep -q PNG; then ok
        else no "curve-entry-$f.png"; fi
    done
fi
finish
