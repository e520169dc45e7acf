# mv-flux: flow tables of synthetic series, Reynolds numbers, sound, plot
# and failures.
. tests/cli/lib.sh
F=$MVBIN/mv-flux

# Piecewise-linear periodic flow 0 -> 300 (0.2 s) -> -50 (0.5 s) -> 0 (0.8 s)
# with dp > 0 until 0.4 s, sampled every 10 ms for 2.3 beats.  Per beat:
# total 60 ml, positive 68.5714 ml, negative -8.5714 ml.
awk 'function q(t) { t -= 0.8 * int(t / 0.8 + 1e-9); if (t < 0) t = 0
		if (t < 0.2) return 1500 * t; if (t < 0.5) return 300 - 350 / 0.3 * (t - 0.2)
		return -50 + 50 / 0.3 * (t - 0.5) }
	function dp(t) { t -= 0.8 * int(t / 0.8 + 1e-9); return t < 0.4 ? 5 : -95 }
	BEGIN { print "# t[s] dp[mmHg] Q[ml/s]"; for (i = 0; i <= 184; i++) printf "%.10g %.10g %.17g\n", i / 100, dp(i / 100), q(i / 100) }' >"$T/pl"
$F --skip-first "$T/pl" >"$T/tab" 2>"$T/err"
check "runs on a series of 2.3 beats" test $? -eq 0
col() { awk -v b="$1" -v c="$2" '$1 == b { print $c }' "$T/tab"; }
check "beat 2 total 60 ml ($(col 2 4))" num_close "$(col 2 4)" 60 1e-8
check "beat 2 positive 68.5714 ml ($(col 2 5))" num_close "$(col 2 5)" 68.57142857 1e-7
check "beat 2 negative -8.5714 ml ($(col 2 6))" num_close "$(col 2 6)" -8.571428571 1e-7
check "beat 2 mean 4.5 L/min ($(col 2 8))" num_close "$(col 2 8)" 4.5 1e-9
check "beat 2 Q_max 300 ml/s ($(col 2 9))" num_close "$(col 2 9)" 300 1e-7
check "partial third beat is flagged" grep -q '^# partial beat: 0.24 s of 0.8' "$T/tab"
check "partial beat ends at 1.84 s" num_close "$(col 3 3)" 1.84 1e-12
check "summary of 1 beat after the first" grep -q '^# summary: mean per beat over 1 complete beat after the first' "$T/tab"
check "summary total 60 ml" num_close "$(col all 4)" 60 1e-8
check "summary forward mean 150 ml/s" num_close "$(col all 10)" 150 1e-6

# The paper's Reynolds numbers: Q_max = 334.5 ml/s, forward mean 122.2 ml/s.
awk 'BEGIN { print "0 1 122.2"; print "0.4 1 122.2"; print "0.40001 1 334.5"; print "0.40002 1 122.2";
	print "0.79999 -1 122.2"; print "0.8 -1 0" }' >"$T/re"
$F --paper-ring "$T/re" >"$T/tab"
check "Re_max 2706 with the paper's ring ($(col all 11))" num_close "$(col all 11)" 2706 0.5
$F --area 10.99 --mean-radius 1.78 "$T/re" >"$T/tab"
check "Re_max 2709 with A = 10.99, rbar = 1.78 ($(col all 11))" num_close "$(col all 11)" 2708.9 0.1
check "header states the geometry" grep -q '^# period 0.8 s; ring area 10.99 cm^2, mean radius 1.78 cm; rho 1 g/cm^3, mu 0.04 P' "$T/tab"
$F "$T/re" >"$T/tab"
check "default: the continuous default ring (10.2575 cm^2)" grep -q 'ring area 10.2575 cm^2, mean radius 1.87329 cm' "$T/tab"
$MVBIN/mv-ring -N 256 >"$T/ring.mv"
$F --ring "$T/ring.mv" "$T/re" >"$T/tab"
check "--ring: polygon area and arc-length mean" grep -q 'ring area 10.2562 cm^2, mean radius 1.87056 cm' "$T/tab"
check "stdin works" sh -c "$F --rho 1.06 --mu 0.035 <'$T/re' | grep -q 'rho 1.06 g/cm^3, mu 0.035 P'"

# Sound and plot.
$F --wav "$T/s1.wav" --plot "$T/flow.png" "$T/pl" >/dev/null 2>"$T/err"
check "--wav and --plot exit 0" test $? -eq 0
n=$(wc -c <"$T/s1.wav")
check "WAV: 44 + 2 x 81145 bytes for 1.84 s ($n)" test "$n" -eq $((44 + 2 * 81145))
check "PNG written" sh -c "head -c 8 '$T/flow.png' | od -An -c | grep -q 'P   N   G'"

# Failures: exit 1, nothing on stdout, the line named.
printf '0 1 2\n0.2 1 2\n0.1 1 2\n' >"$T/in"
expect_fail "non-monotone time" 1 '^mv-flux: <stdin>:3: time 0.1.* does not follow 0.2.*: times must increase' $F
printf '0 1 2\n0.1 1\n' >"$T/in"
expect_fail "missing column" 1 "^mv-flux: <stdin>:2: expected 't\\[s\\] dp\\[mmHg\\] Q\\[ml/s\\]', got 2 columns" $F
printf '0 1 2\n0.1 1 NaN\n' >"$T/in"
expect_fail "NaN" 1 "^mv-flux: <stdin>:2: expected a finite number, got 'NaN'" $F
printf '# empty\n' >"$T/in"
expect_fail "empty series" 1 'needs at least two' $F
printf '0 1 2\n0.5 1 2\n' >"$T/in"
expect_fail "--skip-first with one beat" 1 'no complete beat after the first' $F --skip-first
printf '0 1 2\n0.4 1 2\n0.8 1 2\n' >"$T/in"
expect_fail "--wav without systole" 1 'no flow while dp < 0' $F --wav "$T/x.wav"
check "... and no WAV left behind" test ! -e "$T/x.wav"
rm -f "$T/in"
expect_fail "bad --period" 2 '^mv-flux: --period 0: expected a number > 0 \(s\)' $F --period 0 "$T/pl"
expect_fail "missing file" 1 '^mv-flux: /nonexistent: No such file' $F /nonexistent
expect_fail "bad ring file" 1 '^mv-flux: ' $F --ring /nonexistent "$T/pl"
$F -h >"$T/h"
check "-h to stdout" grep -q '^usage: mv-flux' "$T/h"
