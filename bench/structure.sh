# bench structure: time of each structure stage (mv-remesh, mv-thicken,
# mv-vtk, mv-info --intersections) at N = 64 ... 512, beside mv-mesh and
# mv-equilibrium where it exists.  Input of mv-remesh: the unloaded valve
# of mv-constitute when it exists, else tests/cli/collagen.awk applied to
# the loaded valve of mv-equilibrium (what mv-constitute --no-relax
# writes), else to the design initial guess.
# Sizes: $BENCH_N (default "64 128 256 512").  Best of 3 runs each.
# mv-constitute runs with $CONSTITUTE_OPTS (default none: its default, one
# tangent step and inexact Newton, which reaches the recipe's unloaded valve
# to 1e-14 cm; CONSTITUTE_OPTS="--tangent 0 --stall 0 --krylov 0 --refine 2 --factor lu"
# for the authors' recipe).
: "${MVBIN:=bin}" "${BENCH_N:=64 128 256 512}"
: "${CONSTITUTE_OPTS=}"
out=bench/results/structure.txt
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# best IN CMD...: best wall time of 3 runs of CMD < IN > $tmp/o
best() {
	in=$1; shift
	b=""
	for i in 1 2 3; do
		t0=$(now); "$@" <"$in" >"$tmp/o" 2>"$tmp/err" || { echo "bench structure: $* failed: $(tail -1 "$tmp/err")" >&2; exit 1; }
		t1=$(now)
		b=$(awk -v a="$t0" -v c="$t1" -v b="$b" 'BEGIN { t = c - a; if (b == "" || t < b) b = t; printf "%.3f", b }')
	done
	echo "$b"
}
# cpu IN CMD...: least CPU time (user + sys, children included) of 3 runs;
# "-" without GNU time.  The machine is shared, so wall times carry the
# load of others; CPU times do not.
cpu() {
	in=$1; shift
	[ -x /usr/bin/time ] || { echo -; return; }
	b=""
	for i in 1 2 3; do
		/usr/bin/time -f "%U %S" -o "$tmp/cpu" "$@" <"$in" >/dev/null 2>/dev/null || { echo "bench structure: $* failed" >&2; exit 1; }
		b=$(awk -v b="$b" '{ t = $1 + $2; if (b == "" || t < b) b = t; printf "%.2f", b }' "$tmp/cpu")
	done
	echo "$b"
}
{
	echo "# structure stages: wall time [s], best of 3, input from a file, output to a file"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=structure (BENCH_N=\"$BENCH_N\")"
	if [ -x "$MVBIN/mv-constitute" ]; then src="mv-equilibrium | mv-constitute"
	elif [ -x "$MVBIN/mv-equilibrium" ]; then
		src="loaded valve as collagen (no mv-constitute yet): mv-equilibrium | awk -f tests/cli/collagen.awk"
	else src="synthetic collagen stream (no mv-constitute yet): mv-mesh | awk -f tests/cli/collagen.awk"; fi
	echo "# programs: MVBIN=$MVBIN${BENCH_NOTE:+ ($BENCH_NOTE)}"
	echo "# input of mv-remesh: $src"
	echo "# mv-constitute options: ${CONSTITUTE_OPTS:-(none: its default, --tangent 1 --stall 2 --krylov 20 --refine 0 --factor auto)}"
	echo "# pipeline: mv-mesh | ... | mv-thicken from the ring stream, all stages of one pipe; cpu = user + sys [s]"
	echo "# N     mesh   equil  const  remesh  thicken  vtk   vtk-xml  intersect  verts(thick)  links(thick)  pipeline  equil-cpu  pipe-cpu"
	for n in $BENCH_N; do
		"$MVBIN/mv-ring" -N "$n" >"$tmp/ring"
		tm=$(best "$tmp/ring" "$MVBIN/mv-mesh") || exit 1; cp "$tmp/o" "$tmp/mesh"
		te=- ce=-
		if [ -x "$MVBIN/mv-equilibrium" ]; then
			te=$(best "$tmp/mesh" "$MVBIN/mv-equilibrium") || exit 1; cp "$tmp/o" "$tmp/loaded"
			ce=$(cpu "$tmp/mesh" "$MVBIN/mv-equilibrium") || exit 1
		fi
		tc=-
		if [ -x "$MVBIN/mv-constitute" ]; then
			tc=$(best "$tmp/loaded" "$MVBIN/mv-constitute" $CONSTITUTE_OPTS) || exit 1; cp "$tmp/o" "$tmp/c"
		elif [ -x "$MVBIN/mv-equilibrium" ]; then
			awk -f tests/cli/collagen.awk "$tmp/loaded" >"$tmp/c"
		else
			awk -f tests/cli/collagen.awk "$tmp/mesh" >"$tmp/c"
		fi
		tr=$(best "$tmp/c" "$MVBIN/mv-remesh" -q) || exit 1; cp "$tmp/o" "$tmp/r"
		tt=$(best "$tmp/r" "$MVBIN/mv-thicken") || exit 1; cp "$tmp/o" "$tmp/t"
		tv=$(best "$tmp/t" "$MVBIN/mv-vtk") || exit 1
		tx=$(best "$tmp/t" "$MVBIN/mv-vtk" -f xml) || exit 1
		ti=$(best "$tmp/c" "$MVBIN/mv-info" --intersections) || exit 1
		set -- $(awk '/^vertices /{v=$2} /^links /{l=$2} END {print v, l}' "$tmp/t")
		# the whole pipeline as a user runs it, stages in parallel in one pipe
		stages="\"$MVBIN/mv-mesh\""
		[ -x "$MVBIN/mv-equilibrium" ] && stages="$stages | \"$MVBIN/mv-equilibrium\""
		if [ -x "$MVBIN/mv-constitute" ]; then stages="$stages | \"$MVBIN/mv-constitute\" $CONSTITUTE_OPTS"; else
			stages="$stages | awk -f tests/cli/collagen.awk"; fi
		stages="$stages | \"$MVBIN/mv-remesh\" -q | \"$MVBIN/mv-thicken\""
		tp=$(best "$tmp/ring" sh -c "$stages") || exit 1
		cp_=$(cpu "$tmp/ring" sh -c "$stages") || exit 1
		row=$(printf "%-5s %6s %7s %6s %7s %8s %6s %8s %9s %13s %13s %9s %10s %9s" "$n" "$tm" "$te" "$tc" "$tr" "$tt" "$tv" "$tx" "$ti" "$1" "$2" "$tp" "$ce" "$cp_")
		echo "$row"
		rows="$rows
$row"
	done
	if [ ! -x "$MVBIN/mv-equilibrium" ]; then
		echo "# mv-equilibrium not built yet: the goal (pipeline < 1.5 x the loaded solve at N = 512) cannot be checked here"
	else
		echo "# goal: pipeline (mesh ... thicken) < 1.5 x equil at N = 512; ratio pipeline/equil per N, wall and cpu:"
		echo "$rows" | awk 'NF { printf "#   N %s: wall %.2f, cpu %s\n", $1, $12 / $3, $13 == "-" ? "-" : sprintf("%.2f", $14 / $13) }'
	fi
} >"$out"
cat "$out"
