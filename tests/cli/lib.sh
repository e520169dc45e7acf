# Shared helpers for CLI tests (sourced).  Programs are in $MVBIN.
: "${MVBIN:=bin}"
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
ok() { echo "ok - $*"; }
nok() { echo "FAIL - $*"; }
# check NAME CONDITION-COMMAND...
check() { name=$1; shift; if "$@"; then ok "$name"; else nok "$name"; fi; }
# expect_fail NAME EXIT REGEX CMD...: runs CMD (stdin from $T/in if it
# exists), requires exit status EXIT, empty stdout and a stderr line
# matching REGEX.
expect_fail() {
	name=$1 want=$2 re=$3; shift 3
	if [ -f "$T/in" ]; then "$@" <"$T/in" >"$T/out" 2>"$T/err"; else "$@" </dev/null >"$T/out" 2>"$T/err"; fi
	rc=$?
	if [ "$rc" -ne "$want" ]; then nok "$name: exit $rc, want $want ($(head -1 "$T/err"))"; return; fi
	if [ -s "$T/out" ]; then nok "$name: stdout not empty"; return; fi
	if ! grep -Eq -- "$re" "$T/err"; then nok "$name: stderr '$(head -1 "$T/err")' does not match '$re'"; return; fi
	ok "$name"
}
# num_close A B TOL: |A - B| <= TOL
num_close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
