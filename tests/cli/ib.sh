# mv-ibsim with an immersed structure: membrane2d (the paper's pressurised
# circle), the structure round trip through a stream, dt auto and its
# warning, Lagrangian snapshots, the walled 3D cylinder, the relaxing
# ellipse, restart bit for bit, points outside a wall; the divergence-free
# interpolation (area kept, restart, threads, its refusals).
. tests/cli/lib.sh
S="$MVBIN/mv-ibsim -q -j1"
col() { awk -v n="$2" '/^# step/ { for (i = 2; i <= NF; i++) if ($i == n) print i - 1; exit }' "$1"; }
val() { c=$(col "$1" "$2"); awk -v c="$c" -v s="$3" '!/^#/ && $1 == s { print $c }' "$1"; }
rel() { awk -v a="$1" -v b="$2" 'BEGIN { d = a / b - 1; print d < 0 ? -d : d }'; }

# membrane2d, 3 layers at h/2, to t = 0.01 s (500 steps)
$S --scene membrane2d --set layers=3 --steps 500 >$T/m3 2>$T/m3.err
dp=$(val $T/m3 jump 500) a0=$(val $T/m3 area 0) a=$(val $T/m3 area 500) u3=$(val $T/m3 umax 500)
check "membrane2d layers=3: pressure jump $dp within 1 % of 31250" num_close "$(rel "$dp" 31250)" 0 0.01
check "membrane2d layers=3: area drift $(rel "$a" "$a0") < 3e-3 over 0.01 s" num_close "$(rel "$a" "$a0")" 0 3e-3
check "membrane2d: no dt warning at the scene's dt" test ! -s $T/m3.err
$S --scene membrane2d --steps 500 >$T/m1
u1=$(val $T/m1 umax 500)
check "membrane2d: 1 layer max|u| $u1 >= 5 x 3 layers at h/2 $u3 (the paper: 7.7x)" \
	awk -v a="$u1" -v b="$u3" 'BEGIN { exit !(a >= 5 * b) }'
# the one-layer area leak is the method's (bench/area.txt): D.u at round-off in every
# sampled step, the loss the same at half the dt (the points' velocity at the right time
# level), and a steady leak rather than a start-up transient
dm=$(awk -v c="$(col $T/m1 divmax)" '!/^#/ && $c > m { m = $c } END { print m + 0 }' $T/m1)
check "membrane2d: max |D.u| $dm < 1e-9 1/s with the membrane" num_close "$dm" 0 1e-9
$S --scene membrane2d --set dt=1e-5 --steps 500 >$T/m1h
a0=$(val $T/m1 area 0) a5=$(val $T/m1 area 250) a10=$(val $T/m1 area 500) b5=$(val $T/m1h area 500)
check "membrane2d: area loss to 5 ms at dt/2 equals dt's ($b5, $a5)" \
	awk -v a="$a5" -v b="$b5" -v z="$a0" 'BEGIN { d = a - b; exit !((d < 0 ? -d : d) <= 1e-3 * (z - a)) }'
check "membrane2d: area loss 5-10 ms above 0-5 ms (a steady leak)" \
	awk -v z="$a0" -v a="$a5" -v b="$a10" 'BEGIN { exit !(a - b > z - a && z - a > 0) }'

# the structure as a stream: dump, inspect, run from stdin = generated run
$S --scene membrane2d --set layers=3 --dump-structure >$T/s.mv
check "--dump-structure: 603 vertices for 3 layers" grep -q "^vertices 603 " $T/s.mv
check "--dump-structure: mv-info reads it" sh -c "$MVBIN/mv-info <$T/s.mv >/dev/null"
$S --scene membrane2d --set layers=3 --steps 50 >$T/g
$S --scene membrane2d --set structure=stream --steps 50 <$T/s.mv >$T/r
check "structure from stdin runs like the generated one (step 50 row)" \
	test "$(grep '^50 ' $T/g)" = "$(grep '^50 ' $T/r)"
$S --scene membrane2d --steps 50 $T/s.mv >$T/r2
check "structure file operand = stdin" test "$(grep '^50 ' $T/r2)" = "$(grep '^50 ' $T/r)"

# dt auto: dt_factor (10) times the estimate; a larger dt warns
$S --scene membrane2d --dt auto --steps 1 >$T/auto
check "--dt auto: dt = 10 x the estimate" awk '/^# structure/ { d = $8; e = $13 } END { exit !(d > 0 && d / e > 9.999 && d / e < 10.001) }' $T/auto
$S --scene membrane2d --dt 1e-4 --steps 1 >/dev/null 2>$T/w
check "--dt beyond the suggestion warns" grep -q "warning: dt 0.0001 s is beyond the suggested" $T/w

# Lagrangian snapshots: an mv stream and a VTK file per frame
$S --scene membrane2d --steps 20 --set structure_every=10 --set output=$T/snap >/dev/null
check "structure_every: snap_valve_000010.mv and snap_valve_000020.vtp written" test -s $T/snap_valve_000010.mv -a -s $T/snap_valve_000020.vtp
check "snapshot stream has tensions and its time" sh -c "grep -q '^time 0.0002' $T/snap_valve_000010.mv && grep -q 'tension' $T/snap_valve_000010.mv"
check "structure_every: the index snap_valve.pvd lists both snapshots in time order" \
	sh -c "grep -c 'DataSet timestep' $T/snap_valve.pvd | grep -qx 2 && grep -A1 'timestep=\"0.0002\"' $T/snap_valve.pvd | grep -q 'snap_valve_000020.vtp'"

# 3D: the cylinder in the walled box
$S --scene cylinder3d --steps 50 >$T/c
dp=$(val $T/c jump 50)
check "cylinder3d: pressure jump $dp within 1 % of k/R = 66667" num_close "$(rel "$dp" 66666.667)" 0 0.01

# the relaxing ellipse: area kept, pressure jump -> kappa / R = 4
$S --scene ellipse2d >$T/el
a0=$(val $T/el area 0) a=$(val $T/el area 2000) dp=$(val $T/el jump 2000)
check "ellipse2d: area drift $(rel "$a" "$a0") < 3e-3 over 1 s" num_close "$(rel "$a" "$a0")" 0 3e-3
check "ellipse2d: pressure jump $dp within 5 % of 4" num_close "$dp" 4 0.2

# failures
expect_fail "cylinder beyond the walls: exit 1, names the point" 1 "mv-ibsim: .*point 0 at .* is outside the walls at x" \
	$S --scene cylinder3d --set radius=3.5 --steps 1
expect_fail "restart from a missing checkpoint: exit 1 naming it" 1 "--restart .*x.ckpt: No such file" \
	$S --scene membrane2d --restart $T/x.ckpt
expect_fail "bad --dt" 2 "--dt fast: expected" $S --scene membrane2d --dt fast
expect_fail "2D structure in 3D refused" 1 "structure membrane needs dim 2" $S --scene cylinder3d --set structure=membrane

# interpolation divfree (dfib.h): one layer keeps its area, the spurious
# flow collapses; restart and threads as bit for bit as the standard pair
$S --scene membrane2d --set interpolation=divfree --steps 500 >$T/d1
a0=$(val $T/d1 area 0) a=$(val $T/d1 area 500) ud=$(val $T/d1 umax 500) us=$(val $T/m1 umax 500)
check "membrane2d divfree 1 layer: area drift $(rel "$a" "$a0") < 1e-4 over 0.01 s" num_close "$(rel "$a" "$a0")" 0 1e-4
check "membrane2d divfree 1 layer: max|u| $ud < standard's $us / 10" awk -v a="$ud" -v b="$us" 'BEGIN { exit !(a < b / 10) }'
dp=$(val $T/d1 jump 500)
check "membrane2d divfree 1 layer: pressure jump $dp (fluid + load) within 1 % of 31250" num_close "$(rel "$dp" 31250)" 0 0.01
$S --scene membrane2d --set interpolation=divfree --steps 100 --checkpoint-every 50 --checkpoint $T/da.ckpt >$T/dfull
$S --scene membrane2d --set interpolation=divfree --steps 50 --checkpoint-every 50 --checkpoint $T/db.ckpt >/dev/null
$S --scene membrane2d --set interpolation=divfree --restart $T/db.ckpt --steps 50 >$T/drest
check "divfree restart: the step-100 row is identical" test "$(grep '^100 ' $T/dfull)" = "$(grep '^100 ' $T/drest)"
$MVBIN/mv-ibsim -q -j2 --scene membrane2d --set interpolation=divfree --steps 100 >$T/dj2
check "divfree: -j2 gives the -j1 rows bit for bit" test "$(grep -v '^#' $T/dfull)" = "$(grep -v '^#' $T/dj2)"
expect_fail "divfree with walls refused" 1 "interpolation divfree: needs both axes periodic \(axis x has walls\)" \
	$S --scene membrane2d --set interpolation=divfree --set bc=noslip,periodic --steps 1
expect_fail "divfree in 3D refused" 1 "interpolation divfree: 2D only" \
	$S --scene cylinder3d --set interpolation=divfree --steps 1
expect_fail "unknown interpolation" 1 "interpolation: 'fast' is not one of standard\|divfree" \
	$S --scene membrane2d --set interpolation=fast

# threads: the binned spread sums in an order independent of the thread count
$MVBIN/mv-ibsim -q -j2 --scene membrane2d --set layers=3 --steps 50 >$T/g2
check "membrane2d: -j2 gives the -j1 rows bit for bit" test "$(grep -v '^#' $T/g)" = "$(grep -v '^#' $T/g2)"

# restart: the structure's state rides in the checkpoint; the rows continue bit for bit
$S --scene membrane2d --set layers=3 --steps 100 --checkpoint-every 50 --checkpoint $T/a.ckpt >$T/full
$S --scene membrane2d --set layers=3 --steps 50 --checkpoint-every 50 --checkpoint $T/b.ckpt >/dev/null
$S --scene membrane2d --set layers=3 --restart $T/b.ckpt --steps 50 --checkpoint-every 50 --checkpoint $T/b.ckpt >$T/rest
check "restart with a structure: the step-100 row is identical" test "$(grep '^100 ' $T/full)" = "$(grep '^100 ' $T/rest)"
check "restart with a structure: the checkpoints (fluid and structure) are identical" cmp -s $T/a.ckpt $T/b.ckpt

# the valve of the pipeline (collagen links, ties, targets) in the paper's walled box
$MVBIN/mv-ring -N 32 | $MVBIN/mv-mesh | $MVBIN/mv-equilibrium -q | $MVBIN/mv-constitute -q |
	$MVBIN/mv-remesh 2>/dev/null | $MVBIN/mv-thicken >$T/valve.mv
$S --scene duct --set n=16,16,32 --set force=0,0,0 --set dt=1e-5 --steps 10 $T/valve.mv >$T/v 2>$T/v.err
check "valve stream in the duct: 10 steps, finite structure velocity" \
	awk '!/^#/ && $1 == 10 { ok = $NF > 0 && $NF < 1e3 } END { exit !ok }' $T/v
check "valve stream: header names its 804 points (3 layers of 268)" grep -q "^# structure: 804 points" $T/v

# grid-aligned jets: with one layer the flow's energy gathers near the axes
$S --scene membrane2d --steps 500 --set output_every=500 --set output=$T/jet >/dev/null
fr=$(awk -v cx=0.5 -v cy=0.5 -f tests/cli/axis.awk $T/jet_field_000500.vtk)
check "membrane2d 1 layer: $fr of the kinetic energy within 10 deg of an axis (> 0.3; uniform 0.222)" \
	awk -v f="$fr" 'BEGIN { exit !(f > 0.3) }'
