# mv-thicken: counts, layer offsets, the default spacing from mv-remesh's
# ds, the run's variant, targets, and failures.
. tests/cli/lib.sh
counts() { awk '/^(vertices|links|targets) /{printf "%s ", $2} END {print ""}' "$1"; }
"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | awk -f tests/cli/collagen.awk | "$MVBIN/mv-remesh" -q >"$T/r.mv"
"$MVBIN/mv-thicken" "$T/r.mv" >"$T/t.mv"
set -- $(counts "$T/r.mv") $(counts "$T/t.mv")
nv=$1 nl=$2
check "3 layers: vertices 3 x $nv" test "$3" -eq $((3 * nv))
check "links 3 x $nl + 2 x $nv ties" test "$4" -eq $((3 * nl + 2 * nv))
check "targets 3 (N + 8) = 120" test "$5" -eq 120
check "spacing defaults to the remesh ds" grep -q '^spacing 0.42971570217276' "$T/t.mv"
# vertex nv + 5 (layer 1) lies ds below vertex 5 (layer 0)
z() { awk -v r="$2" '/^vertices /{s=1; for (i = 3; i <= NF; i++) if ($i == "z") c = i - 2; n = -1; next} s && !/^#/ {n++; if (n == r) {print $c; exit}}' "$1"; }
check "layer 1 is shifted by -ds in z" num_close "$(z "$T/t.mv" $((nv + 5)))" "$(awk -v z="$(z "$T/t.mv" 5)" 'BEGIN {printf "%.17g", z - 0.42971570217276334}')" 1e-14
check "layer 2 by -2 ds" num_close "$(z "$T/t.mv" $((2 * nv + 5)))" "$(awk -v z="$(z "$T/t.mv" 5)" 'BEGIN {printf "%.17g", z - 2 * 0.42971570217276334}')" 1e-14
tie() { awk '/^links /{s=1; for (i = 3; i <= NF; i++) c[$i] = i - 2; next} s && $c["region"] == "tie" {print $c["kappa"], $c["rest"]; exit}' "$1"; }
set -- $(tie "$T/t.mv")
check "tie kappa 2e4 tau/(256 N)/3 = 1.9726912879e6 at N = 32 (MODEL.md 7.3)" num_close "$1" 1972691.2879 0.01
check "tie rest = spacing" num_close "$2" 0.42971570217276334 1e-15
"$MVBIN/mv-thicken" --run "$T/r.mv" >"$T/run.mv"
set -- $(tie "$T/run.mv")
check "--run: tie rest ds" num_close "$2" 0.42971570217276334 1e-15
check "--run: spacing ds/2" grep -q '^spacing 0.214857851086' "$T/run.mv"
"$MVBIN/mv-thicken" --layers 2 --spacing 0.05 --tie-rest 0.07 --tie-stiffness 1000 "$T/r.mv" >"$T/two.mv"
set -- $(counts "$T/two.mv") $(tie "$T/two.mv")
check "--layers 2: 2 nv vertices, nv ties" test "$1" -eq $((2 * nv)) -a "$2" -eq $((2 * nl + nv))
check "--tie-stiffness 1000 over 2 layers: 500" num_close "$4" 500 1e-12
check "--tie-rest 0.07" num_close "$5" 0.07 1e-15
check "thickened stream: leaflets (layer 0) apart" sh -c "'$MVBIN/mv-info' --intersections '$T/t.mv' | grep -q '^intersections 0 '"
"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | awk -f tests/cli/collagen.awk >"$T/in"
expect_fail "no ds and no --spacing" 1 '^mv-thicken: no --spacing and no ds from mv-remesh' "$MVBIN/mv-thicken"
cp "$T/t.mv" "$T/in"
expect_fail "thickening twice" 1 'already thickened' "$MVBIN/mv-thicken"
rm -f "$T/in"
expect_fail "--layers 0" 2 'mv-thicken: --layers 0: expected an integer in 1..1000' "$MVBIN/mv-thicken" --layers 0
expect_fail "--spacing x" 2 'mv-thicken: --spacing x: expected a number > 0' "$MVBIN/mv-thicken" --spacing x
