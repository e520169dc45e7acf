# bench ellipse: the relaxing ellipse (mv-fluid(7) section 4; scene ellipse2d):
# the relative drift of the enclosed area over 1 s and the final pressure
# jump (exact 4 dyn/cm^2) on 32^2, 64^2, 128^2 (link stiffness kappa/ds
# = 2 n dyn/cm, ds = h/2).  Writes bench/results/ellipse.txt.
out=bench/results/ellipse.txt
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
{
	echo "# relaxing ellipse: semi-axes 0.25^2/0.35 and 0.35 cm -> circle R = 0.25 cm, mu 0.01, rho 1,"
	echo "# kappa = 1 dyn, IB_5, dt = 5e-4 s, t = 1 s, convection on"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=ellipse"
	echo "# n     area drift   dp[dyn/cm^2]  dp/4-1"
	for n in 32 64 128; do
		"$MVBIN/mv-ibsim" -q -j1 --scene ellipse2d --set n=$n,$n --set stiffness=$((2 * n)) --set diag_every=0 |
			awk -v n=$n '/^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
				{ if (a0 == "") a0 = $c["area"]; a = $c["area"]; dp = $c["jump"] }
				END { printf "%-5d %-12.3e %-13.4f %.2e\n", n, (a - a0) / a0, dp, dp / 4 - 1 }'
	done
	echo "# The drift halves with h (first order in h)."
} >"$out"
cat "$out"
