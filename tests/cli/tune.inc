# Helpers for the mv-tune tests (sourced after lib.sh): a server started
# in a folder of the test's, its address, its stop.
TUNE_PID=
# tune_start DIR ARGS...: starts mv-tune ARGS in DIR, log in $T/tune.log;
# sets TUNE_URL once it has printed its address (30 s at most).
tune_start() {
	_dir=$1; shift
	_bin=$(cd "$MVBIN" && pwd)
	rm -f "$T/tune.url"   # a last server's address is not this one's
	(cd "$_dir" && exec "$_bin/mv-tune" "$@") >"$T/tune.url" 2>"$T/tune.log" &
	TUNE_PID=$!
	_i=0
	while [ "$_i" -lt 300 ] && ! grep -q '^http' "$T/tune.url" 2>/dev/null; do
		kill -0 "$TUNE_PID" 2>/dev/null || break
		sleep 0.1; _i=$((_i + 1))
	done
	TUNE_URL=$(head -1 "$T/tune.url")
	[ -n "$TUNE_URL" ]
}
# tune_stop: SIGTERM, then its exit status in TUNE_RC.
tune_stop() {
	TUNE_RC=1
	[ -n "$TUNE_PID" ] || return
	kill "$TUNE_PID" 2>/dev/null
	wait "$TUNE_PID"
	TUNE_RC=$?
	TUNE_PID=
}
trap 'tune_stop; rm -rf "$T"' EXIT
