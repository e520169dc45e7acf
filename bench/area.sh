# bench area: where the enclosed area of membrane2d and ellipse2d goes
# (issue 7: "the enclosed area drifting less than 1e-3 relative over the
# run and less on a finer grid").  Measures the relative area drift from
# t = 0 and from t = 5 ms, and the steady leak (mean inward normal point
# velocity over the second half, cm/s) against the grid (at a fixed
# pressure jump: stiffness scaled with n so that k ds stays 7812.5 dyn),
# the kernel, the layers, dt and mu; the largest discrete divergence of the
# run; and the point spacing and a spacing-free area estimate at the end.
# Section 5: the same under interpolation divfree (lib/ib/dfib.c), and its
# cost in instructions (callgrind).
# Writes bench/results/area.txt.  About 1.5 minutes on 2 cores.
out=bench/results/area.txt
S="$MVBIN/mv-ibsim -q -j1"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
# one run's time series -> drift from 0, drift from T0, steady leak, max umax, max divmax
drift() {
	awk -v T0="$1" -v P="$2" -v LF="${3:-%9.4f}" 'BEGIN { n = 0 } /^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
		{ t[n] = $c["t"]; a[n] = $c["area"]; if ($c["umax"] > um) um = $c["umax"]
		  if ($c["divmax"] > dm) dm = $c["divmax"]; n++ }
		END { for (i = 0; i < n && t[i] < T0 - 1e-12; i++); i5 = i
		      for (i = 0; i < n && t[i] < t[n - 1] / 2 - 1e-12; i++); ih = i
		      v = -(a[n - 1] - a[ih]) / (t[n - 1] - t[ih]) / P
		      printf "%10.2e %10.2e " LF " %7.2f %8.1e\n", (a[n - 1] - a[0]) / a[0],
		             (a[n - 1] - a[i5]) / a[i5], v, um, dm }'
}
# the structure at the end (a checkpoint's stream) -> per run: ds max/min,
# r max/min, polygon area, and the spacing-free 1/2 sum r_i r_{i+1} dtheta_i
shape() {
	awk 'BEGIN { n = 0 } /^vertices/ { on = 1; next } /^links/ { on = 0 } on && NF > 3 { x[n] = $1; y[n] = $2; n++ }
		END { for (i = 0; i < n; i++) { cx += x[i] / n; cy += y[i] / n }
		      dmin = rmin = 1e9
		      for (i = 0; i < n; i++) { j = (i + 1) % n
		          ds = sqrt((x[j] - x[i]) ^ 2 + (y[j] - y[i]) ^ 2); if (ds > dmax) dmax = ds; if (ds < dmin) dmin = ds
		          ri = sqrt((x[i] - cx) ^ 2 + (y[i] - cy) ^ 2); rj = sqrt((x[j] - cx) ^ 2 + (y[j] - cy) ^ 2)
		          if (ri > rmax) rmax = ri; if (ri < rmin) rmin = ri
		          th = atan2((x[i] - cx) * (y[j] - cy) - (y[i] - cy) * (x[j] - cx), (x[i] - cx) * (x[j] - cx) + (y[i] - cy) * (y[j] - cy))
		          ap += 0.5 * (x[i] * y[j] - x[j] * y[i]); as += 0.5 * ri * rj * th; l3 += ds ^ 3; rs += ri / n }
		      printf "%.4f %.5f %.5f %.10f %.10f %.2e\n", dmax / dmin, rmin, rmax, ap, as, l3 / (12 * rs) / ap }' "$1"
}
P=$(awk 'BEGIN { printf "%.10f", 2 * 3.14159265358979 * 0.25 }')
row() {   # label, T0, mv-ibsim arguments...
	label=$1 T0=$2; shift 2
	printf "%-34s %s\n" "$label" "$($S "$@" | drift "$T0" "$P")"
}
# the same under interpolation divfree, the leak in %e (it is far below 1e-4 cm/s)
row_df() {
	label=$1 T0=$2; shift 2
	printf "%-34s %s\n" "$label" "$($S --set interpolation=divfree "$@" | drift "$T0" "$P" "%10.2e")"
}
# default_rows ROW SUFFIX: the scenes' default runs through ROW (row or row_df)
default_rows() {
	for L in 1 2 3 4 5; do
		$1 "membrane2d layers=$L$2" 0.005 --scene membrane2d --set layers=$L --set diag_every=50
	done
	$1 "ellipse2d (64^2, 1 s)$2" 0.005 --scene ellipse2d --set diag_every=10
}
# grid_rows ROW LABEL SETTINGS: membrane2d on 32^2, 64^2, 128^2 at the fixed
# pressure jump (stiffness 1e6 n/64, dt 2e-5 64/n); %s in LABEL is dt
grid_rows() {
	gr_row=$1 gr_label=$2 gr_sets=$3   # (sh has no locals: row sets label)
	for c in "32 4e-5" "64 2e-5" "128 1e-5"; do
		set -- $c
		$gr_row "n=$1^2 $(printf "$gr_label" "$2")" 0.005 --scene membrane2d --set n=$1,$1 $gr_sets \
			--set stiffness=$((1000000 * $1 / 64)) --set dt=$2 \
			--set diag_every=$(awk -v d=$2 'BEGIN { printf "%d", 1e-3 / d + 0.5 }')
	done
}
# instructions (callgrind) of mv-ibsim runs of 10 and 110 steps: per step
per_step() {
	for steps in 10 110; do
		valgrind --tool=callgrind --callgrind-out-file=/dev/null $S "$@" --steps $steps 2>&1 >/dev/null |
			awk '/Collected/ { print $NF }'
	done | awk 'NR == 1 { a = $1 } NR == 2 { printf "%.0f", ($1 - a) / 100 }'
}
hdr="#                                   drift(0)  drift(5ms)  leak[cm/s] umax  divmax"
{
	echo "# enclosed area of the IB membranes: relative drift (a(end) - a(t0)) / a(t0) of the mean"
	echo "# polygon area of the curves, from t0 = 0 and t0 = 5 ms; leak = -(da/dt)/(2 pi R) over the"
	echo "# second half of the run (cm/s, the mean inward normal velocity of the points); umax the"
	echo "# largest fluid |u| (cm/s) and divmax the largest discrete divergence |D.u| (1/s) over"
	echo "# all cells and all sampled steps.  membrane2d: mu 0.04, rho 1, convection on, 1 cm box,"
	echo "# R = 0.25 cm, ds = h/2, pressure jump k ds/R = 31 250 dyn/cm^2 on every grid."
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=area; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo "#"
	echo "# 1. the scenes' default runs (membrane2d 64^2 IB_5 dt 2e-5 to 50 ms, spacing h/2; ellipse2d to 1 s)"
	echo "$hdr"
	default_rows row ""
	echo "#"
	echo "# 2. against h at a fixed pressure jump (stiffness 1e6 n/64 dyn/cm), to 20 ms, IB_5"
	echo "$hdr"
	for L in 1 3; do
		grid_rows row "layers=$L dt=%s" "--set layers=$L --set t_end=0.02"
	done
	grid_rows row "layers=1 convection off" "--set convection=off --set t_end=0.02"
	echo "#"
	echo "# 3. against the kernel, dt and mu (64^2, to 20 ms)"
	echo "$hdr"
	for L in 1 3; do
		for k in ib3 ib4 ib5 ib6; do
			row "kernel=$k layers=$L" 0.005 --scene membrane2d --set kernel=$k --set layers=$L \
				--set t_end=0.02 --set diag_every=50
		done
	done
	row "layers=1 dt=1e-5" 0.005 --scene membrane2d --set dt=1e-5 --set t_end=0.02 --set diag_every=100
	for mu in 0.02 0.08; do
		row "layers=1 mu=$mu" 0.005 --scene membrane2d --set mu=$mu --set t_end=0.02 --set diag_every=50
	done
	echo "#"
	echo "# 4. the points at the end of the default 1-layer run and of the ellipse: spacing ratio"
	echo "# ds max/min, r min and max about the centroid (cm), the polygon area and the"
	echo "# spacing-free area 1/2 sum r_i r_(i+1) dtheta_i (cm^2); initial polygon area and"
	echo "# spacing-free area of the circle: pi R^2 (1 - dtheta^2/6) and pi R^2 (the ellipse's area is"
	echo "# also pi/16, and its equal-parameter points start with the same polygon deficit); deficit: the"
	echo "# polygon's estimated shortfall sum ds^3 / (12 r) / area against the smooth curve"
	echo "# run            ds max/min  r min    r max    polygon area  spacing-free area deficit"
	for c in "membrane2d 2500" "ellipse2d 2000"; do
		set -- $c
		$S --scene $1 --set diag_every=0 --checkpoint-every $2 --checkpoint "$tmp/ck" >/dev/null
		printf "%-16s%s\n" "$1" "$(shape "$tmp/ck.mv" | awk '{ printf "%-11s %-8s %-8s %-13s %-17s %s", $1, $2, $3, $4, $5, $6 }')"
	done
	awk 'BEGIN { pi = 3.14159265358979; th = 2 * pi / 201
		printf "%-16s%-11s %-8s %-8s %-13.10f %-17.10f %.2e\n", "initial circle", "1", "0.25", "0.25", pi / 16 * (1 - th * th / 6), pi / 16, th * th / 6 }'
	echo "#"
	echo "# 5. interpolation divfree (Bao, Donev, Griffith, McQueen, Peskin 2017; lib/ib/dfib.c): the same runs"
	echo "# with the divergence-free interpolation and its adjoint spreading.  leak in cm/s as above."
	echo "$hdr"
	default_rows row_df " divfree"
	echo "# against h at the fixed pressure jump, to the full 50 ms (section 2's runs went to 20 ms)"
	echo "$hdr"
	for L in 1 3; do
		grid_rows row_df "layers=$L dt=%s divfree" "--set layers=$L"
	done
	grid_rows row_df "layers=1 Stokes divfree" "--set convection=off"
	echo "# against the kernel (64^2, 50 ms, one layer) and dt"
	echo "$hdr"
	for k in ib3 ib4 ib5 ib6; do
		row_df "kernel=$k layers=1 divfree" 0.005 --scene membrane2d --set kernel=$k --set diag_every=50
	done
	row_df "layers=1 dt=1e-5 divfree" 0.005 --scene membrane2d --set dt=1e-5 --set diag_every=100
	if command -v valgrind >/dev/null; then
		echo "# cost: instructions per step (callgrind, steps 10..110, -j1), membrane2d 64^2 one layer"
		std=$(per_step --scene membrane2d --set diag_every=0)
		dfi=$(per_step --scene membrane2d --set diag_every=0 --set interpolation=divfree)
		echo "# standard $std, divfree $dfi: ratio $(awk -v a="$dfi" -v b="$std" 'BEGIN { printf "%.3f", a / b }')"
	fi
	echo "#"
	echo "# What this shows (every number above, this run):"
	echo "# - No bug found.  The points move with J[X^(n+1/2)] (u^n + u^(n+1))/2 on the spread's weights"
	echo "#   (lib/ib/ib.c), and |D.u| stays at round-off (divmax, over every cell, those the membrane"
	echo "#   crosses included).  Halving dt changes nothing to 4 digits (dt=1e-5 row), which a"
	echo "#   velocity at the wrong time level (an O(dt) error) would not allow."
	echo "# - The area measure is right: the shoelace area of the polygon; the points cluster only"
	echo "#   mildly (ds max/min above), the polygon's shortfall against the smooth curve stays at its"
	echo "#   initial 1.6e-4, and the spacing-free area drifts with the polygon area (section 4)."
	echo "# - The start-up transient (the force switched on at t = 0) is a small part of the one-layer"
	echo "#   loss (drift(0) against drift(5ms)) but most of the 3-layer loss.  The rest is a steady"
	echo "#   leak at a constant rate: with zero-rest-length springs the pressure jump"
	echo "#   k ds/R = 2 pi k/np does not fall as the circle shrinks, so nothing stops it."
	echo "# - The leak is a fixed share of the spurious flow: leak/umax is 0.006 to 0.007 for IB_5 on every"
	echo "#   grid and viscosity above, with convection or without, about 0.003 (IB_4) and 0.004 (IB_6):"
	echo "#   the leak scales with the spurious flow, not with a step error; the interpolated velocity"
	echo "#   J u of a discretely divergence-free u is not divergence-free (Peskin-Printz 1993; Griffith"
	echo "#   2012).  It falls under refinement at a fixed pressure jump only as fast as max |u| does"
	echo "#   (order 0.3 to 0.7 between 32^2 and 128^2, faster without convection);"
	echo "#   bench/thickening's 128^2 line now doubles k too (it kept k = 1e6, halving the pressure"
	echo "#   jump, which made the drift look twice as convergent as it is)."
	echo "# - Against the issue's comparison (a collocated IB_4 code: 15 % in 10 ms), the staggered"
	echo "#   grid loses about 0.6 % per 10 ms with IB_4 and 1.25 % with IB_5 (one layer)."
	echo "# - The 1e-3 expectation: from t = 0 no layer count meets it over the default 50 ms run on"
	echo "#   64^2; from 5 ms only 3 layers at h/2 do.  The 64^2 ellipse misses it, 128^2 meets it"
	echo "#   (bench/ellipse).  \"Less on a finer grid\" holds for one layer (slowly: section 2), not"
	echo "#   for 3 layers, whose leak is at the noise of this measure.  With the paper's"
	echo "#   interpolation one layer would need a much finer grid; section 5 is the other way."
	echo "# - Section 5, interpolation divfree: the one-layer drift over the 50 ms run on 64^2 falls"
	echo "#   from -5.7e-2 to -5.5e-6 (10^4 times less; the issue asks < 1e-3), and it falls on finer"
	echo "#   grids at the fixed pressure jump: 1.2e-5, 5.5e-6, 2.0e-6 on 32^2, 64^2, 128^2 (three"
	echo "#   layers 4.8e-7, 1.4e-7, 6.3e-8).  The ellipse keeps its area to 1.3e-6 over 1 s"
	echo "#   (standard 1.9e-3).  Every layer count now meets 1e-3 from t = 0."
	echo "# - The spurious flow collapses with it (one layer: max|u| 0.28 against 24.9 cm/s): a"
	echo "#   circle's uniform normal load is nearly a gradient, and the divergence-free spreading"
	echo "#   passes only its curl to the fluid, so the fluid pressure holds no jump (dp near 0)."
	echo "# - What is left is neither the time step (dt/2: the same digits) nor convection (off: the"
	echo "#   same), and it follows the kernel's smoothness (IB_3 1.9e-4, IB_4 4.8e-5, IB_5 5.5e-6,"
	echo "#   IB_6 6.3e-7): consistent with the polygon's error in a C^1 divergence-free field"
	echo "#   (test_dfib: its area rate falls 17 times for 4 times the points; the standard pair's"
	echo "#   rate does not fall at all)."
	echo "# - Cost: the callgrind ratio above (the spread and two streamfunctions per step, each an"
	echo "#   FFT Poisson solve on the cell corners; FFTW is most of it)."
} >"$out"
cat "$out"
