# mv-vtk: both formats load in VTK's own readers (python3-vtk9, installed
# by make deps) and carry the stream's points, lines and arrays.
. tests/cli/lib.sh
PY=/usr/bin/python3
"$MVBIN/mv-ring" -N 32 | "$MVBIN/mv-mesh" | awk -f tests/cli/collagen.awk |
	sed '/^vertices/i note a value with spaces and 100% of it' >"$T/c.mv"
"$MVBIN/mv-remesh" -q "$T/c.mv" | "$MVBIN/mv-thicken" >"$T/t.mv"
check "pipeline builds a thickened stream" test -s "$T/t.mv"
"$MVBIN/mv-vtk" "$T/t.mv" >"$T/t.vtk"
"$MVBIN/mv-vtk" --format xml "$T/t.mv" >"$T/t.vtp"
check "legacy header" grep -q '^# vtk DataFile Version 3.0$' "$T/t.vtk"
if optional "$PY -c 'import vtkmodules.vtkIOLegacy, vtkmodules.vtkIOXML'" python3-vtk9; then
	$PY tests/cli/vtk_check.py "$T/t.vtk" "$T/t.mv"
	$PY tests/cli/vtk_check.py "$T/t.vtp" "$T/t.mv"
	"$MVBIN/mv-ring" -N 32 >"$T/ring.mv"
	"$MVBIN/mv-vtk" -f xml "$T/ring.mv" >"$T/ring.vtp"
	check "a stream without links loads too" $PY -c "
import sys
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
r = vtkXMLPolyDataReader(); r.SetFileName('$T/ring.vtp'); r.Update()
sys.exit(r.GetOutput().GetNumberOfPoints() != 32)"
fi
"$MVBIN/mv-vtk" -f segments "$T/t.mv" >"$T/seg"
check "segments: one line per link" test "$(grep -vc '^#' "$T/seg")" -eq "$(awk '/^links/ { print $2 }' "$T/t.mv")"
expect_fail "unknown format" 2 'mv-vtk: --format vtu: expected legacy, xml or segments' "$MVBIN/mv-vtk" -f vtu
printf 'mv 1\nvertices 1 x y z region\n0 0 0 ring\n' >"$T/in"
expect_fail "stream cut short" 1 '^mv-vtk: .*cut short' "$MVBIN/mv-vtk"
