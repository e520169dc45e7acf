"""vtk_check.py: loads mv-vtk output with VTK's own readers (python3-vtk9)
and checks it against the stream it came from.  Usage:
    vtk_check.py FILE.vtk|FILE.vtp STREAM.mv
Prints "ok - ..." / "FAIL - ..." lines."""
import math
import sys

from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def read_stream(path):
    meta, tabs, cur, left = {}, {}, None, 0
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        if left:
            tabs[cur]["rows"].append(f)
            left -= 1
        elif f[0] in ("vertices", "links", "targets", "motion"):
            cur, left = f[0], int(f[1])
            tabs[cur] = {"cols": f[2:], "rows": []}
        elif f[0] not in ("mv", "end"):
            meta[f[0]] = line.split(None, 1)[1]
    return meta, tabs


def check(cond, name):
    print(("ok - " if cond else "FAIL - ") + name)


def main():
    out, stream = sys.argv[1], sys.argv[2]
    reader = vtkXMLPolyDataReader() if out.endswith(".vtp") else vtkPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    pd = reader.GetOutput()
    kind = "xml" if out.endswith(".vtp") else "legacy"
    meta, tabs = read_stream(stream)
    v, l = tabs["vertices"], tabs["links"]
    vc = {c: i for i, c in enumerate(v["cols"])}
    lc = {c: i for i, c in enumerate(l["cols"])}
    check(pd.GetNumberOfPoints() == len(v["rows"]), f"{kind}: {len(v['rows'])} points")
    check(pd.GetNumberOfLines() == len(l["rows"]), f"{kind}: {len(l['rows'])} lines")
    worst = 0.0
    for i in range(0, len(v["rows"]), 7):
        p = pd.GetPoint(i)
        worst = max(worst, max(abs(p[k] - float(v["rows"][i][vc[a]])) for k, a in enumerate("xyz")))
    check(worst == 0.0, f"{kind}: points exact (worst {worst:.3g})")
    cd, fd = pd.GetCellData(), pd.GetFieldData()
    names = fd.GetAbstractArray("links_region_names")
    reg, ln, ten = cd.GetArray("region"), cd.GetArray("length"), cd.GetArray("tension")
    check(None not in (names, reg, ln, ten, cd.GetArray("strain")),
          f"{kind}: cell data region, length, tension, strain")
    bad_ends = bad_reg = 0
    wl = wt = 0.0
    for r, row in enumerate(l["rows"]):
        ids = pd.GetCell(r).GetPointIds()
        a, b = int(row[lc["a"]]), int(row[lc["b"]])
        bad_ends += (ids.GetId(0), ids.GetId(1)) != (a, b)
        bad_reg += names.GetValue(int(reg.GetValue(r))) != row[lc["region"]]
        pa, pb = pd.GetPoint(a), pd.GetPoint(b)
        L = math.dist(pa, pb)
        wl = max(wl, abs(ln.GetValue(r) - L) / L)
        if row[lc["law"]] in ("collagen", "linear"):
            k, R = float(row[lc["kappa"]]), float(row[lc["rest"]])
            if row[lc["law"]] == "linear":
                T = k * (L - R)
            else:
                lam, es, E = float(meta["lambda"]), float(meta["estar"]), L / R - 1
                T = 0 if E < 0 else k * (math.exp(lam * E) - 1) if E < es else \
                    k * (math.exp(lam * es) - 1 + lam * math.exp(lam * es) * (E - es))
            wt = max(wt, abs(ten.GetValue(r) - T) / max(abs(T), 1.0))
    check(bad_ends == 0, f"{kind}: every line joins its link's vertices ({bad_ends} wrong)")
    check(bad_reg == 0, f"{kind}: region codes name each link's region ({bad_reg} wrong)")
    check(wl < 1e-12, f"{kind}: length = |X_b - X_a| (worst rel {wl:.3g})")
    check(wt < 1e-10, f"{kind}: tension = the link's law at its length (worst rel {wt:.3g})")
    bad_meta = [k for k, val in meta.items()
                if fd.GetAbstractArray(k) is None
                or str(fd.GetAbstractArray(k).GetVariantValue(0).ToString()) != val
                and not _same_number(fd.GetAbstractArray(k), val)]
    check(not bad_meta, f"{kind}: every metadata value in field data (bad: {bad_meta})")


def _same_number(arr, val):
    try:
        return arr.GetValue(0) == float(val)
    except (TypeError, ValueError, AttributeError):
        return False


main()
