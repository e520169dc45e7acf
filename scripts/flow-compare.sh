#!/bin/sh
# flow-compare.sh OUT.png TMAX TITLE LABEL FLOW [LABEL FLOW ...]: the flow
# through the ring and the cumulative flow of several series over [0, TMAX]
# s, one curve each, for comparing grids, valves or scenarios.  Each FLOW
# is a series mv-flux reads (its t and Q columns found by name in the
# '# ...' header).  Needs gnuplot.
set -e
[ $# -ge 5 ] && [ $(($# % 2)) -eq 1 ] ||
	{ echo "usage: flow-compare.sh OUT.png TMAX TITLE LABEL FLOW [LABEL FLOW ...]" >&2; exit 2; }
out=$1 tmax=$2 title=$3
shift 3
die() { echo "flow-compare: $*" >&2; exit 1; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp" "$out.tmp"' EXIT
# columns FLOW: "t Q cumulative" rows up to TMAX; the columns by the header's names
columns() {
	awk -v tmax="$tmax" -v f="$1" '
		# a header: a comment whose words are all names, as mv-flux reads it
		/^#/ { n = split(substr($0, 2), w, " "); ct = cq = 0
			for (i = 1; i <= n; i++) { if (w[i] !~ /^[A-Za-z_][A-Za-z0-9_]*(\[[^]]*\])?$/) next
				sub(/\[.*/, "", w[i]); if (w[i] == "t") ct = i; if (w[i] == "Q") cq = i }
			if (ct && cq) { T = ct; Q = cq } next }
		!T { print "flow-compare: " f ": no header naming t and Q before line " NR > "/dev/stderr"; bad = 1; exit 1 }
		$T > tmax + 1e-9 { exit }
		{ if (rows++) v += 0.5 * ($Q + qp) * ($T - tp); tp = $T; qp = $Q; print $T, $Q, v }
		END { if (!bad && rows < 2) { print "flow-compare: " f ": fewer than two rows up to " tmax " s" > "/dev/stderr"; exit 1 } }' "$1"
}
case $out$title in *[\'\"\\]*) die "OUT or TITLE with a quote or backslash (they go into gnuplot strings)" ;; esac
k=0 flows= sums=
while [ $# -gt 0 ]; do
	k=$((k + 1))
	case $1$2 in *[\'\"\\]*) die "'$1' '$2': a label or path with a quote or backslash (they go into gnuplot strings)" ;; esac
	[ -r "$2" ] || die "$2: cannot read it"
	columns "$2" >"$tmp/$k.dat" || exit 1
	flows="$flows${flows:+, }'$tmp/$k.dat' using 1:2 with lines lw 1.5 title '$1'"
	sums="$sums${sums:+, }'$tmp/$k.dat' using 1:3 with lines lw 1.5 title '$1'"
	shift 2
done
gnuplot <<EOF || die "gnuplot failed (exit status $?) writing $out"
set terminal pngcairo size 1000,800
set output "$out.tmp"
set multiplot layout 2,1
set grid
set xrange [0:$tmax]
set key top right
set title "$title"
set ylabel 'flow through the ring (ml/s)'
plot $flows
unset title
set xlabel 't (s)'
set ylabel 'cumulative flow (ml)'
set key top left
plot $sums
unset multiplot
EOF
mv "$out.tmp" "$out"
