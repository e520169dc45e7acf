# bench chamber-partition: the partition as points (the paper's, scene key
# partition points) beside the partition as a wall on the grid (partition
# wall), the normal drive, --dt auto, one thread a run, for each grid of
# GRIDS (default "32 64": the valves of data/chamber.mk GRID=32 and
# GRID=64, the latter with the paper's edge change):
#   - BEATS beats from rest (32: default 2; 64: BEATS_64, default 1):
#     mv-flux's table, and per beat the leak around the valve (Q_plane -
#     Q, the flux through z = -0.5 less the ring's) integrated over the
#     systole (dp < 0) and its largest |value|, and the closing transient
#     (the least Q, and Q 0.55, 0.6, 0.7 s into the beat);
#   - the plate closed: the valve's hole shut by a disk of target points
#     like the partition's in each layer (bench/closeplate.awk), dp ramped
#     to -100 mmHg over 0.02 s and held to 0.1 s: the spurious flux
#     through the closed plate (mean and largest |Q_plane| over 0.05-0.1
#     s), the membrane test of the partition.
# Runs are resumable: a run whose series reaches its end is kept, one cut
# short goes on from its checkpoint.  MV_BENCH_WORK: the work directory
# (default bench/work/partition).  Writes bench/results/chamber-partition.txt.
# About 25 minutes at 32 and 3 hours at 64 on one quiet core per run.
out=${MV_BENCH_OUT:-bench/results/chamber-partition.txt}
: "${GRIDS:=32 64}" "${BEATS:=2}" "${BEATS_64:=1}" "${THREADS:=1}"
work=${MV_BENCH_WORK:-bench/work/partition}
mkdir -p "$work" bench/results
MV_DATA=$PWD/data; export MV_DATA
. bench/chamber-valve.inc
"$MVBIN/mv-pressure" --scenario normal --coefficients >"$work/drive.txt" || exit 1
printf '0 0\n0.02 -100\n10 -100\n' >"$work/steady.txt"

valve() { # GRID: $work/valve-GRID.mv, as data/chamber.mk makes it
	if [ "$1" = 64 ]; then chamber_valve 64 "$work/valve-64.mv" -P edge_rows=1 -P alpha_edge=0.25
	else chamber_valve "$1" "$work/valve-$1.mv"; fi
}
# done FLOW T_END: the series has a row at T_END (less one step)
reached() {
	awk -v t="$2" '/^# structure/ { dt = $8 } !/^#/ { last = $2 } END { exit !(last != "" && last >= t - 1.5 * dt) }' "$1" 2>/dev/null
}
# simulate DIR STRUCTURE DRIVE T_END PARTITION [OPTION...]: DIR/flow.txt
simulate() {
	d=$1 st=$2 dr=$3 te=$4 p=$5
	shift 5
	mkdir -p "$d"
	reached "$d/flow.txt" "$te" && return 0
	if [ -s "$d/ck" ]; then
		"$MVBIN/mv-ibsim" -j"$THREADS" --scene chamber --drive "$dr" --set partition="$p" "$@" \
			--restart "$d/ck" --set t_end="$te" >>"$d/flow.txt" 2>>"$d/log.txt"
	else
		"$MVBIN/mv-ibsim" -j"$THREADS" --scene chamber --drive "$dr" --set partition="$p" "$@" \
			--set t_end="$te" --set output=none --set checkpoint="$d/ck" --set checkpoint_every=5000 \
			"$st" >"$d/flow.txt" 2>"$d/log.txt"
	fi || { echo "# $d: the run failed: $(tail -1 "$d/log.txt")"; return 1; }
}
# leak FLOW: per whole beat, the leak's integral over dp < 0 and its max
# |value|; the closing transient: min Q (at t), Q at 0.55, 0.6, 0.7 s of the beat
leak_table() {
	awk '/^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
	     { t = $c["t"]; b = int(t / 0.8 + 1e-9) + 1; tb = t - 0.8 * (b - 1)
	       if (n && $c["dp"] < 0) L[b] += 0.5 * (lk + $c["leak"]) * (t - tp)
	       v = $c["leak"] < 0 ? -$c["leak"] : $c["leak"]; if (v > M[b]) M[b] = v
	       if (!(b in mq) || $c["Q"] < mq[b]) { mq[b] = $c["Q"]; mt[b] = tb }
	       for (k = 1; k <= 3; k++) if (!((b, k) in at) && tb >= w[k] - 1e-9) { at[b, k] = 1; q[b, k] = $c["Q"] }
	       tp = t; lk = $c["leak"]; n++; if (b > nb) nb = b; if (tb > tm[b]) tm[b] = tb }
	     BEGIN { w[1] = 0.55; w[2] = 0.6; w[3] = 0.7 }
	     END { for (b = 1; b <= nb; b++) if (tm[b] >= 0.79) printf "%d %.4f %.3f %.1f %.3f %.2f %.2f %.2f\n", b, L[b], M[b], mq[b], mt[b], q[b, 1], q[b, 2], q[b, 3] }' "$1"
}
closed_table() { # FLOW: mean and max |Q_plane| over 0.05-0.1 s, and mean Q
	awk '/^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
	     $c["t"] >= 0.05 { n++; s += $c["Q_plane"]; r += $c["Q"]; v = $c["Q_plane"] < 0 ? -$c["Q_plane"] : $c["Q_plane"]; if (v > m) m = v }
	     END { printf "%.4f %.4f %.4f\n", s / n, m, r / n }' "$1"
}
for_grid() {
	g=$1 beats=$BEATS
	[ "$g" = 64 ] && beats=$BEATS_64
	valve "$g" || { echo "# the $g grid's valve failed"; return; }
	[ -s "$work/closed-$g.mv" ] || awk -f bench/closeplate.awk "$work/valve-$g.mv" "$work/valve-$g.mv" \
		>"$work/closed-$g.mv" 2>"$work/closed-$g.log" || { echo "# closing the plate failed"; return; }
	n="n=$g,$g,$((2 * g))"
	te=$(awk -v b="$beats" 'BEGIN { print 0.8 * b }')
	echo "## $g x $g x $((2 * g)), $(awk '/^vertices/ { print $2; exit }' "$work/valve-$g.mv") points; $beats beat(s) from rest, start relaxed, --dt auto, $THREADS thread(s)"
	for p in points wall; do
		simulate "$work/$g-$p" "$work/valve-$g.mv" "$work/drive.txt" "$te" $p -S "$n" &&
		simulate "$work/$g-$p-closed" "$work/closed-$g.mv" "$work/steady.txt" 0.1 $p -S "$n" \
			--set papillary_shift=0,0,0 --set papillary_times=0,0.1,0.46,0.5,0.8
	done
	echo "# mv-flux (ml, L/min, ml/s):"
	echo "# partition beat t0[s] t1[s] total positive negative systolic mean Qmax Qfwd Re_max Re_avg"
	for p in points wall; do
		"$MVBIN/mv-flux" "$work/$g-$p/flow.txt" 2>/dev/null | awk -v p=$p '!/^#/ && $1 != "all" { printf "%-9s %s\n", p, $0 }'
	done
	echo "# the leak and the closing transient, per beat: leak[ml] = the integral of Q_plane - Q over"
	echo "# dp < 0; max|leak| over the beat (ml/s); min Q (ml/s) at t (s of the beat); Q at 0.55, 0.6, 0.7 s"
	echo "# partition beat leak[ml] max|leak| minQ at_t Q0.55 Q0.6 Q0.7"
	for p in points wall; do leak_table "$work/$g-$p/flow.txt" | awk -v p=$p '{ printf "%-9s %s\n", p, $0 }'; done
	echo "# the plate closed ($(sed -n 's/closeplate: \([0-9]*\) disk points.*/\1/p' "$work/closed-$g.log") disk points a layer), dp -100 mmHg: over 0.05-0.1 s the mean and max |Q_plane| (ml/s)"
	echo "# through the whole plate, and the mean Q through the ring (its disk)"
	echo "# partition mean_Q_plane max|Q_plane| mean_Q"
	for p in points wall; do echo "$p $(closed_table "$work/$g-$p-closed/flow.txt")" | awk '{ printf "%-9s %s %s %s\n", $1, $2, $3, $4 }'; done
	for p in points wall; do
		echo "# $p: $(grep 'cost per step' "$work/$g-$p/log.txt" | tail -1 | sed 's/^mv-ibsim: //')"
	done
	echo "#"
}
{
	echo "# the partition as points beside the partition as a wall on the grid (scene key partition)"
	echo "# machine: $(nproc) cores; $(git rev-parse --short HEAD 2>/dev/null); load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber-partition"
	echo "#"
	for g in $GRIDS; do for_grid "$g"; done
	echo "# load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); date: $(date -u +%Y-%m-%dT%H:%MZ)"
} >"$out"
cat "$out"
