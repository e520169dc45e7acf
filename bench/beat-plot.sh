# beat-plot.sh OUT.png TITLE LABEL=FLOW[@BEAT] ...: the flow Q(t) and the
# cumulative flow of the series FLOW (mv-ibsim's, columns by name) over its
# beat BEAT (default 1; beats of 0.8 s), on the beat's own clock 0-0.8 s,
# one curve per LABEL, in one picture (gnuplot): the convergence
# comparisons of bench/results/chamber-64.txt.  Not a bench
# of its own (bench/run runs *.sh: this one is called by hand).
usage="usage: beat-plot.sh OUT.png TITLE LABEL=FLOW[@BEAT] ..."
[ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
# gq TEXT: TEXT as the inside of a gnuplot single-quoted string (' doubled)
gq() { printf '%s' "$1" | sed "s/'/''/g"; }
out=$1 title=$(gq "$2")
shift 2
tmp=${TMPDIR:-/tmp}/beat-plot.$$
mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
plots= cums= i=0
for a in "$@"; do
	i=$((i + 1)) label=$(gq "${a%%=*}") f=${a#*=} beat=1
	case $f in *@*) beat=${f##*@} f=${f%@*} ;; esac
	case $beat in '' | *[!0-9]* | 0) echo "beat-plot: '$a': BEAT must be a whole number >= 1" >&2; exit 2 ;; esac
	# the rows from t0 = 0.8 (BEAT - 1) to t0 + 0.8, time from t0
	awk -v b="$beat" 'BEGIN { t0 = 0.8 * (b - 1) }
	     /^# step/ { for (k = 2; k <= NF; k++) c[$k] = k - 1; next } /^#/ { next }
	     $c["t"] >= t0 - 1e-9 && $c["t"] <= t0 + 0.8 + 1e-9 {
		t = $c["t"] - t0; q = $c["Q"]; if (n++) v += 0.5 * (q + qp) * (t - tp); print t, q, v; tp = t; qp = q }
	     END { if (n < 2) { print "beat-plot: " FILENAME ": no rows in the beat" > "/dev/stderr"; exit 1 } }' \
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
