#!/bin/sh
# valve-frame.sh SNAPSHOT PNG [TITLE]: one picture of a structure snapshot
# of mv-ibsim (OUTPUT_valve_NNNNNN.mv, or any valve stream): the valve seen
# from the atrium (down the z axis) and from the side (toward +x), leaflets
# and chordae coloured by link tension (dyn, log scale).  The partition
# (link regions net_*) and the ties between layers are left out: they carry
# next to no tension and would hide the valve.  Only layer $LAYER (default
# 0, the layer in z = 0 at the ring; "all": every layer) is drawn, since the
# three layers of mv-thicken lie h/2 apart and only blur one another.  The
# title is TITLE (default the file's name) and the snapshot's time.
# Environment: MVBIN (bin), LAYER (0), TENSION (the colour range, dyn,
# default 10:1e5, fixed so that frames compare; "auto": each frame's own),
# ZRANGE (the side view's z range, cm, default -4:1.5), SIZE (1400,700).
set -e
: "${MVBIN:=bin}" "${LAYER:=0}" "${TENSION:=10:1e5}" "${ZRANGE:=-4:1.5}" "${SIZE:=1400,700}"
snap=${1:?usage: valve-frame.sh SNAPSHOT PNG [TITLE]}
png=${2:?usage: valve-frame.sh SNAPSHOT PNG [TITLE]}
title=${3:-$(basename "$snap" .mv)}
[ -r "$snap" ] || { echo "valve-frame: $snap: cannot read the snapshot" >&2; exit 1; }
case $LAYER in all | [0-9] | [0-9][0-9]) ;; *) echo "valve-frame: LAYER=$LAYER: expected a layer number or all" >&2; exit 1 ;; esac
command -v gnuplot >/dev/null || { echo "valve-frame: gnuplot not found (make deps)" >&2; exit 1; }
tmp=$(mktemp -d) || exit 1
out="$png.$$.tmp"
trap 'rm -rf "$tmp" "$out"' EXIT

# mv-vtk evaluates every link's tension (one segment line per link, in the
# stream's link order); the stream itself gives the layer of each vertex,
# the time and the box, so the two are read side by side.
"$MVBIN/mv-vtk" -f segments "$snap" >"$tmp/all"
awk -v layer="$LAYER" -v info="$tmp/info" '
FNR == NR {
	if (sec == "" && $1 == "time") time = $2
	if (sec == "" && $1 == "box") box = $2
	if (($1 == "vertices" || $1 == "links" || $1 == "targets" || $1 == "motion") && $2 ~ /^[0-9]+$/) {
		sec = $1; n = 0
		delete col
		for (i = 3; i <= NF; i++) col[$i] = i - 2
		next
	}
	if ($1 == "end" || /^#/ || NF == 0) next
	if (sec == "vertices") lay[n++] = ("layer" in col) ? $(col["layer"]) : 0
	else if (sec == "links") {
		a = $(col["a"]) ; b = $(col["b"]); reg = $(col["region"])
		keep[n++] = reg !~ /^net_/ && reg != "tie" && (layer == "all" || (lay[a] == layer && lay[b] == layer))
	}
	next
}
/^#/ { next }
keep[r++] { print; drawn++ }
END {
	printf "time=%s\nbox=%s\ndrawn=%d\n", time, box, drawn > info
}' "$snap" "$tmp/all" >"$tmp/seg"
drawn=0 time='' box=''
. "$tmp/info"
[ "$drawn" -gt 0 ] || { echo "valve-frame: $snap: no valve link to draw in layer $LAYER" >&2; exit 1; }
[ -n "$box" ] || box=3
[ -n "$time" ] && title="$title, t = $(awk -v t="$time" 'BEGIN { printf "%.4f", t }') s"
if [ "$TENSION" = auto ]; then cbrange="set autoscale cb"; else cbrange="set cbrange [$TENSION]"; fi

# Both views are orthographic projections, so they are drawn as 2D plots at
# equal scale: the panels fill the picture and share one colour box.
gnuplot <<GP
set terminal pngcairo size $SIZE font ",12"
set output "$out"
set multiplot layout 1,2 title "$title" font ",15"
set size ratio -1
set logscale cb
$cbrange
set cblabel "link tension (dyn)"
set format cb "10^{%L}"
set palette rgbformulae 22,13,-31
set grid front lc rgb "#dddddd"
unset key
set title "from the atrium (looking down z)"
set xlabel "x (cm)"; set ylabel "y (cm)"
set xrange [-$box:$box]; set yrange [-$box:$box]
unset colorbox
plot "$tmp/seg" using 1:2:(\$4-\$1):(\$5-\$2):(\$7 > 1e-12 ? \$7 : 1e-12) with vectors nohead lw 1 lc palette
set title "from the side (from +x, looking toward -x)"
set xlabel "y (cm)"; set ylabel "z (cm)"
set yrange [$ZRANGE]
set colorbox
plot "$tmp/seg" using 2:3:(\$5-\$2):(\$6-\$3):(\$7 > 1e-12 ? \$7 : 1e-12) with vectors nohead lw 1 lc palette
unset multiplot
GP
mv "$out" "$png"
