# mv-ibsim: scenes run from a clean build and meet their exact answers;
# drive series, checkpoint/restart bit for bit, guard, VTK, failures.
. tests/cli/lib.sh
S="$MVBIN/mv-ibsim -q -j1"
# shared machine: idle OpenMP threads sleep rather than spin (the -j2 run)
: "${OMP_WAIT_POLICY:=passive}"; export OMP_WAIT_POLICY
# col FILE NAME: the column index of NAME in the "# step ..." header
col() { awk -v n="$2" '/^# step/ { for (i = 2; i <= NF; i++) if ($i == n) print i - 1; exit }' "$1"; }
# val FILE NAME STEP: that column at that step
val() { c=$(col "$1" "$2"); awk -v c="$c" -v s="$3" '!/^#/ && $1 == s { print $c }' "$1"; }

$MVBIN/mv-ibsim --help >$T/h 2>&1
check "--help exits 0 and names the purpose" grep -q "staggered grid" $T/h

# Taylor-Green 2D: error against the exact solution, div at round-off
$S --scene taylor-green >$T/tg
e=$(val $T/tg tg_error 100)
check "taylor-green: max error at t = 0.5 is $e < 2e-4 cm/s" num_close "$e" 0 2e-4
d=$(awk -v c="$(col $T/tg divmax)" '!/^#/ && $c > m { m = $c } END { print m + 0 }' $T/tg)
check "taylor-green: max |div u| over the run $d < 1e-12" num_close "$d" 0 1e-12
$S --scene taylor-green-3d --steps 20 >$T/tg3
e=$(val $T/tg3 tg_error 20)
check "taylor-green-3d: max error after 20 steps $e < 2e-4" num_close "$e" 0 2e-4

# Threads: 1 and 2 give the same series to round-off
$MVBIN/mv-ibsim -q -j2 --scene taylor-green >$T/tg2
a=$(val $T/tg ke 100) b=$(val $T/tg2 ke 100)
check "taylor-green: ke with -j1 $a, -j2 $b (rel 1e-12)" num_close "$a" "$b" "$(awk -v a="$a" 'BEGIN{print a*1e-12}')"

# Duct start-up on a 32^2 cross-section: G a^2 / mu = 0.01 * 9 / 0.04 = 2.25 cm/s
$S --scene duct --set n=32,32,4 >$T/duct
m05=$(val $T/duct mean 225) m25=$(val $T/duct mean 1125)
r05=$(awk -v m="$m05" 'BEGIN { print m / 2.25 / 0.034771 - 1 }')
r25=$(awk -v m="$m25" 'BEGIN { print m / 2.25 / 0.101792 - 1 }')
check "duct: mean w at nu t/a^2 = 0.05 off the table by $r05 (< 1%)" num_close "$r05" 0 0.01
check "duct: mean w at nu t/a^2 = 0.25 off the table by $r25 (< 1%)" num_close "$r25" 0 0.01
s=$(val $T/duct slip 1125)
check "duct: wall slip $s (unidirectional flow: none)" num_close "$s" 0 1e-12

# The same force from a drive series: -P / H = 0.01 with H = 12 cm
p=$(awk 'BEGIN { printf "%.17g", -0.01 * 12 / 1333.22368 }')
printf '# t dp(mmHg)\n0 %s\n100 %s\n' "$p" "$p" >$T/drive.txt
$S --scene duct --set n=32,32,4 --set force=0,0,0 --set drive=$T/drive.txt --steps 225 >$T/duct2
m2=$(val $T/duct2 mean 225)
check "duct: drive series gives the same mean ($m2 vs $m05)" num_close "$m2" "$m05" 1e-12

# Checkpoint and restart: bit for bit
$S --scene taylor-green --steps 20 --checkpoint-every 10 --checkpoint $T/a.ckpt >$T/full
$S --scene taylor-green --steps 10 --checkpoint-every 10 --checkpoint $T/b.ckpt >/dev/null
$S --scene taylor-green --restart $T/b.ckpt --steps 10 --checkpoint-every 10 --checkpoint $T/b.ckpt >$T/rest
check "restart: checkpoint at step 20 equals the uninterrupted run's" cmp -s $T/a.ckpt $T/b.ckpt
check "restart: the step-20 row is identical" test "$(grep '^20 ' $T/full)" = "$(grep '^20 ' $T/rest)"
expect_fail "restart: checkpoint of another grid is rejected" 1 "another fluid setup" \
	$S --scene taylor-green --set n=16,16 --restart $T/b.ckpt
printf 'mv-checkpoint 9\n' >$T/v9.ckpt
expect_fail "restart: other checkpoint version is rejected" 1 "version 9" \
	$S --scene taylor-green --restart $T/v9.ckpt
head -c 300 $T/b.ckpt >$T/cut.ckpt
expect_fail "restart: truncated checkpoint is rejected" 1 "truncated" \
	$S --scene taylor-green --restart $T/cut.ckpt

# Guard: CFL above the limit stops the run, the last good checkpoint stays
$S --scene shear-layer --set n=32,32 --set dt=0.012 --set cfl_max=0.9 --checkpoint-every 1 \
	--checkpoint $T/g.ckpt >$T/g.out 2>$T/g.err
rc=$?
check "guard: exit 1 ($rc) with step, time and where" \
	sh -c "[ $rc -eq 1 ] && grep -Eq 'step [0-9]+, t = .*CFL .* > limit 0.9 .*at face' $T/g.err"
check "guard: the last good checkpoint is kept" grep -q '^mv-checkpoint 3' $T/g.ckpt

# Snapshots: VTK image data, full field and a plane
(cd $T && $OLDPWD/$MVBIN/mv-ibsim -q -j1 --scene taylor-green-3d --steps 2 --output-every 2 \
	--set output=snap >/dev/null && $OLDPWD/$MVBIN/mv-ibsim -q -j1 --scene taylor-green-3d \
	--steps 2 --output-every 2 --set output=plane --set output_axis=x --set output_at=0.2 >/dev/null)
check "vtk: full-field snapshot has the grid's dimensions" grep -q '^DIMENSIONS 16 32 32' $T/snap_field_000002.vtk
check "vtk: plane snapshot is one cell thick" grep -q '^DIMENSIONS 1 32 32' $T/plane_field_000002.vtk
n=$(awk '/^SCALARS pressure/ { getline; for (i = 0; i < 1024; i++) { getline; k++ } } END { print k }' $T/plane_field_000002.vtk)
check "vtk: plane has 1024 pressure values ($n)" test "$n" = 1024

# Failures: nothing on stdout, one line naming the problem
expect_fail "unknown scene key" 1 "unknown scene key 'foo'" $S --scene taylor-green --set foo=1
expect_fail "bad boundary word" 1 "bc: 'wall' is not one of periodic\\|noslip\\|freeslip" \
	$S --scene duct --set bc=wall,noslip,periodic
expect_fail "unknown scene name" 1 "scene 'nosuch'" $S --scene nosuch
expect_fail "bad scene file line" 1 "bad.scene:2: dt: expected a finite number" \
	sh -c "printf 'dim 2\ndt fast\n' >$T/bad.scene; $S --scene $T/bad.scene"
expect_fail "init plane outside the box" 1 "init_plane" $S --scene taylor-green --set init_plane=yz
expect_fail "missing --scene" 2 "--scene is required" $S
expect_fail "bad thread count" 2 "threads 0" $S --scene taylor-green -j 0
expect_fail "drive file missing" 1 "nofile" $S --scene duct --set drive=$T/nofile

# Viscosity: the automatic choice is logged and can be overridden
head -3 $T/duct | grep -q "viscosity implicit"
check "duct: implicit viscosity chosen (mu dt/(rho h^2) > 0.01)" [ $? -eq 0 ]
$S --scene shear-layer --set n=32,32 --set dt=0.008 --set diag_every=0 >$T/sl
head -3 $T/sl | grep -q "viscosity explicit"
check "shear-layer: explicit viscosity chosen (mu dt/(rho h^2) = 0.0027)" [ $? -eq 0 ]
$S --scene shear-layer --set n=32,32 --set dt=0.008 --set viscosity=implicit --steps 1 | head -3 |
	grep -q "viscosity implicit"
check "shear-layer: --set viscosity=implicit overrides" [ $? -eq 0 ]

# Shear layer at Re 3000, delta = h/2.5 on 32^2: bounded, energy decays, and
# the final energy within 5% of a 128^2 run's (0.43226 at t = 1.2)
k0=$(val $T/sl ke 0) k1=$(val $T/sl ke 150) um=$(val $T/sl umax 150)
check "shear-layer 32^2: ke $k0 -> $k1 decays" awk -v a="$k0" -v b="$k1" 'BEGIN { exit !(b < a) }'
check "shear-layer 32^2: final ke $k1 within 5% of 0.43226" num_close "$k1" 0.43226 0.0216
check "shear-layer 32^2: max|u| $um stays below 1.6 (128^2: 1.31)" num_close "$um" 1 0.6

# Straightener: its axial force has zero mean over the slab, so the duct's
# mean flow stays close (it damps w - wbar there, so not equal)
$S --scene duct --set n=16,16,8 --steps 100 >$T/st0
$S --scene duct --set n=16,16,8 --set straightener=on --set straightener_at=-3 --steps 100 >$T/st
a=$(val $T/st0 mean 100) b=$(val $T/st mean 100)
check "straightener: mean flow $b within 5% of $a without, and changed" \
	awk -v a="$a" -v b="$b" 'BEGIN { exit !(b != a && b < 1.05 * a && b > 0.95 * a) }'

# The exact coupled pressure solve: a closed box under a uniform force is
# hydrostatic, u = 0 exactly; the projection leaves spurious flow
printf 'dim 2\nn 16 16\nsize 1 1\nbc noslip noslip\nmu 0.01\ndt 0.01\nt_end 0.1\nforce 0 1\npressure exact\n' >$T/box.scene
$S --scene $T/box.scene >$T/box
$S --scene $T/box.scene --set pressure=projection >$T/boxp
i=$(val $T/box cg_iters 10) ux=$(val $T/box umax 10) up=$(val $T/boxp umax 10)
check "pressure exact: hydrostatic box max|u| $ux < 1e-12 (projection: $up)" num_close "$ux" 0 1e-12
check "pressure exact: $i CG iterations (1..10)" test "$i" -ge 1 -a "$i" -le 10
check "pressure projection: spurious max|u| $up > 1e-9 (it is not exact)" awk -v u="$up" 'BEGIN { exit !(u > 1e-9) }'

# --print-scene writes a scene file that reads back to itself
$S --scene duct --set n=16,16,8 --set drive=$T/drive.txt --print-scene >$T/p1.scene
$S --scene $T/p1.scene --print-scene >$T/p2.scene
check "--print-scene round-trips" cmp -s $T/p1.scene $T/p2.scene
check "--print-scene shows overrides" grep -q '^n 16 16 8$' $T/p1.scene
# a 2D scene's papillary_shift (not one value per axis) prints its three
# numbers, which read back; an axis key prints two
$S --scene membrane2d --set papillary_shift=0.1,0.2,0.3 --set papillary_times=0,1,2,3,4 \
	--print-scene >$T/p2d1.scene
$S --scene $T/p2d1.scene --print-scene >$T/p2d2.scene 2>$T/p2d.err
check "--print-scene 2D: papillary_shift prints 3 numbers" grep -q '^papillary_shift 0.1 0.2 0.3$' $T/p2d1.scene
check "--print-scene 2D: centre prints 2 (one per axis)" grep -q '^centre [^ ]* [^ ]*$' $T/p2d1.scene
check "--print-scene 2D with papillary_shift round-trips" cmp -s $T/p2d1.scene $T/p2d2.scene
# dt_factor's old name dt_safety is read as it
$S --scene duct --set dt_safety=7 --print-scene >$T/old.scene
check "dt_safety (old name) sets dt_factor" grep -q '^dt_factor 7$' $T/old.scene
check "--print-scene names dt_factor, not dt_safety" sh -c "! grep -q dt_safety $T/old.scene"

# The drive from mv-pressure: its Fourier series (-c) and its own table of
# the same series at the half steps give the same flow (table: 10 digits)
printf 'dim 3\nn 8 8 8\nsize 1 1 12\nbc periodic periodic periodic\nmu 0.04\ndt 0.001\ninit rest\nmeter_axis z\ndiag_every 0\n' >$T/per.scene
$MVBIN/mv-pressure -c >$T/dp.series
$MVBIN/mv-pressure --dt 0.0005 >$T/dp.table.full
awk '!/^#/ { print $1, $4 }' $T/dp.table.full >$T/dp.table
$S --scene $T/per.scene --drive $T/dp.series --steps 100 >$T/df
$S --scene $T/per.scene --drive $T/dp.table --steps 100 >$T/dt
a=$(val $T/df mean 100) b=$(val $T/dt mean 100)
check "drive: Fourier series and table give mean w $a, $b (rel 1e-8)" \
	num_close "$a" "$b" "$(awk -v a="$a" 'BEGIN { print (a < 0 ? -a : a) * 1e-8 }')"
check "drive: the flow moves ($a cm/s)" awk -v a="$a" 'BEGIN { exit !(a * a > 0) }'
# ... and in a periodic box the mean velocity is exactly sum dt (-P(t + dt/2) / H) / rho
w=$(awk '!/^#/ { k = int($1 / 0.0005 + 0.5); if (k % 2 == 1 && k < 200) s += -$4 * 1333.22368 / 12 * 0.001 } END { printf "%.12g", s }' $T/dp.table.full)
check "drive: mean w $a equals the integrated force $w" \
	num_close "$a" "$w" "$(awk -v a="$a" 'BEGIN { print (a < 0 ? -a : a) * 1e-8 }')"

# scene files read whole lines; a directory is no scene; each per-axis key takes dim values
expect_fail "a directory as the scene: refused" 1 "/tmp: a directory: expected a regular file \\(a scene\\)" $S --scene /tmp --steps 1
{ printf '# note '; head -c 1100 /dev/zero | tr '\0' x; printf ' stiffness 5\n'; cat data/scenes/membrane2d.scene; } >$T/long.scene
check "a long comment's tail sets no key" sh -c "$S --scene $T/long.scene --print-scene | grep -qx 'stiffness 1000000'"
expect_fail "--set n=48 on a 2D scene: refused (one per axis)" 1 "n: 1 value for a 2D box: expected 2" \
	$S --scene membrane2d --set n=48 --steps 1
expect_fail "--set n=48,40,7 on a 2D scene: refused" 1 "n: 3 values for a 2D box" \
	$S --scene membrane2d --set n=48,40,7 --steps 1
expect_fail "t_end 1e300: refused, not a negative step count" 1 "too many" \
	$S --scene taylor-green --set t_end=1e300
expect_fail "--set dt=0: names --set and the key, not the scene file" 1 "^mv-ibsim: --set: dt 0: expected > 0" \
	$S --scene taylor-green --set dt=0
printf 'dim 2\nn 16 16\nsize 1 1\nrho -1\n' >$T/rho.scene
expect_fail "a range error in a scene file names its line and key" 1 "rho.scene:4: rho -1: expected > 0" \
	$S --scene $T/rho.scene
printf 'dim 2\nn 64 64 64\n' >$T/n3.scene
expect_fail "a scene line n 64 64 64 in 2D: refused" 1 "n3.scene: n: 3 values for a 2D box" $S --scene $T/n3.scene
expect_fail "mv-ring -N 100000000: the cap is named" 2 "^mv-ring: -N 100000000: expected a whole number in 4\.\.16777216$" \
	$MVBIN/mv-ring -N 100000000
$MVBIN/mv-ibsim --scene taylor-green --foo >$T/o 2>$T/e
check "a bad option: one line naming it, then the hint" \
	sh -c "[ \$(wc -l <$T/e) -eq 2 ] && grep -q \"unrecognized option '--foo'\" $T/e && grep -q '^Try ' $T/e"
