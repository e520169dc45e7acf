# data/chamber.mk end to end at a tiny size: GRID=16 (N = 64, --dx 0.375),
# "beats" of PERIOD = 0.5 ms (24 steps), 4 snapshots in the last: every
# output of every scenario, the per-beat tables, a second make that does
# nothing, what a changed design coefficient reruns, and a run stopped by
# SIGINT that make continues to the same rows bit for bit.
. tests/cli/lib.sh
OMP_WAIT_POLICY=passive
export OMP_WAIT_POLICY
cp data/params/default.txt "$T/params.txt"
mk() { make --no-print-directory -f data/chamber.mk MVBIN="$MVBIN" GRID=16 FRAMES=4 THREADS=1 \
	PARAMS="$T/params.txt" "$@"; }
S=$T/s
study() { mk OUT="$S" PERIOD=0.0005 "$@"; }

study >"$T/log" 2>&1
rc=$?
check "the study makes at GRID=16 (exit $rc$( [ $rc -eq 0 ] || echo ": $(grep -v '^ ' "$T/log" | tail -1)"))" test $rc -eq 0
newer() { [ -n "$(find "$1" -prune -newer "$2")" ]; }
png() { for f in "$@"; do head -c 8 "$f" | od -An -c | grep -q 'P   N   G' || return 1; done; }
for s in normal low high no-atrial-systole; do
	for f in flow.txt flux.txt change.txt flow.png valve-peak.png valve-midsystole.png frames/run_valve.pvd; do
		check "$s/$f is there, not empty" test -s "$S/$s/$f"
	done
	check "$s: the pictures are PNG" png "$S/$s/flow.png" "$S/$s/valve-peak.png" "$S/$s/valve-midsystole.png"
	check "$s/flux.txt names the per-beat columns" \
		grep -q '^# beat t0\[s\] t1\[s\] total\[ml\] positive\[ml\] negative\[ml\] systolic\[ml\]' "$S/$s/flux.txt"
	b=2; [ $s = normal ] && b=3
	n=$(awk '$1 ~ /^[0-9]+$/' "$S/$s/flux.txt" | wc -l)
	check "$s: $b whole beats in the table ($n), none partial" sh -c "[ $n -eq $b ] && ! grep -q partial '$S/$s/flux.txt'"
	check "$s: a summary row" grep -q '^all ' "$S/$s/flux.txt"
	check "$s/slices.txt: eight slices a beat, each beat's adding up to its total" awk -v t="$S/$s/flux.txt" '
		BEGIN { while ((getline l <t) > 0) { split(l, w, " "); if (w[1] ~ /^[0-9]+$/) total[w[1]] = w[4] } }
		/^# beat v1/ { cols = NF - 2 } $1 ~ /^[0-9]+$/ { n++; s = 0; for (i = 2; i <= NF; i++) s += $i
			d = s - total[$1]; if (d < 0) d = -d; if (d > 1e-6 * (1 + (s < 0 ? -s : s))) bad++ }
		END { exit !(cols == 8 && n > 0 && !bad) }' "$S/$s/slices.txt"
	check "$s/change.txt: beats 2 to $b, each total the difference of flux.txt's" awk -v t="$S/$s/flux.txt" -v b=$b '
		BEGIN { while ((getline l <t) > 0) { split(l, w, " "); if (w[1] ~ /^[0-9]+$/) total[w[1]] = w[4] } }
		$1 ~ /^[0-9]+$/ { n++; d = $2 - (total[$1] - total[$1 - 1]); if (d < 0) d = -d
			if ($1 != n + 1 || d > 1e-5 * (1 + (total[$1] < 0 ? -total[$1] : total[$1]))) bad++ }
		END { exit !(n == b - 1 && !bad) }' "$S/$s/change.txt"
	n=$(grep -c 'DataSet' "$S/$s/frames/run_valve.pvd")
	check "$s: 4 snapshots in the last beat ($n)" test "$n" -eq 4
done
n=$(grep -c ' all ' "$S/summary.txt")
check "summary.txt: one row per scenario ($n)" test "$n" -eq 4

check "the study's runs hold the partition as a wall (PARTITION=wall, the default)" \
	sh -c "grep -q '^# partition wall: [0-9]* grid nodes' '$S/normal/flow.txt' && grep -q 'PARTITION=wall' '$S/normal/run.opts'"

# A second make does nothing, and make -q agrees.
touch "$T/mark"
study >"$T/log" 2>&1
check "a second make: nothing to be done" grep -q "Nothing to be done for 'all'" "$T/log"
check "... and writes no file" test -z "$(find "$S" -newer "$T/mark" -type f)"
study -q
check "make -q: up to date" test $? -eq 0
study -q THREADS=2
check "make -q: THREADS is no setting of the runs" test $? -eq 0

# A touched PARAMS file remakes the valve, the runs and what follows, not
# the drives; a -P override (PARAM) does the same.
touch "$T/params.txt"
study >"$T/log" 2>&1
check "after touching PARAMS: make exits 0" test $? -eq 0
check "... the valve is remade" newer "$S/valve.mv" "$T/params.txt"
check "... every run is remade" test "$(grep -c 'chamber-run.sh ' "$T/log")" -eq 4
check "... no drive is remade" test -z "$(find "$S" -name 'drive-*' -newer "$T/mark")"
check "... the pictures follow" newer "$S/high/valve-peak.png" "$S/high/flow.txt"
check "PARAM=... remakes the valve (make -q)" sh -c "! make -s -q -f data/chamber.mk MVBIN='$MVBIN' GRID=16 FRAMES=4 \
	PARAMS='$T/params.txt' OUT='$S' PERIOD=0.0005 PARAM=tree_scale=0.9"
study -n PARAM=tree_scale=0.9 >"$T/log" 2>&1
check "... and the four runs, not the drives (make -n)" \
	sh -c "grep -q 'mv-ring -N 64' '$T/log' && [ \$(grep -c 'chamber-run.sh ' '$T/log') -eq 4 ] && ! grep -q mv-pressure '$T/log'"
study -n BEATS_low=3 >"$T/log" 2>&1
check "BEATS_low=3 reruns low only (make -n)" \
	sh -c "[ \$(grep -c 'chamber-run.sh ' '$T/log') -eq 1 ] && grep -q 'chamber-run.sh $S/low ' '$T/log'"
study -n PARTITION=points >"$T/log" 2>&1
check "PARTITION=points reruns the four runs with partition points, not the valve (make -n)" \
	sh -c "[ \$(grep -c 'chamber-run.sh ' '$T/log') -eq 4 ] && [ \$(grep -c -- '-S partition=points' '$T/log') -eq 4 ] && ! grep -q 'mv-ring' '$T/log'"
study -n PARTITION=plates >"$T/log" 2>&1
check "PARTITION=plates: refused, naming both" grep -q 'PARTITION=plates: expected wall .* or points' "$T/log"
study -q
check "make -n and -q leave the settings as they were" test $? -eq 0

# Stopped by SIGINT in its last beat (mv-ibsim saves a checkpoint), the run
# is continued by the next make to the rows of an uninterrupted run.
R=$T/r
run1() { mk OUT="$1" PERIOD=0.002 SCENARIOS=normal BEATS=2 runs; }
run1 "$T/ref" >"$T/log" 2>&1
check "an uninterrupted run of 2 beats of 2 ms" test -s "$T/ref/normal/flow.txt"
# (the stop comes at step 50 of 72, in the last beat, through MV_IBSIM_STOP_AFTER, the path SIGINT
# takes, so the test does not race the run)
export MV_IBSIM_STOP_AFTER=50
run1 "$R" >"$T/log" 2>&1
rc=$?
unset MV_IBSIM_STOP_AFTER
check "a stop at step 50 ends make (exit $rc) and leaves flow.part" sh -c "[ $rc -ne 0 ] && [ -s '$R/normal/flow.part' ] && [ ! -e '$R/normal/flow.txt' ]"
check "... with mv-ibsim's checkpoint" grep -q 'state saved in' "$R/normal/run.log"
run1 "$R" >"$T/log" 2>&1
check "the next make resumes" grep -q "resuming at step" "$T/log"
grep -v '^#' "$T/ref/normal/flow.txt" >"$T/ref.rows"
grep -v '^#' "$R/normal/flow.txt" >"$T/r.rows" 2>/dev/null
check "... to the rows of the uninterrupted run, bit for bit" cmp -s "$T/r.rows" "$T/ref.rows"

# The paper's coarse grid: GRID=64 builds the N = 256 valve with the
# paper's edge change, EDGES=none without it; GRID=128 (the fine grid,
# N = 512) has none; at a tiny size the change reaches the valve's history.
mesh_line() { make --no-print-directory -s -n -f data/chamber.mk MVBIN="$MVBIN" OUT="$T/dry" "$@" valve | grep -o 'mv-ring -N [0-9]* | [^|]*mv-mesh [^|]*'; }
l64=$(mesh_line GRID=64) l64n=$(mesh_line GRID=64 EDGES=none) l128=$(mesh_line GRID=128) l32=$(mesh_line GRID=32)
check "GRID=64: N = 256 with -P edge_rows=1 -P alpha_edge=0.25 ($l64)" \
	sh -c "echo '$l64' | grep -q -- '-N 256 .*-P edge_rows=1 -P alpha_edge=0.25'"
check "GRID=64 EDGES=none: the unadjusted valve ($l64n)" sh -c "echo '$l64n' | grep -q -- '-N 256 ' && ! echo '$l64n' | grep -q edge_rows"
check "GRID=128: N = 512 without the change ($l128)" sh -c "echo '$l128' | grep -q -- '-N 512 ' && ! echo '$l128' | grep -q edge_rows"
check "GRID=32: without the change ($l32)" sh -c "echo '$l32' | grep -q -- '-N 128 ' && ! echo '$l32' | grep -q edge_rows"
lp=$(mesh_line GRID=64 PARAM=alpha_edge=0.5)
check "GRID=64 PARAM=alpha_edge=0.5: PARAM comes after the change, so it wins ($lp)" \
	sh -c "echo '$lp' | grep -q -- '-P alpha_edge=0.25 -P alpha_edge=0.5'"
mk OUT="$T/edge" EDGES=paper valve >"$T/log" 2>&1
check "GRID=16 EDGES=paper: the valve's history has the change" \
	grep -q '^# mv-mesh --params [^ ]* -P edge_rows=1 -P alpha_edge=0.25$' "$T/edge/valve.mv"
check "... and the default GRID=16 valve has not" sh -c "grep -q '^# mv-mesh --params [^ ]*$' '$S/valve.mv'"
expect_fail "EDGES=some is refused" 2 'EDGES=some: expected paper' mk OUT="$T/bad" EDGES=some

# Bad settings fail at once, saying which.
expect_fail "GRID=20 is refused" 2 'GRID=20: expected 32, 48, 64 or 128' mk OUT="$T/bad" GRID=20
expect_fail "an unknown scenario is refused" 2 "SCENARIOS: 'nonesuch' is not a scenario" mk OUT="$T/bad" SCENARIOS=nonesuch
expect_fail "a missing PARAMS file is refused" 2 'PARAMS=/nonexistent: no such file' mk OUT="$T/bad" PARAMS=/nonexistent
expect_fail "chamber-run.sh: BEATS 0 is refused" 1 "BEATS '0': expected a whole number" \
	sh scripts/chamber-run.sh "$T/bad" "$S/valve.mv" "$S/drive-low.txt" 0 0.8 4
