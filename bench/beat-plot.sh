# beat-plot.sh OUT.png TITLE LABEL=FLOW ...: (TITLE without a single quote) the flow Q(t) and the
# cumulative flow of the series FLOW (mv-ibsim's, columns by name) over
# their first beat (0-0.8 s), one curve per LABEL, in one picture (gnuplot):
# the convergence comparison of bench/results/chamber-64.txt.  Not a bench
# of its own (bench/run runs *.sh: this one is called by hand).
[ $# -ge 3 ] || { echo "usage: beat-plot.sh OUT.png TITLE LABEL=FLOW ..." >&2; exit 2; }
out=$1 title=$2
shift 2
tmp=${TMPDIR:-/tmp}/beat-plot.$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
plots= cums= i=0
for a in "$@"; do
	i=$((i + 1)) label=${a%%=*} f=${a#*=}
	awk '/^# step/ { for (k = 2; k <= NF; k++) c[$k] = k - 1; next } /^#/ { next }
	     $c["t"] <= 0.8 + 1e-9 { t = $c["t"]; q = $c["Q"]; if (n++) v += 0.5 * (q + qp) * (t - tp); print t, q, v; tp = t; qp = q }' \
		"$f" >"$tmp/$i" || exit 1
	plots="$plots${plots:+, }'$tmp/$i' using 1:2 with lines title '$label'"
	cums="$cums${cums:+, }'$tmp/$i' using 1:3 with lines title '$label'"
done
gnuplot <<GP || exit 1
set terminal pngcairo size 900,800 font ",10"
set output '$out'
set multiplot layout 2,1 title '$title'
set grid
set ylabel 'Q (ml/s, forward > 0)'
set xrange [0:0.8]
plot $plots
set xlabel 't (s)'
set ylabel 'cumulative flow (ml)'
set key left top
plot $cums
unset multiplot
GP
