# Runs and restarts under a hostile user (issue 29): signals during the
# checkpoint and during input, a restart that changes the drive, a run
# continued to a later t_end appended to its first part, checkpoint paths
# checked before work, bounded -j and sizes, the process's name, a chamber
# run without its drive.  The chamber on 16 x 16 x 32, a few steps.
. tests/cli/lib.sh
B=$(cd "$MVBIN" && pwd)

# --- bounds: -j, generated structures, mv-flux --slices ---
expect_fail "-j 100000 is refused (libgomp crashed on it)" 2 "^mv-ibsim: --threads 100000: expected a whole number in 1\.\.1024$" \
	$B/mv-ibsim -s duct -S n=8,8,8 -j 100000 --steps 1 -q
expect_fail "membrane2d ds=1e-5 (6 GB of stream) is refused before any work" 1 \
	"^mv-ibsim: structure: ds 1e-05 cells makes 1.01e\+07 points .* more than 1e\+06" \
	$B/mv-ibsim -s membrane2d -S ds=1e-5 --dump-structure
expect_fail "mv-flux --slices 1e-9 is refused before the series is read" 2 \
	"^mv-flux: --slices 1e-09: 8e\+08 slices a beat of 0.8 s, at most 10000" $B/mv-flux --slices 1e-9

# --- the process keeps its name through the OMP_WAIT_POLICY re-exec ---
env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT $B/mv-ibsim -q -s duct -S n=8,8,8 --steps 100000000 \
	-S checkpoint=$T/name.ckpt >/dev/null 2>&1 &
pid=$!
# Wait (bounded, 10 s) for the new image: its environment has the policy
# and it has set its name again, a moment after the exec (CI read it between).
i=0
while { [ "$(cat /proc/$pid/environ 2>/dev/null | tr '\0' '\n' | grep -c '^OMP_WAIT_POLICY=passive')" = 0 ] ||
	[ "$(cat /proc/$pid/comm 2>/dev/null)" = exe ]; } && [ $i -lt 200 ]; do
	sleep 0.05; i=$((i + 1))
done
name=$(cat /proc/$pid/comm 2>/dev/null)
kill -TERM $pid; wait $pid
check "after the re-exec for OMP_WAIT_POLICY the process is named mv-ibsim ($name), not exe" test "$name" = mv-ibsim

# --- the chamber: a valve for 16 x 16 x 32, the normal and high drives ---
$B/mv-ring -N 64 | $B/mv-mesh | $B/mv-equilibrium -q | $B/mv-constitute -q |
	$B/mv-remesh -q --dx 0.375 | $B/mv-thicken -q --partition >$T/v.mv
$B/mv-pressure --scenario normal --coefficients >$T/drive.txt
$B/mv-pressure --scenario high --coefficients >$T/high.txt
C="$B/mv-ibsim -j1 --scene chamber --set n=16,16,32"
S="$C -q --drive $T/drive.txt"
step_of() { head -n 3 "$1" | sed -n 's/^step \([0-9]*\) .*/\1/p'; }

# --- 13. the chamber needs its drive, and says which file it takes ---
expect_fail "a chamber run without --drive is refused, naming --drive and mv-pressure -c" 1 \
	"^mv-ibsim: .*chamber.scene: the scene needs a drive \(need_drive on\): give --drive FILE, e.g. of mv-pressure --scenario normal -c" \
	$C -q --steps 1 $T/v.mv
$B/mv-pressure --scenario normal >$T/table.txt
expect_fail "--drive given mv-pressure's own table: the message names -c" 1 \
	"^mv-ibsim: --drive: .*table.txt:3: 4 numbers: expected the series of mv-pressure -c .*give its -c series" \
	$C -q --drive $T/table.txt --steps 1 $T/v.mv

# --- 4. the checkpoint's directory is checked before the first step ---
expect_fail "--checkpoint in a missing directory: refused before any step" 1 \
	"^mv-ibsim: cannot write /nonexistent/x.ckpt.tmp: .*where a stop saves the state" \
	$S --steps 5 --checkpoint /nonexistent/x.ckpt $T/v.mv

mkdir $T/none && (cd $T/none && $S --steps 5 -S checkpoint=none $T/v.mv >/dev/null)
check "checkpoint none: the run ends 0 ($?) and writes no file" sh -c "[ $? -eq 0 ] && [ -z \"\$(ls -A $T/none)\" ]"
expect_fail "checkpoint none with checkpoint_every: refused before any step" 1 \
	"checkpoint_every 5 with checkpoint none" $S --steps 5 -S checkpoint=none --checkpoint-every 5 $T/v.mv

# --- 1, 5. two signals: the second is noted, the state saved where the message says ---
$S --steps 20 --checkpoint-every 20 --checkpoint $T/s.ckpt $T/v.mv >/dev/null
$C --drive $T/drive.txt --steps 100000 --checkpoint $T/s.ckpt $T/v.mv >$T/sig 2>$T/sig.err &
pid=$!
i=0
while [ "$(grep -c '^[0-9]' $T/sig)" -lt 3 ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
kill -INT $pid; sleep 0.005; kill -INT $pid
wait $pid
rc=$?
at=$(sed -n 's/.*interrupted at step \([0-9]*\),.*/\1/p' $T/sig.err)
check "two SIGINTs: exit 1 ($rc, not killed by the second), interrupted at step $at" \
	sh -c "[ $rc -eq 1 ] && [ -n '$at' ]"
check "... the state saved under its full path, named in the message" \
	grep -q "state saved in $T/s.ckpt (continue with --restart $T/s.ckpt" $T/sig.err
check "... the checkpoint is the stop's (step $(step_of $T/s.ckpt)), not the earlier run's (20)" \
	sh -c "[ -n '$at' ] && [ '$(step_of $T/s.ckpt)' = '$at' ]"
check "... the earlier run's checkpoint was announced as about to be replaced" \
	grep -q "note: $T/s.ckpt holds an earlier run's state" $T/sig.err
check "... the series ends with a whole row" sh -c "tail -c 1 $T/sig | od -c | grep -q '\\\\n'"
# (the chamber's default checkpoint is in the directory a run starts in:
# one, from a run in the repository, was tracked)
check "checkpoints are ignored by git and none is tracked" sh -c "grep -qx '*.ckpt' .gitignore && \
	! { git rev-parse --git-dir >/dev/null 2>&1 && git ls-files | grep -q '\.ckpt\$'; }"

# --- 1. a signal while the valve is still arriving on a pipe ---
(sleep 3; cat $T/v.mv) | $C --drive $T/drive.txt --checkpoint $T/e.ckpt >$T/e 2>$T/e.err &
pid=$!
sleep 1
kill -INT $pid
i=0
while kill -0 $pid 2>/dev/null && [ $i -lt 15 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 $pid 2>/dev/null && early=no || early=yes
wait $pid
rc=$?
check "a signal during input: the run ends at once ($early), before the input arrives" test $early = yes
check "... exit 1 ($rc), says nothing was saved, writes nothing" \
	sh -c "[ $rc -eq 1 ] && grep -q '^mv-ibsim: interrupted before the first step .*no state to save, nothing written' $T/e.err && [ ! -s $T/e ] && [ ! -e $T/e.ckpt ]"

# --- 2. a restart must be the run's: the drive, a generated structure, no stream ---
$S --steps 20 --checkpoint-every 20 --checkpoint $T/n.ckpt $T/v.mv >/dev/null
expect_fail "a restart with the high drive of a normal run's checkpoint: refused, naming the drive" 1 \
	"^mv-ibsim: --restart .*n.ckpt: checkpoint of another run: drive \(the checkpoint's [0-9a-f]{16}, this run's [0-9a-f]{16}\) differs" \
	$C -q --drive $T/high.txt --restart $T/n.ckpt --steps 1
expect_fail "... without a drive (need_drive off): refused, the drive named" 1 \
	"checkpoint of another run: drive \(the checkpoint's [0-9a-f]{16}, this run's 0{16}\) differs" \
	$C -q -S need_drive=off --restart $T/n.ckpt --steps 1
expect_fail "... with another straightener and kernel: both named" 1 \
	"checkpoint of another run: kernel \(the checkpoint's ib5, this run's ib4\), straightener \(the checkpoint's 1, this run's 0\) differ" \
	$S -S kernel=ib4 -S straightener=off --restart $T/n.ckpt --steps 1
cp $T/v.mv $T/in
expect_fail "... with a stream on stdin (which it would not read): refused" 1 \
	"^mv-ibsim: --restart takes the structure from its checkpoint: .*a stream is on stdin" \
	$S --restart $T/n.ckpt --steps 1
rm -f $T/in
M="$B/mv-ibsim -q -j1 --scene membrane2d --set n=16,16"
$M --steps 5 --checkpoint-every 5 --checkpoint $T/m.ckpt >/dev/null
expect_fail "a membrane's restart with another stiffness (its structure is the checkpoint's): refused" 1 \
	"checkpoint of another run: stiffness \(the checkpoint's [0-9.e+]*, this run's 2\) differs" \
	$M --set stiffness=2 --restart $T/m.ckpt --steps 1
$M --restart $T/m.ckpt --steps 1 >/dev/null
check "... and with the run's own keys it goes on" test $? -eq 0
# a checkpoint from before the ring flux's copy went (state 3: Q, the
# copy, checkpoint_every) still restarts, and as the new one does;
# old_ckpt IN OUT [SECOND]: IN's state as 3 values, the second SECOND
# (default the first), its checksum (FNV-1a 64) made again
old_ckpt() {
	python3 - "$@" <<'EOF'
import re, sys
b = open(sys.argv[1], 'rb').read()
body = b[:b.rindex(b'checksum ')]
m = re.search(rb'\nstate 2 (\S+) (\S+)\nstructure \d+\n', body)
second = sys.argv[3].encode() if len(sys.argv) > 3 else m.group(1)
body = body[:m.start(1) - 2] + b'3 ' + m.group(1) + b' ' + second + b' ' + body[m.start(2):]
h = 0xcbf29ce484222325
for c in body:
    h = ((h ^ c) * 0x100000001b3) & 0xffffffffffffffff
open(sys.argv[2], 'wb').write(body + b'checksum %016x\nend\n' % h)
EOF
}
old_ckpt $T/m.ckpt $T/m3.ckpt
$M --restart $T/m.ckpt --steps 5 --checkpoint $T/m2r.ckpt | grep -v '^#' >$T/m2.out
$M --restart $T/m3.ckpt --steps 5 --checkpoint $T/m3r.ckpt | grep -v '^#' >$T/m3.out
check "an old checkpoint (state 3, the copy of Q) restarts as the new one does: rows, checkpoint" \
	sh -c "grep -aq '^state 3 ' $T/m3.ckpt && [ -s $T/m3.out ] && cmp -s $T/m2.out $T/m3.out && cmp -s $T/m2r.ckpt $T/m3r.ckpt"
old_ckpt $T/m.ckpt $T/m4.ckpt 0x1p+0
expect_fail "... one whose second value is not the first: refused" 1 \
	"m4.ckpt: 3 state values, expected 2 \(or 3, the second the first\)" $M --restart $T/m4.ckpt --steps 1

# --- 3. a run continued to a later t_end, appended to its first part ---
$S --steps 50 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/ref.ckpt $T/v.mv >$T/ref
$S --steps 30 --set diag_every=10 --checkpoint-every 20 --checkpoint $T/c.ckpt $T/v.mv >$T/flow.txt
check "a run that ends normally leaves its last state (step 30, checkpoint_every 20)" test "$(step_of $T/c.ckpt)" = 30
dt=$(awk '/^# structure/ { print $8 }' $T/flow.txt)
t_end=$(awk -v d="$dt" 'BEGIN { printf "%.17g", 50 * d }')
$S --set diag_every=10 --restart $T/c.ckpt --set t_end=$t_end >>$T/flow.txt
check "continued to t_end = 50 dt: the steps run on without a repeat" \
	test "$(grep -v '^#' $T/flow.txt | awk '{ printf "%s ", $1 }')" = "0 10 20 30 40 50 "
check "... its rows are the uninterrupted run's, bit for bit" \
	test "$(grep -v '^#' $T/flow.txt)" = "$(grep -v '^#' $T/ref)"
check "... the header once, then one line saying where it goes on" \
	sh -c "[ \$(grep -c '^# step' $T/flow.txt) -eq 1 ] && [ \$(grep -c '^# structure' $T/flow.txt) -eq 1 ] && grep -q '^# continued from $T/c.ckpt at step 30, t = ' $T/flow.txt"
$B/mv-flux --period "$(awk -v d="$dt" 'BEGIN { printf "%.17g", 25 * d }')" $T/flow.txt >$T/fx
check "... mv-flux reads the joined series (2 beats)" sh -c "[ \$? -eq 0 ] && grep -q '^all ' $T/fx"
check "... checkpoint_every 20 carried over: the restart's checkpoint keeps it" \
	sh -c "grep -a '^state 2 ' $T/c.ckpt | grep -q ' 0x1.4p+4\$'"
check "... the restart's last state is at step 50, in the file it started from" test "$(step_of $T/c.ckpt)" = 50
check "... and equals the uninterrupted run's, byte for byte" cmp -s $T/c.ckpt $T/ref.ckpt
