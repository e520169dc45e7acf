#!/bin/sh
# chamber-frames.sh DIR PERIOD MIDSYSTOLE [LABEL]: pictures of the valve in
# the last beat of a run of chamber-run.sh, from DIR/flow.txt and the
# snapshots indexed in DIR/frames/run_valve.pvd:
#   DIR/valve-peak.png        the snapshot nearest the time of the largest Q
#                             in the last beat (peak filling);
#   DIR/valve-midsystole.png  the snapshot nearest MIDSYSTOLE s into the
#                             last beat (0.65 s: mid-systole of the paper's
#                             pressures); "-" for none.
# The last beat is the last PERIOD s of the series.  On a tie the earlier
# snapshot is taken.  LABEL (default DIR's name) starts the titles.
# Environment: MVBIN (bin), PEAK (what the first picture is called: "peak
# filling"); valve-frame.sh's LAYER, TENSION, ZRANGE, SIZE.
set -e
: "${MVBIN:=bin}" "${PEAK:=peak filling}"
[ $# -ge 3 ] || { echo "usage: chamber-frames.sh DIR PERIOD MIDSYSTOLE [LABEL]" >&2; exit 2; }
dir=$1 period=$2 mid=$3 label=${4:-$(basename "$1")}
die() { echo "chamber-frames: $*" >&2; exit 1; }
flow=$dir/flow.txt pvd=$dir/frames/run_valve.pvd
[ -r "$flow" ] || die "$flow: no flow series (run chamber-run.sh first)"
[ -r "$pvd" ] || die "$pvd: no snapshot index (run chamber-run.sh first)"
here=$(dirname "$0")

# t and Q by name from the header (the last '#' line before the first row),
# as mv-flux reads them: t0 = the last beat's start, tq = the time of max Q.
set -- $(awk -v p="$period" '
	/^#/ { if (!rows) hdr = $0; next }
	NF && !rows++ {
		n = split(hdr, h, " ")
		for (i = 2; i <= n; i++) { sub(/\[.*/, "", h[i]); c[h[i]] = i - 1 }
		if (!("t" in c) || !("Q" in c)) { print "bad"; exit }
	}
	NF { t[++k] = $(c["t"]); q[k] = $(c["Q"]) }
	END {
		if (!k) { print "bad"; exit }
		t0 = t[k] - p; if (t0 < t[1]) t0 = t[1]
		for (i = 1; i <= k; i++) if (t[i] >= t0 - 1e-12 && (!best || q[i] > qm)) { best = i; qm = q[i] }
		printf "%.17g %.17g %.4g\n", t0, t[best], qm
	}' "$flow")
[ $# -eq 3 ] || die "$flow: no header naming t and Q, or no rows"
t0=$1 tq=$2 qmax=$3

# nearest T: the snapshot of the index nearest time T (in the last beat).
nearest() {
	sed -n 's/.*timestep="\([^"]*\)" file="\([^"]*\)\.vtp".*/\1 \2.mv/p' "$pvd" |
		awk -v t="$1" -v t0="$t0" '$1 >= t0 - 1e-9 { d = $1 - t; if (d < 0) d = -d
			if (!n++ || d < best - 1e-12) { best = d; f = $2 } } END { if (n) print f }'
}
render() {   # render TIME NAME WHAT
	f=$(nearest "$1")
	[ -n "$f" ] || die "$pvd: no snapshot in the last beat (from t = $t0 s)"
	MVBIN=$MVBIN sh "$here/valve-frame.sh" "$dir/frames/$f" "$dir/valve-$2.png" "$label: $3"
	echo "chamber-frames: $dir/valve-$2.png ($f)" >&2
}
render "$tq" peak "$PEAK (Q max $qmax ml/s at $(awk -v t="$tq" 'BEGIN { printf "%.4f", t }') s)"
if [ "$mid" != - ]; then
	tm=$(awk -v a="$t0" -v b="$mid" 'BEGIN { printf "%.17g", a + b }')
	render "$tm" midsystole "mid-systole ($mid s into the last beat)"
fi
