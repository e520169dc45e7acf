#!/bin/sh
# bench/equilibrium.sh: the design solve (mv-equilibrium): speed table,
# UMFPACK orderings and BLAS, the Newton history at N = 512 beside the
# paper's, the mesh refinement study beside the paper's table, run time
# against error (table and PNG), and the stability stress test.
#
# Writes bench/results/equilibrium.txt and equilibrium.png: about 5 minutes
# on 2 idle cores (orderings and BLAS at N = 256, stress at N = 32).
# MV_BENCH_FULL=1 writes equilibrium-full.txt instead: orderings and BLAS at
# N = 512, stress at N = 64 (about 15 minutes).  MV_BENCH_BIG=1 (implies
# FULL) adds N = 1024 everywhere: an hour.  MV_BENCH_NMAX caps N (512).
: "${MVBIN:=bin}" "${MVBENCHBIN:=build/obj/bench}"
full=${MV_BENCH_FULL:-0}
nmax=${MV_BENCH_NMAX:-512}
[ "${MV_BENCH_BIG:-0}" = 1 ] && nmax=1024 full=1
out=bench/results/equilibrium.txt
png=bench/results/equilibrium.png
[ "$full" = 1 ] && out=bench/results/equilibrium-full.txt png=bench/results/equilibrium-full.png
mkdir -p bench/results
W=$(mktemp -d) || exit 1
trap 'rm -rf "$W"' EXIT
BLAS_REF=/usr/lib/x86_64-linux-gnu/blas
BLAS_OPEN=/usr/lib/x86_64-linux-gnu/openblas-pthread
sizes=""
n=32
while [ "$n" -le "$nmax" ]; do sizes="$sizes $n"; n=$((n * 2)); done

. bench/summary.inc

{
echo "# mv-equilibrium benchmark"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "# date: $(date -u '+%Y-%m-%d %H:%M UTC'); made by: MV_BENCH_FULL=$full MV_BENCH_NMAX=$nmax sh bench/equilibrium.sh (make bench: BENCH=equilibrium)"
echo "# BLAS: $(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# The machine is shared: timings carry noise of other users' jobs."
} >"$out"

for N in $sizes; do
	"$MVBIN/mv-ring" -N "$N" | "$MVBIN/mv-mesh" >"$W/m$N"
done

# ---- speed ------------------------------------------------------------
speed_row() { # N label log
	it=$(field iterations "$3"); nf=$(nfact numeric "$3"); num=$(field numeric "$3"); tot=$(field total "$3")
	printf '%5s %-9s %7s %8s %9s %4s %8s %8s %8s %8s %8s %8s %6s\n' "$1" "$2" \
		"$(field unknowns "$3")" "$(field 'nnz(J)' "$3")" "$(field 'nnz(L+U)' "$3")" "$it" \
		"$(field assembly "$3")" "$(field symbolic "$3")" "$num" "$(field solve "$3")" \
		"$(field line-search "$3")" "$tot" \
		"$(awk -v t="$tot" -v n="$num" -v f="$nf" -v i="$it" 'BEGIN { if (f > 0 && i > 0) printf "%.2f", t / (i * n / f) }')"
}
{
echo
echo "## Speed (seconds; OPENBLAS_NUM_THREADS=1, ordering auto: amd below 10000 unknowns, else metis)"
echo "# recipe = the default (the reference run's Newton method, --polish 10);"
echo "# stall2 = --stall 2 (stop once converged and a step gains < 2x)."
echo "# ratio = total / (iterations x one numeric factorization)."
printf '%5s %-9s %7s %8s %9s %4s %8s %8s %8s %8s %8s %8s %6s\n' N mode unknowns 'nnz(J)' 'nnz(L+U)' it assembly symbolic numeric solve lsearch total ratio
} >>"$out"
for N in $sizes; do
	for mode in recipe stall2; do
		opt=""; [ "$mode" = stall2 ] && opt="--stall 2"
		OPENBLAS_NUM_THREADS=1 "$MVBIN/mv-equilibrium" --recipe $opt "$W/m$N" >"$W/s$N.$mode" 2>"$W/log$N.$mode" ||
			echo "# N = $N $mode FAILED: $(tail -1 "$W/log$N.$mode")" >>"$out"
		speed_row "$N" "$mode" "$W/log$N.$mode" >>"$out"
	done
done
echo "# goal: N = 512 < 5 s, N = 64 < 0.1 s on 2 cores; paper: 20-44 s per iteration at N = 512." >>"$out"

# ---- nested iteration -------------------------------------------------------
{
echo
echo "## Nested iteration: each N started from the N/2 solution (--guess, interpolated),"
echo "# --polish 1, OPENBLAS_NUM_THREADS=1; N = 32 from mv-mesh's start."
echo "# |dX| = max distance to the direct (stall2) solution, cm."
printf '%5s %4s %8s %10s %10s   %s\n' N it seconds cumulative '|dX|' 'direct: it seconds'
} >>"$out"
cum=0; prev=""
for N in $sizes; do
	g=""; [ -n "$prev" ] && g="--guess $prev"
	OPENBLAS_NUM_THREADS=1 "$MVBIN/mv-equilibrium" --recipe --polish 1 $g "$W/m$N" \
		>"$W/n$N" 2>"$W/nlog$N" || { echo "# N = $N FAILED: $(tail -1 "$W/nlog$N")" >>"$out"; break; }
	t=$(field total "$W/nlog$N"); cum=$(awk -v a="$cum" -v b="$t" 'BEGIN { print a + b }')
	dx=$(paste "$W/n$N" "$W/s$N.stall2" | awk '/^vertices/ { v = $2; next } v > 0 { v--; for (i = 1; i <= 3; i++) { d = $i - $(i + 8); if (d < 0) d = -d; if (d > m) m = d } } END { printf "%.2e", m }')
	printf '%5s %4s %8s %10s %10s   %s %s\n' "$N" "$(field iterations "$W/nlog$N")" "$t" "$cum" "$dx" \
		"$(field iterations "$W/log$N.stall2")" "$(field total "$W/log$N.stall2")" >>"$out"
	prev="$W/n$N"
done

# ---- orderings and BLAS ----------------------------------------------------
ob=$nmax; [ "$ob" -gt 256 ] && ob=256
[ "$full" = 1 ] && { ob=$nmax; [ "$ob" -gt 512 ] && ob=512; }
{
echo
echo "## UMFPACK ordering and strategy at N = $ob (--stall 2, OPENBLAS_NUM_THREADS=1)"
printf '%-8s %-12s %-12s %4s %10s %10s %8s %8s %8s\n' ordering strategy used it 'nnz(L+U)' flops symbolic numeric total
} >>"$out"
for o in amd metis cholmod best; do
	for st in auto unsymmetric; do
		OPENBLAS_NUM_THREADS=1 "$MVBIN/mv-equilibrium" --recipe --stall 2 --ordering $o --strategy $st "$W/m$ob" \
			>/dev/null 2>"$W/olog" || { echo "# $o $st FAILED" >>"$out"; continue; }
		printf '%-8s %-12s %-12s %4s %10s %10s %8s %8s %8s\n' $o $st \
			"$(field ordering "$W/olog")/$(field strategy "$W/olog")" "$(field iterations "$W/olog")" \
			"$(field 'nnz(L+U)' "$W/olog")" \
			"$(field flops "$W/olog")" "$(field symbolic "$W/olog")" "$(field numeric "$W/olog")" \
			"$(field total "$W/olog")" >>"$out"
	done
done
{
echo
echo "## BLAS under UMFPACK at N = $ob (--stall 2, metis; LD_LIBRARY_PATH picks the library)"
printf '%-28s %8s %8s %6s\n' BLAS numeric total it
} >>"$out"
for b in "reference:$BLAS_REF:1" "openblas-1-thread:$BLAS_OPEN:1" "openblas-2-threads:$BLAS_OPEN:2"; do
	name=${b%%:*}; rest=${b#*:}; dir=${rest%:*}; th=${rest##*:}
	LD_LIBRARY_PATH=$dir OPENBLAS_NUM_THREADS=$th "$MVBIN/mv-equilibrium" --recipe --stall 2 "$W/m$ob" \
		>/dev/null 2>"$W/blog" || { echo "# $name FAILED" >>"$out"; continue; }
	printf '%-28s %8s %8s %6s\n' "$name" "$(field numeric "$W/blog")" "$(field total "$W/blog")" \
		"$(field iterations "$W/blog")" >>"$out"
done

# ---- Newton history at the largest N (paper: N = 512) ------------------------
hn=$nmax; [ "$hn" -gt 512 ] && hn=512
{
echo
echo "## Newton history at N = $hn (default recipe) beside the paper's table (N = 512)"
printf '%4s %14s %-10s %8s   %10s %-6s %8s\n' iter '|F| (dyn)' s seconds 'paper |F|' s 'paper s'
} >>"$out"
cat >"$W/paper" <<'EOF'
0 2.40e+05 - -
1 2.32e+05 1/32 43.86
2 2.14e+05 1/16 37.14
3 1.79e+05 1/8 35.02
4 1.29e+05 1/4 31.05
5 7.02e+04 1/2 25.96
6 4.93e+04 1/2 24.35
7 4.62e+04 1/2 24.15
8 4.18e+04 1/2 24.43
9 3.33e+04 1/2 24.08
10 2.34e+04 1/2 24.10
11 1.47e+04 1 20.46
12 4.28e+02 1 20.49
13 3.50e+01 1 20.47
14 1.91e-01 1 20.44
15 9.47e-06 1 20.49
EOF
awk '/p = .*mmHg/ { print 0, $NF, "-", "-"; next } /mv-equilibrium: +[0-9]+ / { print $2, $3, $4, $5 }' \
	"$W/log$hn.recipe" >"$W/hist"
awk 'NR == FNR { p[$1] = $2 " " $3 " " $4; next }
	{ split(p[$1], q, " "); s = $3; if (s != "-") { s = s + 0; s = s == 1 ? "1" : "1/" int(1 / s + 0.5) }
	  printf "%4d %14s %-10s %8s   %10s %-6s %8s\n", $1, $2, s, $4, q[1] == "" ? "" : q[1], q[2], q[3] }' \
	"$W/paper" "$W/hist" >>"$out"
echo "# The paper's run stopped at 15 (its line search found no decrease); the recipe goes on" >>"$out"
echo "# polishing (at most 10 steps) while |F| still falls by round-off-level amounts." >>"$out"

# ---- mesh refinement ---------------------------------------------------------
{
echo
echo "## Mesh refinement: |X_N - X_2N,interp| (cm), the finer solution interpolated linearly"
echo "# at the coarse (u, v) points; over the free leaflet points (those needing a missing fine"
echo "# point are skipped), L1 = sum d du dv, L2 = (sum d^2 du dv)^1/2, Linf = max d."
printf '%-10s %10s %10s %10s %6s %5s   %-30s\n' 'N,2N' L1 L2 Linf points skip 'paper L1 / L2 / Linf'
} >>"$out"
paper_ref() { case $1 in 64) echo "5.65e-03 / 1.26e-02 / 1.06e-01";; 128) echo "4.38e-03 / 9.74e-03 / 7.83e-02";;
	256) echo "3.51e-03 / 7.98e-03 / 6.34e-02";; 512) echo "3.27e-03 / 8.07e-03 / 6.28e-02";; *) echo "-";; esac; }
for N in $sizes; do
	F=$((N * 2)); [ "$F" -le "$nmax" ] || continue
	r=$("$MVBENCHBIN/refine" "$W/s$N.stall2" "$W/s$F.stall2") || r="failed"
	set -- $r
	printf '%-10s %10s %10s %10s %6s %5s   %-30s\n' "$N,$F" "$1" "$2" "$3" "$4" "$5" "$(paper_ref "$N")" >>"$out"
done

# ---- run time against error ---------------------------------------------------
{
echo
echo "## Run time against error: solve time (--stall 2) and distance to the finest solution (N = $nmax)"
printf '%5s %8s %10s %10s %10s\n' N seconds L1 L2 Linf
} >>"$out"
: >"$W/tve"
for N in $sizes; do
	[ "$N" -lt "$nmax" ] || continue
	r=$("$MVBENCHBIN/refine" "$W/s$N.stall2" "$W/s$nmax.stall2") || continue
	set -- $r
	t=$(field total "$W/log$N.stall2")
	printf '%5s %8s %10s %10s %10s\n' "$N" "$t" "$1" "$2" "$3" >>"$out"
	echo "$N $t $2 $3" >>"$W/tve"
done
if command -v gnuplot >/dev/null 2>&1 && [ -s "$W/tve" ]; then
	gnuplot <<EOF 2>/dev/null
set terminal pngcairo size 800,560
set output "$png"
set logscale xy
set xlabel "solve time (s)"
set ylabel "distance to the N = $nmax solution (cm)"
set title "mv-equilibrium: run time against error ($(nproc) cores)"
set key top right
plot "$W/tve" using 2:3:1 with linespoints title "L2", \
     "" using 2:4 with linespoints title "Linf", \
     "" using 2:3:(sprintf("N=%d", \$1)) with labels offset 1,1 notitle
EOF
	echo "# plot: bench/results/equilibrium.png" >>"$out"
fi

# ---- stability stress ---------------------------------------------------------
# run LABEL FILE OPTIONS...: one solve under a time limit; prints one row
run() {
	label=$1 file=$2; shift 2
	timeout 300 "$MVBIN/mv-equilibrium" --recipe "$@" "$file" >/dev/null 2>"$W/slog"
	rc=$?
	if [ $rc -eq 0 ]; then
		printf '%-34s ok   %4s %4s %s\n' "$label" "$(field iterations "$W/slog")" \
			"$(field continuation "$W/slog")" \
			"$(field '|F|' "$W/slog")"
	else
		why=$(tail -1 "$W/slog" | cut -c1-110)
		[ $rc -eq 1 ] || why="EXIT $rc (crash or hang) $why"
		printf '%-34s FAIL %s\n' "$label" "$why"
	fi
}
# perturb FILE AMP SEED: free vertices moved by uniform [-AMP, AMP] cm per coordinate
perturb() {
	awk -v a="$2" -v seed="$3" 'BEGIN { srand(seed) }
		/^vertices/ { nv = $2; print; next }
		nv > 0 { nv--; if ($4 != "ring" && $4 != "papillary") { $1 += a * (2 * rand() - 1); $2 += a * (2 * rand() - 1); $3 += a * (2 * rand() - 1) } }
		{ print }' "$1"
}
{
echo
echo "## Stability stress test (default recipe unless noted; time limit 300 s per solve)"
printf '%-34s %-4s %4s %4s %s\n' case result it cont '|F| or reason'
} >>"$out"
sn=32; [ "$full" = 1 ] && [ "$nmax" -ge 64 ] && sn=64
for amp in 0.003 0.01 0.03 0.1 0.3; do
	for seed in 1 2 3; do
		perturb "$W/m$sn" $amp $seed >"$W/pert"
		run "N=$sn perturb $amp cm seed $seed" "$W/pert" >>"$out"
	done
done
for N in $(echo 32 $sn | tr ' ' '\n' | sort -un); do
	for p in 10 25 50 75 100 125 150 175 200; do
		run "N=$N p=$p mmHg" "$W/m$N" -p $p >>"$out"
	done
done
# the same loads with tau scaled to the load (tau_pressure = p): the
# equations scale, so the geometry is that of 100 mmHg
for p in 10 50 150 200; do
	"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" -P "tau_pressure=$p" >"$W/pt"
	run "N=32 p=$p mmHg, tau_pressure=$p" "$W/pt" -p $p >>"$out"
done
keys=$(awk '!/^#/ && NF >= 2 && $1 !~ /^root/ { print $1 }' data/params/default.txt)
for k in $keys; do
	v=$(awk -v k="$k" '$1 == k { print $2 }' data/params/default.txt)
	for f in 0.8 1.2; do
		nv=$(awk -v v="$v" -v f="$f" 'BEGIN { printf "%.17g", v * f }')
		if "$MVBIN/mv-ring" -N $sn | "$MVBIN/mv-mesh" -P "$k=$nv" >"$W/pm" 2>"$W/pmlog"; then
			run "N=$sn $k x $f" "$W/pm" >>"$out"
		else
			printf '%-34s FAIL mv-mesh: %s\n' "N=$sn $k x $f" "$(tail -1 "$W/pmlog")" >>"$out"
		fi
	done
done
big=$nmax
run "N=$big (largest)" "$W/m$big" --stall 2 >>"$out"
awk '/^## Stability/ { s = 1; next } s && / ok / { ok++ } s && / FAIL / { f++ } s && /EXIT/ { x++ } END { printf "# stress: %d ok, %d failed cleanly (exit 1, reason given), %d crashed or hung\n", ok, f - x, x + 0 }' "$out" >>"$out"
echo "bench: wrote $out" >&2
