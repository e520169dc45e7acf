# Helpers for the solver tests (sourced after lib.sh).
# small X TOL: X is a number and |X| <= TOL
small() { [ -n "$1" ] && num_close "$1" 0 "$2"; }
# maxdx A B: max |dX| (cm) over the vertices of two streams of one mesh
maxdx() { paste "$1" "$2" | awk '/^vertices/ { v = $2; next } v > 0 { v--; for (i = 1; i <= 3; i++) { d = $i - $(i + 8); if (d < 0) d = -d; if (d > m) m = d } } END { printf "%.3g", m }'; }
