# What a hostile tester found: crashes on absurd index columns and
# lengths, partial streams on failure, setups changed by long lines, and
# non-finite or meaningless numbers written with exit 0.  Each case: one
# message naming the program and the input line, exit status, empty stdout.
. tests/cli/lib.sh
B=$MVBIN

# --- 1. index columns are checked where they are read; remesh is bounded ---
printf 'mv 1\nvertices 3 x y z region j k\n0 0 0 anterior 1 1\n0 0 0 anterior 4611686018427387904 1\n0 0 0 posterior 1 2\nend\n' >"$T/in"
expect_fail "mv-info --intersections: j = 2^62 is refused at its line" 1 \
	'^mv-info: <stdin>:4: vertices: column j: expected an integer in 0\.\.3' "$B/mv-info" --intersections
for col in k tree node layer; do
	printf 'mv 1\nvertices 2 x y z region %s\n0 0 0 ring 1\n0 0 0 ring -1\nend\n' $col >"$T/in"
	expect_fail "column $col = -1 is refused" 1 "^mv-info: <stdin>:4: vertices: column $col: expected an integer" "$B/mv-info"
done
printf 'mv 1\nvertices 2 x y z region j\n0 0 0 ring 0.5\n0 0 0 ring 1\nend\n' >"$T/in"
expect_fail "column j = 0.5 is refused" 1 '^mv-info: <stdin>:3: vertices: column j: expected an integer' "$B/mv-info"
"$B/mv-ring" -N 32 | "$B/mv-mesh" | awk -f tests/cli/collagen.awk >"$T/c.mv"
cp "$T/c.mv" "$T/in"
expect_fail "mv-remesh --dx 1e-300 is refused, naming the link" 1 \
	'^mv-remesh: links row 1 \(line [0-9]+\): length .* more than 10000' "$B/mv-remesh" --dx 1e-300
for x in 1e308 1e5; do
	awk -v x=$x '/^vertices /{v=NR} v && NR == v + 1 {$1 = x} {print}' "$T/c.mv" >"$T/in"
	expect_fail "mv-remesh: a vertex at x = $x is refused, naming the link" 1 \
		'^mv-remesh: links row [0-9]+ \(line [0-9]+\): length .* more than 10000' "$B/mv-remesh"
done
rm -f "$T/in"

# --- 2. a stage that fails writes nothing ---
"$B/mv-ring" -N 32 >"$T/ring"
cp "$T/ring" "$T/in"
for p in ell=0 tau_pressure=0 root_div=0 leaf_length=0; do
	"$B/mv-mesh" -P $p <"$T/in" >"$T/out" 2>"$T/err"
	check "mv-mesh -P $p fails ($?) with empty stdout ($(head -1 "$T/err"))" \
		sh -c "[ -s '$T/err' ] && [ ! -s '$T/out' ]"
done
rm -f "$T/in"
