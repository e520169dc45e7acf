# mv-tune in a real browser: headless Chromium loads the page, changes
# alpha_ant through the page's own input (the address carries the test
# action: ?test=alpha_ant:1.9), ticks the box of the unloaded valve
# (&unloaded=1), the server re-solves, and the screenshot shows the valve
# (WebGL by SwiftShader, no GPU needed).
. tests/cli/lib.sh
. tests/cli/tune.inc
optional "command -v chromium" chromium || exit 0
mkdir "$T/run" "$T/profile"
tune_start "$T/run" -N 32 || nok "mv-tune starts"
timeout 90 chromium --headless=new --no-sandbox --no-first-run --disable-extensions --disable-dev-shm-usage \
	--user-data-dir="$T/profile" --use-angle=swiftshader --enable-unsafe-swiftshader \
	--window-size=1000,700 --virtual-time-budget=15000 \
	--screenshot="$T/shot.png" --dump-dom "${TUNE_URL}?test=alpha_ant:1.9&unloaded=1" \
	>"$T/dom.html" 2>"$T/chromium.log"
check "chromium loads the page and takes a screenshot (status $?)" [ -s "$T/shot.png" ]
check "the page's control changed alpha_ant and shows revision 1" \
	grep -q 'data-rev="1"' "$T/dom.html"
check "the page shows what changed" grep -q 'revision 1: alpha_ant\[1\] 1.75 -&gt; 1.9' "$T/dom.html"
check "the page shows the unloaded valve's judgement" grep -q 'the unloaded valve (p = 0, collagen law)' "$T/dom.html"
check "the page shows how it was solved" grep -q '[0-9] Newton steps from the previous solution' "$T/dom.html"
check "the two valves side by side are labelled" \
	sh -c "grep -q 'id=\"label-loaded\" class=\"vlabel\" style=\"display: block;[^\"]*\">loaded, 100 mmHg<' '$T/dom.html' &&
	       grep -q 'id=\"label-unloaded\" class=\"vlabel\" style=\"display: block;[^\"]*\">unloaded, p = 0' '$T/dom.html'"
check "the view is fitted to both valves (every corner of their box on screen)" grep -q 'data-fit="inside"' "$T/dom.html"
python3 -c '
import json, sys, urllib.request
s = json.load(urllib.request.urlopen(sys.argv[1] + "api/state"))["state"]
a = [p["v"][0] for p in s["params"] if p["key"] == "alpha_ant"][0]
sys.exit(not (s["rev"] == 1 and a == 1.9 and s["solve"]["warm"] and s["solve"]["residual"] < 1e-3))
' "$TUNE_URL"
check "the server re-solved: rev 1, alpha_ant 1.9, warm, converged" [ $? -eq 0 ]
check "the server's log has the change" grep -q "rev 1: alpha_ant\[1\] 1.75 -> 1.9" "$T/tune.log"
# the view is right of the 440 px panel; the legend and keys sit in its
# bottom 100 px: count above them
[ -n "$MV_TUNE_SHOT" ] && cp "$T/shot.png" "$MV_TUNE_SHOT"
set -- $(python3 tests/cli/png_ink.py "$T/shot.png" 450 600)
check "screenshot ${1}x$2: the valve is drawn ($3 dark, $4 coloured pixels of 330000)" \
	[ "${3:-0}" -gt 15000 -a "${4:-0}" -gt 8000 ]
# a value the model refuses: the reason on the page, the valve kept
timeout 90 chromium --headless=new --no-sandbox --no-first-run --disable-extensions --disable-dev-shm-usage \
	--user-data-dir="$T/profile" --use-angle=swiftshader --enable-unsafe-swiftshader \
	--window-size=1000,700 --virtual-time-budget=10000 \
	--dump-dom "${TUNE_URL}?test=alpha_ant:-1" >"$T/dom2.html" 2>>"$T/chromium.log"
check "a refused value: the page shows the reason" \
	grep -q 'class="error">refused, the last good valve kept: .*alpha_ant -1: expected a number in' "$T/dom2.html"
check "a refused value: the page still shows revision 1" grep -q 'data-rev="1"' "$T/dom2.html"
tune_stop
