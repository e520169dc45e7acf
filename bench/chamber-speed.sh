# bench chamber-speed: the cost of a step of the valve in the chamber, this
# build against an earlier one, on the study's valve (mv-mesh -P
# edge_rows=1 -P alpha_edge=0.25, N = 4 GRID, its partition) for each grid
# of GRIDS (default "32 64 128"): GRID x GRID x 2 GRID, --dt auto (128:
# the paper's dt 1.5e-6 s, start released: the relaxed start's solve at N = 512
# is long and a step costs the same), STEPS steps from rest, REPEATS times
# interleaved build by build (the best of each kept: interference only
# adds time), 2 threads, and 1 thread on the grids of ONE (default "32
# 64").  Per point family: the same runs on the valve without its
# partition (mv-thicken without --partition, the full valve's dt) give
# the valve's cost; the partition's is the difference of the parts that
# go with the points (force, weights, spread, interp) and the wall.
# Three builds: before, after (this build) and wall (this build with
# --set partition=wall, the partition as a wall on the grid).
#   BEFORE: the bin directory of the earlier build; unset, the build of
#   commit BEFORE_COMMIT (default 885f10a, before issue 26's work), made
#   in a scratch clone under the work directory.
#   REPEATS_BIG, STEPS_BIG: repeats and steps at 128 (default REPEATS,
#   STEPS); FAMILY_BIG: repeats of its valve-only runs (default 1).
#   AGREE_STEPS (default 300; 0: none): on the first grid, one more run
#   of that many steps per build (2 threads, a row every 10 steps), and
#   how far their flow series (Q, Q_plane) are apart.
#   REPEATS=0 (one grid in GRIDS): no runs, the table of the rows an
#   earlier, interrupted run of that grid left in the work directory.
# Each timing: the wall time of the steps (the run's less that of a
# one-step run, so the setup is left out), mv-ibsim's cost line per part,
# and the load average when it started.  Writes
# bench/results/chamber-speed.txt (MV_BENCH_OUT: elsewhere).  About 40
# minutes on two quiet cores.
out=${MV_BENCH_OUT:-bench/results/chamber-speed.txt}
: "${STEPS:=300}" "${REPEATS:=3}" "${GRIDS:=32 64 128}" "${ONE:=32 64}" "${BEFORE:=}"
: "${AGREE_STEPS:=300}" "${BEFORE_COMMIT:=885f10a}" "${REPEATS_BIG:=$REPEATS}" "${STEPS_BIG:=$STEPS}" "${FAMILY_BIG:=1}"
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
work=${MV_BENCH_WORK:-bench/work/speed}
mkdir -p "$work" bench/results
# data_of BIN: the data directory (scenes) of a build's own tree, BIN/../data:
# an earlier build reads the scene it knows, whose keys may be fewer
data_of() { if [ -d "$1/../data/scenes" ]; then (cd "$1/../data" && pwd); else echo "$PWD/data"; fi; }
if [ -z "$BEFORE" ]; then
	src=$work/before-$BEFORE_COMMIT
	if [ ! -x "$src/bin/mv-ibsim" ]; then
		rm -rf "$src"
		git clone -q . "$src" && git -C "$src" checkout -q "$BEFORE_COMMIT" &&
			make -C "$src" -j2 all >"$work/before-build.log" 2>&1 ||
			{ echo "chamber-speed: cannot build commit $BEFORE_COMMIT (see $work/before-build.log)" >&2; exit 1; }
	fi
	BEFORE=$src/bin
fi
[ -x "$BEFORE/mv-ibsim" ] || { echo "chamber-speed: BEFORE=$BEFORE: no mv-ibsim there" >&2; exit 1; }
"$MVBIN/mv-pressure" --scenario normal --coefficients >"$work/drive.txt" || exit 1

. bench/chamber-valve.inc
# valve GRID: $work/study-GRID.mv (with its partition) and
# $work/study-GRID-valve.mv (without)
valve() {
	chamber_valve "$1" "$work/study-$1.mv" -P edge_rows=1 -P alpha_edge=0.25 &&
		{ [ -s "$work/study-$1-valve.mv" ] ||
			"$MVBIN/mv-thicken" -q <"$work/study-$1.mv.design" >"$work/study-$1-valve.mv"; }
}
# run BIN GRID THREADS STEPS FILE DT-OPTION...: one run from rest; prints
# "wall-s ms/step force weights spread fluid interp wall meter
# straightener output dt load cpu-s" (the cost line's ms per step; cpu: user + system
# seconds of all threads) or fails
run() {
	bin=$1 g=$2 j=$3 n=$4 file=$5
	shift 5
	load=$(cut -d' ' -f1 /proc/loadavg)
	MV_DATA=$(data_of "$bin") /usr/bin/time -f "wall %e %U %S" "$bin/mv-ibsim" -j"$j" --scene chamber --set n=$g,$g,$((2 * g)) \
		"$@" --steps "$n" --drive "$work/drive.txt" --set checkpoint=none --set output=none \
		"$file" >"$work/out" 2>"$work/log" || return 1
	dt=$(awk '/^# structure/ { print $8; exit }' "$work/out")
	awk -v dt="$dt" -v load="$load" 'BEGIN {
		split("steps: force weights spread fluid interp wall meter straightener output", name)
		for (i = 1; i <= 10; i++) at[name[i]] = i
	} /cost per step over/ {   # a part that took no time is left out of the line: 0
		for (i = 3; i <= NF; i++) if (($i == "ms," || $i == "ms") && ($(i - 2) in at)) v[at[$(i - 2)]] = $(i - 1)
	} /^wall/ { w = $2; c = $3 + $4 } END {
		if (!(1 in v)) exit 1
		printf "%s ", w; for (i = 1; i <= 10; i++) printf "%s ", v[i] + 0; printf "%s %s %s\n", dt, load, c }' "$work/log"
}
# timed BIN GRID THREADS FILE DT-OPTION...: run's line with fields 1 and
# 13 the wall and CPU ms per step of the steps alone: a STEPS run less a
# one-step run
timed() {
	bin=$1 g=$2 j=$3 file=$4
	shift 4
	set -- "$(run "$bin" "$g" "$j" 1 "$file" "$@")" "$(run "$bin" "$g" "$j" "$steps" "$file" "$@")" || return 1
	[ -n "$1" ] && [ -n "$2" ] || return 1
	echo "$1 $2" | awk -v n="$steps" '{ m = NF / 2; printf "%.2f", 1000 * ($(m + 1) - $1) / (n - 1)
		for (i = m + 2; i < NF; i++) printf " %s", $i; printf " %.2f\n", 1000 * ($NF - $m) / (n - 1) }'
}
# build_opts BUILD: the options of a build's runs (wall: this build with
# the partition as a wall on the grid)
build_opts() {
	[ "$1" = wall ] && echo "--set partition=wall"
}
best() { # the row with the least wall ms/step of several
	sort -g | head -1
}
# row BUILD THREADS FAMILY LINE ("-": a part not attributed)
row() {
	echo "$4" | awk -v b="$1" -v j="$2" -v f="$3" '{ printf "%-7s %-3s %-10s %-9.1f %-8.1f", b, j, f, $1, $2
		for (i = 3; i <= 11; i++) if ($i == "-") printf " %-6s", "-"; else printf " %-6.2f", $i
		printf " %-5s %s\n", $13, $14 }'
}
# partition LINE-ALL LINE-VALVE: the parts that go with the points
# (force, weights, spread, interp) and the wall of all less the valve's,
# their sum as the wall and cost columns; the grid's parts (fluid, meter,
# straightener, output) are the same work in both runs: "-"
partition() {
	echo "$1 $2" | awk '{ m = NF / 2; split("3 4 5 7 8", k, " ")
		for (i in k) { d[k[i]] = $(k[i]) - $(m + k[i]); sum += d[k[i]] }
		printf "%.3f %.3f %.3f %.3f %.3f - %.3f %.3f - - - %s - -\n", sum, sum, d[3], d[4], d[5], d[7], d[8], $12 }'
}
# agree GRID FILE DT-OPTION...: the two builds' series side by side, both
# started balanced (a start the earlier build knows) at its dt
agree() {
	g=$1 file=$2
	shift 2
	set -- --set start=balanced --dt "$(best <"$work/rows-before-2" | awk '{ print $12 }')" "$@"
	for b in before after; do
		bin=$MVBIN; [ $b = before ] && bin=$BEFORE
		MV_DATA=$(data_of "$bin") "$bin/mv-ibsim" -j2 --scene chamber --set n=$g,$g,$((2 * g)) "$@" --steps "$AGREE_STEPS" \
			--drive "$work/drive.txt" --set checkpoint=none --set output=none --set diag_every=10 \
			"$file" >"$work/series-$b" 2>"$work/log" || { echo "# agreement: the $b run failed"; return; }
	done
	awk 'FNR == 1 { f++ } /^#/ { next } f == 1 { q[$1] = $4; p[$1] = $5; next }
	     ($1 in q) { n++; for (c = 4; c <= 5; c++) { o = c == 4 ? q[$1] : p[$1]; d = $c - o
	       if (d < 0) d = -d; if (o < 0) o = -o; if (d > dm) dm = d; if (o > om) om = o } }
	     END { printf "# flow agreement, %d rows over %s steps (2 threads): max |after - before| of Q and Q_plane %.3g ml/s, %.3g of their max %.4g ml/s\n",
	           n, steps, dm, (om > 0 ? dm / om : 0), om }' steps="$AGREE_STEPS" "$work/series-before" "$work/series-after"
}
for_grid() {
	g=$1
	valve "$g" || { echo "# the valves for the $g grid failed"; return; }
	full=$work/study-$g.mv alone=$work/study-$g-valve.mv
	dtopt=""; [ "$g" = 128 ] && dtopt="--dt 1.5e-6 --set start=released"   # a step costs the same from any start
	reps=$REPEATS fam=$REPEATS steps=$STEPS
	[ "$g" = 128 ] && reps=$REPEATS_BIG fam=$FAMILY_BIG steps=$STEPS_BIG
	threads=2; case " $ONE " in *" $g "*) threads="1 2" ;; esac
	[ "$reps" -gt 0 ] && for f in "$work"/rows-*; do rm -f "$f"; done
	r=0
	while [ $r -lt "$reps" ]; do
		for b in before after wall; do
			bin=$MVBIN; [ $b = before ] && bin=$BEFORE
			for j in $threads; do
				# shellcheck disable=SC2086
				timed "$bin" "$g" $j "$full" $dtopt $(build_opts $b) >>"$work/rows-$b-$j" ||
					echo "# $g $b -j$j failed: $(grep -v '^wall' "$work/log" | tail -1)"
			done
			if [ $r -lt "$fam" ] && [ $b != wall ]; then   # wall: its valve alone is after's
				dt=$(best <"$work/rows-$b-2" | awk '{ print $12 }')
				timed "$bin" "$g" 2 "$alone" $dtopt --dt "$dt" --set need_partition=off --set meter_ring=off \
					>>"$work/rows-$b-valve" || echo "# $g $b valve alone failed: $(grep -v '^wall' "$work/log" | tail -1)"
			fi
		done
		r=$((r + 1))
	done
	pts=$(awk '/^vertices/ { print $2; exit }' "$full") vpts=$(awk '/^vertices/ { print $2; exit }' "$alone")
	dt=$(best <"$work/rows-after-2" | awk '{ print $12 }')
	echo "## $g x $g x $((2 * g)), N = $((4 * g)) study valve: $pts points (valve $vpts, partition $((pts - vpts))), dt $dt s, $steps steps from rest, best of $(grep -c . "$work/rows-after-2") interleaved (valve alone: of $(grep -c . "$work/rows-after-valve"))"
	echo "# build  -j  family     wall[ms]  cost[ms] force  weights spread fluid  interp wall   meter  straigh output load  cpu[ms]"
	for b in before after wall; do
		for j in $threads; do row $b $j all "$(best <"$work/rows-$b-$j")"; done
		vb=$b; [ $b = wall ] && vb=after
		a=$(best <"$work/rows-$b-2") v=$(best <"$work/rows-$vb-valve")
		row $b 2 valve "$v"
		row $b 2 partition "$(partition "$a" "$v")"
	done
	for b in before after wall; do
		set -- $(best <"$work/rows-$b-2"); two=$1 dt=${12}
		one=""; [ "$threads" = "1 2" ] && { set -- $(best <"$work/rows-$b-1"); one=$1; }
		awk -v b=$b -v a="$one" -v c="$two" -v dt="$dt" 'BEGIN {
			printf "# %s: a beat (0.8 s, %d steps of %.4g s) %.1f min on 2 threads", b, 0.8 / dt, dt, 0.8 / dt * c / 60000
			if (a != "") printf "; 2 threads %.2f x faster than 1", a / c
			printf "; %.3f core-s a step on 2\n", 2 * c / 1000 }'
	done
	set -- $(best <"$work/rows-before-2"); bt=$1
	set -- $(best <"$work/rows-after-2"); echo "$bt $1" | awk '{ printf "# after against before, 2 threads: %.2f x faster\n", $1 / $2 }'
	set -- $(best <"$work/rows-wall-2"); echo "$bt $1" | awk '{ printf "# wall against before, 2 threads: %.2f x faster\n", $1 / $2 }'
	# shellcheck disable=SC2086
	[ "$g" = "${GRIDS%% *}" ] && [ "$AGREE_STEPS" -gt 0 ] && [ "$reps" -gt 0 ] && agree "$g" "$full" $dtopt
	echo "#"
}
{
	echo "# the cost of a step of the valve in the chamber: wall ms per step of the steps (setup left out)"
	echo "# and mv-ibsim's cost line per part (ms per step; this build's fluid includes the guard, the"
	echo "# before build's cost line leaves it out); family valve: the valve without its partition at"
	echo "# the same dt, partition: all less valve; load: the 1-minute load average at the run's start;"
	echo "# cpu: user + system ms per step of all threads (time spent waiting for a core not counted)"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# before: $BEFORE; after: $MVBIN ($(git rev-parse --short HEAD 2>/dev/null))"
	echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=chamber-speed"
	echo "#"
	for g in $GRIDS; do for_grid "$g"; done
	echo "# load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); date: $(date -u +%Y-%m-%dT%H:%MZ)"
} >"$out"
cat "$out"
