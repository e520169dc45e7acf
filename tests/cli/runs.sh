# Runs and restarts under a hostile user (issue 29): signals during the
# checkpoint and during input, a restart that changes the drive, a run
# continued to a later t_end appended to its first part, checkpoint paths
# checked before work, bounded -j and sizes, the process's name, a chamber
# run without its drive.  The chamber on 16 x 16 x 32, a few steps.
. tests/cli/lib.sh
B=$MVBIN

# --- bounds: -j, generated structures, mv-flux --slices ---
expect_fail "-j 100000 is refused (libgomp crashed on it)" 2 "^mv-ibsim: --threads 100000: expected at most 1024" \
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
i=0
while [ "$(cat /proc/$pid/environ 2>/dev/null | tr '\0' '\n' | grep -c '^OMP_WAIT_POLICY=passive')" = 0 ] && [ $i -lt 100 ]; do
	sleep 0.05; i=$((i + 1))
done
name=$(cat /proc/$pid/comm)
kill -TERM $pid; wait $pid
check "after the re-exec for OMP_WAIT_POLICY the process is named mv-ibsim ($name), not exe" test "$name" = mv-ibsim
