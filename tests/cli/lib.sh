# Shared helpers for CLI tests (sourced).  Programs are in $MVBIN.
: "${MVBIN:=bin}"
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
ok() { echo "ok - $*"; }
nok() { echo "FAIL - $*"; }
# check NAME CONDITION-COMMAND...
check() { _n=$1; shift; if "$@"; then ok "$_n"; else nok "$_n"; fi; }
# expect_fail NAME EXIT REGEX CMD...: runs CMD (stdin from $T/in if it
# exists), requires exit status EXIT, empty stdout and a stderr line
# matching REGEX.
expect_fail() {
	_n=$1 _want=$2 _re=$3; shift 3
	if [ -f "$T/in" ]; then "$@" <"$T/in" >"$T/out" 2>"$T/err"; else "$@" </dev/null >"$T/out" 2>"$T/err"; fi
	_rc=$?
	if [ "$_rc" -ne "$_want" ]; then nok "$_n: exit $_rc, want $_want ($(head -1 "$T/err"))"; return; fi
	if [ -s "$T/out" ]; then nok "$_n: stdout not empty"; return; fi
	if ! grep -Eq -- "$_re" "$T/err"; then nok "$_n: stderr '$(head -1 "$T/err")' does not match '$_re'"; return; fi
	ok "$_n"
}
# num_close A B TOL: |A - B| <= TOL
num_close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
# optional CMD WHAT: CMD (a program, or a shell test) is there; if not, as
# root a failure (make deps installs WHAT), otherwise a skip; false then.
optional() {
	if sh -c "$1" >/dev/null 2>&1; then return 0; fi
	if [ "$(id -u)" = 0 ]; then nok "$2 is missing (make deps installs it)"
	else ok "skipped: no $2 (as root, make deps installs it)"; fi
	return 1
}
