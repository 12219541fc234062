#!/bin/sh
# The manual pages: flange-lua.7 is what the doc modules make now (so help()
# and the page cannot drift), and both pages pass groff's mdoc checks and
# render with man -l.
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

date=$(sed -n 's/^\.Dd //p' man/flange-lua.7)
if [ -z "$date" ]; then
    no "man/flange-lua.7 has no .Dd line"
else
    MAN_DATE=$date "$FLANGE" -e "io.write(require('flange.mkman').page(os.getenv('MAN_DATE')))" \
        >"$tmp/page.7" 2>"$tmp/err" ||
        no "flange.mkman failed: $(cat "$tmp/err")"
    if cmp -s "$tmp/page.7" man/flange-lua.7; then ok; else
        no "man/flange-lua.7 differs from the doc modules: run 'make man' and commit it"
        diff man/flange-lua.7 "$tmp/page.7" | head -20
    fi
fi

for page in man/flange.1 man/flange-lua.7; do
    # -ww: all warnings; any output at all is a failure
    out=$(groff -mdoc -ww -z "$page" 2>&1)
    if [ -z "$out" ]; then ok; else no "groff -mdoc -ww -z $page: $out"; fi
    if MANPAGER=cat MANWIDTH=80 man -l "$page" >"$tmp/out" 2>"$tmp/err" && [ ! -s "$tmp/err" ] &&
        grep -q "NAME" "$tmp/out"; then ok; else no "man -l $page: $(cat "$tmp/err")"; fi
done

# the synopsis of flange.1 names every option that flange -h lists
for opt in $("$FLANGE" -h | sed -n 's/^  \(-[a-z]\) .*/\1/p'); do
    if grep -q "^\.\(Op \|It \)Fl ${opt#-}\b" man/flange.1; then ok; else no "flange.1 lacks option $opt"; fi
done

finish
