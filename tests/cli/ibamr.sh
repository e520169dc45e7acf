# mv-ibamr: with the run's options the files' counts, order and indices
# are mv-model(7) section 7's check tables at N = 32, 64, 128, the springs
# in the authors' order (ibamr_order.awk states the rule) with the
# authors' kappa convention; with the defaults they are the structure
# mv-ibsim --scene chamber simulates (read back and compared with
# --dump-structure, through the convention); the drive's Fourier file, the
# input database; the chamber's checks and ranges, refusals that leave
# nothing behind.
. tests/cli/lib.sh
B=$MVBIN
unloaded() { $B/mv-ring -N "$1" | $B/mv-mesh | $B/mv-equilibrium -q | $B/mv-constitute -q; }
first() { sed -n "$2p" "$1" | awk '{ print $1 }'; }
count_lines() { awk -v want="$2" 'NR == 1 { n = $1 } END { exit !(n == want && NR == want + 1) }' "$1"; }

# The authors' files: their remesh (ds = 2 pi r/N) leaves links up to 2 ds, longer than the
# chamber's link_max 1 on any of its grids (1.15 h on the paper's at N = 512): link_max=0.
A="--set start=released --set link_max=0"
# N vertices/layer springs targets meter collagen/layer ties roots (layer 0, or -)
while read -r N nv ns nt meter coll ties roots; do
	unloaded "$N" | $B/mv-remesh -q | $B/mv-thicken -q --run --partition >$T/run$N.mv
	D=$T/run$N
	$B/mv-ibamr -q $A $D $T/run$N.mv
	check "N = $N: .vertex holds 3 x $nv + 1024 = $((3 * nv + 1024)) vertices" count_lines $D/valve.vertex $((3 * nv + 1024))
	check "N = $N: .spring holds $ns springs" count_lines $D/valve.spring "$ns"
	check "N = $N: .target holds $nt targets" count_lines $D/valve.target "$nt"
	check "N = $N: the first meter vertex is $meter" test "$(first $D/valve.inst 4)" = "$meter"
	check "N = $N: .inst repeats its $N-point block per layer" \
		test "$(grep -c '^meter_0 # name$' $D/valve.inst)" = 3 -a "$(wc -l <$D/valve.inst)" = $((3 * (N + 3)))
	c=$(awk 'NR > 1 && $5 == 1' $D/valve.spring | wc -l)
	check "N = $N: 3 x $coll collagen springs (function 1), the rest linear ($c)" test "$c" = $((3 * coll))
	t=$(awk 'NR > 1 && $5 == 0 && $4 + 0 > 0 { k = sprintf("%.10e", $3); n[k]++ } END { m = 0; for (k in n) if (n[k] > m) m = n[k]; print m }' $D/valve.spring)
	check "N = $N: the $ties ties share one stiffness" test "$t" -ge "$ties"
	r=$(sed -n '4,11p' $D/valve.papillary | awk '{ printf "%s%s", s, $1; s = "," }')
	check "N = $N: 24 roots, layer 0's at $r" test "$(first $D/valve.papillary 1)" = 24 -a \( "$roots" = - -o "$r" = "$roots" \)
	r2=$(sed -n '12p' $D/valve.papillary | awk '{ print $1 }')
	check "N = $N: layer 1's first root is layer 0's + $nv" test "$r2" = $(($(first $D/valve.papillary 4) + nv))
	check "N = $N: the springs in the authors' order: per layer the valve's and the ties, the rings, each ray whole from its ring vertex, the Cartesian net" \
		awk -v spring=$D/valve.spring -f tests/cli/ibamr_order.awk $T/run$N.mv
done <<EOF
32 450 2398 666 268 422 538 208,216,224,226,228,232,236,238
64 1905 9937 3237 898 1468 1798 672,688,704,708,712,720,728,732
128 8056 42503 14739 3279 5583 6560 -
EOF

# the order at the first partition spring of layer 0 (line 424 at N = 32, 1470 at 64)
ends() { awk -v from="$2" -v to="$3" 'NR >= from && NR <= to { printf "%s%s-%s", s, $1, $2; s = " " }' "$1"; }
check "N = 32: lines 424-465 are ring 1 (268-269 .. 268-299), then rays 1-3 whole from 176, 177, 178" \
	test "$(ends $T/run32/valve.spring 424 425) $(ends $T/run32/valve.spring 454 465)" = \
	"268-269 269-270 298-299 268-299 176-300 300-301 301-302 302-303 177-304 304-305 305-306 306-307 307-308 178-309"
check "N = 64: line 1470 is ring 1's first spring, 898-899" test "$(ends $T/run64/valve.spring 1470 1470)" = 898-899
awk '/^links / { n = $2; print n; next } n > 0 { n--; print ($1 < $2 ? $1 : $2), ($1 < $2 ? $2 : $1) }' \
	$T/run32.mv >$T/stream_order.spring
check "the order check sees the stream's order (each ray's first spring with the valve's)" \
	sh -c "! awk -v spring=$T/stream_order.spring -f tests/cli/ibamr_order.awk $T/run32.mv 2>/dev/null"

# kappa: a collagen spring (function 1) holds the k the application's function multiplies by
# 4643.4: the C^1 law's kappa / 4643.4, the run's law's kappa as it is (the authors' digits)
kap() { awk -v l="$2" 'NR == l { print $3 }' "$1"; }
stream_kappa() { awk '/^links / { for (i = 3; i <= NF; i++) if ($i == "kappa") c = i - 2; n = 1; next } n && n++ == 1 { print $c; exit }' "$1"; }
check "N = 32, C^1 law: spring 0-215 holds kappa / 4643.4 = 0.00399654398539 ($(kap $T/run32/valve.spring 2))" \
	sh -c "sed -n 2p $T/run32/valve.spring | grep -q '^0	 215	 0.00399654398539	 0.39234361088141	 1	 # 1\$'"
check "N = 32, C^1 law: the stream's kappa / the file's = 4643.4" \
	awk -v s="$(stream_kappa $T/run32.mv)" -v f="$(kap $T/run32/valve.spring 2)" 'BEGIN { r = s / f; exit !(r > 4643.4 - 1e-6 && r < 4643.4 + 1e-6) }'
unloaded32run() { $B/mv-ring -N 32 | $B/mv-mesh | $B/mv-equilibrium -q | $B/mv-constitute -q --law collagen_run; }
unloaded32run | $B/mv-remesh -q | $B/mv-thicken -q --run --partition >$T/law_run.mv
$B/mv-ibamr -q $A $T/law_run $T/law_run.mv
k=$(stream_kappa $T/law_run.mv)
check "N = 32, the run's law: spring 0-215 holds the authors' 0.00399653889219, the stream's kappa ($k)" \
	sh -c "sed -n 2p $T/law_run/valve.spring | grep -q '^0	 215	 0.00399653889219	' && test $(printf %.14f "$k") = 0.00399653889219"
cut -f1,2,4,5,6 $T/run32/valve.spring >$T/cols_c1
cut -f1,2,4,5,6 $T/law_run/valve.spring >$T/cols_run
check "N = 32: the two laws' files differ only in kappa" cmp -s $T/cols_c1 $T/cols_run
check "linear springs (function 0) hold their kappa: ring 1's first, 268-269" \
	sh -c "awk '\$1 == 268 && \$2 == 269' $T/run32/valve.spring | grep -q '	 115562.0893367516[0-9]*	 0.21850114193823	 0	'"

D=$T/run32
tab=$(printf '\t') num='-?[0-9]+\.[0-9]{14}'
every_line() { ! tail -n +2 "$1" | grep -vqE "$2"; }
check ".vertex: %.14f with tabs" every_line $D/valve.vertex "^$num$tab $num$tab $num\$"
check ".spring: i j kappa rest function # flag" \
	every_line $D/valve.spring "^[0-9]+$tab [0-9]+$tab $num$tab $num$tab [01]$tab # [01]\$"
check ".spring: the smaller index first" awk 'NR > 1 && $1 + 0 >= $2 + 0 { exit 1 }' $D/valve.spring
check ".target: i k eta" every_line $D/valve.target "^[0-9]+$tab $num$tab $num\$"
p=$(sed -n 302p $D/valve.vertex)
check "N = 32: vertex 300, the first ray point, is (0.83826468588632, -2.31117124577001, 0) to 1e-8 ($p)" \
	sh -c "echo '$p' | awk '{ exit !(\$1 - 0.83826468588632 < 1e-8 && 0.83826468588632 - \$1 < 1e-8 && \$2 + 2.31117124577001 < 1e-8 && -2.31117124577001 - \$2 < 1e-8 && \$3 == 0) }'"
check "N = 32: ring and partition targets k = 2 tau/3, eta = k/5000" \
	sh -c "sed -n 2p $D/valve.target | grep -q '1616028.703030303[0-9]*	 323.2057406060606'"
check "N = 32: root targets k = (40/128) tau/3, eta = k/500" \
	sh -c "awk '\$1 == 208' $D/valve.target | grep -q '	 252504.4848484848[0-9]*	 505.0089696969697'"
check "N = 32: the partition's net springs 58760.823393642 dyn/cm per layer" grep -q '	 58760.82339364[0-9]*	 0.42971570217276	 0	 # 0$' $D/valve.spring
check ".particles: 1024" test "$(cat $D/valve.particles)" = 1024
check "tracers: 1024 after the layers, i outer, k inner, 0.75 cm apart" \
	test "$(sed -n 1352p $D/valve.vertex)" = "-2.62500000000000	 -2.62500000000000	 -8.62500000000000" -a \
	     "$(sed -n 1353p $D/valve.vertex)" = "-2.62500000000000	 -2.62500000000000	 -7.87500000000000" -a \
	     "$(tail -1 $D/valve.vertex)" = "2.62500000000000	 2.62500000000000	 2.62500000000000"
check ".papillary: the shift and the times of mv-model(7) section 7.5" \
	test "$(sed -n 2,3p $D/valve.papillary | tr '\n' '|')" = "1.25 0 0.25|0 0.1 0.46 0.5 0.8|"
check "released start: the roots' anchors are their vertices" \
	test "$(sed -n 4p $D/valve.papillary | awk '{ print $2, $3, $4 }')" = "$(sed -n 210p $D/valve.vertex | awk '{ print $1, $2, $3 }')"

# the drive: N + 1 coefficients so that the authors' reader (N - 1 pairs) keeps all 600
F=$D/fourier_coeffs.txt
check "fourier: 601 coefficients, period 0.8, a0 = -28.95 mmHg, 600 pairs" \
	sh -c "test \"\$(sed -n 1,2p $F | tr '\n' ' ')\" = '601 0.80000000000000004 ' && test \$(wc -l <$F) = 603 && sed -n 3p $F | grep -q '^-28.95'"
$B/mv-pressure --scenario normal -c | grep -v '^#' >$T/series
check "fourier: period, a0 and the 600 pairs are mv-pressure -c's" \
	sh -c "tail -n +2 $F | cmp -s - $T/series"
last=$(tail -1 $F | awk '{ print sqrt($1 * $1 + $2 * $2) }')
prev=$(tail -2 $F | head -1 | awk '{ print sqrt($1 * $1 + $2 * $2) }')
check "fourier: the last pair (j = 600, a zero of the smoothing bump: 750 Hz = 75/(2 tau)) is $last mmHg < 1e-15; j = 599 is $prev" \
	awk -v a="$last" -v b="$prev" 'BEGIN { exit !(a < 1e-15 && b > 1e-10) }'

# the input database
I=$D/input3d
for kv in 'MU  = 0.04' 'RHO = 1' 'DELTA_FUNCTION      = "IB_5"' 'DT         = 1.5e-06' 'N_X = 32' 'N_Z = 64' \
	'x_lo = -3, -3, -9' 'x_up = 3, 3, 3' 'periodic_dimension = 0, 0, 1' 'straightener_center   = -8.5' \
	'structure_names = "valve"' 'stokes_precond_type = "PROJECTION_PRECONDITIONER"' 'collagen_law          = "collagen"'; do
	check "input3d: $kv" grep -qF "$kv" $I
done
$B/mv-ibamr -q --set n=128,128,256 --set link_max=0 --set start=released --dt 2e-6 $T/grid $T/run32.mv
check "input3d: --set n=128,128,256 and --dt 2e-6" \
	sh -c "grep -q '^N_X = 128$' $T/grid/input3d && grep -q '^N_Z = 256$' $T/grid/input3d && grep -q '^DT         = 1.9999999999999999e-06$' $T/grid/input3d"
check "input3d: no-slip faces 0-3 of each component, none on the periodic z faces" \
	sh -c "test \$(grep -c 'acoef_function_[0-3] = \"1.0\"' $I) = 12 && ! grep -q 'acoef_function_[45]' $I"

# the defaults: the files are the structure mv-ibsim simulates, relaxed start included
S="--scene chamber --set n=16,16,32"
unloaded 64 | $B/mv-remesh -q --dx 0.375 | $B/mv-thicken -q --partition >$T/v.mv
$B/mv-ibsim -q -j1 $S --dump-structure $T/v.mv >$T/dump.mv
$B/mv-ibamr -q $S $T/def $T/v.mv
check "round trip: positions, springs, stiffnesses, rest lengths, targets, anchors and motion are the dump's" \
	awk -v dir=$T/def -v name=valve -f tests/cli/ibamr.awk $T/dump.mv
$B/mv-ibamr -q $S --set start=released $T/rel $T/v.mv
check "round trip: the comparison sees the released start's anchors" \
	sh -c "! awk -v dir=$T/rel -v name=valve -f tests/cli/ibamr.awk $T/dump.mv 2>/dev/null"
check "relaxed start: the anchors are the released start's, the vertices are not" \
	sh -c "cmp -s $T/def/valve.target_positions $T/rel/valve.target_positions && ! cmp -s $T/def/valve.vertex $T/rel/valve.vertex"
$B/mv-ibamr -q $S --set start=balanced $T/bal $T/v.mv
check "balanced start: anchors differ from the vertices, the vertices are the stream's" \
	sh -c "! cmp -s $T/bal/valve.target_positions $T/rel/valve.target_positions && cmp -s $T/bal/valve.vertex $T/rel/valve.vertex"
$B/mv-ibamr -q $S --name mitral_tree_64 $T/named $T/v.mv
check "--name: the files' stem and structure_names" \
	sh -c "test -s $T/named/mitral_tree_64.spring && grep -q 'structure_names = \"mitral_tree_64\"' $T/named/input3d"
check "deterministic: the same input gives the same files" \
	sh -c "$B/mv-ibamr -q $S $T/def2 $T/v.mv && diff -r $T/def $T/def2 >/dev/null"
check "the directory gets mkdir's permissions (not mkdtemp's 0700)" \
	test "$(stat -c %a $T/def)" = "$(mkdir $T/perm && stat -c %a $T/perm)"

# a stream without the collagen law's lambda and estar has mv-format(5)'s defaults, as in
# mv-ibsim; a bad one is refused
sed 's/^lambda .*/lambda 30/; /^estar /d' $T/v.mv >$T/lam30.mv
$B/mv-ibamr -q $S $T/lam30 $T/lam30.mv
check "metadata lambda 30 reaches the input database" grep -q 'collagen_lambda *= 30$' $T/lam30/input3d
check "no estar in the metadata: the default 0.145" grep -q 'collagen_estar *= 0.14499999999999999$' $T/lam30/input3d
sed '/^lambda /d; /^estar /d' $T/v.mv >$T/nolam.mv
$B/mv-ibamr -q $S $T/nolam $T/nolam.mv
check "no lambda in the metadata: the default 49.9643" grep -q 'collagen_lambda *= 49.964300000000001$' $T/nolam/input3d
sed 's/^lambda .*/lambda fast/' $T/v.mv >$T/badlam.mv
expect_fail "a lambda that is not a number is refused" 1 "collagen law.*lambda: expected a finite number, got 'fast'" \
	$B/mv-ibamr $S $T/x7 $T/badlam.mv

# refusals: clear messages, nothing written, no temporary directory left
leftovers() { ls -a "$T" | grep -c '\.tmp' ; }
awk '/^targets [0-9]+ / { skip = $2 + 1 } /^motion [0-9]+ / { skip = $2 + 1 } skip > 0 { skip--; next } { print }' $T/v.mv >$T/notargets.mv
expect_fail "a stream without targets is refused" 1 'mv-ibamr: the structure has no targets' $B/mv-ibamr $S $T/x1 $T/notargets.mv
unloaded 32 | $B/mv-remesh -q --dx 0.375 | $B/mv-thicken -q >$T/nopart.mv
expect_fail "a stream without the partition is refused" 1 'mv-ibamr: the structure has no partition.*--partition' \
	$B/mv-ibamr $S $T/x2 $T/nopart.mv
expect_fail "partition wall is refused: the files hold the authors' partition points" 1 \
	'mv-ibamr: .*partition wall has no IBAMR form' $B/mv-ibamr $S --set partition=wall $T/x8 $T/v.mv
sed 's/^\(links [0-9]* .*\) kappa rest /\1 k2 r2 /' $T/v.mv >$T/nokappa.mv
expect_fail "a stream without the collagen columns is refused" 1 'mv-ibamr: links: no column kappa' \
	$B/mv-ibamr $S $T/x3 $T/nokappa.mv
$B/mv-ring -N 32 | $B/mv-mesh | $B/mv-equilibrium -q | $B/mv-thicken -q --partition --spacing 0.2 >$T/design.mv
expect_fail "links of the design law (no mv-constitute) are refused" 1 'law decreasing: IBAMR gets linear and collagen' \
	$B/mv-ibamr $S $T/x4 $T/design.mv
check "refused: no directory made, no temporary one left" \
	test ! -e $T/x1 -a ! -e $T/x2 -a ! -e $T/x3 -a ! -e $T/x4 -a "$(leftovers)" = 0
mkdir $T/full && echo keep >$T/full/notes
expect_fail "a directory that is not empty is refused" 1 'full: the directory exists and is not empty \(--force' \
	$B/mv-ibamr $S $T/full $T/v.mv
check "refused: the directory is as it was" test "$(ls $T/full)" = notes
$B/mv-ibamr -q $S --force $T/full $T/v.mv
check "--force: the files are written beside what was there" \
	sh -c "test \"\$(cat $T/full/notes)\" = keep && diff -r -x notes $T/def $T/full >/dev/null && test $(leftovers) = 0"
mkdir $T/empty
$B/mv-ibamr -q $S $T/empty $T/v.mv
check "an empty directory is filled" test -s $T/empty/valve.vertex
: >$T/afile
expect_fail "DIR a file: refused" 1 'afile: exists and is not a directory' $B/mv-ibamr $S $T/afile $T/v.mv
expect_fail "no DIR: usage error" 2 'expected the output directory DIR' $B/mv-ibamr
expect_fail "a bad --dt: usage error" 2 '\-\-dt x: expected a number > 0' $B/mv-ibamr --dt x $T/x5
expect_fail "--name with a slash: refused" 1 "name 'a/b'" $B/mv-ibamr $S --name a/b $T/x6 $T/v.mv

# the chamber's checks (mv-ibsim's) and ranges, before anything is written
expect_fail "a valve remeshed for another grid: refused as mv-ibsim refuses it (link_max)" 1 \
	'mv-ibamr: .*chamber.scene: links row [0-9]+ .* cm long, more than link_max 1 x h = 0.1875 cm: .*mv-remesh --dx 0.1875$' \
	$B/mv-ibamr $S --set n=32,32,64 $T/x8 $T/v.mv
expect_fail "mv-ibsim refuses the same structure" 1 'more than link_max 1 x h = 0.1875 cm' \
	$B/mv-ibsim -q -j1 --scene chamber --set n=32,32,64 --dump-structure $T/v.mv
expect_fail "the authors' N = 32 files on the paper's grid: refused without link_max=0" 1 \
	'is 0.8574 cm long, more than link_max 1 x h = 0.04688 cm' $B/mv-ibamr -S n=128,128,256 $T/x9 $T/run32.mv
sed 's/^box 3$/box 2.5/' $T/v.mv >$T/box.mv
expect_fail "a partition for another box: refused" 1 'partition fills the box \[-2.5, 2.5\]\^2.*scene.s box is \[-3, 3\]' \
	$B/mv-ibamr $S $T/x10 $T/box.mv
expect_fail "--dt 1e300: longer than the run" 1 'mv-ibamr: --dt 1e\+300 s: longer than the run \(t_end - t_start = 0.8 s\)' \
	$B/mv-ibamr $S --dt 1e300 $T/x11 $T/v.mv
expect_fail "--dt 1e-3: too coarse for the drive's 600 harmonics" 1 \
	'--dt 0.001 s: .*600 harmonics of the 0.8 s period need dt <= period/\(2 n\) = 0.0006667 s' \
	$B/mv-ibamr $S --dt 1e-3 $T/x12 $T/v.mv
expect_fail "--dt 1e-300: more steps than IBAMR counts" 1 "--dt 1e-300 s: .* steps in 0.8 s: more than IBAMR's int" \
	$B/mv-ibamr $S --dt 1e-300 $T/x13 $T/v.mv
expect_fail "the scene's dt is checked too" 1 "the scene's dt 5 s: longer than the run" \
	$B/mv-ibamr $S --set dt_auto=off --set dt=5 $T/x14 $T/v.mv
$B/mv-ibamr -q $S --dt 6.6e-4 $T/dtok $T/v.mv
check "--dt 6.6e-4, within period/(2 n), is taken" grep -q '^DT         = 0.00066' $T/dtok/input3d
check "refused by the checks: nothing written" \
	test ! -e $T/x8 -a ! -e $T/x9 -a ! -e $T/x10 -a ! -e $T/x11 -a ! -e $T/x12 -a ! -e $T/x13 -a ! -e $T/x14
check "after the refusals no temporary directory is left" test "$(leftovers)" = 0
