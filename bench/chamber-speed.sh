# bench chamber-speed: the cost of a step of the valve in the chamber,
# split by part (mv-ibsim's cost line), per thread count and grid, and the
# wall time of one beat it projects.
#   32 x 32 x 64 (N = 128 valve, --dt auto): STEPS steps on 1 and 2
#   threads, REPEATS times interleaved (the best of each), for this build
#   and, when BEFORE names the bin directory of an earlier build (for
#   instance the one before the speed work), for that build in the same
#   run: the before/after table.
#   BIG grids (default "64 128"; "none": skip): 64 x 64 x 128 with the
#   N = 256 valve (--dt auto) and 128 x 128 x 256 with the N = 512 valve
#   at the paper's dt 1.5e-6 s, BIG_STEPS steps each on 2 threads, with
#   the peak memory, the core-seconds per step and the projected beat.
# Writes bench/results/chamber-speed.txt.  About 25 minutes with the
# defaults on two cores; run it on a quiet machine.
out=bench/results/chamber-speed.txt
: "${STEPS:=300}" "${REPEATS:=2}" "${BIG:=64 128}" "${BIG_STEPS:=200}" "${BEFORE:=}"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
work=${MV_BENCH_WORK:-bench/work/speed}
[ -z "$BEFORE" ] || [ -x "$BEFORE/mv-ibsim" ] ||
	{ echo "chamber-speed: BEFORE=$BEFORE: no mv-ibsim there" >&2; exit 1; }
mkdir -p "$work" bench/results
"$MVBIN/mv-pressure" --scenario normal --coefficients >"$work/drive.txt" || exit 1

. bench/chamber-valve.inc
valve() { chamber_valve "$1" "$work/valve-$1.mv"; }
# run BIN GRID THREADS STEPS DT-OPTION [ENV-ARG...]: one run from rest
# (under env ENV-ARG...); prints
# "ms/step force weights spread fluid interp meter straightener output
# dt peak-MB" (ms per step for the parts) or fails
run() {
	bin=$1 g=$2 j=$3 n=$4 dtopt=$5
	shift 5
	env "$@" /usr/bin/time -f "peak %M" "$bin/mv-ibsim" -j"$j" --scene chamber --set n=$g,$g,$((2 * g)) \
		$dtopt --steps "$n" --drive "$work/drive.txt" --set checkpoint=none --set output=none \
		"$work/valve-$g.mv" >"$work/out" 2>"$work/log" || return 1
	dt=$(awk '/^# structure/ { print $8; exit }' "$work/out")
	awk -v dt="$dt" '/cost per step over/ {
		for (i = 1; i <= NF; i++) if ($i == "ms,") v[++k] = $(i - 1); else if ($i == "ms") v[++k] = $(i - 1)
	} /^peak/ { mb = $2 / 1024 } END {
		if (!k) exit 1
		for (i = 1; i <= k; i++) printf "%s ", v[i]; printf "%s %.0f\n", dt, mb }' "$work/log"
}
best() { # the row with the least ms/step of several
	sort -g | head -1
}
row() { # label threads row
	echo "$3" | awk -v l="$1" -v j="$2" '{ printf "%-8s %-3s %-8.1f", l, j, $1
		for (i = 2; i <= 9; i++) printf " %-6.2f", $i; printf "\n" }'
}
{
	echo "# the cost of a step of the valve in the chamber (mv-ibsim's cost line, ms per step)"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber-speed"
	echo "#"
	valve 32 || { echo "# the valve for the 32 grid failed"; exit 1; }
	echo "## 32 x 32 x 64, N = 128 valve ($(awk '/^vertices/ { print $2; exit }' "$work/valve-32.mv") points), --dt auto, $STEPS steps from rest, best of $REPEATS"
	echo "# build    -j  ms/step  force  weights spread fluid  interp meter  straigh output"
	builds="after"; [ -n "$BEFORE" ] && builds="before after"
	for b in $builds; do
		for j in 1 2; do : >"$work/rows-$b-$j"; done
	done
	r=0
	while [ $r -lt "$REPEATS" ]; do
		for b in $builds; do
			bin=$MVBIN; [ $b = before ] && bin=$BEFORE
			for j in 1 2; do run "$bin" 32 $j "$STEPS" "" >>"$work/rows-$b-$j" || echo "# $b -j$j failed: $(grep -v '^peak' "$work/log" | tail -1)"; done
		done
		r=$((r + 1))
	done
	for b in $builds; do
		for j in 1 2; do row $b $j "$(best <"$work/rows-$b-$j")"; done
	done
	for b in $builds; do
		set -- $(best <"$work/rows-$b-1") ; one=$1 dt=${10}
		set -- $(best <"$work/rows-$b-2") ; two=$1
		awk -v b=$b -v a="$one" -v c="$two" -v dt="$dt" 'BEGIN {
			printf "# %s: 2 threads %.2f x faster than 1; a beat (0.8 s, %d steps of %.4g s): %.1f min on 2 threads, %.1f min on 1\n",
			       b, a / c, 0.8 / dt, dt, 0.8 / dt * c / 60000, 0.8 / dt * a / 60000 }'
	done
	[ -n "$BEFORE" ] && {
		set -- $(best <"$work/rows-before-2"); bt=$1
		set -- $(best <"$work/rows-after-2"); echo "$bt $1" | awk '{ printf "# after against before, 2 threads: %.2f x faster\n", $1 / $2 }'
	}
	echo "#"
	echo "## 2 threads by OpenMP wait policy (this build, $STEPS steps, best of $REPEATS)"
	echo "# policy           ms/step  force  weights spread fluid  interp meter  straigh output"
	for w in passive spin10k spin100k active; do
		case $w in
		passive) set -- OMP_WAIT_POLICY=passive ;;
		active) set -- OMP_WAIT_POLICY=active ;;
		spin10k) set -- -u OMP_WAIT_POLICY GOMP_SPINCOUNT=10000 ;;
		spin100k) set -- -u OMP_WAIT_POLICY GOMP_SPINCOUNT=100000 ;;
		esac
		: >"$work/rows-wait"
		r=0
		while [ $r -lt "$REPEATS" ]; do run "$MVBIN" 32 2 "$STEPS" "" "$@" >>"$work/rows-wait"; r=$((r + 1)); done
		best <"$work/rows-wait" | awk -v l=$w '{ printf "%-18s %-8.1f", l, $1; for (i = 2; i <= 9; i++) printf " %-6.2f", $i; printf "\n" }'
	done
	echo "# passive: threads sleep at once when idle (mv-ibsim's default); spinN: GOMP_SPINCOUNT=N"
	echo "# spins before sleeping; active: they spin while idle (a busy core for each)"
	[ "$BIG" = none ] && BIG=""
	[ -n "$BIG" ] && echo "#" &&
	echo "## finer grids, 2 threads, $BIG_STEPS steps from rest" &&
	echo "# grid         points  dt[s]      ms/step  core-s/step  peak[MB]  beat[h]  parts (ms): force weights spread fluid interp meter straightener output"
	for g in $BIG; do
		valve $g || { echo "# the valve for the $g grid failed"; continue; }
		dtopt=""; [ $g = 128 ] && dtopt="--dt 1.5e-6"
		set -- $(run "$MVBIN" $g 2 "$BIG_STEPS" "$dtopt") || { echo "# grid $g failed: $(tail -1 "$work/log")"; continue; }
		awk -v g=$g -v p="$(awk '/^vertices/ { print $2; exit }' "$work/valve-$g.mv")" -v ms=$1 -v dt=${10} -v mb=${11} \
			-v parts="$2 $3 $4 $5 $6 $7 $8 $9" 'BEGIN {
			printf "%-12s %-7s %-10.4g %-8.0f %-12.3f %-9s %-8.1f %s\n", g "x" g "x" 2 * g, p, dt, ms,
			       2 * ms / 1000, mb, 0.8 / dt * ms / 3.6e6, parts }'
	done
	[ -n "$BIG" ] && echo "# core-s/step = 2 threads x wall; the paper's run: about 34 core-s per step (84 cores, 0.4 s)"
} >"$out"
cat "$out"
