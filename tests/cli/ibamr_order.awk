# Reads the mv stream mv-ibamr read (mv-thicken --partition) and checks
# that the .spring file lists its links in the authors' order (mv-model(7)
# section 7.8), layer by layer (a tie in its upper layer):
#   1. the valve's springs and the ties, in the stream's order;
#   2. the partition's ring springs (region net_ring), in the stream's order;
#   3. each ray (net_ray) whole: from its spring at a leaflet ring vertex,
#      then the spring whose lower end is that spring's upper end, and so
#      on outward; the rays in the stream's order of their first springs;
#   4. the Cartesian springs (net_grid), in the stream's order.
# Only the ends are compared (smaller index first).  Prints the first
# difference on stderr and exits 1; exits 0 when the order is the rule's.
# Usage: awk -v spring=FILE -f ibamr_order.awk stream.mv
function fail(msg) { print "ibamr_order.awk: " msg >"/dev/stderr"; bad = 1; exit 1 }
function lo(r) { return A[r] < B[r] ? A[r] : B[r] }
function hi(r) { return A[r] < B[r] ? B[r] : A[r] }
function put(r) { want[n++] = r; done[r] = 1 }
function kind_of(reg) { return reg == "net_ring" ? 1 : reg == "net_ray" ? 2 : reg ~ /^net_/ ? 3 : 0 }
function take(c, k,   r) { for (r = 0; r < nl; r++) if (!done[r] && K[r] == k && Lay[r] == c) put(r) }
/^#/ { next }
rows > 0 {
	rows--
	if (sec == "vertices") { vreg[r] = $col["region"]; vlay[r] = ("layer" in col) ? $col["layer"] : 0 }
	else if (sec == "links") { A[r] = $col["a"] + 0; B[r] = $col["b"] + 0; lreg[r] = $col["region"] }
	r++
	next
}
$1 == "vertices" || $1 == "links" || $1 ~ /^[a-z_]+$/ && $2 ~ /^[0-9]+$/ && NF > 2 {
	sec = $1; rows = $2; r = 0
	if (sec == "links") nl = $2
	delete col
	for (i = 3; i <= NF; i++) col[$i] = i - 2
	next
}
END {
	if (bad) exit 1
	if (!nl) fail("no links in the stream")
	layers = 0
	for (r = nl - 1; r >= 0; r--) {
		K[r] = kind_of(lreg[r]); Lay[r] = vlay[hi(r)]
		if (Lay[r] + 1 > layers) layers = Lay[r] + 1
		if (K[r] == 2 && vreg[lo(r)] ~ /^net_/) next_of[lo(r)] = r
	}
	n = 0
	for (c = 0; c < layers; c++) {
		take(c, 0); take(c, 1)
		for (r = 0; r < nl; r++)
			if (K[r] == 2 && Lay[r] == c && vreg[lo(r)] !~ /^net_/)
				for (x = r; x != "" && !done[x]; x = (hi(x) in next_of) ? next_of[hi(x)] : "")
					put(x)
		take(c, 2); take(c, 3)
	}
	if (n != nl) fail(n " of " nl " links placed")
	if ((getline got <spring) <= 0 || got + 0 != nl) fail(spring ": count " got ", expected " nl)
	for (i = 0; i < nl; i++) {
		if ((getline got <spring) <= 0) fail(spring ": ends at spring " i)
		split(got, F, /[ \t]+/)
		w = want[i]
		if (F[1] != lo(w) || F[2] != hi(w))
			fail(spring ": line " i + 2 ": " F[1] "-" F[2] ", expected " lo(w) "-" hi(w) " (link " w ", " lreg[w] ")")
	}
	exit 0
}
