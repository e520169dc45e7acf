# collagen.awk: test fixture.  Turns a design stream (law decreasing, e.g.
# mv-mesh output) into a collagen stream at its current geometry, as
# mv-constitute does at the loaded one (mv-model(7) section 6): rest =
# L/(1 + E0), kappa such that tau(E0) = the link's design tension
# T = tmax L^2/(lscale^2 + L^2); columns kappa rest strain, metadata
# lambda estar strain.  Usage: awk -f collagen.awk [-v E0=0.16] < design.mv
BEGIN { if (E0 == "") E0 = 0.16; lam = 49.9643; es = 0.145; n = 0 }
function tauE(E) { return E < es ? exp(lam * E) - 1 : (exp(lam * es) - 1) + lam * exp(lam * es) * (E - es) }
sec == "" && /^vertices / {
	printf "lambda %.17g\nestar %.17g\nstrain %.17g\n", lam, es, E0
	sec = "v"; nv = $2; for (i = 3; i <= NF; i++) vc[$i] = i - 2; print; next
}
sec == "v" && nv > 0 && !/^#/ {
	x[n] = $vc["x"]; y[n] = $vc["y"]; z[n] = $vc["z"]; n++; nv--; print; next
}
sec == "v" && /^links / {
	sec = "l"; nl = $2; for (i = 3; i <= NF; i++) lc[$i] = i - 2
	print $0 " kappa rest strain"; next
}
sec == "l" && nl > 0 && !/^#/ {
	a = $lc["a"]; b = $lc["b"]
	L = sqrt((x[b] - x[a])^2 + (y[b] - y[a])^2 + (z[b] - z[a])^2)
	T = $lc["tmax"] * L * L / ($lc["lscale"]^2 + L * L)
	$lc["law"] = "collagen"
	printf "%s %.17g %.17g %.17g\n", $0, T / tauE(E0), L / (1 + E0), E0; nl--; next
}
{ print }
