# mv-pressure: tables, series, scenarios and failures.
. tests/cli/lib.sh
P=$MVBIN/mv-pressure

$P --scenario normal --dt 1e-4 --beats 3 >"$T/n3" 2>"$T/err"
check "normal table runs" test $? -eq 0
check "header names the columns" grep -q '^# t\[s\] p_atrial\[mmHg\] p_ventricular\[mmHg\] dp\[mmHg\]$' "$T/n3"
rows=$(grep -vc '^#' "$T/n3")
check "3 beats at 1e-4 s: 24001 rows ($rows)" test "$rows" -eq 24001
awk '!/^#/ { if (n++ == 0 || $4 < mn) { mn = $4; tmn = $1 } if (n == 1 || $4 > mx) { mx = $4; tmx = $1 } }
     END { printf "%s %s %s %s\n", mn, tmn, mx, tmx }' "$T/n3" >"$T/ext"
read mn tmn mx tmx <"$T/ext"
check "min dp -116.3 mmHg ($mn)" num_close "$mn" -116.31 0.01
check "min near 0.689 s, mod 0.8 ($tmn)" num_close "$(awk -v t="$tmn" 'BEGIN { print t - 0.8 * int(t / 0.8) }')" 0.6885 0.0006
check "max dp 15.1 mmHg ($mx)" num_close "$mx" 15.127 0.01
check "max near 0.025 s ($tmx)" num_close "$(awk -v t="$tmx" 'BEGIN { print t - 0.8 * int(t / 0.8) }')" 0.0246 0.0006
d=$(awk '!/^#/ { d = $2 - $3 - $4; if (d < 0) d = -d; if (d > m) m = d } END { print m + 0 }' "$T/n3")
check "dp = p_atrial - p_ventricular to the printed digits ($d)" num_close "$d" 0 1e-6
p0=$(awk '!/^#/ && $1 == 0 { print $4 }' "$T/n3")
p2=$(awk '!/^#/ && $1 == 2.4 { print $4 }' "$T/n3")
check "periodic: dp(0) = dp(2.4) ($p0, $p2)" num_close "$p0" "$p2" 1e-8

rows=$($P --beats 0.5 --dt 0.1 | grep -vc '^#')
check "--beats 0.5 --dt 0.1: 5 rows ($rows)" test "$rows" -eq 5

$P -c >"$T/c" 2>"$T/err"
n=$(grep -v '^#' "$T/c" | awk 'NF == 2' | wc -l)
check "--coefficients: 600 pairs ($n)" test "$n" -eq 600
a0=$(grep -v '^#' "$T/c" | sed -n 2p)
check "a0 = -28.95 mmHg ($a0)" num_close "$a0" -28.9508 1e-4
check "period first (0.8)" num_close "$(grep -v '^#' "$T/c" | sed -n 1p)" 0.8 1e-15
n=$($P -c --harmonics 37 | grep -v '^#' | awk 'NF == 2' | wc -l)
check "--harmonics 37: 37 pairs ($n)" test "$n" -eq 37

for s in low high no-atrial-systole; do
	$P --scenario $s --dt 1e-4 | awk '!/^#/ { if (n++ == 0 || $4 < mn) mn = $4; if (n == 1 || $4 > mx) mx = $4 }
		END { print mn, mx }' >"$T/ext"
	read mn mx <"$T/ext"
	case $s in
	low) wmn=-55.26 wmx=9.06 ;;
	high) wmn=-243.37 wmx=15.18 ;;
	*) wmn=-116.31 wmx=15.13 ;;
	esac
	check "$s: min $mn ~ $wmn, max $mx ~ $wmx" sh -c "$(printf 'awk "BEGIN { exit !(((%s) - (%s))^2 < 1e-4 && ((%s) - (%s))^2 < 1e-4) }"' "$mn" "$wmn" "$mx" "$wmx")"
done

# --exact tabulates the smoothed waveform; the series agrees to 1e-5 mmHg.
$P --exact --dt 1e-3 >"$T/ex"
$P --dt 1e-3 >"$T/se"
d=$(paste "$T/ex" "$T/se" | awk '!/^#/ { d = $4 - $8; if (d < 0) d = -d; if (d > m) m = d } END { print m + 0 }')
check "series within 1e-5 mmHg of the smoothed waveform ($d)" num_close "$d" 0 1e-5
check "and not identical to it" awk -v d="$d" 'BEGIN { exit !(d > 0) }'
# --smooth 0 leaves the points themselves in the (exact) table.
v=$($P --exact --smooth 0 --dt 0.01 | awk '$1 == 0.58 { print $3 }')
check "--smooth 0 --exact: p_ventricular(0.58) = 120 ($v)" num_close "$v" 120 1e-9

# Own points file.
cat >"$T/pts" <<'PTS'
period 1
atrial
0 10
0.5 10
ventricular
0 0
0.5 20
1 0
PTS
v=$($P --points "$T/pts" --dt 0.25 --smooth 0.1 | awk '$1 == 0.25 { print $4 }')
check "--points: dp(0.25) = 10 - 10 = 0 ($v)" num_close "$v" 0 1e-5

$P -h >"$T/h"
check "-h to stdout, exit 0" grep -q '^usage: mv-pressure' "$T/h"
check "-V" sh -c "$P -V | grep -q 'mvtools'"
expect_fail "unknown scenario" 1 '^mv-pressure: .*scenario .bogus.' $P --scenario bogus
expect_fail "bad --dt" 2 '^mv-pressure: --dt -1: expected' $P --dt -1
expect_fail "all option errors at once" 2 '^mv-pressure: --beats x' $P --dt 0 --beats x
check "... the first one too" grep -q '^mv-pressure: --dt 0: expected' "$T/err"
expect_fail "--scenario and --points" 2 'exclude each other' $P --scenario low --points "$T/pts"
expect_fail "missing points file" 1 '^mv-pressure: /nonexistent: No such file' $P --points /nonexistent
printf 'period 1\natrial\n0 1\n0.5 x\nventricular\n0 0\n' >"$T/bad"
expect_fail "bad points line named" 1 "^mv-pressure: $T/bad:4: expected a finite number, got 'x'" $P --points "$T/bad"
# a keyword line holds nothing else: a point after 'atrial' was dropped
# unread, a second period silently replaced the first
printf 'period 1\natrial 0 1\n0.5 2\nventricular\n0 0\n' >"$T/bad"
expect_fail "a point on the 'atrial' line is refused" 1 \
	"^mv-pressure: $T/bad:2: expected 'atrial' alone on its line, its points below" $P --points "$T/bad"
printf 'period 1\natrial\n0 1\nventricular\n0 0\nperiod 0.8\n' >"$T/bad"
expect_fail "a second period line is refused" 1 "^mv-pressure: $T/bad:6: second 'period' line" \
	$P --points "$T/bad"
expect_fail "--smooth above period/2" 1 'smoothing tau = 0.5 s' $P --smooth 0.5
expect_fail "harmonics above Nyquist" 1 '600 harmonics need more than 1200 samples' $P --samples 1000
