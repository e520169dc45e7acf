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
check "tie kappa 2e4 tau/(256 N)/3 = 1.9726912879e6 at N = 32 (mv-model(7) section 7.3)" num_close "$1" 1972691.2879 0.01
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
expect_fail "--layers 0" 2 'mv-thicken: --layers 0: expected a whole number in 1..1000' "$MVBIN/mv-thicken" --layers 0
expect_fail "--spacing x" 2 'mv-thicken: --spacing x: expected a number > 0' "$MVBIN/mv-thicken" --spacing x

# --partition (mv-model(7) section 7.2): every partition point a target, the run's
# extra tie at the first partition vertex
"$MVBIN/mv-thicken" -q --partition "$T/r.mv" >"$T/p.mv"
np=$(awk '/^vertices /{s=1; for (i = 3; i <= NF; i++) if ($i == "region") c = i - 2; next} /^links /{s=0} s && $c ~ /^net_/ {n++} END {print n / 3}' "$T/p.mv")
set -- $(counts "$T/p.mv")
check "--partition: targets 3 (N + 8 + $np partition points)" test "$3" -eq $((3 * (40 + np)))
check "--partition: partition vertices not tied" test "$(grep -c ' tie linear ' "$T/p.mv")" -eq $((2 * nv))
"$MVBIN/mv-thicken" -q --run --partition "$T/r.mv" >"$T/pr.mv"
check "--run --partition: n_v + 1 ties per layer pair" test "$(grep -c ' tie linear ' "$T/pr.mv")" -eq $((2 * (nv + 1)))
expect_fail "--rays bad" 2 'mv-thicken: --rays sideways: expected run or paper' "$MVBIN/mv-thicken" --rays sideways
# a net too large to hold is refused before any point is made (--box 1e300
# went on until the memory ran out)
expect_fail "--partition --box 1e300 is refused" 1 \
	'^mv-thicken: partition: box 1e\+300 cm at ds [0-9.e+-]+ cm is [0-9.e+-]+ net points a side: more than 4096' \
	"$MVBIN/mv-thicken" -q --partition --box 1e300 "$T/r.mv"

# mv-model(7) section 7.5: the papillary roots' targets move (section motion, column moving)
motion() { awk '/^motion /{n = $2; next} n > 0 && !/^#/ {print $1, $2, $3, $4; n--}' "$1"; }
# moving targets: "count on-papillary per-layer counts"
moving() {
	awk '/^vertices /{s = "v"; for (i = 3; i <= NF; i++) c[$i] = i - 2; next}
	     /^targets /{s = "t"; for (i = 3; i <= NF; i++) d[$i] = i - 2; next}
	     /^[a-z]+ [0-9]+ /{s = ""} /^#/ {next}
	     s == "v" {reg[nv] = $c["region"]; lay[nv++] = $c["layer"]}
	     s == "t" && d["moving"] && $d["moving"] == 1 {n++; v = $d["vertex"]; p += reg[v] == "papillary"; per[lay[v]]++}
	     s == "t" && reg[$d["vertex"]] == "papillary" {roots++}
	     END {print n + 0, p + 0, per[0] + 0, per[1] + 0, per[2] + 0, roots + 0}' "$1"
}
motion "$T/p.mv" >"$T/mrows"
check "--partition: a motion section with the paper's rows" \
	awk 'NR == 1 {ok = $1 == 0 && $2 == 0 && $3 == 0 && $4 == 0} NR == 2 {ok = ok && $1 == 0.1 && $2 == 1.25 && $3 == 0 && $4 == 0.25}
	     NR == 3 {ok = ok && $1 == 0.46 && $2 == 1.25 && $3 == 0 && $4 == 0.25} NR == 4 {ok = ok && $1 == 0.5 && $2 == 0 && $3 == 0 && $4 == 0}
	     NR == 5 {ok = ok && $1 == 0.8 && $2 == 0 && $3 == 0 && $4 == 0} END {exit !(ok && NR == 5)}' "$T/mrows"
set -- $(moving "$T/p.mv")
check "--partition: 24 moving targets ($1), all papillary ($2), 8 per layer ($3 $4 $5), every root target ($6)" \
	test "$1" -eq 24 -a "$2" -eq 24 -a "$3" -eq 8 -a "$4" -eq 8 -a "$5" -eq 8 -a "$6" -eq 24
"$MVBIN/mv-thicken" -q --partition --papillary-still "$T/r.mv" >"$T/still.mv"
check "--papillary-still: no motion section" sh -c "! grep -q '^motion ' '$T/still.mv'"
check "--papillary-still: no moving column" sh -c "grep '^targets ' '$T/still.mv' | grep -vq moving"
# the moving stream less its motion section and moving column
grep -v '^#' "$T/still.mv" >"$T/a"
grep -v '^#' "$T/p.mv" | awk '/^motion /{skip = 1; next} /^end/ {skip = 0} skip {next}
	/^targets /{t = 1; sub(/ moving$/, ""); print; next} /^[a-z]+ [0-9]+ / {t = 0} t {sub(/ [01]$/, "")} {print}' >"$T/b"
check "--papillary-still: otherwise the same stream" cmp -s "$T/a" "$T/b"
"$MVBIN/mv-thicken" --papillary-shift 1,-2,0.5 --papillary-times 0.05,0.15,0.3,0.4,1 "$T/r.mv" >"$T/shift.mv"
check "--papillary-shift 1,-2,0.5 --papillary-times 0.05,...,1: rows 0, T0 still, then the shift" \
	test "$(motion "$T/shift.mv" | tr '\n' ' ')" = "0 0 0 0 0.050000000000000003 0 0 0 0.14999999999999999 1 -2 0.5 0.29999999999999999 1 -2 0.5 0.40000000000000002 0 0 0 1 0 0 0 "
expect_fail "--papillary-times not increasing" 2 \
	'^mv-thicken: --papillary-times 0,0.2,0.1,0.5,0.8: expected five increasing times T0,T1,T2,T3,T4 >= 0 \(s\)' \
	"$MVBIN/mv-thicken" --papillary-times 0,0.2,0.1,0.5,0.8 "$T/r.mv"
expect_fail "--papillary-times four" 2 '^mv-thicken: --papillary-times 0,0.1,0.46,0.5: expected five' \
	"$MVBIN/mv-thicken" --papillary-times 0,0.1,0.46,0.5 "$T/r.mv"
expect_fail "--papillary-times negative" 2 '^mv-thicken: --papillary-times -0.1,0.1,0.46,0.5,0.8: expected' \
	"$MVBIN/mv-thicken" --papillary-times -0.1,0.1,0.46,0.5,0.8 "$T/r.mv"
expect_fail "--papillary-shift two numbers" 2 '^mv-thicken: --papillary-shift 1,,2: expected three numbers DX,DY,DZ \(cm\)' \
	"$MVBIN/mv-thicken" --papillary-shift 1,,2 "$T/r.mv"
expect_fail "--papillary-shift four numbers" 2 '^mv-thicken: --papillary-shift 1,2,3,4: expected three' \
	"$MVBIN/mv-thicken" --papillary-shift 1,2,3,4 "$T/r.mv"

# mv-model(7) section 7.2-7.8 counts on the real unloaded valve, when it can be made.
# The check values are the authors' run's, so the run's collagen law is
# used (the paper's law moves the unloaded valve by up to 7e-8 cm, enough to
# move the first ray point by 1e-9 cm).  mv-model(7)'s paper-direction ray
# counts come from an independent implementation that we do not match
# exactly (113/487 here against 115/469, with the same angle statistics
# between the two directions, max 6.6 and mean 2.4 degrees): those counts
# are checked to 5 %.
if [ -x "$MVBIN/mv-constitute" ] && [ -x "$MVBIN/mv-equilibrium" ]; then
	for case in "32 450 112 115 666 538 2398" "64 1905 496 469 3237 1798 9937"; do
		set -- $case
		"$MVBIN/mv-ring" -N "$1" | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q | "$MVBIN/mv-constitute" -q --law collagen_run |
			"$MVBIN/mv-remesh" -q >"$T/u$1.mv"
		"$MVBIN/mv-thicken" --run --partition "$T/u$1.mv" >"$T/v$1.mv" 2>"$T/n$1"
		"$MVBIN/mv-thicken" --run --partition --rays paper "$T/u$1.mv" 2>"$T/m$1" >/dev/null
		set -- "$@" $(counts "$T/v$1.mv")
		check "N $1: $2 vertices per layer" test "$8" -eq $((3 * $2))
		check "N $1: $3 ray points (run)" grep -q " $3 ray," "$T/n$1"
		check "N $1: targets $5" test "${10}" -eq "$5"
		check "N $1: $6 run ties, $7 springs" test "$(grep -c ' tie linear ' "$T/v$1.mv")" -eq "$6" -a "$9" -eq "$7"
		paper=$(grep -o '[0-9]* ray,' "$T/m$1" | cut -d' ' -f1)
		check "N $1: ray points with the paper's direction ($paper) within 5 % of $4, not the run's $3" \
			awk -v p="$paper" -v w="$4" -v r="$3" 'BEGIN { d = p - w; if (d < 0) d = -d; exit !(d <= 0.05 * w && p != r) }'
	done
	awk '/^vertices /{s=1; next} s && !/^#/ {if (n++ == 300) {print $1, $2, $3; exit}}' "$T/v32.mv" >"$T/first"
	check "N 32: first ray point is vertex 300 at (0.83826468588632, -2.31117124577001, 0)" \
		awk '{ exit !(($1 - 0.83826468588632)^2 + ($2 + 2.31117124577001)^2 < 1e-20 && $3 == 0) }' "$T/first"
fi
