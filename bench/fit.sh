#!/bin/sh
# bench/fit.sh: mv-fit's speed and its gradients.  Five coefficients of the
# default design perturbed by 14-25 % and fitted back to the default
# loaded valve at N = 64 and 128 (goals: 2 s and 10 s): wall and CPU
# seconds, evaluations, factorizations, the coefficients' and the
# geometry's error; the adjoint gradient against central differences at
# the start (time, factorizations, agreement).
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

maxdist() {
	awk 'FNR == 1 { f++ } /^vertices/ { v = 1; next } /^links/ { v = 0 }
	     v && f == 1 { x[++n] = $1; y[n] = $2; z[n] = $3 }
	     v && f == 2 { i++; d = sqrt(($1 - x[i])^2 + ($2 - y[i])^2 + ($3 - z[i])^2); if (d > m) m = d }
	     END { printf "%.1e", m }' "$1" "$2"
}
maxrel() {
	awk -v keys="$V" 'BEGIN { n = split(keys, k, ",") } FNR == 1 { f++ } /^#/ { next }
	    f == 1 { d[$1] = $2 } f == 2 { p[$1] = $2 }
	    END { for (i = 1; i <= n; i++) { r = (p[k[i]] - d[k[i]]) / d[k[i]]; if (r < 0) r = -r; if (r > m) m = r }
	          printf "%.1e", m }' data/params/default.txt "$1"
}

{
	echo "# mv-fit: five coefficients fitted back to the default loaded valve"
	echo "# start: $P (SLSQP, xtol 1e-10)"
	echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores"
	echo "#   N  wall_s   cpu_s  evals  fold  factorizations  adjoint_fact  coeff_rel  geometry_cm"
	for N in 64 128; do
		"$MVBIN/mv-ring" -N $N | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q >$W/eq$N.mv
		/usr/bin/time -f "%e %U" -o $W/time "$MVBIN/mv-fit" $P --vary $V --target $W/eq$N.mv \
			--params-out $W/p$N.txt <$W/eq$N.mv >$W/f$N.mv 2>$W/log$N
		awk -v N=$N -v t="$(cat $W/time)" -v rel="$(maxrel $W/p$N.txt)" -v geo="$(maxdist $W/f$N.mv $W/eq$N.mv)" '
			/evaluations/ { ev = $2; fold = $4; sub(/\(/, "", fold); fa = $10; sub(/\(/, "", fa)
			                ad = $15; sub(/\(/, "", ad) }
			END { split(t, w, " "); printf "%5d %7.2f %7.2f %6d %5d %15d %13d %10s %12s\n", N, w[1], w[2], ev, fold, fa, ad, rel, geo }' $W/log$N
	done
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
	grep 'Hessian' $W/log64 | sed 's/^mv-fit: /# /'
	echo
} >$W/out
[ -f "$out" ] && sed -n '/^== design-goal study/,$p' "$out" >>$W/out
mv $W/out "$out"
cat "$out"
