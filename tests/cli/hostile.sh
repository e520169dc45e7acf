# What a hostile tester found: crashes on absurd index columns and
# lengths, partial streams on failure, setups changed by long lines, and
# non-finite or meaningless numbers written with exit 0.  Each case: one
# message naming the program and the input line, exit status, empty stdout.
. tests/cli/lib.sh
B=$MVBIN

# --- 1. index columns are checked where they are read; remesh is bounded ---
printf 'mv 1\nvertices 3 x y z region j k\n0 0 0 anterior 1 1\n0 0 0 anterior 4611686018427387904 1\n0 0 0 posterior 1 2\nend\n' >"$T/in"
expect_fail "mv-info --intersections: j = 2^62 is refused at its line" 1 \
	'^mv-info: <stdin>:4: vertices: column j: expected a whole number in 0\.\.3' "$B/mv-info" --intersections
for col in k tree node layer; do
	printf 'mv 1\nvertices 2 x y z region %s\n0 0 0 ring 1\n0 0 0 ring -1\nend\n' $col >"$T/in"
	expect_fail "column $col = -1 is refused" 1 "^mv-info: <stdin>:4: vertices: column $col: expected a whole number" "$B/mv-info"
done
printf 'mv 1\nvertices 2 x y z region j\n0 0 0 ring 0.5\n0 0 0 ring 1\nend\n' >"$T/in"
expect_fail "column j = 0.5 is refused" 1 '^mv-info: <stdin>:3: vertices: column j: expected a whole number' "$B/mv-info"
"$B/mv-ring" -N 32 | "$B/mv-mesh" | awk -f tests/cli/collagen.awk >"$T/c.mv"
cp "$T/c.mv" "$T/in"
expect_fail "mv-remesh --dx 1e-300 is refused, naming the link" 1 \
	'^mv-remesh: links row 1 \(line [0-9]+\): length .* more than 10000' "$B/mv-remesh" --dx 1e-300
awk '/^vertices /{v=NR} v && NR == v + 1 {$1 = 1e5} {print}' "$T/c.mv" >"$T/in"
expect_fail "mv-remesh: a vertex at x = 1e5 is refused, naming the link" 1 \
	'^mv-remesh: links row [0-9]+ \(line [0-9]+\): length .* more than 10000' "$B/mv-remesh"
awk '/^vertices /{v=NR} v && NR == v + 1 {$1 = 1e308} {print}' "$T/c.mv" >"$T/in"
expect_fail "mv-remesh: a vertex at x = 1e308 is refused at its line" 1 \
	'^mv-remesh: <stdin>:[0-9]+: vertices: column x: expected a position in \[-1e\+06, 1e\+06\] cm' "$B/mv-remesh"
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

# --- 4. no non-finite or meaningless number with exit 0 ---
sed 's/^0.06  4$/0.06  1e308/' "${MVDATA:-data}/pressure/normal.txt" >"$T/p.txt"
expect_fail "mv-pressure: a point of 1e308 mmHg is refused at its line" 1 \
	"^mv-pressure: $T/p.txt:15: pressure 1e\+308: expected a number in" "$B/mv-pressure" --points "$T/p.txt"
expect_fail "mv-pressure -c: the same" 1 "^mv-pressure: $T/p.txt:15: pressure" "$B/mv-pressure" -c --points "$T/p.txt"
"$B/mv-ring" -N 32 | "$B/mv-mesh" >"$T/m.mv"
"$B/mv-equilibrium" -q "$T/m.mv" >"$T/eq.mv" 2>/dev/null
expect_fail "mv-constitute --lambda 5000 is refused" 2 '^mv-constitute: --lambda 5000: expected a number in \(0, 1000\]' \
	"$B/mv-constitute" -q --lambda 5000 --no-relax "$T/eq.mv"
expect_fail "mv-constitute --strain 1e300 is refused" 2 '^mv-constitute: --strain 1e300: expected a number in \(0, 1\]' \
	"$B/mv-constitute" -q --strain 1e300 "$T/eq.mv"
expect_fail "mv-constitute --estar 2 is refused" 2 '^mv-constitute: --estar 2: expected' \
	"$B/mv-constitute" -q --estar 2 "$T/eq.mv"
awk '/^links /{s=1; print; next} s && !d {$5 = -$5; d = 1} {print}' "$T/eq.mv" >"$T/in"
expect_fail "mv-constitute: a negative tmax is refused, naming its line" 1 \
	'^mv-constitute: links row 1 \(line [0-9]+\): law decreasing needs a finite positive tmax \(got -' \
	"$B/mv-constitute" -q --no-relax
awk '/^links /{s=1; print; next} s && !d {$5 = -$5; d = 1} {print}' "$T/m.mv" >"$T/in"
expect_fail "mv-equilibrium: a negative tmax is refused" 1 '^mv-equilibrium: links row 1 \(line [0-9]+\): law decreasing needs a finite positive tmax' \
	"$B/mv-equilibrium" -q
cp "$T/ring" "$T/in"
for p in alpha_ant=-1 tau_pressure=-100 ell=0 a_post=1e300; do
	expect_fail "mv-mesh -P $p is refused with the range" 2 "^mv-mesh: --param: ${p%%=*} [^:]*: expected a number in \(0, 1e\+06\]" \
		"$B/mv-mesh" -P $p
done
expect_fail "mv-mesh -P tau_pressure=-100 names the unit, mmHg" 2 \
	'^mv-mesh: --param: tau_pressure -100: expected a number in \(0, 1e\+06\] \(mmHg\)$' "$B/mv-mesh" -P tau_pressure=-100
expect_fail "mv-mesh -P ell=0 names the unit, cm" 2 \
	'^mv-mesh: --param: ell 0: expected a number in \(0, 1e\+06\] \(cm\)$' "$B/mv-mesh" -P ell=0
# every comma splits: "1,,2,3" was taken for the three numbers 1,2,3
expect_fail "mv-mesh -P root1=-2,,-1.5,-2.6 is refused (an empty value)" 2 \
	"^mv-mesh: --param root1=-2,,-1.5,-2.6: expected numbers separated by single commas, got ''" \
	"$B/mv-mesh" -P root1=-2,,-1.5,-2.6
expect_fail "mv-mesh -P ell=4.6, is refused" 2 "^mv-mesh: --param ell=4.6,: expected numbers" "$B/mv-mesh" -P ell=4.6,
expect_fail "mv-mesh -P root1=1e5,0,0 is refused" 2 '^mv-mesh: --param: root1 100000: expected a coordinate' \
	"$B/mv-mesh" -P root1=1e5,0,0
printf 'tau_pressure -100\n' >"$T/p.params"
expect_fail "mv-mesh --params: a negative coefficient is refused at its line" 1 \
	"^mv-mesh: $T/p.params:1: tau_pressure -100: expected a number in" "$B/mv-mesh" --params "$T/p.params"
printf 'mv 1\nvertices 2 x y z region\n1e308 0 0 ring\n-1e308 0 0 ring\nlinks 1 a b region law\n0 1 ring linear\nend\n' >"$T/in"
for p in mv-info mv-vtk; do
	expect_fail "$p: a vertex at 1e308 cm is refused at its line" 1 "^$p: <stdin>:3: vertices: column x: expected a position" "$B/$p"
done
rm -f "$T/in"

# --- 5. messages: counts, one row numbering, one usage line, no raw bytes ---
"$B/mv-ring" -N 32 | "$B/mv-mesh" >"$T/m.mv"
sed 's/^vertices 240 /vertices 239 /' "$T/m.mv" >"$T/in"
expect_fail "a vertex count one too small names the count and what follows" 1 \
	"^mv-info: <stdin>:252: vertices: 239 rows as counted, then '-1\.12[0-9]*': expected a section or 'end' \(row count too small\?\)" \
	"$B/mv-info"
awk '/^vertices/{v=NR} v && NR == v + 2 {$4 = "anterior"} {print}' "$T/ring" >"$T/in"
expect_fail "mv-mesh numbers a ring row from 1, with its line" 1 \
	"^mv-mesh: vertices row 2 \(line 9\): region 'anterior'" "$B/mv-mesh"
rm -f "$T/in"
for p in mv-ring mv-mesh mv-info mv-remesh mv-vtk mv-pressure mv-constitute mv-equilibrium; do
	"$B/$p" --no-such-option </dev/null >"$T/out" 2>"$T/err"
	check "$p: a bad option is one line naming it, then the hint ($(wc -l <"$T/err") lines)" \
		sh -c "[ \$(wc -l <'$T/err') -eq 2 ] && grep -q \"^$p: unrecognized option '--no-such-option'\" '$T/err' &&
		       sed -n 2p '$T/err' | grep -q \"^Try '$p --help'\""
done
"$B/mv-ring" -N </dev/null >"$T/out" 2>"$T/err"
check "a missing option value names the option, without the program's path" \
	sh -c "[ \$(wc -l <'$T/err') -eq 2 ] && grep -q \"^mv-ring: option requires an argument -- 'N'\" '$T/err'"
printf 'mv 1\nke\033[31my\001\377 value\nvertices 0 x y z region\nend\n' >"$T/in"
expect_fail "a bad metadata key is quoted with its bytes escaped" 1 \
	"^mv-info: <stdin>:2: bad metadata key 'ke\\\\x1B\\[31my\\\\x01\\\\xFF'" "$B/mv-info"
check "... and no control byte reaches the terminal" sh -c "! LC_ALL=C grep -q '[[:cntrl:]]' '$T/err'"
rm -f "$T/in"
