# mv-tune: option errors; the server's API (tests/cli/tune_api.py: pages,
# a warm change, every bad request a 4xx that changes nothing, concurrent
# clients, undo/redo, saves, the unloaded valve); a saved parameter file
# that mv-mesh reads back to the saved valve; a clean stop.
. tests/cli/lib.sh
. tests/cli/solve.inc
. tests/cli/tune.inc
M=$MVBIN
expect_fail "-N 48 is refused" 2 "power of two" "$M/mv-tune" -N 48
expect_fail "-N 512 is refused (not interactive)" 2 "power of two in \[32, 256\]" "$M/mv-tune" -N 512
expect_fail "--port 70000 is refused" 2 "port 70000" "$M/mv-tune" --port 70000
expect_fail "-p -2000 is refused in the unit given" 1 \
	"^mv-tune: N = 64: pressure -2000 mmHg: expected at most 1000 mmHg in magnitude" "$M/mv-tune" -p -2000
expect_fail "an operand is refused" 2 "unexpected operand 'valve.mv'" "$M/mv-tune" valve.mv
expect_fail "--params of a missing file" 1 "nope.txt" "$M/mv-tune" --params "$T/nope.txt"
expect_fail "--param of an unknown key" 1 "unknown parameter 'zeta'" "$M/mv-tune" --param zeta=1

mkdir "$T/run"
tune_start "$T/run" -N 32 || nok "mv-tune starts"
echo "$TUNE_URL" | grep -Eq '^http://127\.0\.0\.1:[0-9]+/$'
check "mv-tune prints its address, on 127.0.0.1: $TUNE_URL" [ $? -eq 0 ]
port=${TUNE_URL#http://127.0.0.1:}
port=${port%/}
expect_fail "a second server on the same port: a clear failure" 1 "cannot listen on 127.0.0.1:$port" \
	"$M/mv-tune" -q -N 32 --port "$port"
python3 tests/cli/tune_api.py "$TUNE_URL" "$T/run"
# a save into a folder that is gone names the folder's error, not "all taken"
mv "$T/run" "$T/run.moved"
python3 -c '
import http.client, json, sys, urllib.parse
u = urllib.parse.urlparse(sys.argv[1])
c = http.client.HTTPConnection(u.hostname, u.port, timeout=30)
c.request("POST", "/api/save", body="", headers={"Content-Type": "application/x-www-form-urlencoded"})
r = c.getresponse()
print(r.status, json.loads(r.read())["error"])
' "$TUNE_URL" >"$T/gone" 2>&1
mv "$T/run.moved" "$T/run"
check "a save into a removed folder: 500, the folder's error ($(cat "$T/gone"))" \
	grep -q "^500 save: cannot create .*/run/tune-001.params: No such file or directory$" "$T/gone"

# the saved coefficients rebuild the saved valve through the pipeline
p=$(awk '$1 == "pressure" { print $2 }' "$T/run/tune-001.mv")
"$M/mv-ring" -N 32 | "$M/mv-mesh" --params "$T/run/tune-001.params" |
	"$M/mv-equilibrium" -q --pressure-dyn "$p" >"$T/rebuilt" 2>"$T/rlog"
check "mv-mesh --params tune-001.params | mv-equilibrium solves" [ -s "$T/rebuilt" ]
check "the saved parameter file is not the default one" \
	grep -q "^alpha_ant  *1.8375$" "$T/run/tune-001.params"
grep -v '^#' "$T/run/tune-001.mv" >"$T/saved.data"
grep -v '^#' "$T/rebuilt" >"$T/rebuilt.data"
d=$(maxdx "$T/saved.data" "$T/rebuilt.data")
check "the rebuilt valve is the saved one (max |dX| $d cm <= 1e-7)" num_close "$d" 0 1e-7
"$M/mv-info" -q "$T/run/tune-001.mv"
check "the saved valve stream is valid (mv-info -q)" [ $? -eq 0 ]
tune_stop
check "SIGTERM stops it with status 0 ($TUNE_RC)" [ "$TUNE_RC" -eq 0 ]
check "the log names every change" grep -q "rev 1: alpha_ant\[1\] 1.75 -> 1.8375" "$T/tune.log"

# the manual's scripted example, as it is printed there
mkdir "$T/example"
sed -n '/^\.Sh EXAMPLES/,/^\.Sh DIAGNOSTICS/p' man/mv-tune.1 |
	awk '/^\.Bd/ { n++; next } /^\.Ed/ { next } n == 2 && !/^\./' >"$T/example.sh"
check "the manual's example is found" grep -q "api/save" "$T/example.sh"
bin=$(cd "$MVBIN" && pwd)
(cd "$T/example" && PATH="$bin:$PATH" timeout 60 sh "$T/example.sh") >"$T/example.out" 2>&1
check "the manual's example runs (status $?)" [ $? -eq 0 ]
check "the example saved tune-001.params and rebuilt the valve" \
	[ -s "$T/example/tune-001.params" -a -s "$T/example/again.mv" ]
