# bench chamber: the valve in the test chamber under the paper's four
# driving pressures (data/chamber.mk does the work: valve, drives, runs of
# several beats, mv-flux's tables, plots, pictures), and the flow table
# from the second beat on beside the paper's, each volume as a fraction
# of the paper's, and the order of the totals.  A beat takes about 3
# minutes at the default GRID=32 on two quiet cores, 34 at GRID=64 (9
# beats in all); make resumes a stopped study.  GRID, BEATS_*, SET as for
# data/chamber.mk.  Writes bench/results/chamber-study-GRID.txt (the
# study's pictures and plots stay in bench/work/chamber-GRID/).
: "${GRID:=32}"
out=bench/results/chamber-study-$GRID.txt
dir=${MV_BENCH_WORK:-bench/work}/chamber-$GRID
mkdir -p bench/results
t0=$(date +%s)
make --no-print-directory -f data/chamber.mk OUT="$dir" GRID="$GRID" MVBIN="$MVBIN" ||
	{ echo "bench chamber: the study failed (resume with the same command)" >&2; exit 1; }
t1=$(date +%s)
{
	echo "# the valve in the chamber at ${GRID}x${GRID}x$((2 * GRID)): per-beat flows (ml) from the second"
	echo "# beat on (mv-flux --skip-first), beside the paper's table (128x128x256, N = 512)"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber GRID=$GRID; $((t1 - t0)) s"
	echo "# scenario           total   positive negative systolic | paper: total positive negative systolic | ratio: total positive"
	awk 'BEGIN {
		p["normal"] = "68.87 74.96 -6.09 -1.81"; p["low"] = "71.00 76.49 -5.49 -2.58"
		p["high"] = "65.63 73.38 -7.75 -2.17"; p["no-atrial-systole"] = "57.71 64.35 -6.64 -2.29" }
	     /^#/ { next }
	     { split(p[$1], q, " "); printf "%-18s %8.2f %8.2f %8.2f %8.2f | %s | %.3f %.3f\n", $1, $5, $6, $7, $8, p[$1], $5 / q[1], $6 / q[2] }' \
		"$dir/summary.txt"
	echo "# the order of the totals here: $(awk '!/^#/ { print $5, $1 }' "$dir/summary.txt" | sort -gr |
		awk '{ printf "%s%s", (NR > 1 ? " > " : ""), $2 }')"
	echo "# the order of the totals in the paper: low > normal > high > no-atrial-systole"
} >"$out"
cat "$out"
