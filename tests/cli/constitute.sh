# mv-constitute: the collagen law on the loaded valve and the p = 0 solve:
# columns and metadata, the run's law and the rounded lambda against the
# reference's displacements, failures.
. tests/cli/lib.sh
. tests/cli/solve.inc
M=$MVBIN
"$M/mv-ring" -N 32 | "$M/mv-mesh" | "$M/mv-equilibrium" -q >"$T/l32" || nok "loaded N = 32"
"$M/mv-constitute" "$T/l32" >"$T/u32" 2>"$T/log"
check "N = 32 unloaded solve succeeds" [ $? -eq 0 ]
# the reference run's recipe (its LU factorizations too)
RECIPE="--tangent 0 --stall 0 --krylov 0 --refine 2 --factor lu"
"$M/mv-constitute" $RECIPE "$T/l32" >"$T/rc32" 2>"$T/rlog"
d=$(maxdx "$T/u32" "$T/rc32")
check "the default reaches the recipe's unloaded valve (|dX| $d <= 1e-12 cm)" small "$d" 1e-12
res=$(awk '$1 == "residual" { print $2 }' "$T/u32")
check "residual $res <= 1e-6 dyn" small "$res" 1e-6
check "metadata pressure 0, lambda, estar, strain" \
	awk '$1 == "pressure" && $2 == 0 { a = 1 } $1 == "lambda" && $2 + 0 == 49.9643 { b = 1 }
	     $1 == "estar" && $2 + 0 == 0.145 { c = 1 } $1 == "strain" && $2 + 0 == 0.16 { d = 1 }
	     END { exit !(a && b && c && d) }' "$T/u32"
check "links carry law collagen and columns kappa rest strain" \
	awk '/^links/ { h = ($0 ~ / kappa / && $0 ~ / rest / && $0 ~ / strain/); n = $2; next }
	     n > 0 { n--; if ($4 != "collagen") bad = 1 } END { exit !(h && !bad) }' "$T/u32"
check "recipe log: start |F| 2.104426e+05 (mv-model(7) section 6)" grep -q "0 2.104426e+05" "$T/rlog"
"$M/mv-info" "$T/u32" >/dev/null
check "mv-info accepts the unloaded stream" [ $? -eq 0 ]
"$M/mv-constitute" -q --law collagen_run "$T/l32" >"$T/r32"
d=$(maxdx "$T/u32" "$T/r32")
check "the run's law moves the unloaded valve by $d <= 7e-8 cm" \
	awk -v d="$d" 'BEGIN { exit !(d > 0 && d <= 7e-8) }'
"$M/mv-constitute" -q --lambda 49.96 "$T/l32" >"$T/x32"
d=$(maxdx "$T/u32" "$T/x32")
check "the rounded lambda 49.96 moves it by $d (reference: 9e-6 cm)" \
	awk -v d="$d" 'BEGIN { exit !(d > 3e-6 && d < 2e-5) }'
expect_fail "--law linear refused" 2 "--law linear: expected collagen" "$M/mv-constitute" --law linear "$T/l32"
expect_fail "--strain 0 refused" 2 "--strain 0" "$M/mv-constitute" --strain 0 "$T/l32"
expect_fail "no convergence: named step and pressure" 1 "step 2, p = 0: no convergence" \
	"$M/mv-constitute" $RECIPE --max-iter 2 --max-continuations 0 "$T/l32"
head -30 "$T/l32" >"$T/cut"
expect_fail "truncated input" 1 "mv-constitute: " "$M/mv-constitute" "$T/cut"
# --tangent: continuation from the design pressure with a tangent
# predictor: the recipe's unloaded valve in fewer Newton steps
"$M/mv-ring" -N 64 | "$M/mv-mesh" | "$M/mv-equilibrium" -q >"$T/l64" || nok "loaded N = 64"
"$M/mv-constitute" -q $RECIPE "$T/l64" >"$T/u64"
for o in "1 --stall 2 --krylov 0 --refine 2" "4 --stall 2" "1 --stall 2 --krylov 20"; do
	"$M/mv-constitute" -q --tangent $o "$T/l64" >"$T/t64"
	check "--tangent $o: converged" [ $? -eq 0 ]
	d=$(maxdx "$T/u64" "$T/t64")
	check "--tangent $o: the recipe's unloaded valve (|dX| $d <= 1e-12 cm)" small "$d" 1e-12
	res=$(awk '$1 == "residual" { print $2 }' "$T/t64")
	check "--tangent $o: residual $res <= 1e-6 dyn" small "$res" 1e-6
done
ir=$(awk '$1 == "iterations" { print $2 }' "$T/u64")
"$M/mv-constitute" -q --tangent 1 --stall 2 --krylov 0 "$T/l64" >"$T/t64"
it=$(awk '$1 == "iterations" { print $2 }' "$T/t64")
check "--tangent 1 --stall 2: $it Newton steps <= 2/3 of the recipe's $ir" [ $((3 * it)) -le $((2 * ir)) ]
"$M/mv-constitute" "$T/l64" 2>&1 >/dev/null | sed -n 's/.* numeric [0-9.]* (x\([0-9]*\)).*/\1/p' >"$T/nf"
"$M/mv-constitute" $RECIPE "$T/l64" 2>&1 >/dev/null | sed -n 's/.* numeric [0-9.]* (x\([0-9]*\)).*/\1/p' >"$T/nfr"
nf=$(cat "$T/nf") nfr=$(cat "$T/nfr")
check "default: $nf factorizations <= 1/3 of the recipe's $nfr" [ $((3 * ${nf:-999})) -le "${nfr:-0}" ]
# --factor: the p = 0 Jacobian is symmetric negative definite, so the
# default factors it by Cholesky, and the tangent step at the design
# pressure (unsymmetric) is GMRES on those factors; with --krylov 0 the
# tangent step factors its own Jacobian (LU); --factor lu gives the same valve
nchol() { sed -n 's/.* cholesky \([0-9]*\).*/\1/p' "$1"; }
nfact() { sed -n 's/.* numeric [0-9.]* (x\([0-9]*\)).*/\1/p' "$1"; }
"$M/mv-constitute" "$T/l64" 2>"$T/fa" >"$T/ua64"
"$M/mv-constitute" --factor lu "$T/l64" 2>"$T/fl" >"$T/ul64"
"$M/mv-constitute" --krylov 0 "$T/l64" 2>"$T/fk" >/dev/null
nca=$(nchol "$T/fa") nfa=$(nfact "$T/fa") ncl=$(nchol "$T/fl") nck=$(nchol "$T/fk") nfk=$(nfact "$T/fk")
check "--factor auto: $nca of $nfa factorizations by Cholesky (all)" \
	[ "${nca:-0}" -ge 1 -a "${nca:-0}" -eq "${nfa:-0}" ]
check "--krylov 0: $nck of $nfk by Cholesky (all but the tangent step's LU)" \
	[ "${nck:-0}" -ge 1 -a "${nck:-0}" -eq $((${nfk:-0} - 1)) ]
check "--factor lu: no Cholesky ($ncl)" [ "${ncl:-1}" -eq 0 ]
d=$(maxdx "$T/ul64" "$T/ua64")
check "--factor lu and auto: the same unloaded valve (|dX| $d <= 1e-12 cm)" small "$d" 1e-12
expect_fail "--factor x refused" 2 "--factor x" "$M/mv-constitute" --factor x "$T/l32"
grep -v '^pressure ' "$T/l32" >"$T/nop"
expect_fail "a stream without the design pressure: not mv-equilibrium's (not blamed on --tangent)" 1 \
	"^mv-constitute: expected the loaded valve of mv-equilibrium, which records its design pressure \(a stream of mv-mesh\?\): metadata: missing 'pressure'" \
	"$M/mv-constitute" --tangent 1 "$T/nop"
expect_fail "--tangent x refused" 2 "--tangent x: expected a whole number >= 0$" "$M/mv-constitute" --tangent x "$T/l32"

# --no-relax: the loaded valve with the new law, positions untouched,
# strain E0 on every link, and still an equilibrium at the design pressure
"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" -q >"$T/nr-loaded.mv"
"$MVBIN/mv-constitute" --no-relax "$T/nr-loaded.mv" >"$T/nr.mv" 2>"$T/nr.err"
check "--no-relax exits 0 and is silent" [ $? -eq 0 ] && [ ! -s "$T/nr.err" ]
awk '/^vertices /{s=1; next} /^links /{s=0} s && !/^#/ {print $1, $2, $3}' "$T/nr-loaded.mv" >"$T/nr-a"
awk '/^vertices /{s=1; next} /^links /{s=0} s && !/^#/ {print $1, $2, $3}' "$T/nr.mv" >"$T/nr-b"
check "--no-relax keeps every position bit for bit" cmp -s "$T/nr-a" "$T/nr-b"
awk '/^links /{for (i = 3; i <= NF; i++) c[$i] = i - 2; s=1; next} /^end/{s=0}
     s && !/^#/ { n++; if ($c["law"] != "collagen" || ($c["strain"] - 0.16)^2 > 1e-24) bad++ }
     END { exit !(n == 394 && bad == 0) }' "$T/nr.mv"
check "--no-relax: 394 collagen links, strain E0 = 0.16 on each" [ $? -eq 0 ]
"$MVBIN/mv-equilibrium" --max-iter 1 -p 100 "$T/nr.mv" >/dev/null 2>"$T/nr.log"
r0=$(awk '/p = .*: +0 /{print $NF; exit}' "$T/nr.log")
check "--no-relax stream is an equilibrium of the new law at 100 mmHg (|F| $r0 <= 1e-6)" num_close "${r0:-1}" 0 1e-6

# the issue's option names: --law run is collagen_run, --recruit is --estar
"$MVBIN/mv-constitute" --no-relax --law run "$T/nr-loaded.mv" | grep -c ' collagen_run ' >"$T/nrun"
check "--law run writes the run's law on every link" [ "$(cat "$T/nrun")" -eq 394 ]
"$MVBIN/mv-constitute" --no-relax --recruit 0.15 "$T/nr-loaded.mv" | grep -q '^estar 0.14999999999999999$'
check "--recruit sets E* (metadata estar)" [ $? -eq 0 ]
