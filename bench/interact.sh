# bench interact: cost per Lagrangian point of IB_5 spreading and
# interpolation (lib/ib/interact.c): the weights (prepare), the one-thread loop
# (row order: the table of bench/results before 2026-12-19 timed the input order) and the sorted, binned loops (slabs of one
# parity in parallel) with 1 and 2 threads.  Writes
# bench/results/interact.txt.  MV_BENCH_INTERACT_NP=N sets the 3D point
# count (default 100000).
out=bench/results/interact.txt
np=${MV_BENCH_INTERACT_NP:-100000}
B="$MVBENCHBIN/interact"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
{
	echo "# IB_5 spread and interpolate, ns per Lagrangian point (best of 9), all velocity components"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=interact ($B DIM N NP THREADS 9 [sheet])"
	echo "# load average at start: $(cut -d" " -f1-3 /proc/loadavg) (other users share the cores); OMP_WAIT_POLICY=$OMP_WAIT_POLICY"
	echo "# 3D: 64^3 grid, walls in x and y (odd images), periodic z; 2D: 256^2 periodic."
	echo "# points: box = uniform in the box, sheet = a thin slab z in [0.5, 0.51] (a valve-like surface)"
	echo "# mv-fluid(7) section 5: a naive IB_5 spread or interpolation costs 0.6-2.4 us per point."
	echo "# grid      points   where threads  weights  straight:spread  interp  binned:spread  interp"
	for th in 1 2; do
		"$B" 3 64 "$np" $th 9
		"$B" 3 64 "$np" $th 9 sheet
		"$B" 2 256 20000 $th 9
	done | awk '{ printf "%-2s %-6s %-8s %-6s %-7s %8s %16s %8s %14s %7s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }'
	echo "# load average at end: $(cut -d" " -f1-3 /proc/loadavg); with other jobs on both cores the"
	echo "# 2-thread rows measure contention, not scaling."
	echo "# One IB step computes the weights twice (X^{n+1/2}, X^{n+1}), spreads once and"
	echo "# interpolates three times (J u^n and J u^{n+1} at X^{n+1/2}, J u^{n+1} at X^{n+1})."
} >"$out"
cat "$out"
