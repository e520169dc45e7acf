# bench structure: time of each structure stage (mv-remesh, mv-thicken,
# mv-vtk, mv-info --intersections) at N = 64 ... 512, beside mv-mesh and
# mv-equilibrium where it exists.  Input: the unloaded valve of
# mv-constitute when it exists, else the synthetic collagen stream of
# tests/cli/collagen.awk (the design initial guess turned collagen).
# Sizes: $BENCH_N (default "64 128 256 512").  Best of 3 runs each.
: "${MVBIN:=bin}" "${BENCH_N:=64 128 256 512}"
out=bench/results/structure.txt
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# best IN CMD...: best wall time of 3 runs of CMD < IN > $tmp/o
best() {
	in=$1; shift
	b=""
	for i in 1 2 3; do
		t0=$(now); "$@" <"$in" >"$tmp/o" 2>/dev/null; t1=$(now)
		b=$(awk -v a="$t0" -v c="$t1" -v b="$b" 'BEGIN { t = c - a; if (b == "" || t < b) b = t; printf "%.3f", b }')
	done
	echo "$b"
}
{
	echo "# structure stages: wall time [s], best of 3, input from a file, output to a file"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
	echo "# date: $(date -u +%Y-%m-%dT%H:%MZ); command: make bench BENCH=structure (BENCH_N=\"$BENCH_N\")"
	if [ -x "$MVBIN/mv-constitute" ]; then src="mv-equilibrium | mv-constitute"; else
		src="synthetic collagen stream (no mv-constitute yet): mv-mesh | awk -f tests/cli/collagen.awk"; fi
	echo "# input of mv-remesh: $src"
	echo "# N     mesh   equil  remesh  thicken  vtk   vtk-xml  intersect  verts(thick)  links(thick)  pipeline"
	for n in $BENCH_N; do
		"$MVBIN/mv-ring" -N "$n" >"$tmp/ring"
		tm=$(best "$tmp/ring" "$MVBIN/mv-mesh"); cp "$tmp/o" "$tmp/mesh"
		te=-
		if [ -x "$MVBIN/mv-equilibrium" ]; then
			te=$(best "$tmp/mesh" "$MVBIN/mv-equilibrium"); cp "$tmp/o" "$tmp/loaded"
		fi
		if [ -x "$MVBIN/mv-constitute" ]; then
			"$MVBIN/mv-constitute" <"$tmp/loaded" >"$tmp/c"
		else
			awk -f tests/cli/collagen.awk "$tmp/mesh" >"$tmp/c"
		fi
		tr=$(best "$tmp/c" "$MVBIN/mv-remesh" -q); cp "$tmp/o" "$tmp/r"
		tt=$(best "$tmp/r" "$MVBIN/mv-thicken"); cp "$tmp/o" "$tmp/t"
		tv=$(best "$tmp/t" "$MVBIN/mv-vtk")
		tx=$(best "$tmp/t" "$MVBIN/mv-vtk" -f xml)
		ti=$(best "$tmp/c" "$MVBIN/mv-info" --intersections)
		set -- $(awk '/^vertices /{v=$2} /^links /{l=$2} END {print v, l}' "$tmp/t")
		# the whole pipeline as a user runs it, stages in parallel in one pipe
		stages="\"$MVBIN/mv-mesh\""
		[ -x "$MVBIN/mv-equilibrium" ] && stages="$stages | \"$MVBIN/mv-equilibrium\""
		if [ -x "$MVBIN/mv-constitute" ]; then stages="$stages | \"$MVBIN/mv-constitute\""; else
			stages="$stages | awk -f tests/cli/collagen.awk"; fi
		stages="$stages | \"$MVBIN/mv-remesh\" -q | \"$MVBIN/mv-thicken\""
		tp=$(best "$tmp/ring" sh -c "$stages")
		printf "%-5s %6s %7s %7s %8s %6s %8s %9s %13s %13s %9s\n" "$n" "$tm" "$te" "$tr" "$tt" "$tv" "$tx" "$ti" "$1" "$2" "$tp"
	done
	if [ ! -x "$MVBIN/mv-equilibrium" ]; then
		echo "# mv-equilibrium not built yet: the goal (pipeline < 1.5 x the loaded solve at N = 512) cannot be checked here"
	fi
} >"$out"
cat "$out"
