# closeplate.awk: the chamber's valve stream with its ring's hole closed by
# a Cartesian disk of target points (region plate) in each layer, spacing
# ds, one ds inside the ring; k and eta those of the partition's targets.
function inside(x, y,   i, j, c, a, b) {
	c = 0
	j = nr - 1
	for (i = 0; i < nr; i++) {
		a = ry[i] > y ? 1 : 0; b = ry[j] > y ? 1 : 0
		if (a != b && x < (rx[j] - rx[i]) * (y - ry[i]) / (ry[j] - ry[i]) + rx[i]) c = !c
		j = i
	}
	return c
}
function shrink(   i, cx, cy, d) {   # the ring pulled in by one ds toward its centroid
	for (i = 0; i < nr; i++) { cx += rx[i]; cy += ry[i] }
	cx /= nr; cy /= nr
	for (i = 0; i < nr; i++) { d = sqrt((rx[i] - cx)^2 + (ry[i] - cy)^2); rx[i] = cx + (rx[i] - cx) * (d - ds) / d; ry[i] = cy + (ry[i] - cy) * (d - ds) / d }
}
FNR == 1 { pass++ }
pass == 1 && $1 == "ds" { ds = $2 }
pass == 1 && $1 == "spacing" { sp = $2 }
pass == 1 && $1 == "layers" { nl = $2 }
pass == 1 && $1 == "vertices" { nv = $2; left = nv; sec = "v"; ncol = NF - 2; for (i = 3; i <= NF; i++) col[$i] = i - 2; next }
pass == 1 && $1 == "targets" { nt = $2; left = nt; sec = "t"; for (i = 3; i <= NF; i++) tcol[$i] = i - 2; next }
pass == 1 && sec == "v" && left > 0 { left--; row = nv - left - 1
	if ($col["region"] == "ring" && $col["layer"] == 0) { rx[nr] = $1; ry[nr] = $2; nr++ }
	if ($col["region"] == "net_grid") isgrid[row] = 1
	next }
pass == 1 && sec == "t" && left > 0 { left--; if (isgrid[$1] && k == "") { k = $tcol["k"]; eta = $tcol["eta"]; mv = $tcol["moving"] } next }
pass == 1 && left == 0 { sec = "" }
pass == 2 && FNR == 1 { shrink(); np = 0
	for (x = -3 + ds / 2; x < 3; x += ds) for (y = -3 + ds / 2; y < 3; y += ds) if (inside(x, y)) { px[np] = x; py[np] = y; np++ }
	printf "closeplate: %d disk points a layer, %d layers, k %s eta %s\n", np, nl, k, eta > "/dev/stderr" }
pass == 2 && $1 == "vertices" { $2 = nv + nl * np; print; left = nv; sec = "v"; next }
pass == 2 && $1 == "targets" { $2 = nt + nl * np; print; left = nt; sec = "t"; next }
pass == 2 && sec != "" && left > 0 { print; left--
	if (left == 0 && sec == "v") for (l = 0; l < nl; l++) for (i = 0; i < np; i++) {
		line = ""; for (c = 1; c <= ncol; c++) { v = 0
			if (c == col["x"]) v = px[i]; else if (c == col["y"]) v = py[i]; else if (c == col["z"]) v = -l * sp
			else if (c == col["region"]) v = "plate"; else if (c == col["layer"]) v = l
			line = line (c > 1 ? " " : "") v }
		print line }
	if (left == 0 && sec == "t") for (l = 0; l < nl; l++) for (i = 0; i < np; i++) {
		line = ""; for (c = 1; c <= length(tcol); c++) { v = 0
			for (n in tcol) if (tcol[n] == c) nm = n
			if (nm == "vertex") v = nv + l * np + i; else if (nm == "k") v = k; else if (nm == "eta") v = eta; else if (nm == "moving") v = 0
			line = line (c > 1 ? " " : "") v }
		print line }
	if (left == 0) sec = ""
	next }
pass == 2 { print }
