# Reads an mv stream (mv-ibsim --dump-structure) and compares it with the
# IBAMR files dir/NAME.* that mv-ibamr wrote: positions, springs (ends,
# stiffness, rest length, function), targets (vertex, k, eta), anchors
# (.target_positions, .papillary) and the papillary motion.  Springs are
# matched by their ends (the file has the authors' order, the dump the
# stream's), each link to one spring, and read through mv-ibamr(1)'s kappa
# convention: a collagen spring of the C^1 law holds kappa / 4643.4 (the
# application multiplies it back), every other spring the link's kappa.
# Prints the first difference on stderr and exits 1; exits 0 when all
# agree.
# Usage: awk -v dir=DIR -v name=NAME -f ibamr.awk dump.mv
function fail(msg) { print "ibamr.awk: " msg >"/dev/stderr"; bad = 1; exit 1 }
function near(a, b, tol,   d, s) { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; return d <= tol * (1 + s) }
function line(f,   got) { if ((getline got <f) <= 0) fail(f ": ends early"); n = split(got, F, /[ \t]+/); return got }
/^#/ { next }
rows > 0 {
	rows--
	for (c in col) V[sec, r, c] = $col[c]
	r++
	next
}
$1 == "vertices" || $1 == "links" || $1 == "targets" || $1 == "motion" {
	sec = $1; rows = $2; cnt[sec] = $2; r = 0
	delete col
	for (i = 3; i <= NF; i++) col[$i] = i - 2
	next
}
END {
	if (bad) exit 1
	base = dir "/" name
	f = base ".vertex"
	line(f); if (F[1] != cnt["vertices"] + 1024) fail(f ": count " F[1])
	for (i = 0; i < cnt["vertices"]; i++) {
		line(f)
		if (!near(F[1], V["vertices", i, "x"], 1e-13) || !near(F[2], V["vertices", i, "y"], 1e-13) ||
		    !near(F[3], V["vertices", i, "z"], 1e-13))
			fail(f ": vertex " i ": " F[1] " " F[2] " " F[3])
	}
	f = base ".spring"
	line(f); if (F[1] != cnt["links"]) fail(f ": count " F[1])
	for (s = 0; s < cnt["links"]; s++) {
		line(f)
		key = F[1] " " F[2]
		S[key, seen[key]++] = F[3] " " F[4] " " F[5]
	}
	for (i = 0; i < cnt["links"]; i++) {
		a = V["links", i, "a"] + 0; b = V["links", i, "b"] + 0
		key = (a < b ? a : b) " " (a < b ? b : a)
		if (used[key] >= seen[key]) fail(f ": link " i " (" key "): no spring left with these ends")
		split(S[key, used[key]++], G, " ")
		law = V["links", i, "law"]
		fcn = law == "linear" ? 0 : 1
		scale = law == "collagen" ? 4643.4 : 1
		if (G[3] != fcn) fail(f ": link " i " (" key "): function " G[3])
		if (!near(G[1], V["links", i, "kappa"] / scale, 1e-13) || !near(G[2], V["links", i, "rest"], 1e-13))
			fail(f ": link " i " (" key ", law " law "): kappa " G[1] " rest " G[2])
	}
	f = base ".target"; g = base ".target_positions"
	line(f); if (F[1] != cnt["targets"]) fail(f ": count " F[1])
	line(g); if (F[1] != cnt["targets"]) fail(g ": count " F[1])
	for (i = 0; i < cnt["targets"]; i++) {
		line(f)
		if (F[1] != V["targets", i, "vertex"] || !near(F[2], V["targets", i, "k"], 1e-13) ||
		    !near(F[3], V["targets", i, "eta"], 1e-13))
			fail(f ": target " i)
		line(g)
		if (F[1] != V["targets", i, "vertex"] || !near(F[2], V["targets", i, "tx"], 1e-13) ||
		    !near(F[3], V["targets", i, "ty"], 1e-13) || !near(F[4], V["targets", i, "tz"], 1e-13))
			fail(g ": anchor " i ": " F[2] " " F[3] " " F[4])
	}
	f = base ".papillary"
	line(f); roots = F[1]
	line(f)
	split("dx dy dz", K, " ")
	for (d = 1; d <= 3; d++)   # the shift is the knot at diastole full
		if (!near(F[d], V["motion", 1, K[d]], 1e-14)) fail(f ": shift " F[d])
	line(f)
	for (d = 1; d <= 5; d++)
		if (!near(F[d], V["motion", d - 1, "t"], 1e-14)) fail(f ": time " F[d])
	for (i = 0; i < cnt["targets"]; i++) {
		if (V["targets", i, "moving"] != 1) continue
		m++
		line(f)
		if (F[1] != V["targets", i, "vertex"] || !near(F[2], V["targets", i, "tx"], 1e-13) ||
		    !near(F[3], V["targets", i, "ty"], 1e-13) || !near(F[4], V["targets", i, "tz"], 1e-13))
			fail(f ": root " i)
	}
	if (m != roots || m == 0) fail(f ": " roots " roots, " m " moving targets")
	exit 0
}
