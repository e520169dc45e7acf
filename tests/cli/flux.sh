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

# --slices: the volume in each slice of a beat, exact for this series.  Per
# beat, 0.2 s slices: 30, 36.6667, -3.3333, -3.3333 ml; 0.3 s slices (the
# last one 0.2 s): 54.1667, 9.1667, -3.3333 ml.  The third beat (0.24 s)
# reaches two 0.2 s slices: 30 and 11.0667 ml.
$F --skip-first --slices 0.2 "$T/pl" >"$T/sl"
sl() { awk -v b="$1" -v c="$2" '$1 == b { print $c }' "$T/sl"; }
check "slices of 0.2 s: beat 2 v1 30 ml ($(sl 2 2))" num_close "$(sl 2 2)" 30 1e-9
check "slices of 0.2 s: beat 2 v2 36.6667 ml ($(sl 2 3))" num_close "$(sl 2 3)" 36.66666667 1e-7
check "slices of 0.2 s: beat 1 v3 -3.3333 ml ($(sl 1 4))" num_close "$(sl 1 4)" -3.333333333 1e-7
check "slices of 0.2 s: the summary v4 -3.3333 ml ($(sl all 5))" num_close "$(sl all 5)" -3.333333333 1e-7
check "slices of 0.2 s: beat 3 (0.24 s) v2 11.0667 ml ($(sl 3 3))" num_close "$(sl 3 3)" 11.06666667 1e-7
check "slices of 0.2 s: beat 3's unreached slices are nan" test "$(sl 3 4) $(sl 3 5)" = "nan nan"
check "slices: the partial beat is flagged" grep -q '^# partial beat: 0.24 s of 0.8, left out' "$T/sl"
check "slices: four columns named v1[ml] .. v4[ml]" grep -q '^# beat v1\[ml\] v2\[ml\] v3\[ml\] v4\[ml\]$' "$T/sl"
$F --slices 0.3 "$T/pl" >"$T/sl"
check "slices of 0.3 s: three, the last [0.6, 0.8]" grep -q '^# v1 \[0, 0.3\] v2 \[0.3, 0.6\] v3 \[0.6, 0.8\] s$' "$T/sl"
check "slices of 0.3 s: v1 54.1667 ml ($(sl all 2))" num_close "$(sl all 2)" 54.16666667 1e-7
check "slices of 0.3 s: v2 9.1667 ml ($(sl 2 3))" num_close "$(sl 2 3)" 9.166666667 1e-7
check "slices of 0.3 s: they add up to the beat's 60 ml" \
	num_close "$(awk '$1 == 1 { print $2 + $3 + $4 }' "$T/sl")" 60 1e-8
expect_fail "--slices 0: usage error" 2 '^mv-flux: --slices 0: expected a number > 0 \(s\)' $F --slices 0 "$T/pl"
expect_fail "--slices longer than the period: usage error" 2 '^mv-flux: --slices 1: expected at most the period 0.8 s' \
	$F --slices 1 "$T/pl"

# The paper's Reynolds numbers: Q_max = 334.5 ml/s, forward mean 122.2 ml/s.
awk 'BEGIN { print "# t dp Q"; print "0 1 122.2"; print "0.4 1 122.2"; print "0.40001 1 334.5"; print "0.40002 1 122.2";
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

# Columns by name: the series as mv-ibsim writes it, t, dp and Q among
# other columns in another order, comments before and after the header,
# gives the table of the plain series row for row.
$F --skip-first "$T/pl" | grep -v '^# mv-flux' >"$T/tab"
awk 'BEGIN { print "# mv-ibsim --scene chamber"; print "# scene x"; print "# step Q ke t leak dp"
	print "# viscosity implicit (mu dt / (rho h^2) = 0.3)" }
	!/^#/ { print NR * 25, $3, 0.5, $1, 0, $2 " # a comment" }' "$T/pl" >"$T/ib"
$F --skip-first "$T/ib" 2>"$T/err" | grep -v '^# mv-flux' >"$T/tab2"
check "columns found by name, any order, among others: the same table" cmp -s "$T/tab" "$T/tab2"
n=$(awk '!/^#/' "$T/tab2" | wc -l)
check "... of 4 rows ($n)" test "$n" -eq 4

# scripts/flow-compare.sh: several series in one plot; a series without t
# and Q named, or a failing gnuplot, leaves no picture.
C="sh scripts/flow-compare.sh"
png_file() { head -c 8 "$1" | od -An -c | grep -q 'P   N   G'; }
$C "$T/cmp.png" 0.8 "two series" plain "$T/pl" "as mv-ibsim" "$T/ib" 2>"$T/err"
check "flow-compare: two series make a PNG" png_file "$T/cmp.png"
printf '# a comment\n1 2 3\n' >"$T/nohead"
expect_fail "flow-compare: a series without a header naming t and Q" 1 'nohead: no header naming t and Q before line 2' \
	$C "$T/cmp2.png" 0.8 x a "$T/pl" b "$T/nohead"
check "flow-compare: ... and no picture" test ! -e "$T/cmp2.png" -a ! -e "$T/cmp2.png.tmp"
mkdir -p "$T/fake2" && printf '#!/bin/sh\ncat >/dev/null\nexit 3\n' >"$T/fake2/gnuplot" && chmod +x "$T/fake2/gnuplot"
expect_fail "flow-compare: gnuplot failing fails it" 1 'gnuplot failed \(exit status 3\) writing' env PATH="$T/fake2:$PATH" $C "$T/cmp3.png" 0.8 x a "$T/pl"
check "flow-compare: ... and no picture" test ! -e "$T/cmp3.png" -a ! -e "$T/cmp3.png.tmp"
expect_fail "flow-compare: a LABEL without its FLOW is a usage error" 2 '^usage: flow-compare.sh' $C "$T/x.png" 0.8 x a "$T/pl" b

# Sound and plot.
$F --wav "$T/s1.wav" --plot "$T/flow.png" "$T/pl" >/dev/null 2>"$T/err"
check "--wav and --plot exit 0" test $? -eq 0
n=$(wc -c <"$T/s1.wav")
check "WAV: 44 + 2 x 81145 bytes for 1.84 s ($n)" test "$n" -eq $((44 + 2 * 81145))
check "PNG written" sh -c "head -c 8 '$T/flow.png' | od -An -c | grep -q 'P   N   G'"
check "no temporary file left" test -z "$(ls "$T" | grep '\.tmp$')"

# Failures: exit 1, nothing on stdout, the line named.
printf '# t dp Q\n0 1 2\n0.2 1 2\n0.1 1 2\n' >"$T/in"
expect_fail "non-monotone time" 1 '^mv-flux: <stdin>:4: time 0.1.* does not follow 0.2.*: times must increase' $F
printf '# t dp Q\n0 1 2\n0.1 1\n' >"$T/in"
expect_fail "short row" 1 "^mv-flux: <stdin>:3: expected 3 columns as the header of line 1 names \(t dp Q\), got 2$" $F
printf '# t dp Q\n0 1 2\n0.1 1 2 3\n' >"$T/in"
expect_fail "long row" 1 "^mv-flux: <stdin>:3: expected 3 columns .*, got 4$" $F
printf '# t dp Q\n0 1 2\n0.1 1 NaN\n' >"$T/in"
expect_fail "NaN" 1 "^mv-flux: <stdin>:3: column 3 \(Q\): expected a finite number, got 'NaN'$" $F
printf '# step t ke dp Q\n0 0 x 1 2\n1 0.1 0 1 2\n' >"$T/in"
expect_fail "a word in a column not read" 1 "^mv-flux: <stdin>:2: column 3 \(ke\): expected a finite number, got 'x'$" $F
printf '# t dp Q\n0 1 2\n0.1 1 1e999\n' >"$T/in"
expect_fail "a number beyond doubles" 1 "^mv-flux: <stdin>:3: column 3 \(Q\): expected a finite number, got '1e999'$" $F
printf '# mv-ibsim --scene chamber ...\n# scene chamber\n# fluid 64^3\n# step t ke umax\n0 0 0 0\n25 0.0005 1 2\n' >"$T/in"
expect_fail "header without Q and dp" 1 "^mv-flux: <stdin>:4: header names no column 'dp' or 'Q' \(columns: step t ke umax\)$" $F
printf '# step t dp ke umax\n0 0 1 0 0\n25 0.0005 1 1 2\n' >"$T/in"
expect_fail "header without Q" 1 "^mv-flux: <stdin>:1: header names no column 'Q' \(columns: step t dp ke umax\)$" $F
printf '0 1 2\n0.8 1 2\n' >"$T/in"
expect_fail "no header" 1 "^mv-flux: <stdin>:1: no header names the columns: expected a line '# t dp Q' before the first row" $F
printf '# t dp Q\n# period 0.8 s (a comment: not all names)\n0 1 2\n0.8 1 2\n' >"$T/in"
check "a comment after the header" sh -c "$F <'$T/in' | grep -q '^all 0 0.8 1.6 '"
printf '# t dp Q\n# note this\n0 1 2\n0.8 1 2\n' >"$T/in"
expect_fail "the last line of names is the header" 1 "^mv-flux: <stdin>:2: header names no column 't' or 'dp' or 'Q' \(columns: note this\)" $F
printf '# t dp Q Q\n0 1 2 3\n0.8 1 2 3\n' >"$T/in"
expect_fail "Q named twice" 1 "^mv-flux: <stdin>:1: header names column 'Q' twice \(columns 3 and 4\)$" $F
printf '# t[s] dp[dyn/cm^2] Q[ml/s]\n0 1 2\n0.8 1 2\n' >"$T/in"
expect_fail "dp in another unit" 1 "^mv-flux: <stdin>:1: header gives 'dp\[dyn/cm\^2\]': dp is read in mmHg$" $F
printf '# empty\n' >"$T/in"
expect_fail "empty series" 1 'needs at least two' $F
# A series that is not a whole beat: its partial beat, and no summary row.
printf '# t dp Q\n0 1 2\n0.5 1 2\n' >"$T/in"
$F <"$T/in" >"$T/out"
check "0.5 s of a beat: exit 0, its partial beat 1 from 0 to 0.5 s, 1 ml" \
	sh -c "grep -q '^# partial beat: 0.5 s of 0.8' '$T/out' && grep -q '^1 0 0.5 1 1 0 0 ' '$T/out'"
check "... no summary row, a comment saying why" \
	sh -c "! grep -q '^all' '$T/out' && grep -q '^# summary: none, no complete beat:' '$T/out'"
$F --slices 0.1 <"$T/in" >"$T/out"
check "... --slices: its five slices of 0.2 ml, nan beyond, no mean row" \
	sh -c "grep -q '^1 0.2 0.2 0.2 0.2 0.2 nan nan nan$' '$T/out' && ! grep -q '^all' '$T/out'"
printf '# t dp Q\n0 1 2\n0.8 1 2\n1.0 1 4\n' >"$T/in"
$F --skip-first <"$T/in" >"$T/out"
check "a beat and 0.2 s, --skip-first: both rows, beat 2 partial (0.8 to 1 s, 0.6 ml), no summary" \
	sh -c "grep -q '^1 0 0.8 1.6 ' '$T/out' && grep -q '^2 0.8 1 0.6 ' '$T/out' && \
	       grep -q '^# partial beat: 0.2 s' '$T/out' && grep -q '^# summary: none, no complete beat after the first' '$T/out' && ! grep -q '^all' '$T/out'"
$F <"$T/in" >"$T/out"
check "... without --skip-first: the summary is beat 1's" grep -q '^all 0 0.8 1.6 1.6 ' "$T/out"
printf '# t dp Q\n0 1 2\n0.4 1 2\n0.8 1 2\n' >"$T/in"
expect_fail "--wav without systole" 1 'no flow while dp < 0' $F --wav "$T/x.wav"
check "... and no WAV left behind" test ! -e "$T/x.wav"
check "... nor its temporary file" test -z "$(ls "$T" | grep '\.tmp$')"

# Every number written is finite, or nothing is written.
printf '# t dp Q\n0 1 1e308\n0.4 -1 1e308\n0.8 -1 1e308\n' >"$T/in"
expect_fail "Q = 1e308: no inf in the table" 1 '^mv-flux: beat 1: [^ ]+ is inf, not a number the table can hold' $F
printf '# t dp Q\n0 1 1e308\n2 -1 1e308\n4 -1 1e308\n' >"$T/in"
expect_fail "Q = 1e308 for 4 s: the total overflows" 1 '^mv-flux: beat 1: total\[ml\] is inf' $F --period 4
printf '# t dp Q\n0 1 5e307\n0.4 -1 5e307\n0.8 -1 5e307\n' >"$T/in"
expect_fail "Q = 5e307: Re_max overflows" 1 '^mv-flux: beat 1: Re_max is inf' $F
$MVBIN/mv-ring -N 16 | awk '$4 == "ring" { $2 = 0 } 1' >"$T/flat.mv"
expect_fail "a flat ring: area 0" 1 "^mv-flux: $T/flat.mv: ring area 0 cm\^2, mean radius 0.9278.* cm: expected both finite and > 0" $F --ring "$T/flat.mv" "$T/pl"
$MVBIN/mv-ring -N 16 | sed 's/^radius .*/radius 0/' >"$T/r0.mv"
expect_fail "--paper-ring of radius 0" 1 "^mv-flux: $T/r0.mv: ring area 0 cm\^2, mean radius 0 cm" $F --paper-ring --ring "$T/r0.mv" "$T/pl"

# Side outputs: checked before any work, never mixed into the table,
# renamed into place only when all went well.
expect_fail "--plot into a missing directory" 1 '^mv-flux: --plot /nonexistent/x.png: cannot write /nonexistent/x.png.tmp: No such file or directory$' sh -c "$F --plot /nonexistent/x.png <'$T/pl'"
expect_fail "... checked before the input is read" 1 '^mv-flux: --plot /nonexistent/x.png: ' $F --plot /nonexistent/x.png /nonexistent
expect_fail "--wav into a directory" 1 "^mv-flux: --wav $T: is a directory$" $F --wav "$T" "$T/pl"
expect_fail "--plot name with a quote" 2 '^mv-flux: --plot a"b.png: the name holds a quote' $F --plot 'a"b.png' "$T/pl"
mkdir "$T/fake"
printf '#!/bin/sh\ncat >/dev/null\necho PNGDATA\nexit 3\n' >"$T/fake/gnuplot"
chmod +x "$T/fake/gnuplot"
echo old >"$T/keep.wav"
expect_fail "gnuplot failing: its exit status, its stdout not ours" 1 '^mv-flux: plot: gnuplot failed writing .*/p.png \(exit status 3\)$' env PATH="$T/fake:$PATH" $F --wav "$T/keep.wav" --plot "$T/p.png" "$T/pl"
check "... the WAV asked for is not replaced" test "$(cat "$T/keep.wav")" = old
check "... no PNG and no temporary file" test ! -e "$T/p.png" -a -z "$(ls "$T" | grep '\.tmp$')"
awk 'BEGIN { print "# t dp Q"; for (i = 0; i <= 40000; i++) print i * 1e-4, -1, i % 7 }' >"$T/long"
printf '#!/bin/sh\nexit 5\n' >"$T/fake/gnuplot"
expect_fail "gnuplot gone before reading: no SIGPIPE death" 1 '\(exit status 5\)$' env PATH="$T/fake:$PATH" $F --plot "$T/p.png" "$T/long"
printf '#!/bin/sh\ncat >/dev/null\n' >"$T/fake/gnuplot"
expect_fail "gnuplot exiting 0 without a PNG" 1 '^mv-flux: plot: gnuplot exited 0 but wrote no whole PNG' env PATH="$T/fake:$PATH" $F --plot "$T/p.png" "$T/pl"
check "... no PNG left" test ! -e "$T/p.png"
expect_fail "no gnuplot" 1 '^mv-flux: plot: cannot run gnuplot \(exit status 127' env PATH=/nonexistent $F --plot "$T/p.png" "$T/pl"
# A WAV cut short by the file size limit: killed (SIGXFSZ) or told (EFBIG),
# nothing under the name asked for.
sh -c 'ulimit -f 20; exec "$0" --wav "$1" "$2"' $F "$T/k.wav" "$T/pl" >/dev/null 2>&1
check "a kill while writing the WAV leaves no k.wav" test ! -e "$T/k.wav"
rm -f "$T"/k.wav.tmp
expect_fail "a write error on the WAV" 1 '^mv-flux: --wav .*/k.wav: .*k.wav.tmp: write error$' sh -c 'ulimit -f 20; trap "" XFSZ; exec "$0" --wav "$1" "$2"' $F "$T/k.wav" "$T/pl"
check "... no k.wav nor temporary file" test ! -e "$T/k.wav" -a -z "$(ls "$T" | grep '\.tmp$')"
rm -f "$T/in"
expect_fail "bad --period" 2 '^mv-flux: --period 0: expected a number > 0 \(s\)' $F --period 0 "$T/pl"
expect_fail "missing file" 1 '^mv-flux: /nonexistent: No such file' $F /nonexistent
expect_fail "bad ring file" 1 '^mv-flux: ' $F --ring /nonexistent "$T/pl"
$F -h >"$T/h"
check "-h to stdout" grep -q '^usage: mv-flux' "$T/h"

# a simulation's rows end a step past the beat: no partial beat of a few us
awk 'BEGIN { print "# t dp Q"; for (i = 0; i <= 1601; i++) { t = i * 0.0009995; u = t - 0.8 * int(t / 0.8); print t, (u < 0.45 ? 5 : -100), (u < 0.45 ? 100 : -2) } }' >$T/steps
$F $T/steps >$T/steps.out
check "rows ending half a sample past 2 beats: 2 beats, no third" \
	sh -c "[ \$(grep -c '^[0-9]' $T/steps.out) = 2 ] && grep -q 'over 2 complete beats' $T/steps.out"
