#!/bin/sh
# bench/tune.sh: what mv-tune's warm start saves.  One coefficient changed
# in a converged design and solved from the previous solution, as the
# server does it (bench/tune.c: the solve time the server measures),
# against the same design solved from the mesh's guess; then the whole
# round trip of a change through the HTTP API (python3 client: request,
# solve, judgement, the JSON of the valve); then how soon the page shows
# the new valve (headless Chromium, bench/tune_page.py).
#
# Writes bench/results/tune.txt: about 2 minutes on 2 loaded cores.
# MV_BENCH_REPS repeats (5).
: "${MVBIN:=bin}" "${MVBENCHBIN:=build/obj/bench}"
reps=${MV_BENCH_REPS:-5}
out=bench/results/tune.txt
mkdir -p bench/results
W=$(mktemp -d) || exit 1
pid=
trap '[ -n "$pid" ] && kill "$pid"; rm -rf "$W"' EXIT
export OPENBLAS_NUM_THREADS=1

# serve N: mv-tune at N in the background, its address in $W/url
serve() {
	rm -f "$W/url"   # else the last server's address may be read before this one's is written
	"$MVBIN/mv-tune" -q -N "$1" >"$W/url" &
	pid=$!
	i=0
	while [ "$i" -lt 600 ] && ! grep -qs '^http' "$W/url"; do sleep 0.1; i=$((i + 1)); done
}
unserve() {
	kill "$pid"
	wait "$pid" 2>/dev/null
	pid=
}

# roundtrip N: median and largest seconds of REPS changes alpha_ant +-5 %
# (alternating) posted to a server at N, and the answer's size
roundtrip() {
	serve "$1"
	python3 - "$(cat "$W/url")" "$reps" "$1" <<'EOF'
import sys, time, urllib.request
url, reps, N = sys.argv[1], int(sys.argv[2]), sys.argv[3]
times, size = [], 0
for r in range(2 * reps):
    body = ('alpha_ant=%s' % ('1.8375' if r % 2 == 0 else '1.75')).encode()
    t0 = time.perf_counter()
    data = urllib.request.urlopen(url + 'api/set', body).read()
    times.append(time.perf_counter() - t0)
    size = len(data)
times.sort()
print('%5s %-24s %8.4f %8.4f %9d' % (N, 'alpha_ant 1.75 <-> 1.8375', times[len(times) // 2], times[-1], size))
EOF
	unserve
}

# page N: the page's drawing times at N (bench/tune_page.py)
page() {
	serve "$1"
	timeout 300 python3 bench/tune_page.py "$(cat "$W/url")" "$reps" "$1" ||
		echo "# N = $1: the page's times could not be read"
	unserve
}

{
	echo "# mv-tune: a change solved from the previous solution (warm) against a solve from scratch"
	echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
	echo "# date: $(date -u '+%Y-%m-%d %H:%M UTC'); made by: MV_BENCH_REPS=$reps sh bench/tune.sh"
	echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg) (shared machine: medians of $reps repeats)"
	echo "# OPENBLAS_NUM_THREADS=1.  mv-tune's options (mv_tune_defaults): stop at |F| < 1e-3 dyn,"
	echo "# no polish, GMRES on the last factors (--krylov 20), --refine 0; the Newton matrix and its"
	echo "# symbolic analysis kept between solves at one N."
	echo "# warm = mv_tune_change, the solve time the server reports (median, max over the repeats),"
	echo "#   it = Newton steps, st = stages (1: the whole change at once);"
	echo "# cold = the same design from the mesh's initial guess with mv-tune's options;"
	echo "# recipe = from the mesh with mv-equilibrium --recipe (the authors' recipe);"
	echo "# cold/w, recipe/w = what the warm start saves.  Goals: warm <= 0.1 s at N = 64, <= 0.5 s at"
	echo "# N = 128.  The warm valve is the cold one to 1e-7 cm (tests/unit/test_tune.c)."
	echo "    N change              warm(s)   max(s)    it     st  cold(s)    it recipe(s)  it cold/w recipe/w"
	"$MVBENCHBIN/tune" 64 "$reps"
	"$MVBENCHBIN/tune" 128 "$reps"
	echo
	echo "## Through the HTTP API: POST /api/set to the answer's last byte (python3 on the same"
	echo "## machine), median and max of $((2 * reps)) changes; the answer holds the state, the judgement"
	echo "## (coaptation, intersections, extremes per region) and the valve for drawing"
	echo "    N change                   round(s)   max(s)   bytes"
	roundtrip 64
	roundtrip 128
	echo
	echo "## In the page (bench/tune_page.py: headless Chromium over the DevTools protocol clicks the"
	echo "## page's own +5% / -5% buttons): seconds from the answer's arrival to the new valve drawn"
	echo "## (the JSON read, the drawing updated in place, rendered) and to the next frame (on screen)."
	echo "## WebGL is SwiftShader's, on the loaded CPU: a GPU only makes it faster.  Goal: 0.1 s."
	echo "    N change                   drawn(s)   max(s) screen(s)  max(s)"
	if command -v chromium >/dev/null 2>&1; then
		page 64
		page 128
	else
		echo "# skipped: no chromium"
	fi
} >"$W/table" || exit 1
mv "$W/table" "$out"
cat "$out"
