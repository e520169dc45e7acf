#!/bin/sh
# figures-valve.sh OUTDIR [STREAM NAME ...]: pictures of valve streams,
# links coloured by their tension (dyn, log scale), each seen from two
# sides: from the atrium (down the z axis) and from the side (toward the
# anterior leaflet, +x).  Writes OUTDIR/valve-NAME-top.png and
# OUTDIR/valve-NAME-side.png.  Without streams it builds them at N = $N
# (default 64) with the stages in $MVBIN: the loaded (closed) valve of
# mv-equilibrium and the unloaded one of mv-constitute where those exist,
# else the design problem's initial guess.
set -e
: "${MVBIN:=bin}" "${N:=64}"
out=${1:?usage: figures-valve.sh OUTDIR [STREAM NAME ...]}
shift
mkdir -p "$out"
command -v gnuplot >/dev/null || { echo "figures-valve: gnuplot not found (make deps)" >&2; exit 1; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

if [ $# -eq 0 ]; then
	"$MVBIN/mv-ring" -N "$N" | "$MVBIN/mv-mesh" >"$tmp/design.mv"
	set -- "$tmp/design.mv" "design-N$N"
	if [ -x "$MVBIN/mv-equilibrium" ]; then
		"$MVBIN/mv-equilibrium" -q <"$tmp/design.mv" >"$tmp/loaded.mv"
		set -- "$tmp/loaded.mv" "loaded-N$N"
		if [ -x "$MVBIN/mv-constitute" ]; then
			"$MVBIN/mv-constitute" -q <"$tmp/loaded.mv" >"$tmp/unloaded.mv"
			set -- "$@" "$tmp/unloaded.mv" "unloaded-N$N"
		fi
	fi
fi

# plot SEGMENTS TITLE VIEW PNG
plot() {
	gnuplot <<GP
set terminal pngcairo size 900,800 font ",11"
set output "$4"
set title "$2"
set view $3
set view equal xyz
set xlabel "x (cm)"; set ylabel "y (cm)"; set zlabel "z (cm)"
set logscale cb
set cblabel "link tension (dyn)"
set palette rgbformulae 22,13,-31
set xyplane at 0
unset key
splot "$1" using 1:2:3:(\$4-\$1):(\$5-\$2):(\$6-\$3):(\$7 > 1 ? \$7 : 1) with vectors nohead lw 1 lc palette
GP
}

while [ $# -ge 2 ]; do
	stream=$1 name=$2
	shift 2
	# ties carry no tension at rest and hide the layers: leave them out
	"$MVBIN/mv-vtk" -f segments "$stream" | awk '!/^#/ && $8 != "tie"' >"$tmp/seg"
	plot "$tmp/seg" "$name: seen from the atrium" "0,0" "$out/valve-$name-top.png"
	plot "$tmp/seg" "$name: seen from the side (+x)" "90,90" "$out/valve-$name-side.png"
	echo "figures-valve: $out/valve-$name-top.png $out/valve-$name-side.png" >&2
done
