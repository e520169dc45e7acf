#!/bin/sh
# bench/fit.sh: mv-fit's speed and its gradients.  Five coefficients of the
# default design perturbed by 14-25 % (set A) and fitted back to the
# default loaded valve at N = 64 and 128 (goals: 2 s and 10 s), sets B and
# C (6 and 7 coefficients, 10-30 %, as in tests/cli/fit.sh) at N = 64:
# wall and CPU seconds, evaluations, factorizations, the coefficients' and
# the geometry's error; the adjoint gradient against central differences
# at the start (time, factorizations, agreement).
#
# Writes bench/results/fit.txt (a minute or two on 2 loaded cores); the
# design-goal study with its chamber beats (section "design-goal study",
# made by hand: hours) is kept from the file as it was.
: "${MVBIN:=bin}"
out=bench/results/fit.txt
mkdir -p bench/results
W=$(mktemp -d) || exit 1
trap 'rm -rf "$W"' EXIT
export OPENBLAS_NUM_THREADS=1
P="-P alpha_ant=2.1 -P beta_post=1.2 -P a_post=0.8 -P b_hoops=0.6 -P alpha_post=1.2"
V=alpha_ant,beta_post,a_post,b_hoops,alpha_post
PB="-P alpha_hoops=0.4 -P mult_ant=1.8 -P a_ant=2.0 -P tree_scale=0.75 -P alpha_post=0.8 -P beta_post=1.1"
VB=alpha_hoops,mult_ant,a_ant,tree_scale,alpha_post,beta_post
PC="-P alpha_ant=1.5 -P b_ant=1.8 -P beta_ant=1.25 -P a_hoops=2.4 -P mult_post=1.3 -P mult_comm=2.3 -P root_ratio=0.5"
VC=alpha_ant,b_ant,beta_ant,a_hoops,mult_post,mult_comm,root_ratio

maxdist() {
	awk 'FNR == 1 { f++ } /^vertices/ { v = 1; next } /^links/ { v = 0 }
	     v && f == 1 { x[++n] = $1; y[n] = $2; z[n] = $3 }
	     v && f == 2 { i++; d = sqrt(($1 - x[i])^2 + ($2 - y[i])^2 + ($3 - z[i])^2); if (d > m) m = d }
	     END { if (n == 0 || i != n) printf "nan"; else printf "%.1e", m }' "$1" "$2"
}
maxrel() {
	awk -v keys="$2" 'BEGIN { n = split(keys, k, ",") } FNR == 1 { f++ } /^#/ { next }
	    f == 1 { d[$1] = $2 } f == 2 { p[$1] = $2 }
	    END { for (i = 1; i <= n; i++) { r = (p[k[i]] - d[k[i]]) / d[k[i]]; if (r < 0) r = -r; if (r > m) m = r }
	          printf "%.1e", m }' data/params/default.txt "$1"
}

# row SET N VARY PERTURBATIONS...: one fit back to the default, its line
row() {
	_set=$1 _N=$2 _v=$3; shift 3
	/usr/bin/time -f "%e %U" -o $W/time "$MVBIN/mv-fit" "$@" --vary $_v --target $W/eq$_N.mv \
		--params-out $W/p.txt <$W/eq$_N.mv >$W/f.mv 2>$W/log$_set$_N
	awk -v set=$_set -v N=$_N -v t="$(cat $W/time)" -v rel="$(maxrel $W/p.txt $_v)" \
	    -v geo="$(maxdist $W/f.mv $W/eq$_N.mv)" '
		/evaluations/ { ev = $2; fold = $4; sub(/\(/, "", fold); fa = $10; sub(/\(/, "", fa)
		                ad = $15; sub(/\(/, "", ad) }
		END { split(t, w, " "); printf "%5s %3d %7.2f %7.2f %6d %5d %15d %13d %10s %12s\n", set, N, w[1], w[2], ev, fold, fa, ad, rel, geo }' $W/log$_set$_N
}

{
	echo "# mv-fit: coefficients fitted back to the default loaded valve"
	echo "# A: $P (SLSQP, xtol 1e-10)"
	echo "# B: $PB"
	echo "# C: $PC"
	echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores"
	echo "# set   N  wall_s   cpu_s  evals  fold  factorizations  adjoint_fact  coeff_rel  geometry_cm"
	for N in 64 128; do
		"$MVBIN/mv-ring" -N $N | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q >$W/eq$N.mv
	done
	row A 64 $V $P
	row A 128 $V $P
	row B 64 $VB $PB
	row C 64 $VC $PC
	echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo
	echo "# the gradient at the start: adjoint (one back-substitution with the solve's"
	echo "# factors) against central differences (h 1e-6 in s = p/p0: two solves per coefficient)"
	for N in 64 128; do
		echo "# N = $N"
		"$MVBIN/mv-fit" $P --vary $V --target $W/eq$N.mv --compare-fd 1e-6 <$W/eq$N.mv
	done
	echo
	echo "# identifiability at N = 64: the Hessian of the fit above"
	grep 'Hessian' $W/logA64 | sed 's/^mv-fit: /# /'
	echo "# pairs the geometry cannot tell apart (the unit tension is tau_pressure / tau_length;"
	echo "# a tree's tensions are tree_scale times its kind's mult): the fit reaches the target,"
	echo "# the coefficients need not come back, the Hessian says so"
	for pv in "-P tau_pressure=110 tau_pressure,tau_length" \
	          "-P tree_scale=0.8 tree_scale,mult_ant,mult_comm,mult_post"; do
		set -- $pv
		"$MVBIN/mv-fit" $1 $2 --vary $3 --target $W/eq64.mv <$W/eq64.mv >$W/f.mv 2>$W/logd
		echo "# --vary $3 from $2: largest distance to the target $(maxdist $W/f.mv $W/eq64.mv) cm"
		grep 'Hessian\|not identifiable\|%)$' $W/logd | sed 's/^mv-fit: /#   /'
	done
	echo
} >$W/out
[ -f "$out" ] && sed -n '/^== design-goal study/,$p' "$out" >>$W/out
mv $W/out "$out"
cat "$out"
