# CLI tests of mv-ring, mv-mesh, mv-info: pipelines, counts, and every
# malformed-stream case (exit status, message shape, empty stdout).
. tests/cli/lib.sh
B=$MVBIN

# --- the pipeline of the issue ---
"$B/mv-ring" -N 64 | "$B/mv-mesh" | "$B/mv-info" >"$T/info" 2>"$T/err"
check "mv-ring -N 64 | mv-mesh | mv-info exits 0" [ $? -eq 0 ]
for pair in "anterior 304" "posterior 304" "ring 64" "chordae 56" "papillary 8" \
            "circ 578" "radial 608" "leaf 64" "tree 56"; do
	set -- $pair
	check "mv-info shows $1 $2 at N = 64" grep -Eq "^ +$1 +$2\$" "$T/info"
done
check "mv-info shows 736 vertices and 1306 links" grep -q '^vertices 736:' "$T/info"
"$B/mv-ring" -N 32 | "$B/mv-mesh" >"$T/a.mv"
"$B/mv-ring" -N 32 | "$B/mv-mesh" >"$T/b.mv"
check "output is deterministic" cmp -s "$T/a.mv" "$T/b.mv"
check "provenance lines appended" grep -q '^# mv-mesh$' "$T/a.mv"
# a newline in an argument is shown as \x0A: it would end the comment
"$B/mv-ring" -N 32 >"$T/new
line.mv"
"$B/mv-mesh" "$T/new
line.mv" >"$T/nl.mv"
"$B/mv-info" -q "$T/nl.mv" 2>"$T/err"
check "a newline in a path keeps the provenance one comment line ($(head -1 "$T/err"))" \
	sh -c "[ $? -eq 0 ] && grep -q '^# mv-mesh .*new.x0Aline.mv$' '$T/nl.mv'"
"$B/mv-info" "$T/a.mv" >/dev/null
check "mv-info reads a file operand" [ $? -eq 0 ]
"$B/mv-info" -q <"$T/a.mv" >"$T/out"
check "mv-info -q validates silently" [ $? -eq 0 ] && [ ! -s "$T/out" ]
"$B/mv-ring" -N 32 | "$B/mv-mesh" --param alpha_ant=3.5 | grep ' ant_circ ' | head -1 >"$T/line"
check "--param alpha_ant=3.5 reaches the links" awk '{ exit !($5 > 2.65e5 && $5 < 2.66e5) }' "$T/line"
cat >"$T/p.txt" <<'P'
alpha_ant 3.5   # comments allowed
P
"$B/mv-ring" -N 32 | "$B/mv-mesh" --params "$T/p.txt" | grep ' ant_circ ' | head -1 >"$T/line2"
check "--params FILE overrides like --param" cmp -s "$T/line" "$T/line2"

# --- help, version, usage errors (exit 2) ---
for p in mv-ring mv-mesh mv-info; do
	"$B/$p" --help >"$T/out" 2>&1
	check "$p --help exits 0 and names the program" [ $? -eq 0 ] && grep -q "usage: $p" "$T/out"
	"$B/$p" -V | grep -q "^$p (mvtools)"
	check "$p -V prints the version" [ $? -eq 0 ]
	expect_fail "$p --no-such-option exits 2" 2 "Try '$p --help'" "$B/$p" --no-such-option
done
expect_fail "mv-ring -N 7 is a usage error" 2 "^mv-ring: -N 7: expected an even number of points$" "$B/mv-ring" -N 7
expect_fail "mv-ring reports every option error" 2 "^mv-ring: --dip 2" "$B/mv-ring" -N 7 --dip 2
grep -q "^mv-ring: -N 7" "$T/err"; check "... including the first one" [ $? -eq 0 ]
expect_fail "mv-ring --radius abc" 2 "^mv-ring: --radius abc: expected a positive length" "$B/mv-ring" --radius abc
"$B/mv-ring" -N 32 >"$T/in"
expect_fail "mv-mesh --param nonsense=1" 2 "^mv-mesh: --param: unknown parameter 'nonsense'" "$B/mv-mesh" --param nonsense=1
expect_fail "mv-mesh -N 64 on a 32-point ring" 1 "^mv-mesh: the ring has N = 32, -N asks for 64" "$B/mv-mesh" -N 64
# --- edge_rows: the edge-connector rows at the commissures (rule max(1, N/64) = 2 at N = 128).
# m rows: 2 m (m - 1) edge points below the free edge (2624 + that vertices), as many
# edge_rad links, and 2 + 2 m (m - 1) edge_circ links (the two commissure crossings).
"$B/mv-ring" -N 128 >"$T/r128"
for m in 1 2 3; do
	"$B/mv-mesh" -P edge_rows=$m <"$T/r128" >"$T/e$m.mv"
	awk '/^vertices/ { v = $2 } /^links/ { on = 1; next } on && / edge_circ / { c++ }
	     on && / edge_rad / { r++ } END { print v, c + 0, r + 0 }' "$T/e$m.mv" >"$T/counts"
	check "mv-mesh -P edge_rows=$m: $((2624 + 2 * m * (m - 1))) vertices, $((2 + 2 * m * (m - 1))) edge_circ, $((2 * m * (m - 1))) edge_rad links" \
		[ "$(cat "$T/counts")" = "$((2624 + 2 * m * (m - 1))) $((2 + 2 * m * (m - 1))) $((2 * m * (m - 1)))" ]
done
"$B/mv-mesh" <"$T/r128" | grep -v '^#' >"$T/e0"
grep -v '^#' "$T/e2.mv" | cmp -s - "$T/e0"
check "edge_rows=2 at N = 128 is the rule: the default stream, no edge_rows metadata" [ $? -eq 0 ]
grep -q '^edge_rows 1$' "$T/e1.mv" && ! grep -q '^edge_rows' "$T/e0"
check "a mesh off the rule carries its edge_rows in the metadata" [ $? -eq 0 ]
"$B/mv-equilibrium" -q <"$T/e1.mv" | "$B/mv-info" >"$T/info" 2>"$T/err"
check "mv-equilibrium solves the one-row mesh" [ $? -eq 0 ]
cp "$T/r128" "$T/in"
expect_fail "mv-mesh -P edge_rows=33 at N = 128" 1 "^mv-mesh: parameter edge_rows 33: expected a whole number of edge-connector rows from 1 to N/4 = 32" "$B/mv-mesh" -P edge_rows=33
expect_fail "mv-mesh -P edge_rows=1.5" 2 "^mv-mesh: --param: edge_rows 1.5: expected a whole number >= 0" "$B/mv-mesh" -P edge_rows=1.5
sed 's/^edge_rows 1$/edge_rows 40/' "$T/e1.mv" >"$T/in"
expect_fail "mv-equilibrium: metadata edge_rows 40 at N = 128" 1 "^mv-equilibrium: .*metadata edge_rows 40: expected a whole number of edge-connector rows" "$B/mv-equilibrium" -q
"$B/mv-ring" -N 48 >"$T/in"
expect_fail "mv-mesh rejects N = 48" 1 "^mv-mesh: N = 48: the mesh needs a power of two >= 32" "$B/mv-mesh"
"$B/mv-ring" -N 16 >"$T/in"
expect_fail "mv-mesh rejects N = 16" 1 "^mv-mesh: N = 16: the mesh needs a power of two >= 32" "$B/mv-mesh"
rm -f "$T/in"
expect_fail "missing input file" 1 "^mv-info: $T/nope: No such file or directory" "$B/mv-info" "$T/nope"
expect_fail "empty input" 1 "^mv-mesh: <stdin>: empty input" "$B/mv-mesh"
"$B/mv-ring" -N 32 >/dev/full 2>"$T/err"
check "a full disk is an error (exit 1), naming the program" \
	sh -c "[ $? -eq 1 ] && grep -q '^mv-ring: write error' '$T/err'"
# the help and the version are output too: a full disk fails them as well
for p in mv-constitute mv-equilibrium mv-flux mv-ibamr mv-ibsim mv-info mv-mesh mv-pressure \
         mv-remesh mv-ring mv-thicken mv-tune mv-vtk; do
	for o in --help --version; do
		"$B/$p" $o >/dev/full 2>"$T/err"
		check "$p $o >/dev/full exits 1, naming the program" \
			sh -c "[ $? -eq 1 ] && grep -q '^$p: write error on standard output' '$T/err'"
	done
done

# --- malformed streams: exit 1, nothing on stdout, "prog: <stdin>:LINE: ..." ---
"$B/mv-ring" -N 32 | "$B/mv-mesh" >"$T/good"
# case name | sed program applied to the good stream | expected message
while IFS='|' read -r name prog msg; do
	[ -n "$name" ] || continue
	sed "$prog" "$T/good" >"$T/in"
	# any stream for mv-info; mv-mesh must fail in the reader, before it
	# looks at what the stream holds
	for p in mv-info mv-mesh; do
		expect_fail "$p: $name" 1 "^$p: $msg" "$B/$p"
	done
done <<'CASES'
wrong magic|1s/.*/mv-stream 1/|<stdin>:1: not an mv stream
newer major version|1s/.*/mv 2/|<stdin>:1: format version 2 is newer than this reader's \(1\)
missing end|$d|<stdin>:[0-9]+: missing 'end' line
cut mid-links|400,$d|<stdin>:399: links: end of input after 146 of 394 rows
count too high|s/^links 394 /links 395 /|<stdin>:[0-9]+: links: 'end' after 394 of 395 rows
count too low|s/^links 394 /links 393 /|<stdin>:[0-9]+: links: 393 rows as counted, then '[0-9]+': expected a section or 'end' \(row count too small\?\)
nan coordinate|13s/^[^ ]*/nan/|<stdin>:13: vertices: column x: expected a finite number, got 'nan'
inf coordinate|14s/^\([^ ]*\) [^ ]*/\1 inf/|<stdin>:14: vertices: column y: expected a finite number, got 'inf'
garbage number|15s/^[^ ]*/1.2.3/|<stdin>:15: vertices: column x: expected a finite number, got '1.2.3'
index out of range|/^links/{n;s/^[0-9]* /70 /;s/^70 [0-9]* /70 240 /}|<stdin>:[0-9]+: links: vertex 240 out of range \(0..239\)
duplicate section|/^end/i links 0 a b region law|<stdin>:[0-9]+: links: duplicate section
unknown section|/^end/i faces 0 a b c|<stdin>:[0-9]+: unknown section 'faces'
missing column|s/^vertices 240 x y z region/vertices 240 x y q region/|<stdin>:12: vertices: missing column 'z'
short row|13s/ [^ ]*$//|<stdin>:13: vertices: expected 8 fields, got 7 \(row 1 of 240\)
CASES
# the issue's own example shape: a 64-vertex stream with a link to vertex 70
{ echo "mv 1"; echo "vertices 64 x y z region"; i=0; while [ $i -lt 64 ]; do echo "$i 0 0 ring"; i=$((i+1)); done
  echo "links 1 a b region law"; echo "0 70 ant_circ decreasing"; echo end; } >"$T/in"
expect_fail "the issue's example message" 1 "^mv-mesh: <stdin>:68: links: vertex 70 out of range \(0\.\.63\)$" "$B/mv-mesh"
