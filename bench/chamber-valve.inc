# The chamber's valve for a grid (sourced by the chamber benches): the
# N = 4 GRID design (rounded up to the power of two mv-mesh needs)
# remeshed to h = 6/GRID, with its partition, as data/chamber.mk makes it.
# chamber_valve GRID FILE: writes FILE unless it is there already.
chamber_valve() {
	[ -s "$2" ] && return 0
	n=32; while [ $n -lt $((4 * $1)) ]; do n=$((2 * n)); done
	"$MVBIN/mv-ring" -N $n | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q |
		"$MVBIN/mv-constitute" -q |
		"$MVBIN/mv-remesh" -q --dx "$(awk -v g=$1 'BEGIN { print 6 / g }')" |
		"$MVBIN/mv-thicken" -q --partition >"$2.tmp" && mv "$2.tmp" "$2"
}
