# bench chamber-filling: the early-filling wave of the normal beat per grid,
# the chamber's forward flow against h.  Each run starts from rest with the
# unloaded valve (start balanced) at t = 0 of the normal drive and runs to
# T_END (0.06 s: the wave's rise, peak and fall); per grid the points, dt
# of --dt auto, wall time per simulated second, the volume through the
# ring in each SLICE (0.01 s; mv-flux --slices), in all, and the peak flow
# with its time.  GRIDS (default "32 48 64"; 64 takes about half an hour
# on one thread), THREADS (2), OUT (bench/results/chamber-filling.txt).
out=${OUT:-bench/results/chamber-filling.txt}
: "${GRIDS:=32 48 64}" "${T_END:=0.06}" "${SLICE:=0.01}" "${THREADS:=2}"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
work=${MV_BENCH_WORK:-bench/work/filling}
mkdir -p "$work" bench/results
"$MVBIN/mv-pressure" --scenario normal --coefficients >"$work/drive.txt" || exit 1

. bench/chamber-valve.inc
run() { # grid: the series into $work/filling-GRID.txt
	"$MVBIN/mv-ibsim" -q -j"$THREADS" --scene chamber --set start=balanced --set n=$1,$1,$(($1 * 2)) \
		--drive "$work/drive.txt" --set t_end="$T_END" --set checkpoint=none \
		--set output=none "$work/valve-$1.mv" >"$work/filling-$1.txt" 2>"$work/filling-$1.err"
}
row() { # grid wall-seconds: one row of the table
	f=$work/filling-$1.txt
	slices=$("$MVBIN/mv-flux" --period "$T_END" --slices "$SLICE" "$f" | awk '$1 == "1"') || return 1
	peak=$(awk '/^#/ { next } $4 > m { m = $4; t = $2 } END { printf "%.1f at %.4f", m, t }' "$f")
	awk -v g=$1 -v w=$2 -v T="$T_END" -v s="$slices" -v pk="$peak" '
		/^# structure/ { p = $3; d = $8; exit }
		END { n = split(s, v, " "); tot = 0; sl = ""
			for (i = 2; i <= n; i++) { tot += v[i]; sl = sl sprintf(" %.2f", v[i]) }
			printf "%-11s %-7s %-10.4g %-7.0f %-7.0f%s  %7.2f  %s\n", g "x" g "x" 2 * g, p, d, w,
			       w / T, sl, tot, pk }' "$f"
}
{
	echo "# the early-filling wave of the normal beat from rest (the unloaded valve, start balanced),"
	echo "# t = 0 to $T_END s, per grid; the volume through the ring in each $SLICE s and in all"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), -j$THREADS"
	echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber-filling GRIDS=\"$GRIDS\""
	echo "# grid      points  dt[s]      wall[s] wall/sim-s  ml per slice ...  total[ml]  peak Q[ml/s] at t[s]"
	for g in $GRIDS; do
		chamber_valve "$g" "$work/valve-$g.mv" || { echo "# grid $g: the valve failed"; continue; }
		t0=$(date +%s)
		if run "$g"; then
			row "$g" $(($(date +%s) - t0)) || echo "# grid $g: mv-flux failed on its series"
		else
			echo "# grid $g: the run failed: $(tail -1 "$work/filling-$g.err")"
		fi
	done
} >"$out"
cat "$out"
