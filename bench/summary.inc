# Helpers for the solver benchmarks (sourced): fields of the summary lines
# that mv-equilibrium and mv-constitute print on stderr.
# field NAME FILE: the word after NAME in the summary lines of a log
# (before it for "iterations" and "continuation", as in "in 12 iterations")
field() { awk -v k="$1" '/converged:|seconds:/ { for (i = 2; i < NF; i++) if ($i == k) {
	v = (k == "iterations" || k == "continuation") ? $(i - 1) : $(i + 1); gsub(/[(),;]/, "", v); print v; exit } }' "$2"; }
# nfact NAME FILE: the count in "(xN)" after NAME
nfact() { awk -v k="$1" '/seconds:/ { for (i = 1; i < NF; i++) if ($i == k) { v = $(i + 2); gsub(/[(x)]/, "", v); print v; exit } }' "$2"; }
