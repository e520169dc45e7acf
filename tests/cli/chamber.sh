# mv-ibsim --scene chamber: the valve in the test chamber on a small grid
# (16 x 16 x 32, the N = 64 valve remeshed for it): the series' columns,
# the relaxed and balanced starts, restart bit for bit with moving roots, the single
# checkpoint (checksum, a new dt), a stop on SIGTERM, a blow-up, the
# structure's refusals, snapshots and their indexes.
. tests/cli/lib.sh
S="$MVBIN/mv-ibsim -q -j1 --scene chamber --set n=16,16,32"
col() { awk -v n="$2" '/^# step/ { for (i = 2; i <= NF; i++) if ($i == n) print i - 1; exit }' "$1"; }
val() { c=$(col "$1" "$2"); awk -v c="$c" -v s="$3" '!/^#/ && $1 == s { print $c }' "$1"; }
design="$MVBIN/mv-ring -N 64 | $MVBIN/mv-mesh | $MVBIN/mv-equilibrium -q | $MVBIN/mv-constitute -q"
sh -c "$design" >$T/unloaded.mv
$MVBIN/mv-remesh -q --dx 0.375 <$T/unloaded.mv >$T/remeshed.mv
$MVBIN/mv-thicken -q --partition <$T/remeshed.mv >$T/v.mv
$MVBIN/mv-pressure --scenario normal --coefficients >$T/drive.txt
still="--set papillary_shift=0,0,0 --set papillary_times=0,0.1,0.46,0.5,0.8"
# no drive: dp 0 throughout (the chamber refuses a run without --drive)
printf '0 0\n1 0\n' >$T/zero.txt
Z="--drive $T/zero.txt"

# the series: t dp Q first, as mv-flux reads it
$S --drive $T/drive.txt --steps 20 --set diag_every=10 $T/v.mv >$T/f
check "series header: step t dp Q Q_plane leak first" grep -q '^# step t dp Q Q_plane leak ke' $T/f
check "series: rows at steps 0, 10, 20" test "$(grep -vc '^#' $T/f)" = 3
dp=$(val $T/f dp 0)
check "dp at t = 0 is the drive's P(0) in mmHg ($dp)" num_close "$dp" "$($MVBIN/mv-pressure --scenario normal --dt 0.8 | awk '!/^#/ { print $4; exit }')" 1e-6
check "mv-flux reads the chamber's series by name (no column error)" \
	sh -c "! $MVBIN/mv-flux <$T/f 2>&1 | grep -q 'column'"

# t_start: a window of the beat from rest, the drive at its phase
$S --drive $T/drive.txt --set t_start=0.5 --steps 10 --set diag_every=10 $T/v.mv >$T/ts
dp5=$($MVBIN/mv-pressure --scenario normal --dt 0.1 | awk '!/^#/ && $1 == 0.5 { print $4 }')
t0=$(val $T/ts t 0) d0=$(val $T/ts dp 0)
check "t_start 0.5: the first row is t = $t0" test "$t0" = 0.5
check "t_start 0.5: dp there is the drive's ($d0 = $dp5)" num_close "$d0" "$dp5" 1e-6

# start relaxed (the default) and balanced: with the roots held and no
# drive nothing moves; released, the start kicks
$S $Z $still --steps 10 --set diag_every=10 $T/v.mv >$T/rlx 2>$T/rlx.err
$S $Z $still --set start=balanced --steps 10 --set diag_every=10 $T/v.mv >$T/bal
$S $Z $still --set start=released --steps 10 --set diag_every=10 $T/v.mv >$T/rel
ux=$(val $T/rlx umax_ib 10) ub=$(val $T/bal umax_ib 10) ur=$(val $T/rel umax_ib 10)
check "start relaxed, no drive: max |U| $ux < 1e-8 cm/s after 10 steps" num_close "$ux" 0 1e-8
check "start balanced, no drive: max |U| $ub < 1e-8 cm/s after 10 steps" num_close "$ub" 0 1e-8
check "start released, no drive: max |U| $ur > 1 cm/s (the targets' unbalanced load)" \
	awk -v u="$ur" 'BEGIN { exit !(u > 1) }'
check "start relaxed: no note on stderr under -q" test ! -s $T/rlx.err
$MVBIN/mv-ibsim -j1 --scene chamber --set n=16,16,32 $Z $still --steps 0 $T/v.mv >/dev/null 2>$T/rlx.log
res=$(sed -n 's/.*start relaxed: .* Newton steps, |F|_2 [^ ]* -> \([^ ]*\) dyn.*/\1/p' $T/rlx.log)
check "start relaxed: the run log has the Newton steps and |F|_2 $res < 1e-6 dyn at the end" \
	sh -c "grep -q 'start relaxed: Newton step 1 ' $T/rlx.log && awk -v r='$res' 'BEGIN { exit !(r != \"\" && r < 1e-6) }'"
$S --dump-structure --set start=released $T/v.mv >$T/dump-rel.mv
$S --dump-structure $T/v.mv >$T/dump-rlx.mv
# the first target: its anchor (tx) and its vertex's x, given and relaxed
anchor0() { awk '$1 == "targets" { t = 1; for (i = 2; i <= NF; i++) if ($i == "tx") c = i - 2; next } t { print $c; exit }' "$1"; }
vx=$(awk '$1 == "targets" { t = 1; next } t { print $1; exit }' $T/dump-rlx.mv)
vpos() { awk -v n="$2" '$1 == "vertices" { v = 1; i = 0; next } v { if (i++ == n) { print $1; exit } }' "$1"; }
a_rlx=$(anchor0 $T/dump-rlx.mv)
x_rel=$(vpos $T/dump-rel.mv "$vx") x_rlx=$(vpos $T/dump-rlx.mv "$vx")
check "start relaxed: the first target's anchor is its vertex's given place ($a_rlx = $x_rel)" \
	num_close "$a_rlx" "$x_rel" 1e-12
check "start relaxed: that vertex moved to its equilibrium ($x_rlx, was $x_rel)" \
	awk -v a="$x_rlx" -v b="$x_rel" 'BEGIN { exit !(a - b > 1e-6 || b - a > 1e-6) }'
$S --dump-structure --set start=balanced $T/v.mv >$T/dump.mv
check "--dump-structure: the balanced anchors are in tx ty tz, the motion section is kept" \
	sh -c "grep -q '^targets [0-9]* vertex k eta moving tx ty tz' $T/dump.mv && grep -q '^motion 5 t dx dy dz' $T/dump.mv"
$S --dump-structure --set papillary_shift=1,0,0 --set papillary_times=0,0.2,0.4,0.5,0.8 $T/v.mv >$T/dump2.mv
check "papillary_shift/times: the dumped motion is the scene's" \
	sh -c "grep -A2 '^motion' $T/dump2.mv | tail -1 | grep -qx '0.20000000000000001 1 0 0'"
$S $Z $still --set papillary_shift=0,0,0 --set papillary_times=0,0.1,0.46,0.5,0.8 --steps 2 $T/v.mv >/dev/null
check "papillary keys with the roots still run" test $? = 0

# restart bit for bit with moving roots and the ring's lagged flux
$S --drive $T/drive.txt --steps 40 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/a.ckpt $T/v.mv >$T/full
$S --drive $T/drive.txt --steps 20 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/b.ckpt $T/v.mv >/dev/null
$S --drive $T/drive.txt --restart $T/b.ckpt --steps 20 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/b.ckpt >$T/rest
check "restart: the step-40 row equals the uninterrupted run's" test "$(grep '^40 ' $T/full)" = "$(grep '^40 ' $T/rest)"
check "restart: the step-40 checkpoints are identical (fluid, structure, anchors, meter)" cmp -s $T/a.ckpt $T/b.ckpt
check "restart: no second checkpoint file beside it" test ! -e $T/a.ckpt.mv
# partition wall (ib/wall.h): the partition but its ring 1 as a wall on
# the grid; at rest with no drive, restart bit for bit, a wall checkpoint
# only under partition wall, and the valve still sealed from the drive
W="--set partition=wall"
$S $Z $still $W --steps 10 --set diag_every=10 $T/v.mv >$T/wrlx
uw=$(val $T/wrlx umax_ib 10) umw=$(val $T/wrlx umax 10)
check "partition wall, relaxed, no drive: max |U| $uw < 1e-8 cm/s after 10 steps" num_close "$uw" 0 1e-8
check "partition wall, relaxed, no drive: max |u| $umw < 1e-8 cm/s after 10 steps" num_close "$umw" 0 1e-8
$S $W --drive $T/drive.txt --steps 40 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/wa.ckpt $T/v.mv >$T/wfull
$S $W --drive $T/drive.txt --steps 20 --set diag_every=10 --checkpoint $T/wb.ckpt $T/v.mv >/dev/null
$S $W --drive $T/drive.txt --restart $T/wb.ckpt --steps 20 --set diag_every=10 --checkpoint-every 20 >$T/wrest
check "partition wall: the restart's step-40 row is the uninterrupted run's" \
	test "$(grep '^40 ' $T/wfull)" = "$(grep '^40 ' $T/wrest)"
check "partition wall: ... and so are the step-40 checkpoints (the wall's state in them)" \
	sh -c "cmp -s $T/wa.ckpt $T/wb.ckpt && grep -aq '^wall [0-9]* c node k eta d' $T/wa.ckpt"
awk '/^end$/ { print "wall 1 c node k eta d"; print "0 5 1 0 0" } { print }' $T/v.mv >$T/vwall.mv
expect_fail "partition wall: a stream with both a saved wall and the partition's points is refused" 1 \
	"partition wall: the structure has a saved wall .* 3672 partition vertices beyond ring 1" \
	$S $W --drive $T/drive.txt --steps 1 $T/vwall.mv
expect_fail "partition wall: its checkpoint restarted as points is refused" 1 \
	"holds a partition wall .*run it with partition wall" $S --drive $T/drive.txt --restart $T/wa.ckpt --steps 1
$MVBIN/mv-ibsim -j1 --scene chamber --set n=16,16,32 $Z $still $W --steps 0 $T/v.mv >/dev/null 2>$T/w.log
nw=$(sed -n 's/.*partition wall: \([0-9]*\) partition points and .* links replaced by \([0-9]*\) grid nodes.*/\1 \2/p' $T/w.log)
np=$($MVBIN/mv-info $T/v.mv | awk '/^vertices/ { v = 1 } /^links/ { v = 0 } v && $1 ~ /^net_/ { n += $2 } END { print n }')
check "partition wall: the log says what it replaced ($nw), all partition points but ring 1 of 3 layers ($np - 3 x 64)" \
	test "${nw%% *}" = "$((np - 192))"
# the leak around the valve (Q_plane - Q) over 0.3 s of the normal beat:
# the wall seals at least as well as the points (here ten times better)
maxleak() { awk -v c="$(col "$1" leak)" '!/^#/ { v = $c < 0 ? -$c : $c; if (v > m) m = v } END { print m + 0 }' "$1"; }
for p in points wall; do
	$S --drive $T/drive.txt --set partition=$p --set t_end=0.3 --set diag_every=100 $T/v.mv >$T/leak-$p
done
lp=$(maxleak $T/leak-points) lw=$(maxleak $T/leak-wall)
check "partition wall: max |leak| over 0.3 s $lw ml/s, at most the points' $lp" \
	awk -v w="$lw" -v p="$lp" 'BEGIN { exit !(w > 0 && w <= p) }'
expect_fail "restart with a STRUCTURE operand: refused" 1 "takes the structure from its checkpoint" \
	$S --drive $T/drive.txt --restart $T/a.ckpt $T/v.mv
cp $T/a.ckpt $T/bad.ckpt
printf 'X' | dd of=$T/bad.ckpt bs=1 seek=5000 conv=notrunc 2>/dev/null
expect_fail "restart: a changed byte fails the checksum" 1 "checksum mismatch" \
	$S --drive $T/drive.txt --restart $T/bad.ckpt --steps 1
head -c 20000 $T/a.ckpt >$T/cut.ckpt
expect_fail "restart: a truncated checkpoint is refused" 1 "truncated" $S $Z --restart $T/cut.ckpt --steps 1
{ cat $T/a.ckpt; echo more; } >$T/long.ckpt
expect_fail "restart: a checkpoint with bytes after its end line is refused" 1 "appended to it" \
	$S $Z --restart $T/long.ckpt --steps 1
expect_fail "restart: another scene's checkpoint is refused" 1 "another run" \
	$S --drive $T/drive.txt --restart $T/a.ckpt --set straightener=off --steps 1
expect_fail "restart: papillary keys other than the checkpoint's motion are refused" 1 \
	"papillary_shift and papillary_times are not the checkpoint's papillary motion" \
	$S --drive $T/drive.txt --restart $T/a.ckpt --set papillary_shift=1,0,0 \
	--set papillary_times=0,0.1,0.46,0.5,0.8 --steps 1
$S --drive $T/drive.txt --restart $T/a.ckpt --set papillary_shift=1.25,0,0.25 \
	--set papillary_times=0,0.1,0.46,0.5,0.8 --steps 1 --checkpoint $T/x.ckpt >/dev/null 2>$T/err
check "restart: the keys of the checkpoint's own motion (mv-thicken's, the paper's) run" test $? = 0
dt0=$(awk '/^# structure/ { print $8 }' $T/full)
check "header: the dt estimate's vertex and element kind (chordae tree links)" \
	grep -Eq "^# dt estimate limited at vertex [0-9]+: .* [0-9]+ % from its tree links$" $T/full
$S --drive $T/drive.txt --restart $T/a.ckpt --dt 1e-5 --steps 10 --set diag_every=10 --checkpoint $T/x.ckpt >$T/dt 2>/dev/null
t40=$(val $T/full t 40) t50=$(val $T/dt t 50)
check "restart with --dt 1e-5 (was $dt0): applied, time goes on ($t40 + 1e-4 = $t50)" \
	awk -v a="$t40" -v b="$t50" 'BEGIN { d = b - a - 1e-4; exit !(d < 1e-12 && d > -1e-12) }'

# SIGTERM: the step finishes, a checkpoint is written, exit non-zero, rows complete
# (stopped soon after its step-40 row, not after a fixed time: a faster
# run got to where a link exceeds link_max h, which a restart refuses)
$MVBIN/mv-ibsim -j1 --scene chamber --set n=16,16,32 --drive $T/drive.txt --steps 100000 \
	--checkpoint $T/sig.ckpt $T/v.mv >$T/sig 2>$T/sig.err &
pid=$!
i=0
while [ "$(grep -c '^[0-9]' $T/sig)" -lt 3 ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
kill -TERM $pid
wait $pid
rc=$?
check "SIGTERM: exit non-zero ($rc), says interrupted and where the state is" \
	sh -c "[ $rc -ne 0 ] && grep -q 'interrupted at step [0-9]*, t = .*sig.ckpt' $T/sig.err"
check "SIGTERM: the series ends with a whole row" sh -c "tail -c 1 $T/sig | od -c | grep -q '\\\\n'"
$S --drive $T/drive.txt --restart $T/sig.ckpt --steps 1 >/dev/null
check "SIGTERM: its checkpoint restarts" test $? = 0

# a blow-up stops naming step and time; the last good checkpoint stays
$S --drive $T/drive.txt --set dt=2e-3 --steps 40 --checkpoint-every 1 --checkpoint $T/g.ckpt $T/v.mv \
	>$T/g 2>$T/g.err
rc=$?
check "blow-up: exit 1 ($rc), says unstable, step and time" \
	sh -c "[ $rc -eq 1 ] && grep -q 'unstable .*g.ckpt.*step [0-9]*, t = ' $T/g.err"
$S --drive $T/drive.txt --restart $T/g.ckpt --dt 1e-5 --steps 1 >/dev/null 2>&1
check "blow-up: the kept checkpoint restarts with a smaller dt" test $? = 0

# the structure must suit the scene
$MVBIN/mv-thicken -q <$T/remeshed.mv >$T/nopart.mv
expect_fail "no partition: refused" 1 "no partition .*mv-thicken --partition" $S $Z $T/nopart.mv
expect_fail "links longer than h: refused, names the remesh" 1 "links row [0-9]+ .*more than link_max.*mv-remesh --dx 0.1875" \
	$S $Z --set n=32,32,64 $T/v.mv
expect_fail "a box that is not the stream's: refused" 1 "metadata box 3.*scene's box" \
	$S $Z --set lo=-4,-4,-9 --set size=8,8,12 $T/v.mv
cp $T/v.mv $T/in
expect_fail "a stream on stdin the scene would ignore: refused" 1 "would ignore the stream" \
	$MVBIN/mv-ibsim -q --scene duct --steps 1
rm -f $T/in
printf 'not a series\n' >$T/junk.txt
expect_fail "a drive that is not a series: refused, names --drive" 1 "^mv-ibsim: --drive" \
	$S --drive $T/junk.txt --steps 1 $T/v.mv
printf '0.8\n1e308\n1 0\n' >$T/huge.txt
expect_fail "a drive whose a0 is 1e308 mmHg: refused with its line" 1 "^mv-ibsim: --drive.*huge.txt:2: expected a0 \\(mmHg\\) of at most 200000 mmHg" \
	$S --drive $T/huge.txt --steps 1 $T/v.mv
expect_fail "meter_ring without a structure stream: refused" 1 "meter_ring needs structure stream" \
	$MVBIN/mv-ibsim -q --scene duct --set meter_ring=on --steps 1

# snapshots: field and valve under their own names, each with a .pvd index
$S $Z --steps 4 --set structure_every=2 --set output_every=4 --set output_axis=z --set output=$T/snap $T/v.mv >/dev/null
check "snapshots: snap_valve_000002.mv, .vtp and snap_field_000004.vtk" \
	test -s $T/snap_valve_000002.mv -a -s $T/snap_valve_000004.vtp -a -s $T/snap_field_000004.vtk
check "snapshots: snap_valve.pvd lists 2, snap_field.pvd 1" \
	sh -c "[ \$(grep -c DataSet $T/snap_valve.pvd) = 2 ] && [ \$(grep -c DataSet $T/snap_field.pvd) = 1 ]"
expect_fail "an output directory that does not exist: refused before any step" 1 "cannot write /nonexistent" \
	$S $Z --steps 4 --set structure_every=2 --set output=/nonexistent/x $T/v.mv
