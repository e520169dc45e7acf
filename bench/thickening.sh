# bench thickening: the paper's thin-versus-thickened membrane study
# (section "Thickening the structure", its table of max |u|; mv-fluid(7)
# section 4): membrane2d for layers 1..5 x spacing h/2, h, 2h.  Reports
# max |u_c| at t = 0.05 s (umax, cm/s; the exact answer is 0), the
# pressure jump (exact 31 250 dyn/cm^2) and the relative drift of the
# enclosed area, then the area drift on a grid twice as fine.  Writes
# bench/results/thickening.txt.  MV_BENCH_THICK_T=T changes the end time.
out=bench/results/thickening.txt
T=${MV_BENCH_THICK_T:-0.05}
S="$MVBIN/mv-ibsim -q -j1 --scene membrane2d"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
tmp=$(mktemp) || exit 1
trap 'rm -f "$tmp"' EXIT
# summary: umax at the end, max umax over the second half, dp, area drift
summary() {
	awk -v T="$T" '/^# step/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } /^#/ { next }
		{ if (a0 == "") a0 = $c["area"]; if ($c["t"] >= T / 2 - 1e-12 && $c["umax"] > m) m = $c["umax"];
		  u = $c["umax"]; a = $c["area"]; dp = $c["jump"] }
		END { printf "%.2f %.2f %.1f %.2e\n", u, m, dp, (a - a0) / a0 }'
}
{
	echo "# membrane2d: 64^2 periodic 1 cm box, R = 0.25 cm, k = 1e6 dyn/cm (divided by the layers),"
	echo "# ds = h/2, layers concentric about R; mu = 0.04, rho = 1, IB_5, convection on,"
	echo "# dt = 2e-5 s, end time t = $T s (the paper states none of these)"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=thickening"
	echo "#"
	echo "# max |u| (cm/s) at t = $T s, ours / the paper's"
	printf "%-10s" "spacing"; for L in 1 2 3 4 5; do printf "%16s" "layers $L"; done; echo
	for sp in 0.5 1 2; do
		case $sp in 0.5) name="h/2"; paper="26.10 15.47 3.38 4.22 4.72";;
			1) name="h"; paper="26.10 14.80 9.54 6.79 5.83";;
			2) name="2h"; paper="26.10 13.81 9.87 7.85 6.93";; esac
		printf "%-10s" "$name"
		L=1
		for p in $paper; do
			$S --set layers=$L --set spacing=$sp --set t_end=$T | summary >"$tmp.$sp.$L"
			printf "%16s" "$(cut -d' ' -f1 "$tmp.$sp.$L") / $p"
			L=$((L + 1))
		done
		echo
	done
	r=$(awk -v a="$(cut -d' ' -f1 "$tmp.0.5.1")" -v b="$(cut -d' ' -f1 "$tmp.0.5.3")" 'BEGIN { printf "%.1f", a / b }')
	echo "# 1 layer / 3 layers at h/2: $r (the paper: 7.7; the issue asks >= 5)"
	for sp in 0.5 1 2; do
		case $sp in 0.5) paper="26.10 15.47 3.38 4.22 4.72";; 1) paper="26.10 14.80 9.54 6.79 5.83";;
			2) paper="26.10 13.81 9.87 7.85 6.93";; esac
		ours=$(for L in 1 2 3 4 5; do cut -d' ' -f1 "$tmp.$sp.$L"; done | tr '\n' ' ')
		# the order of layers 2..5 by max |u|, ours and the paper's
		echo "$ours" "$paper" | awk -v sp=$sp '{ o = ""; p = "";
			for (i = 2; i <= 5; i++) { ro = 1; rp = 1; for (j = 2; j <= 5; j++) { if ($j < $i) ro++; if ($(j + 5) < $(i + 5)) rp++ }
				o = o ro; p = p rp }
			printf "# spacing %s x h: rank of layers 2..5 by max |u| (1 = smallest): ours %s, the paper %s%s\n", sp, o, p, o == p ? " (same)" : " (differs)" }'
	done
	for L in 1 3; do
		$S --set layers=$L --set t_end=$T --set output_every=$(awk -v t="$T" 'BEGIN { printf "%d", t / 2e-5 + 0.5 }') \
			--set output="$tmp.jet$L" >/dev/null
	done
	echo "# grid-aligned jets: share of the kinetic energy within 10 deg of an axis (seen from the"
	echo "# centre; uniform 0.222): 1 layer $(awk -v cx=0.5 -v cy=0.5 -f tests/cli/axis.awk "$tmp".jet1_*.vtk)," \
		"3 layers at h/2 $(awk -v cx=0.5 -v cy=0.5 -f tests/cli/axis.awk "$tmp".jet3_*.vtk)"
	rm -f "$tmp".jet*
	echo "# Where the ranks differ, see the max over the second half below: values within about 1 %"
	echo "# of each other swap with the output time (they oscillate by more than that)."
	echo "# Start-up: the force is switched on at t = 0, so max |u| peaks in the first ~5 ms"
	echo "# (e.g. 8.4 cm/s for 3 layers at h/2 on 64^2) and then settles; the table is at the end time."
	echo "#"
	echo "# spacing layers  umax(t)  max umax(t >= T/2)  dp[dyn/cm^2]  dp/31250-1  area drift"
	for sp in 0.5 1 2; do
		for L in 1 2 3 4 5; do
			read u m dp ad <"$tmp.$sp.$L"
			printf "%-8s %-7s %-8s %-19s %-13s %-11.2e %s\n" "$sp" "$L" "$u" "$m" "$dp" "$(awk -v d="$dp" 'BEGIN { print d / 31250 - 1 }')" "$ad"
			rm -f "$tmp.$sp.$L"
		done
	done
	echo "#"
	echo "# how the unstated choices move it: max |u| at the end time, 1 layer / 3 layers at h/2"
	echo "# choice                      1 layer  3 layers  ratio"
	for v in "mu=0.04 kernel=ib5 t_end=$T" "mu=0.01 kernel=ib5 t_end=$T" "mu=0.1 kernel=ib5 t_end=$T" \
		"mu=0.04 kernel=ib4 t_end=$T" "mu=0.04 kernel=ib6 t_end=$T" "mu=0.04 kernel=ib5 t_end=0.02" \
		"mu=0.04 kernel=ib5 t_end=0.1"; do
		sets=$(for kv in $v; do printf -- "--set %s " "$kv"; done)
		u1=$($S $sets --set layers=1 | summary | cut -d' ' -f1)
		u3=$($S $sets --set layers=3 | summary | cut -d' ' -f1)
		printf "%-29s %-8s %-9s %.1f\n" "$v" "$u1" "$u3" "$(awk -v a="$u1" -v b="$u3" 'BEGIN { print a / b }')"
	done
	echo "#"
	echo "# area drift under refinement (t = 0.01 s; 128^2: dt = 1e-5, 402 points per layer, k = 2e6 dyn/cm"
	echo "# so that the pressure jump k ds/R stays 31 250 dyn/cm^2; the leak's study: bench/results/area.txt)"
	for L in 1 3; do
		a=$($S --set layers=$L --set t_end=0.01 | summary | cut -d' ' -f4)
		b=$($S --set layers=$L --set t_end=0.01 --set n=128,128 --set dt=1e-5 --set stiffness=2e6 | summary | cut -d' ' -f4)
		echo "layers $L: 64^2 $a, 128^2 $b"
	done
	echo "#"
	echo "# the same study with interpolation divfree (Bao, Donev, Griffith, McQueen, Peskin 2017;"
	echo "# lib/ib/dfib.c), not the paper's method: spacing h/2, t = $T s; dp is the fluid's pressure"
	echo "# plus the structure's load (mv-ibsim(1)); area drift from t = 0"
	echo "# layers  umax(t)  max umax(t >= T/2)  dp[dyn/cm^2]  dp/31250-1  area drift"
	for L in 1 2 3 4 5; do
		read u m dp ad <<EOF2
$($S --set interpolation=divfree --set layers=$L --set t_end=$T | summary)
EOF2
		printf "%-7s %-8s %-19s %-13s %-11.2e %s\n" "$L" "$u" "$m" "$dp" "$(awk -v d="$dp" 'BEGIN { print d / 31250 - 1 }')" "$ad"
	done
	for n in 32 128; do
		k=$(awk -v n=$n 'BEGIN { print 1e6 * n / 64 }') dt=$(awk -v n=$n 'BEGIN { print 2e-5 * 64 / n }')
		ad=$($S --set interpolation=divfree --set t_end=$T --set n=$n,$n --set dt=$dt --set stiffness=$k | summary | cut -d' ' -f4)
		echo "# divfree 1 layer on $n^2 (k $k dyn/cm, dt $dt s: the same pressure jump): area drift $ad"
	done
} >"$out"
cat "$out"
