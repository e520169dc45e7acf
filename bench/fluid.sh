# bench fluid: the Navier-Stokes step against its FFTW transforms, Taylor-
# Green work-precision, and the largest stable dt of the shear layer.
# Writes bench/results/fluid.txt and fluid-wp.png.  MV_BENCH_FLUID_MAX=N
# caps the largest grid's nx (default 128: grids up to 128x128x256).
# Where valgrind is installed, the same ratios in instructions (callgrind,
# deterministic) at 32x32x64; MV_BENCH_FLUID_CALLGRIND=2 adds 64x64x128,
# =0 skips them.
out=bench/results/fluid.txt
png=bench/results/fluid-wp.png
max=${MV_BENCH_FLUID_MAX:-128}
B="$MVBENCHBIN/fluid"
# the machine is shared: idle OpenMP threads sleep instead of spinning
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
wp=$(mktemp) || exit 1
trap 'rm -f "$wp"' EXIT
{
	echo "# mv-ibsim fluid solver: cost per cell per step"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=fluid ($B speed NX NY NZ THREADS STEPS)"
	echo "# the paper's box: no-slip walls in x, y, periodic z; convection on; FFTW_ESTIMATE."
	echo "# impl: step with Crank-Nicolson viscosity; fft: the 8 transforms it needs (forward and"
	echo "# backward of u, v, w, p), timed in the same run; expl: step with explicit viscosity;"
	echo "# poisson: one pressure solve; ratios impl/fft and expl/poisson (goal <= 1.5)."
	echo "# ns per cell per step (wall time), each the best of 5 interleaved repetitions (the cores"
	echo "# are shared: interference only adds time); core-ns = ns x threads; the paper: ~8000 core-ns."
	echo "# load average at start: $(cut -d" " -f1-3 /proc/loadavg) (other users share the cores); OMP_WAIT_POLICY=$OMP_WAIT_POLICY"
	echo "# grid          threads impl[ns] fft[ns] impl/fft expl[ns] poisson[ns] expl/poisson paper/core-ns"
	for g in "32 32 64 10" "64 64 128 5" "128 128 256 3"; do
		set -- $g
		[ "$1" -le "$max" ] || continue
		for th in 1 2; do
			"$B" speed $1 $2 $3 $th $4 | awk -v th=$th '{ printf "%-14s %7s %8s %7s %8s %8s %11s %12s %12.0f\n", $1, $2, $3, $4, $5, $6, $7, $8, 8000 / ($6 * th) }'
		done
	done
	cg=${MV_BENCH_FLUID_CALLGRIND:-1}
	if [ "$cg" != 0 ] && command -v valgrind >/dev/null 2>&1; then
		echo
		echo "# the same in instructions (deterministic, unlike the wall times above): valgrind"
		echo "# --tool=callgrind --toggle-collect=counted $B count MODE NX NY NZ 2, 1 thread;"
		echo "# instructions per cell per step (per set of transforms, per solve); $(valgrind --version)"
		echo "# grid          impl[Ir] fft[Ir] impl/fft expl[Ir] poisson[Ir] expl/poisson"
		for g in "32 32 64" "64 64 128"; do
			set -- $g
			[ "$cg" = 2 ] || [ "$1" = 32 ] || continue
			for m in impl fft expl poisson; do
				valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect=counted \
					"$B" count $m $1 $2 $3 2 2>&1 | awk -v c=$(($1 * $2 * $3)) '/Collected/ { printf "%.1f ", $4 / (2 * c) }'
			done | awk -v g="${1}x${2}x${3}" '{ printf "%-14s %8s %7s %8.2f %8s %11s %12.2f\n", g, $1, $2, $1 / $2, $3, $4, $3 / $4 }'
		done
	fi
	echo
	echo "# Taylor-Green work-precision: 2D periodic, 1 cm box, nu = 0.01, U = 1, t = 0.5 s, 1 thread"
	echo "# viscosity auto (explicit when nu dt/h^2 <= 0.01); error = max |u - exact| (cm/s)"
	echo "# (with convection the second-order viscous and third-order upwind errors partly cancel"
	echo "# on coarse grids; without it the error is the pure second-order one)"
	echo "# n      dt        steps  wall[s]    error      viscosity convection  error ratio"
	for c in 1 0; do
		for n in 16 32 64 128 256; do
			"$B" tg $n "$(awk -v n=$n 'BEGIN { print 0.16 / n }')" $c
		done | tee -a "$wp.$c"
	done | awk '{ r = $1 == 16 ? "" : sprintf("%.2f", p / $5); p = $5
		printf "%-6s %-9s %6s %9s %10s  %-9s %-10s %s\n", $1, $2, $3, $4, $5, $6, $7, r }'
	echo "# dt series at n = 128, convection on"
	for dt in 0.01 0.005 0.0025 0.00125; do
		"$B" tg 128 $dt 1
	done | tee "$wp.dt" | awk '{ printf "%-6s %-9s %6s %9s %10s  %-9s %s\n", $1, $2, $3, $4, $5, $6, $7 }'
	echo
	echo "# shear layer (data/scenes/shear-layer.scene, Re 3000, delta = 1/80) to t = 1.2 s:"
	echo "# largest stable dt (bisection, 6 halvings of [0.002, 0.1]; stable = finite and final"
	echo "# kinetic energy <= initial), its CFL number U dt / h with U = max |u| at the start"
	echo "# n     h          dt_max     U dt/h"
	for n in 32 64 128; do
		lo=0.002 hi=0.1
		for it in 1 2 3 4 5 6; do
			mid=$(awk -v a=$lo -v b=$hi 'BEGIN { print sqrt(a * b) }')
			if "$MVBIN/mv-ibsim" -q -j1 --scene shear-layer --set n=$n,$n --set dt=$mid --set cfl_max=1e9 \
				--set diag_every=0 2>/dev/null | awk '!/^#/ { k[++m] = $3 } END { exit !(m == 2 && k[2] <= k[1] && k[2] == k[2]) }'; then
				lo=$mid
			else
				hi=$mid
			fi
		done
		awk -v n=$n -v dt=$lo 'BEGIN { printf "%-5s %-10.5g %-10.4g %.3g\n", n, 1 / n, dt, dt * n }'
	done
} >"$out"
gnuplot -e "set terminal pngcairo size 800,560; set output '$png'; set logscale xy; set grid; \
	set xlabel 'wall time [s], 1 thread'; set ylabel 'max |u - exact| [cm/s]'; \
	set title 'Taylor-Green work-precision (2D, t = 0.5 s)'; \
	plot '$wp.1' using 4:5 with linespoints title 'convection on, n = 16..256, dt = 0.16 h', \
	'$wp.0' using 4:5 with linespoints title 'convection off, n = 16..256, dt = 0.16 h', \
	'$wp.dt' using 4:5 with linespoints title 'convection on, n = 128, dt 0.01..0.00125'" 2>/dev/null
rm -f "$wp.0" "$wp.1" "$wp.dt"
cat "$out"
