#!/bin/sh
# bench/solvers.sh: the faster solver strategies beside the reference
# recipe, timed in one run, interleaved and repeated (best of the repeats):
# mv-equilibrium at N = 64 and 512 (iterative refinement off, --stall 2,
# Newton-Krylov, nested iteration) and mv-constitute's p = 0 solve at
# N = 64, 128 and 512 (the recipe against the tangent continuation), each
# with its distance to the recipe's solution.
#
# Writes bench/results/solvers.txt: about 8 minutes on 2 loaded cores.
# MV_BENCH_REPS repeats (2); MV_BENCH_NMAX caps N (512).
: "${MVBIN:=bin}"
reps=${MV_BENCH_REPS:-2}
nmax=${MV_BENCH_NMAX:-512}
out=bench/results/solvers.txt
mkdir -p bench/results
W=$(mktemp -d) || exit 1
trap 'rm -rf "$W"' EXIT
export OPENBLAS_NUM_THREADS=1

. bench/summary.inc
. tests/cli/solve.inc   # maxdx A B: max |dX| (cm) between two streams of one mesh
# run PROG N LABEL IN OPTIONS...: keeps the fastest repeat's log and output
run() {
	prog=$1 N=$2 label=$3 in=$4; shift 4
	t0=$(date +%s.%N)
	"$MVBIN/$prog" "$@" "$in" >"$W/o" 2>"$W/l" || { echo "# $prog N = $N $label FAILED: $(tail -1 "$W/l")" >>"$out"; return; }
	t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.4f", b - a }')
	if [ ! -f "$W/best.$N.$label" ] || awk -v a="$t" -v b="$(cat "$W/best.$N.$label")" 'BEGIN { exit !(a < b) }'; then
		echo "$t" >"$W/best.$N.$label"; cp "$W/l" "$W/log.$N.$label"; cp "$W/o" "$W/out.$N.$label"
	fi
}
row() { # N label reference-label
	l=$W/log.$1.$2
	[ -f "$l" ] || return
	it=$(field iterations "$l"); nf=$(nfact numeric "$l"); num=$(field numeric "$l"); tot=$(field total "$l")
	wall=$(cat "$W/best.$1.$2")
	printf '%5s %-22s %4s %5s %6s %8s %8s %8s %8s %8s %6s %6s %9s\n' "$1" "$2" "$it" "$nf" "$(field gmres "$l")" \
		"$(field assembly "$l")" "$num" "$(field solve "$l")" "$tot" "$wall" \
		"$(awk -v t="$tot" -v n="$num" -v f="$nf" -v i="$it" 'BEGIN { if (f > 0 && i > 0) printf "%.2f", t / (i * n / f) }')" \
		"$(awk -v t="$wall" -v b="$(cat "$W/best.$1.$3")" 'BEGIN { if (t > 0) printf "%.2f", b / t }')" \
		"$(maxdx "$W/out.$1.$3" "$W/out.$1.$2")"
}
header() {
	printf '%5s %-22s %4s %5s %6s %8s %8s %8s %8s %8s %6s %6s %9s\n' N strategy it fact gmres assembly numeric solve total wall ratio speed '|dX| cm'
}

{
echo "# Solver strategies: the reference recipe against the faster options"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "# date: $(date -u '+%Y-%m-%d %H:%M UTC'); made by: MV_BENCH_REPS=$reps MV_BENCH_NMAX=$nmax sh bench/solvers.sh"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg) (shared machine: best of $reps interleaved repeats)"
echo "# OPENBLAS_NUM_THREADS=1, ordering metis.  Columns: it = Newton steps, fact = numeric"
echo "# factorizations, gmres = GMRES iterations, seconds of assembly / numeric / solve / total"
echo "# (of the last solve, as the program's summary says), wall = the whole program (reading,"
echo "# every level of --nested, writing), ratio = total / (it x one numeric factorization),"
echo "# speed = recipe wall / this wall (best repeat by wall),"
echo "# |dX| = max distance to the recipe's solution, cm."
} >"$out"

sizes=""
for N in 64 128 512; do [ "$N" -le "$nmax" ] && sizes="$sizes $N"; done
for N in $sizes; do
	"$MVBIN/mv-ring" -N "$N" | "$MVBIN/mv-mesh" >"$W/m$N"
done
[ "$nmax" -ge 512 ] && "$MVBIN/mv-ring" -N 256 | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q --recipe --stall 2 >"$W/g256"

# ---- mv-equilibrium ------------------------------------------------------
eqsizes=""
for N in 64 512; do [ "$N" -le "$nmax" ] && eqsizes="$eqsizes $N"; done
r=0
while [ "$r" -lt "$reps" ]; do
	for N in $eqsizes; do
		run mv-equilibrium "$N" recipe "$W/m$N" --recipe
		run mv-equilibrium "$N" refine0 "$W/m$N" --recipe --refine 0
		run mv-equilibrium "$N" krylov20 "$W/m$N" --recipe --refine 0 --krylov 20
		run mv-equilibrium "$N" stall2 "$W/m$N" --recipe --stall 2
		run mv-equilibrium "$N" stall2+refine0 "$W/m$N" --recipe --stall 2 --refine 0
		run mv-equilibrium "$N" stall2+krylov20 "$W/m$N" --recipe --stall 2 --refine 0 --krylov 20
		[ "$N" = 512 ] && run mv-equilibrium "$N" guess256+krylov20 "$W/m$N" --recipe --guess "$W/g256" --polish 1 --refine 0 --krylov 20
		run mv-equilibrium "$N" nested32+stall2 "$W/m$N" --recipe --nested 32 --stall 2
		run mv-equilibrium "$N" nested32+tol6+krylov20 "$W/m$N" --recipe --nested 32 --tol 1e-6 --polish 0 --refine 0 --krylov 20
	done
	r=$((r + 1))
done
{
echo
echo "## mv-equilibrium at 100 mmHg (the design solve)"
echo "# recipe = the default; refine0 = --refine 0 (no UMFPACK iterative refinement);"
echo "# krylov20 = --refine 0 --krylov 20 (GMRES on the last LU factors, refactor when needed);"
echo "# stall2 = --stall 2 (stop at the round-off floor) with the same;"
echo "# guess256 = --guess (the N = 256 solution, solved beforehand, not timed) --polish 1;"
echo "# nested32 = --nested 32: N = 32, 64, ... N/2 solved first in the same run (timed: see wall);"
echo "# tol6 = --tol 1e-6 --polish 0 (stop once |F| < 1e-6 dyn)."
header
for N in $eqsizes; do
	for m in recipe refine0 krylov20 stall2 stall2+refine0 stall2+krylov20 guess256+krylov20 \
		nested32+stall2 nested32+tol6+krylov20; do row "$N" "$m" recipe; done
done
echo "# goal: N = 512 < 5 s, N = 64 < 0.1 s on 2 cores."
} >>"$out"

# ---- mv-constitute -------------------------------------------------------
for N in $sizes; do
	cp "$W/out.$N.recipe" "$W/l$N" 2>/dev/null || "$MVBIN/mv-equilibrium" -q --recipe --stall 2 --refine 0 --krylov 20 "$W/m$N" >"$W/l$N"
done
r=0
while [ "$r" -lt "$reps" ]; do
	for N in $sizes; do
		exact="--krylov 0 --refine 2"
		run mv-constitute "$N" c-recipe "$W/l$N" --tangent 0 --stall 0 $exact --factor lu
		run mv-constitute "$N" c-stall2 "$W/l$N" --tangent 0 --stall 2 $exact
		run mv-constitute "$N" c-tangent1 "$W/l$N" --tangent 1 --stall 0 $exact
		run mv-constitute "$N" c-tangent1+stall2 "$W/l$N" --tangent 1 --stall 2 $exact
		run mv-constitute "$N" c-tangent4+stall2 "$W/l$N" --tangent 4 --stall 2 $exact
		run mv-constitute "$N" c-default "$W/l$N"
		run mv-constitute "$N" c-default+lu "$W/l$N" --factor lu
	done
	r=$((r + 1))
done
{
echo
echo "## mv-constitute: the unloaded (p = 0) solve with the collagen law"
echo "# c-recipe = --tangent 0 --stall 0 --krylov 0 --refine 2 --factor lu (Newton from the loaded"
echo "# configuration; reference run: 47 steps at N = 512, mostly s = 1/8); c-tangent1 = --tangent 1:"
echo "# one tangent-predictor step from the design pressure to 0, then Newton; c-tangent4 ="
echo "# --tangent 4 (4 pressure steps at first); +stall2 = --stall 2; these with exact steps"
echo "# (--krylov 0 --refine 2); c-default = mv-constitute's default: --tangent 1 --stall 2"
echo "# --krylov 20 --refine 0 --factor auto (Cholesky of the symmetric p = 0 Jacobian, LU of"
echo "# the tangent step's); c-default+lu = the same with --factor lu (every factorization an LU)."
echo "# All rows but c-recipe and c-default+lu factor by Cholesky at p = 0."
header
for N in $sizes; do
	for m in c-recipe c-stall2 c-tangent1 c-tangent1+stall2 c-tangent4+stall2 c-default c-default+lu; do
		row "$N" "$m" c-recipe
	done
done
} >>"$out"
for N in $sizes; do
	echo "# step lengths at N = $N: recipe $(awk '/mv-constitute: +[0-9]+ /{ c[$4]++ } END { for (s in c) printf "%s x%d, ", s, c[s] }' "$W/log.$N.c-recipe")" >>"$out"
	echo "#   tangent1+stall2 $(awk '/mv-constitute: +[0-9]+ /{ c[$4]++ } END { for (s in c) printf "%s x%d, ", s, c[s] }' "$W/log.$N.c-tangent1+stall2")" >>"$out"
done
