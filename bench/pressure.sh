#!/bin/sh
# Driving-pressure series: truncation error against harmonics and against
# time per evaluation; one beat of paper-resolution steps (533,334 at
# dt = 1.5e-6 s) evaluated naively, by recurrence and from a table.
# PRESSURE_STEPS=n changes the number of steps (default one beat).
: "${MVBENCHBIN:=build/obj/bench}"
out=bench/results/pressure.txt
steps=${PRESSURE_STEPS:-533334}
mkdir -p bench/results
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp" "$tmp.h"' EXIT
"$MVBENCHBIN/pressure" "$steps" >"$tmp" || exit 1
{
	echo "# bench/pressure.sh: the driving-pressure series (normal scenario, tau = 0.05 s)"
	echo "# date: $(date -u '+%Y-%m-%d %H:%M UTC')"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
	echo "# command: $MVBENCHBIN/pressure $steps   (one thread; timings from one run)"
	echo "# error: max over 8000 times of |series - closed-form smoothed waveform|"
	cat "$tmp"
} >"$out"
awk '/^# harmonics/ { on = 1; next } on && NF == 3 { print } on && NF == 0 { exit }' "$tmp" >"$tmp.h"
gnuplot <<GP || exit 1
set terminal pngcairo size 1100,450
set output 'bench/results/pressure.png'
set multiplot layout 1,2 title 'Driving pressure series (normal): truncation error'
set logscale xy
set grid
set format y '10^{%T}'
set xlabel 'harmonics n'
set ylabel 'max |error| (mmHg)'
plot '$tmp.h' using 1:2 with linespoints title 'series vs smoothed waveform', \
     65*x**-3 with lines dashtype 2 title 'n^{-3}'
set xlabel 'time per evaluation, recurrence (ns)'
plot '$tmp.h' using 3:2 with linespoints title 'error vs cost'
unset multiplot
GP
echo "bench: wrote $out and bench/results/pressure.png" >&2
