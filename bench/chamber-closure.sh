# bench chamber-closure: the valve's closure in the chamber, per grid,
# and the largest stable dt through it.  Each run starts from rest with
# the unloaded valve at t_start = 0.5 s of the normal beat (systole full:
# the papillary roots are back at their design place, so the unloaded
# valve is where the beat's motion puts it) and runs to t_end, through
# the ventricular pressure's rise to 120 mmHg at 0.58 s, the stiffest
# moment of the beat.  Per grid: dt of --dt auto (the scene's
# dt_factor x the estimate), wall time per simulated second, the
# systolic flow (ml, t_start..t_end) and the closing transient (the most
# negative Q).  Then the largest stable dt, by bisection on log dt to
# 10 %, beside --dt auto's.  A long bench (hours at 64 x 64 x 128):
# GRIDS (default "32"; none: no closure runs), T_END (0.8), DT_GRID (the
# grids of the dt study, default the first of GRIDS; none: skip), DT_END
# (0.62), DT_TOL (the bisection's end, 1.1: 10 %), THREADS (2), OUT
# (bench/results/chamber-closure.txt).  The dt study takes --dt auto as
# stable when the grid's closure run of this work directory got past
# DT_END, and runs it first otherwise.
out=${OUT:-bench/results/chamber-closure.txt}
: "${GRIDS:=32}" "${T_END:=0.8}" "${THREADS:=2}" "${DT_END:=0.62}" "${DT_TOL:=1.1}"
: "${DT_GRID:=${GRIDS%% *}}"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
work=${MV_BENCH_WORK:-bench/work/closure}
mkdir -p "$work" bench/results
"$MVBIN/mv-pressure" --scenario normal --coefficients >"$work/drive.txt"

. bench/chamber-valve.inc
valve() { chamber_valve "$1" "$work/valve-$1.mv"; }
run() { # grid dt-option t_end name: the window's series into $work/NAME.txt
	"$MVBIN/mv-ibsim" -q -j"$THREADS" --scene chamber --set start=balanced --set n=$1,$1,$(($1 * 2)) $2 \
		--drive "$work/drive.txt" --set t_start=0.5 --set t_end=$3 --set diag_every=10 \
		"$work/valve-$1.mv" >"$work/$4.txt" 2>"$work/$4.err"
}
summary() { # series -> "systolic_ml min_Q"
	awk '/^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
	     { t = $c["t"]; q = $c["Q"]; if (n++) v += (t - t0) * (q + q0) / 2; t0 = t; q0 = q;
	       if (q < m) m = q }
	     END { printf "%.4f %.2f", v, m }' "$1"
}
dt_study() { # grid
	g=$1
	valve $g || { echo "# grid $g: valve failed"; return 0; }
	[ -s "$work/closure-$g.txt" ] || run $g "" 0.5 "closure-$g" # the header: dt auto, the estimate
	est=$(awk '/^# structure/ { print $13; exit }' "$work/closure-$g.txt")
	auto=$(awk '/^# structure/ { print $8; exit }' "$work/closure-$g.txt")
	echo "#"
	echo "# largest stable dt at ${g}x${g}x$((2 * g)) through the closure (to t = $DT_END s), bisection on log dt to $DT_TOL:"
	echo "# dt[s]      stable  systolic[ml] min Q[ml/s]"
	lo=$auto hi=$(awk -v a="$auto" 'BEGIN { print 8 * a }')
	if awk -v e="$DT_END" '!/^#/ { t = $2 } END { exit !(t + 0 >= e) }' "$work/closure-$g.txt"; then
		echo "$lo ok (the closure run at --dt auto)"
	else
		run $g "--dt $lo" "$DT_END" "dt-lo-$g" && echo "$lo ok $(summary "$work/dt-lo-$g.txt")" ||
			{ echo "$lo failed: $(tail -1 "$work/dt-lo-$g.err")"; return 1; }
	fi
	while awk -v a="$lo" -v b="$hi" -v t="$DT_TOL" 'BEGIN { exit !(b / a > t) }'; do
		mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.4g", sqrt(a * b) }')
		if run $g "--dt $mid" "$DT_END" "dt-$g-$mid"; then
			echo "$mid ok $(summary "$work/dt-$g-$mid.txt")"; lo=$mid
		elif grep -Eq "unstable|CFL|not finite|wall" "$work/dt-$g-$mid.err"; then
			echo "$mid unstable: $(tail -1 "$work/dt-$g-$mid.err" | cut -c1-100)"; hi=$mid
		else # not the physics: stop the study and say why
			echo "# the run at dt $mid failed: $(tail -1 "$work/dt-$g-$mid.err")"; return 1
		fi
	done
	awk -v l="$lo" -v a="$auto" -v e="$est" 'BEGIN {
		printf "# largest stable dt %.4g s = %.3g x the estimate %.4g s; --dt auto takes %.4g s (%.3g x)\n",
		       l, l / e, e, a, a / e }'
}
{
	echo "# the valve's closure in the chamber: from rest at t = 0.5 s (the unloaded valve, start"
	echo "# balanced, roots at their design place) to t = $T_END s of the normal drive"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), -j$THREADS"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber-closure GRIDS=\"$GRIDS\""
	echo "# grid        points  dt[s]      steps  wall[s]  wall/sim-s[s]  systolic[ml]  min Q[ml/s]"
	[ "$GRIDS" = none ] && GRIDS=""
	for g in $GRIDS; do
		valve $g || { echo "# grid $g: valve failed"; continue; }
		t0=$(date +%s)
		if run $g "" "$T_END" "closure-$g"; then
			t1=$(date +%s)
			dt=$(awk '/^# structure/ { print $8; exit }' "$work/closure-$g.txt")
			pts=$(awk '/^# structure/ { print $3; exit }' "$work/closure-$g.txt")
			set -- $(summary "$work/closure-$g.txt")
			awk -v g=$g -v p=$pts -v d=$dt -v w=$((t1 - t0)) -v T=$T_END -v v=$1 -v m=$2 'BEGIN {
				printf "%-12s %-7s %-10.4g %-6d %-8d %-14.4g %-13s %s\n", g "x" g "x" 2 * g, p, d,
				       (T - 0.5) / d, w, w / (T - 0.5), v, m }'
		else
			echo "# grid $g: --dt auto unstable: $(tail -1 "$work/closure-$g.err")"
		fi
	done
	[ "$DT_GRID" = none ] || for g in $DT_GRID; do dt_study $g; done
} >"$out"
cat "$out"
