# mv-remesh: mv-model(7) section 7.1 on a collagen stream: piece lengths, counts,
# a second pass changes nothing, --dx = 2 --ds, and its failures.  The
# count table of mv-model(7) section 7.1 needs the real unloaded valve: that part
# runs when bin/mv-constitute exists, else the counts are checked on the
# synthetic collagen stream against an independent awk count.
. tests/cli/lib.sh
# every link's length, of a stream on stdin
lengths() {
	awk 'BEGIN {m = 0} /^vertices /{s="v"; n=$2; for (i = 3; i <= NF; i++) c[$i] = i - 2; next}
	     /^links /{s="l"; n=$2; for (i = 3; i <= NF; i++) d[$i] = i - 2; next}
	     /^#/ {next}
	     s == "v" && n > 0 {x[m] = $c["x"]; y[m] = $c["y"]; z[m] = $c["z"]; m++; n--; next}
	     s == "l" && n > 0 {a = $d["a"]; b = $d["b"];
	         print sqrt((x[b]-x[a])^2 + (y[b]-y[a])^2 + (z[b]-z[a])^2); n--}'
}
# expected SPLIT NEW for ds $1 from the lengths on stdin
expected() { awk -v ds="$1" '{ n = int($1 / ds); if (n >= 2) { s++; p += n - 1 } } END { print s + 0, p + 0 }'; }
counts() { awk '/^vertices /{v=$2} /^links /{l=$2} END {print v, l}' "$1"; }

"$MVBIN/mv-ring" -N 64 | "$MVBIN/mv-mesh" | awk -f tests/cli/collagen.awk >"$T/c.mv"
ds=$(awk '/^radius /{r=$2} /^N /{n=$2} END {printf "%.17g", 2 * 3.14159265358979324 * r / n}' "$T/c.mv")
"$MVBIN/mv-remesh" "$T/c.mv" >"$T/r.mv" 2>"$T/note"
check "runs on a collagen stream" test -s "$T/r.mv"
set -- $(lengths <"$T/c.mv" | expected "$ds")
check "summary: $1 links split, $2 new vertices (independent count)" grep -q "ds 0.2148578511 cm: $1 links split, $2 new vertices" "$T/note"
set -- $(counts "$T/c.mv") $(counts "$T/r.mv") $2
check "vertices and links grow by the new vertices" test $(($3 - $1)) -eq $(($4 - $2))
lengths <"$T/r.mv" >"$T/len"
check "no link reaches 2 ds" awk -v ds="$ds" 'BEGIN { m = 0 } { if ($1 > m) m = $1 } END { exit !(m < 2 * ds) }' "$T/len"
check "ds recorded" grep -q "^ds 0.214857851086" "$T/r.mv"
check "total rest length unchanged" num_close \
	"$(awk '/^links /{s=1; for (i = 3; i <= NF; i++) if ($i == "rest") c = i - 2; next} s && NF > 5 {t += $c} END {printf "%.15g", t}' "$T/c.mv")" \
	"$(awk '/^links /{s=1; for (i = 3; i <= NF; i++) if ($i == "rest") c = i - 2; next} s && NF > 5 {t += $c} END {printf "%.15g", t}' "$T/r.mv")" 1e-9
"$MVBIN/mv-remesh" -q "$T/r.mv" | grep -v '^#' >"$T/rr"
check "remeshing twice changes nothing" sh -c "grep -v '^#' '$T/r.mv' | cmp -s - '$T/rr'"
"$MVBIN/mv-remesh" -q --dx 0.09375 "$T/c.mv" | grep -v '^#' >"$T/dx"
"$MVBIN/mv-remesh" -q --ds 0.046875 "$T/c.mv" | grep -v '^#' >"$T/ds"
check "--dx 0.09375 is --ds 0.046875" cmp -s "$T/dx" "$T/ds"
set -- $(lengths <"$T/c.mv" | expected 0.046875)
check "--ds 0.046875: $2 new vertices" test $(($(awk '/^vertices /{print $2}' "$T/ds") - $(awk '/^vertices /{print $2}' "$T/c.mv"))) -eq "$2"

expect_fail "--ds and --dx together" 2 'mv-remesh: --ds and --dx exclude each other' "$MVBIN/mv-remesh" --ds 0.1 --dx 0.2
expect_fail "negative ds" 2 'mv-remesh: --ds -1: expected a number > 0' "$MVBIN/mv-remesh" --ds -1
"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" >"$T/in"
expect_fail "design law refused" 1 '^mv-remesh: links row [0-9]+ \(line [0-9]+\): law decreasing.*only collagen links' "$MVBIN/mv-remesh"
rm -f "$T/in"

# mv-model(7) section 7.1 counts on the real unloaded valve (run's ds = 2 pi r/N)
if [ -x "$MVBIN/mv-constitute" ] && [ -x "$MVBIN/mv-equilibrium" ]; then
	for case in "32 24 28" "64 87 162"; do
		set -- $case
		"$MVBIN/mv-ring" -N "$1" | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" | "$MVBIN/mv-constitute" |
			"$MVBIN/mv-remesh" 2>"$T/note$1" >/dev/null
		check "N $1 unloaded valve: $2 links split, $3 new points (mv-model(7) section 7.1)" \
			grep -q ": $2 links split, $3 new vertices" "$T/note$1"
	done
else
	"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | awk -f tests/cli/collagen.awk |
		"$MVBIN/mv-remesh" 2>"$T/note32" >/dev/null
	set -- $("$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | lengths | expected 0.42971570217276334)
	check "N 32 synthetic stream (no mv-constitute yet): $1 split, $2 new" grep -q ": $1 links split, $2 new vertices" "$T/note32"
fi
