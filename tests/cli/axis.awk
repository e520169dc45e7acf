# axis.awk: of a 2D VTK snapshot of mv-ibsim (STRUCTURED_POINTS, velocity
# first), the fraction of the kinetic energy in cells whose direction from
# the box centre (cx, cy) lies within 10 degrees of a grid axis (a
# uniform field gives 2/9)
/^DIMENSIONS/ { nx = $2 }
/^ORIGIN/ { ox = $2; oy = $3 }
/^SPACING/ { hx = $2; hy = $3 }
/^VECTORS velocity/ { on = 1; next }
/^SCALARS/ { on = 0 }
on {
	v2 = $1 * $1 + $2 * $2
	x = ox + (q % nx) * hx; y = oy + int(q / nx) * hy; q++
	d = atan2(y - cy, x - cx) * 180 / 3.14159265358979
	while (d < -45) d += 90
	while (d > 45) d -= 90
	if (d < 10 && d > -10) near += v2
	total += v2
}
END { printf "%.3f\n", near / total }
