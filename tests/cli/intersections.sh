# mv-info --intersections: the leaflet surface intersection test.
. tests/cli/lib.sh
"$MVBIN/mv-ring" -N 64 | "$MVBIN/mv-mesh" >"$T/m.mv"
"$MVBIN/mv-info" --intersections "$T/m.mv" >"$T/out"
check "initial guess: leaflets apart" grep -q '^intersections 0 (triangles: anterior [1-9][0-9]*, posterior [1-9][0-9]*)$' "$T/out"
check "-q: exit 0 when apart" "$MVBIN/mv-info" -q --intersections "$T/m.mv"
# push the anterior sheet 2.6 cm toward -x, through the posterior one
awk '/^vertices /{s=1; print; next} /^links /{s=0} s && $4 == "anterior" {$1 = $1 - 2.6} {print}' "$T/m.mv" >"$T/x.mv"
"$MVBIN/mv-info" --intersections "$T/x.mv" >"$T/out"
check "shifted: leaflets cross" grep -q '^intersections [1-9]' "$T/out"
check "shifted: first crossing located" grep -q '^first: vertices [0-9]* and [0-9]*, near (' "$T/out"
"$MVBIN/mv-info" -q --intersections "$T/x.mv" >"$T/q"
check "-q: exit 1 when they cross, nothing printed" test $? -eq 1 -a ! -s "$T/q"
"$MVBIN/mv-ring" -N 32 | sed 's/ j theta$/ jj theta/' >"$T/in"
expect_fail "a stream without j k" 1 '^mv-info: vertices: expected columns region, j and k' "$MVBIN/mv-info" --intersections
# the real valve: the design solve has no contact, so the loaded leaflets
# pass through each other; the unloaded ones must not (paper, section 4)
if [ -x "$MVBIN/mv-equilibrium" ]; then
	"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" 2>/dev/null >"$T/loaded.mv"
	check "N 32 loaded valve: leaflets cross" sh -c "'$MVBIN/mv-info' --intersections '$T/loaded.mv' | grep -q '^intersections [1-9]'"
	if [ -x "$MVBIN/mv-constitute" ]; then
		for n in 32 64; do
			"$MVBIN/mv-ring" -N $n | "$MVBIN/mv-mesh" | "$MVBIN/mv-equilibrium" 2>/dev/null |
				"$MVBIN/mv-constitute" 2>/dev/null >"$T/u.mv"
			check "N $n unloaded valve: leaflets apart" "$MVBIN/mv-info" -q --intersections "$T/u.mv"
		done
	fi
fi
