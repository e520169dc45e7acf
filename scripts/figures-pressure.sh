#!/bin/sh
# The four driving pressures (the paper's pressure panels): atrial,
# ventricular and their difference over three beats, one PNG per scenario.
# Usage: MVBIN=bin sh scripts/figures-pressure.sh OUTDIR
: "${MVBIN:=bin}"
out=${1:?usage: figures-pressure.sh OUTDIR}
mkdir -p "$out" || exit 1
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
for s in normal low high no-atrial-systole; do
	"$MVBIN/mv-pressure" --scenario "$s" --dt 1e-3 --beats 3 >"$tmp" || exit 1
	case $s in
	normal) title='normal driving pressures' ;;
	low) title='low ventricular systolic pressure' ;;
	high) title='high ventricular systolic pressure' ;;
	*) title='no atrial systole' ;;
	esac
	gnuplot <<GP || exit 1
set terminal pngcairo size 900,420
set output '$out/pressure-$s.png'
set title '$title (600 harmonics, tau = 0.05 s)'
set xlabel 't (s)'
set ylabel 'pressure (mmHg)'
set grid
set key below horizontal
set xrange [0:2.4]
plot '$tmp' using 1:2 with lines lw 2 title 'atrial', \
     '' using 1:3 with lines lw 2 title 'ventricular', \
     '' using 1:4 with lines lw 2 title 'atrial - ventricular'
GP
	echo "figures: $out/pressure-$s.png" >&2
done
