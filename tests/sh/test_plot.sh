#!/bin/sh
# Plots with the real gnuplot and with stand-ins that fail: text plots on
# standard output sized from COLUMNS/LINES, the errors for a missing or a
# failing gnuplot (naming GNUPLOT and gnuplot-nox, quoting its message),
# the kept script redrawing the plot, no half-written pictures.
. "$(dirname "$0")/lib.sh"
case $FLANGE in /*) ;; *) FLANGE=$(pwd)/$FLANGE ;; esac
tmp=$(mktemp -d "${TMPDIR:-/tmp}/flange-plot-XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
unset FLANGE_TERMINAL GNUPLOT COLUMNS LINES

sq='local xs, ys = {}, {} for i = 1, 11 do xs[i] = i - 1; ys[i] = (i - 1)^2 end'

# --- a text plot on stdout, sized by COLUMNS and LINES (one of each left
# free), then the 79x24 default when nothing says otherwise (no tty here)
COLUMNS=70 LINES=20 "$FLANGE" -e "$sq flange.plot{{x = xs, y = ys, title = 'squares'}, title = 'My Title', xrange = {0, 10}, yrange = {0, 100}}" >out.txt 2>err.txt
check "dumb plot exits 0" [ $? -eq 0 ]
check "dumb plot has the title" has out.txt "My Title"
check "dumb plot has the key" has out.txt "squares"
check "dumb plot has y tick 100" grep -qE '^ *100 [+|]' out.txt
check "dumb plot has x ticks 0 and 10" grep -qE '^ +0 .* 10 *$' out.txt
w=$(tr -d '\f' <out.txt | awk '{ if (length($0) > m) m = length($0) } END { print m }')
h=$(wc -l <out.txt)
check "dumb plot width 69 (got $w)" [ "$w" -eq 69 ]
check "dumb plot height 19 (got $h)" [ "$h" -eq 19 ]
check "nothing on stderr" [ ! -s err.txt ]
"$FLANGE" -e "$sq flange.plot{{y = ys}}" >out.txt 2>&1
w=$(tr -d '\f' <out.txt | awk '{ if (length($0) > m) m = length($0) } END { print m }')
h=$(wc -l <out.txt)
check "default size 79x24 (got ${w}x$h)" [ "$w" -eq 79 -a "$h" -eq 24 ]

# the plot comes after what the script printed before it
"$FLANGE" -e "print('BEFORE') $sq flange.plot{{y = ys}} print('AFTER')" >out.txt 2>&1
check "output in order" [ "$(grep -n -e BEFORE -e AFTER out.txt | cut -d: -f1 | tr '\n' ' ')" = "1 26 " ]

# gnuplot's warnings reach stderr
"$FLANGE" -e "flange.plot{{y = {1, 1}}}" >out.txt 2>err.txt
check "warning passed on" has err.txt "flange.plot: gnuplot: Warning: empty y range"

# --- defaults from FLANGE_TERMINAL; none draws nothing
FLANGE_TERMINAL=none "$FLANGE" -e "$sq print(flange.plot{{y = ys}})" >out.txt 2>&1
check "none: no plot" [ "$(cat out.txt)" = "true" ]
FLANGE_TERMINAL=png "$FLANGE" -e "$sq print(flange.plot{{y = ys}})" >out.txt 2>&1
check "FLANGE_TERMINAL=png writes plot-1.png" [ "$(cat out.txt)" = "plot-1.png" -a -s plot-1.png ]
# a bad FLANGE_TERMINAL is the shell's to report, once; plots use dumb
FLANGE_TERMINAL=jpg "$FLANGE" -e "$sq flange.plot{{y = ys, title = 'squares'}}" >out.txt 2>/dev/null
check "bad FLANGE_TERMINAL: a text plot" has out.txt "squares"
rm -f plot-1.png

# --- gnuplot missing: the error says so and the script survives
GNUPLOT=/nonexistent/gnuplot "$FLANGE" -e "$sq flange.plot{{y = ys, title = 'kept'}, output = \"it's a.png\", script = \"it's a.gp\"}" >out.txt 2>&1
st=$?
check "missing gnuplot: exit status 1 (got $st)" [ $st -eq 1 ]
check "missing gnuplot: says it cannot run it" has out.txt "flange.plot: cannot run gnuplot '/nonexistent/gnuplot': No such file or directory"
check "missing gnuplot: names GNUPLOT" has out.txt "set GNUPLOT to"
check "missing gnuplot: names gnuplot-nox" has out.txt "gnuplot-nox"
check "missing gnuplot: names the script" has out.txt "the plot script is kept in 'it's a.gp'"
check "missing gnuplot: no picture" [ ! -e "it's a.png" ]
check "missing gnuplot: script kept" [ -s "it's a.gp" ]
# the script is self-contained: gnuplot alone draws the picture from it
gnuplot "it's a.gp" 2>err.txt
check "the kept script draws the PNG" [ "$(head -c 4 "it's a.png" | od -An -c | tr -d ' ')" = "211PNG" ]
check "nothing but the picture and the script" [ "$(ls | grep -v -e '\.txt$' | tr '\n' '|')" = "it's a.gp|it's a.png|" ]

# --- gnuplot failing: its message is quoted; an older picture stays as it was
cat >fake-gnuplot <<'EOF'
#!/bin/sh
cat >/dev/null
echo 'gnuplot> plot $d1' >&2
echo '         line 7: fake failure for the test' >&2
exit 1
EOF
chmod +x fake-gnuplot
cp "it's a.png" before.png
GNUPLOT=$tmp/fake-gnuplot "$FLANGE" -e "$sq flange.plot{{y = ys}, output = \"it's a.png\"}" >out.txt 2>&1
st=$?
check "failing gnuplot: exit status 1 (got $st)" [ $st -eq 1 ]
check "failing gnuplot: exit status in the message" has out.txt "fake-gnuplot' failed with exit status 1: line 7: fake failure for the test"
check "failing gnuplot: names GNUPLOT and gnuplot-nox" has out.txt "(install the Debian package gnuplot-nox, or set GNUPLOT to the gnuplot program)"
check "failing gnuplot: suggests script =" has out.txt "script = 'file.gp' keeps a plot for later"
check "failing gnuplot: old picture untouched" cmp -s before.png "it's a.png"
check "failing gnuplot: no temporary left" [ -z "$(ls | grep -F "it's a.png.")" ]

# a gnuplot that dies half way through reading (the write sees EPIPE; no
# SIGPIPE may kill flange)
cat >fake-gnuplot <<'EOF'
#!/bin/sh
head -c 100 >/dev/null
echo 'stopped early' >&2
exit 2
EOF
GNUPLOT=$tmp/fake-gnuplot "$FLANGE" -e "local ys = {} for i = 1, 200000 do ys[i] = i end flange.plot{{y = ys}, output = 'big.png'}" >out.txt 2>&1
st=$?
check "gnuplot stopping early: error, not SIGPIPE (status $st)" [ $st -eq 1 ]
check "gnuplot stopping early: its message" has out.txt "failed with exit status 2: stopped early"
check "gnuplot stopping early: no picture" [ -z "$(ls | grep big.png)" ]

# --- the outdir (-o) is made when missing; absolute paths ignore it
"$FLANGE" -e "flange.config.outdir = 'a dir/sub' $sq print(flange.plot{{y = ys}, output = 'p.svg'}) print(flange.plot{{y = ys}, output = '$tmp/abs.svg'})" >out.txt 2>&1
check "relative output under the outdir" [ "$(sed -n 1p out.txt)" = "a dir/sub/p.svg" ]
check "the svg in the outdir" has "a dir/sub/p.svg" "<svg"
check "absolute output as given" [ "$(sed -n 2p out.txt)" = "$tmp/abs.svg" -a -s abs.svg ]

finish
