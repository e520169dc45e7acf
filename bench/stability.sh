# bench stability: the largest stable dt of explicit IB (the midpoint
# step) on membrane2d against the spring stiffness k and the grid, beside
# the simple estimate mv-ibsim prints (dt = min sqrt(m / 4K), m = rho h ds
# per point, K = the link stiffness at a point).  A run is stable when it
# reaches t = 0.01 s without tripping the CFL/finite guard; bisection on
# log dt to 5 %.  Writes bench/results/stability.txt.  MV_BENCH_STAB_MAX=N
# caps the grid (default 128).
out=bench/results/stability.txt
max=${MV_BENCH_STAB_MAX:-128}
S="$MVBIN/mv-ibsim -q -j1 --scene membrane2d"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
stable() { # n k dt
	$S --set n=$1,$1 --set stiffness=$2 --set dt=$3 --set t_end=0.01 --set diag_every=0 >/dev/null 2>&1
}
{
	echo "# explicit IB stability on membrane2d (periodic 1 cm box, R = 0.25 cm, ds = h/2, 1 layer,"
	echo "# mu = 0.04, rho = 1, IB_5, convection on): largest stable dt, bisection to 5 %"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=stability"
	echo "# n     k[dyn/cm]  estimate[s]  dt_max[s]   dt_max/estimate  dt_max*sqrt(k)/h"
	for n in 32 64 128; do
		[ "$n" -le "$max" ] || continue
		for k in 1e5 1e6 1e7; do
			est=$($S --set n=$n,$n --set stiffness=$k --steps 0 2>/dev/null | sed -n 's/.*estimate \([^ ]*\) s.*/\1/p')
			lo=$(awk -v e="$est" 'BEGIN { print e }') hi=$(awk -v e="$est" 'BEGIN { print e * 200 }')
			stable $n $k "$lo" || { echo "$n $k $est unstable-at-estimate"; continue; }
			while awk -v a="$lo" -v b="$hi" 'BEGIN { exit !(b / a > 1.05) }'; do
				mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.4g", sqrt(a * b) }')
				if stable $n $k "$mid"; then lo=$mid; else hi=$mid; fi
			done
			awk -v n=$n -v k=$k -v e="$est" -v d="$lo" 'BEGIN { printf "%-5d %-10s %-12.4g %-11.4g %-16.3g %.4g\n", n, k, e, d, d / e, d * sqrt(k) * n }'
		done
	done
	echo "# The estimate has the right scaling (dt ~ h / sqrt(k)) when the ratio column is constant;"
	echo "# --dt auto takes dt_factor (scene key) times the estimate."
} >"$out"
cat "$out"
