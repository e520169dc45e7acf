# The chamber's valve for a grid (sourced by the chamber benches): the
# N = 4 GRID design (rounded up to the power of two mv-mesh needs)
# remeshed to h = 6/GRID, with its partition, as data/chamber.mk makes it.
# chamber_design GRID FILE [MESH-OPTION...]: the design remeshed, before
# mv-thicken, into FILE unless it is there already; the options go to
# mv-mesh (e.g. -P edge_rows=1).
chamber_design() {
	[ -s "$2" ] && return 0
	g=$1 file=$2
	shift 2
	n=32; while [ $n -lt $((4 * g)) ]; do n=$((2 * n)); done
	"$MVBIN/mv-ring" -N $n | "$MVBIN/mv-mesh" "$@" | "$MVBIN/mv-equilibrium" -q |
		"$MVBIN/mv-constitute" -q |
		"$MVBIN/mv-remesh" -q --dx "$(awk -v g=$g 'BEGIN { print 6 / g }')" >"$file.tmp" &&
		mv "$file.tmp" "$file"
}
# chamber_valve GRID FILE [MESH-OPTION...]: the valve with its partition
# into FILE unless it is there already (FILE.design: its design).
chamber_valve() {
	[ -s "$2" ] && return 0
	g=$1 f=$2
	shift 2
	chamber_design "$g" "$f.design" "$@" &&
		"$MVBIN/mv-thicken" -q --partition <"$f.design" >"$f.tmp" && mv "$f.tmp" "$f"
}
