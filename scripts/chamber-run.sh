#!/bin/sh
# chamber-run.sh DIR VALVE DRIVE BEATS PERIOD FRAMES [MV-IBSIM-OPTION ...]:
# one run of the valve in the test chamber for BEATS beats of PERIOD s,
# resumable.  Writes DIR/flow.txt (the series of mv-ibsim, put in place
# only when the run is complete), DIR/frames/run_valve_NNNNNN.mv and .vtp
# and the ParaView index DIR/frames/run_valve.pvd: FRAMES snapshots of the
# structure, evenly spaced over the last beat (the earlier beats have none:
# a snapshot of the valve at the chamber's finest grid is 1.5 GB), the
# checkpoint DIR/run.ckpt and mv-ibsim's notes and progress (steps/s, ETA)
# in DIR/run.log.
#
# The time step is the scene's automatic one (dt_factor x the explicit IB
# estimate), shortened so that a beat is a whole number of steps: every beat
# then ends on a step, which mv-flux needs to count it as complete, and the
# snapshots fall at exact fractions of the beat.  A checkpoint is written at
# every snapshot time (earlier beats too), and mv-ibsim saves one when it is
# stopped by SIGINT or SIGTERM (Ctrl-C, make killed).  Run again, the script
# continues from DIR/run.ckpt when it is newer than VALVE, DRIVE and
# DIR/run.opts (if there: the make file's record of the run's settings),
# keeping the rows up to the checkpoint's step; otherwise it starts afresh.
# The options after FRAMES go to every mv-ibsim call (scene overrides,
# -j); they must be the same for a resumed run.
# Environment: MVBIN (bin), SCENE (chamber).
set -e
: "${MVBIN:=bin}" "${SCENE:=chamber}"
usage="usage: chamber-run.sh DIR VALVE DRIVE BEATS PERIOD FRAMES [MV-IBSIM-OPTION ...]"
[ $# -ge 6 ] || { echo "$usage" >&2; exit 2; }
dir=$1 valve=$2 drive=$3 beats=$4 period=$5 frames=$6
shift 6
die() { echo "chamber-run: $*" >&2; exit 1; }
case $beats in '' | *[!0-9]* | 0) die "BEATS '$beats': expected a whole number >= 1" ;; esac
case $frames in '' | *[!0-9]* | 0) die "FRAMES '$frames': expected a whole number >= 1" ;; esac
awk -v p="$period" 'BEGIN { exit !(p ~ /^[0-9.eE+-]+$/ && p + 0 > 0) }' ||
	die "PERIOD '$period': expected a number of seconds > 0"
[ -r "$valve" ] || die "$valve: cannot read the valve"
[ -r "$drive" ] || die "$drive: cannot read the drive"
mkdir -p "$dir"
ck=$dir/run.ckpt part=$dir/flow.part log=$dir/run.log

# ibsim ARG...: mv-ibsim with the common arguments (ARG after them, so the
# script's own settings win), its notes in the log; on failure the log's
# last lines say why.
ibsim() {
	echo "# mv-ibsim --scene $SCENE --drive $drive$common $*" >>"$log"
	if ! "$MVBIN/mv-ibsim" --scene "$SCENE" --drive "$drive" $common "$@" 2>>"$log"; then
		echo "chamber-run: mv-ibsim failed in $dir (from $log):" >&2
		grep -v ', ETA ' "$log" | tail -n 3 | sed 's/^/  /' >&2
		exit 1
	fi
}
common=
for a in "$@"; do
	case $a in *[!A-Za-z0-9_.,=+:/-]*) die "option '$a': only plain words are passed on" ;; esac
	common="$common $a"
done

# The automatic dt of this valve and these options, from a run of no steps.
dta=$("$MVBIN/mv-ibsim" -q --scene "$SCENE" --drive "$drive" --steps 0 $common "$valve" 2>"$dir/probe.err" |
	sed -n 's/^# structure:.* dt \([0-9.eE+-]*\) s.*/\1/p')
[ -n "$dta" ] || { cat "$dir/probe.err" >&2; die "no dt from mv-ibsim for $valve"; }
rm -f "$dir/probe.err"
# m steps between snapshots, M = FRAMES m steps a beat, dt = PERIOD / M no
# larger than the automatic one (which the header gives to 6 digits).
set -- $(awk -v p="$period" -v f="$frames" -v d="$dta" -v b="$beats" 'BEGIN {
	m = p / (f * d * (1 - 1e-5)); m = (m == int(m)) ? m : int(m) + 1
	printf "%d %.17g %d %d\n", m, p / (f * m), (b - 1) * f * m, b * f * m }')
m=$1 dt=$2 first=$3 last=$4
every="-S checkpoint_every=$m -S checkpoint=$ck"
# A restart checks the scene's link_max against the checkpoint's structure,
# whose links have stretched under load beyond the grid's h: the check is
# for the valve as built, so restarts go without it.
again="--restart $ck -S link_max=0"
snaps="-S structure_every=$m -S output=$dir/frames/run"

# newer FILE...: the checkpoint is newer than each FILE that exists
newer() { for f in "$@"; do [ ! -e "$f" ] || [ -n "$(find "$ck" -prune -newer "$f")" ] || return 1; done; }
step=
if [ -f "$ck" ] && [ -f "$part" ] && newer "$valve" "$drive" "$dir/run.opts"; then
	step=$(head -n 3 "$ck" | sed -n 's/^step \([0-9][0-9]*\) .*/\1/p')
	[ -n "$step" ] && [ "$step" -le "$last" ] || step=
fi
if [ -n "$step" ]; then
	echo "chamber-run: $dir: resuming at step $step of $last from $ck" >&2
	# rows past the checkpoint (a run killed between checkpoints) come again
	awk -v s="$step" '/^#/ || $1 + 0 <= s + 0' "$part" >"$part.tmp"
	mv "$part.tmp" "$part"
	if [ "$step" -lt "$first" ]; then
		ibsim $again --steps $((first - step)) $every >>"$part"
		step=$first
	fi
	[ "$step" -ge "$last" ] || ibsim $again --steps $((last - step)) $every $snaps >>"$part"
else
	rm -rf "$dir/frames" "$ck" "$part" "$log"
	mkdir -p "$dir/frames"
	[ "$beats" -eq 1 ] && b="1 beat" || b="$beats beats"
	echo "chamber-run: $dir: $last steps of dt $dt s ($b of $period s), $frames snapshots in the last" >&2
	if [ "$first" -gt 0 ]; then
		ibsim --dt "$dt" --steps "$first" $every "$valve" >"$part"
		ibsim $again --steps $((last - first)) $every $snaps >>"$part"
	else
		ibsim --dt "$dt" --steps "$last" $every $snaps "$valve" >"$part"
	fi
fi
mv "$part" "$dir/flow.txt"
