# mv-equilibrium: the done-when pipeline, the solved stream's columns and
# metadata, determinism, the Taylor test at the start and the solution, and
# failures (exit status, empty stdout, a message naming step and pressure).
. tests/cli/lib.sh
. tests/cli/solve.inc
M=$MVBIN
"$M/mv-ring" -N 64 | "$M/mv-mesh" >"$T/m64" || nok "mesh N = 64"
"$M/mv-equilibrium" --recipe "$T/m64" >"$T/e64" 2>"$T/log"
check "N = 64 solves at the default 100 mmHg" [ $? -eq 0 ]
res=$(awk '$1 == "residual" { print $2 }' "$T/e64")
check "N = 64: residual $res <= 1e-6 dyn" small "$res" 1e-6
check "metadata pressure is 100 mmHg in dyn/cm^2" \
	num_close "$(awk '$1 == "pressure" { print $2 }' "$T/e64")" 133322.368 1e-9
it=$(awk '$1 == "iterations" { print $2 }' "$T/e64")
check "metadata iterations ($it) at least the reference's 12" [ "$it" -ge 12 ]
"$M/mv-info" "$T/e64" >"$T/info"
check "mv-info accepts the solved stream and shows length and tension" \
	grep -q "^links.*length tension" "$T/info"
# loaded leaflets span z = -2.0 .. +0.04 cm in the reference run
zmin=$(awk '/^vertices/ { v = $2; next } v > 0 { v--; if ($4 == "anterior" || $4 == "posterior") { if (m == "" || $3 < m) m = $3; if (M == "" || $3 > M) M = $3 } } END { print m, M }' "$T/e64")
check "leaflets span z = $zmin (reference: about -2.0 .. 0.04)" \
	awk -v a="${zmin% *}" -v b="${zmin#* }" 'BEGIN { exit !(a > -2.2 && a < -1.8 && b > 0 && b < 0.1) }'
# the log: one line per iteration "iteration |F| s seconds"
check "log: 12th iteration line has |F| < 5e-9 (reference 2.8e-9, round-off) and s = 1" \
	awk '$2 == 12 && $3 + 0 < 5e-9 && $4 == 1 { f = 1 } END { exit !f }' "$T/log"
check "log: a summary line" grep -q "converged: |F|" "$T/log"
"$M/mv-equilibrium" --recipe -q "$T/m64" >"$T/e64b" 2>"$T/log2"
grep -v '^#' "$T/e64" >"$T/e64.data"
same() { grep -v '^#' "$1" | cmp -s - "$T/e64.data"; }
check "deterministic: the same output bit for bit" same "$T/e64b"
check "-q: nothing on stderr" [ ! -s "$T/log2" ]
"$M/mv-equilibrium" --recipe -q --pressure-dyn 133322.368 "$T/m64" >"$T/e64c"
dx=$(maxdx "$T/e64" "$T/e64c")
check "--pressure-dyn 133322.368 gives the solution of -p 100 (|dX| $dx)" small "$dx" 1e-12
"$M/mv-equilibrium" --recipe -q -p 100mmHg "$T/m64" >"$T/e64d"
check "-p 100mmHg equals the default" same "$T/e64d"
# Taylor test: eps^2 decrease; at the start and at the solution
taylor() { # file: count decades with a ratio 100 (x/ 1.5)
	awk 'NR > 1 { r = p / $2; if (r > 66.7 && r < 150) { run++; if (run > best) best = run } else run = 0 } { p = $2 } END { print best + 0 }' "$1"
}
"$M/mv-equilibrium" --recipe --check-jacobian "$T/m64" >"$T/tay0"
check "--check-jacobian prints 8 lines eps err" [ "$(wc -l <"$T/tay0")" -eq 8 ]
d=$(taylor "$T/tay0")
check "Taylor test at the start: second order over $d >= 5 decades" [ "$d" -ge 5 ]
"$M/mv-equilibrium" --recipe --check-jacobian "$T/e64" >"$T/tay1"
d=$(taylor "$T/tay1")
check "Taylor test at the solution: second order over $d >= 5 decades" [ "$d" -ge 5 ]
"$M/mv-equilibrium" -h >"$T/help"
check "-h: usage on stdout" grep -q "^usage: mv-equilibrium" "$T/help"
"$M/mv-ring" -N 32 | "$M/mv-mesh" >"$T/m32"
"$M/mv-equilibrium" --recipe -q --line-search best --stall 2 --ordering amd --strategy unsymmetric "$T/m32" >"$T/e32b"
"$M/mv-equilibrium" --recipe -q "$T/m32" >"$T/e32"
dx=$(maxdx "$T/e32" "$T/e32b")
check "options best/stall/amd/unsymmetric reach the same solution (max |dX| $dx cm)" small "$dx" 1e-9
# failures: nothing on stdout, exit 1 with step and pressure, or 2 for usage
expect_fail "bad option value" 2 "mv-equilibrium: --ordering foo" "$M/mv-equilibrium" --ordering foo "$T/m32"
expect_fail "all option errors at once" 2 "--tol" "$M/mv-equilibrium" --tol -1 --max-iter 0 "$T/m32"
# a finite number of mmHg whose dyn/cm^2 overflow is no pressure
expect_fail "-p 1e306 (infinite in dyn/cm^2) is refused" 2 \
	"^mv-equilibrium: -p 1e306: expected a pressure in mmHg" "$M/mv-equilibrium" -p 1e306 "$T/m32"
expect_fail "--easy-pressure 1e306mmHg is refused" 2 \
	"^mv-equilibrium: --easy-pressure 1e306mmHg: expected a pressure in mmHg" \
	"$M/mv-equilibrium" --easy-pressure 1e306mmHg "$T/m32"
expect_fail "no convergence: names step and pressure" 1 "step 3, p = 133322: no convergence in 3 steps" \
	"$M/mv-equilibrium" --recipe --max-iter 3 --max-continuations 0 "$T/m32"
expect_fail "line search failure" 1 "line search failed" \
	"$M/mv-equilibrium" --recipe --max-halvings 2 --max-continuations 0 "$T/m32"
awk '/^vertices/ { v = 1; print; next } v && $4 == "anterior" && !d { $1 = "1e200"; d = 1 } { print }' "$T/m32" >"$T/nan"
# a position that would overflow the residual is refused by the reader now
expect_fail "a vertex at 1e200 cm is refused before the solve" 1 "nan:[0-9]+: vertices: column x: expected a position" "$M/mv-equilibrium" "$T/nan"
awk '/^links/ { $0 = $0; sub(/ law /, " law "); } { print }' "$T/m32" | sed 's/ decreasing / springy /' >"$T/badlaw"
expect_fail "unknown law" 1 "unknown law 'springy'" "$M/mv-equilibrium" "$T/badlaw"
head -20 "$T/m32" >"$T/cut"
expect_fail "truncated stream" 1 "mv-equilibrium: " "$M/mv-equilibrium" "$T/cut"
awk '{ if ($4 == "anterior" || $4 == "posterior" || $4 == "chordae") $4 = "ring"; print }' "$T/m32" >"$T/fixed"
expect_fail "nothing free" 1 "no free vertex" "$M/mv-equilibrium" "$T/fixed"
# nested iteration: a start interpolated from the N = 32 solution reaches
# the same N = 64 solution in fewer steps
"$M/mv-equilibrium" --recipe -q --guess "$T/e32" "$T/m64" >"$T/e64g"
check "--guess: converged" [ $? -eq 0 ]
dx=$(maxdx "$T/e64" "$T/e64g")
check "--guess: the same solution as the direct solve (|dX| $dx cm)" small "$dx" 1e-9
itg=$(awk '$1 == "iterations" { print $2 }' "$T/e64g")
check "--guess: fewer Newton steps ($itg) than from mv-mesh's start ($it)" [ "$itg" -lt "$it" ]
"$M/mv-equilibrium" --recipe --guess "$T/e32" "$T/m64" 2>"$T/logg" >/dev/null
sm=$(sed -n 's/.*smoothed the guess: |F| \([^ ]*\) -> \([^ ]*\) .*/\1 \2/p' "$T/logg")
check "--guess: the sweeps cut |F| ($sm) at least 4-fold" awk -v a="${sm% *}" -v b="${sm#* }" 'BEGIN { exit !(b > 0 && b * 4 <= a) }'
# --nested: N = 32 and 64 solved first (meshes rebuilt from the metadata)
"$M/mv-ring" -N 128 | "$M/mv-mesh" >"$T/m128" || nok "mesh N = 128"
"$M/mv-equilibrium" --recipe -q --stall 2 "$T/m128" >"$T/e128" 2>/dev/null
"$M/mv-equilibrium" --recipe --nested 32 --stall 2 "$T/m128" >"$T/e128n" 2>"$T/logn"
"$M/mv-equilibrium" --recipe --stall 2 "$T/m64" 2>"$T/logn0" >/dev/null
check "--nested 32: converged" [ $? -eq 0 ]
check "--nested 32: levels 32 and 64 reported" \
	awk '/nested: N = 32 solved/ { a = 1 } /nested: N = 64 solved/ { b = 1 } END { exit !(a && b) }' "$T/logn"
dx=$(maxdx "$T/e128" "$T/e128n")
check "--nested 32: the direct solve's solution (|dX| $dx <= 1e-12 cm)" small "$dx" 1e-12
itn=$(awk '$1 == "iterations" { print $2 }' "$T/e128n") itd=$(awk '$1 == "iterations" { print $2 }' "$T/e128")
check "--nested 32: $itn Newton steps at N = 128 <= half the direct solve's $itd" [ $((2 * itn)) -le "$itd" ]
"$M/mv-equilibrium" --recipe -q --nested 32 "$T/m32" >"$T/e32n"
check "--nested 32 at N = 32: no coarser level, the plain solve" \
	test "$(grep -v '^#' "$T/e32n")" = "$(grep -v '^#' "$T/e32")"
"$M/mv-ring" -N 64 | "$M/mv-mesh" --param alpha_ant=2 >"$T/m64p" 2>/dev/null || nok "mesh --param"
expect_fail "--nested refuses a mesh made with other coefficients" 1 "--nested: the default coefficients do not rebuild" \
	"$M/mv-equilibrium" --nested 32 "$T/m64p"
expect_fail "--nested 48 refused" 2 "--nested 48: expected 0 or a power of two" "$M/mv-equilibrium" --nested 48 "$T/m32"
expect_fail "--nested with --guess refused" 2 "exclude each other" "$M/mv-equilibrium" --nested 32 --guess "$T/e32" "$T/m64"
"$M/mv-ring" -N 32 >"$T/ring"
expect_fail "--guess with a stream without mesh columns" 1 "--guess .*ring: .*mesh columns" "$M/mv-equilibrium" --guess "$T/ring" "$T/m32"
# the default: the fast route (nested from N = 32, tol 1e-6, no polish,
# GMRES, no refinement) to the recipe's solution; --recipe and any of its
# options given override it
"$M/mv-equilibrium" "$T/m128" >"$T/e128f" 2>"$T/logf"
check "default: converged at N = 128" [ $? -eq 0 ]
check "default: nested levels 32 and 64 reported" \
	awk '/nested: N = 32 solved/ { a = 1 } /nested: N = 64 solved/ { b = 1 } END { exit !(a && b) }' "$T/logf"
dx=$(maxdx "$T/e128" "$T/e128f")
check "default: the recipe's solution at N = 128 (|dX| $dx <= 1e-12 cm)" small "$dx" 1e-12
res=$(awk '$1 == "residual" { print $2 }' "$T/e128f")
check "default: residual $res <= 1e-6 dyn" small "$res" 1e-6
check "default: GMRES used" awk '/seconds:/ { for (i = 1; i < NF; i++) if ($i == "gmres" && $(i + 1) > 0) f = 1 } END { exit !f }' "$T/logf"
check "--recipe: no nested levels" sh -c "! grep -q 'nested:' '$T/logn0'" 
"$M/mv-equilibrium" --nested 0 "$T/m64p" >"$T/e64p" 2>/dev/null
"$M/mv-equilibrium" "$T/m64p" >"$T/e64pf" 2>"$T/logp"
check "default on a mesh of other coefficients: solved without nesting" [ $? -eq 0 ]
check "default on a mesh of other coefficients: says why it does not nest" \
	grep -q "no nested iteration (the default coefficients do not rebuild" "$T/logp"
dx=$(maxdx "$T/e64p" "$T/e64pf")
check "default on a mesh of other coefficients: the --nested 0 solution (|dX| $dx)" small "$dx" 1e-12
"$M/mv-equilibrium" --nested 0 --krylov 0 "$T/m64" 2>"$T/logo" >/dev/null
check "--nested 0 --krylov 0 given win over the fast route's" awk '/nested:/ { n = 1 }
	/seconds:/ { for (i = 1; i < NF; i++) if ($i == "gmres" && $(i + 1) > 0) n = 1 } END { exit n }' "$T/logo"
# the faster options: no iterative refinement, Newton-Krylov (GMRES on the
# last LU factors): the recipe's solution, fewer factorizations
nfact() { awk '/seconds:/ { for (i = 1; i < NF; i++) if ($i == "numeric") { v = $(i + 2); gsub(/[(x)]/, "", v); print v } }' "$1"; }
"$M/mv-equilibrium" --recipe "$T/m64" 2>"$T/logr" >/dev/null
"$M/mv-equilibrium" --recipe --refine 0 --krylov 20 "$T/m64" >"$T/e64k" 2>"$T/logk"
check "--refine 0 --krylov 20: converged" [ $? -eq 0 ]
dx=$(maxdx "$T/e64" "$T/e64k")
check "--krylov 20: the recipe's solution (|dX| $dx <= 1e-12 cm)" small "$dx" 1e-12
res=$(awk '$1 == "residual" { print $2 }' "$T/e64k")
check "--krylov 20: residual $res <= 1e-8 dyn" small "$res" 1e-8
fr=$(nfact "$T/logr"); fk=$(nfact "$T/logk")
check "--krylov 20: $fk factorizations < half the recipe's $fr" [ $((2 * fk)) -lt "$fr" ]
gm=$(awk '/seconds:/ { for (i = 1; i < NF; i++) if ($i == "gmres") print $(i + 1) }' "$T/logk")
check "--krylov 20: GMRES iterations ($gm) reported" [ "$gm" -gt 0 ]
"$M/mv-equilibrium" --recipe -q --refine 0 "$T/m64" >"$T/e64r"
dx=$(maxdx "$T/e64" "$T/e64r")
check "--refine 0: the recipe's solution (|dX| $dx <= 1e-12 cm)" small "$dx" 1e-12
"$M/mv-equilibrium" --recipe -q --refine 0 --krylov 20 "$T/m64" >"$T/e64k2"
grep -v '^#' "$T/e64k" >"$T/e64k.data"
check "--krylov: deterministic (bit for bit)" sh -c "grep -v '^#' '$T/e64k2' | cmp -s - '$T/e64k.data'"
expect_fail "--krylov -1 refused" 2 "--krylov -1: expected a whole number >= 0$" "$M/mv-equilibrium" --krylov -1 "$T/m32"
expect_fail "--tol 0 refused, its unit named" 2 "^mv-equilibrium: --tol 0: expected a number > 0 \\(dyn\\)$" "$M/mv-equilibrium" --tol 0 "$T/m32"
expect_fail "--rtol -1 refused" 2 "^mv-equilibrium: --rtol -1: expected a number >= 0$" "$M/mv-equilibrium" --rtol -1 "$T/m32"
expect_fail "--max-eval 0 (mv-fit) refused" 2 "^mv-fit: --max-eval 0: expected a whole number in 1\\.\\.100000$" "$M/mv-fit" --max-eval 0 "$T/m32"
