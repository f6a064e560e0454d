#!/usr/bin/env python3
"""Compare ffvk-atlas against xatlas on the wide evaluation set
(tools/atlas_meshes.py), scoring both with `ffvk-atlas --score` (one
independent metric for both), at equal padding.

Usage: python3 crates/ffvk-atlas/tools/compare_xatlas.py [--bin PATH]
       [--padding 0,2] [--only SUBSTR,...] [--reps N] [--out DIR] [--table]

xatlas 0.0.11 (PyPI, installed if missing) gets the exact triangles that
ffvk-atlas read (taken from the ffvk-atlas output OBJ, whose positions and
faces equal the input), runs with default ChartOptions and
PackOptions(resolution, padding), and its UVs are scaled uniformly (by
max(width, height)) into the unit square.  Times are generation only; for
meshes with >= 1000 triangles they are medians of --reps interleaved runs.

The summary gives, per padding, the distribution (min, 10th percentile,
median) of each margin against its target, the meshes that miss a target
and the worst five by utilization margin with facts that explain them
(chart count, how much of the square's height the layout uses, the largest
chart's share of the UV area and its bounding-box fill).  Per-mesh results
are cached in OUT/results.json (`--summary` reprints from it).
"""
import argparse, json, math, os, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import atlas_meshes  # noqa: E402

try:
    import xatlas  # noqa: F401
except ImportError:
    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "xatlas"])
import numpy as np  # noqa: E402
import xatlas  # noqa: E402

RES = 1024


def read_obj(path):
    v, f, vt, ft = [], [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "vt":
            vt.append([float(x) for x in t[1:3]])
        elif t[0] == "f":
            f.append([int(c.split("/")[0]) - 1 for c in t[1:4]])
            if "/" in t[1]:
                ft.append([int(c.split("/")[1]) - 1 for c in t[1:4]])
    return v, f, vt, ft


def run_xatlas(verts32, faces, pad):
    atlas = xatlas.Atlas()
    atlas.add_mesh(verts32, faces)
    po = xatlas.PackOptions()
    po.resolution = RES
    po.padding = pad
    t0, c0 = time.perf_counter(), time.process_time()
    atlas.generate(xatlas.ChartOptions(), po)
    dt = (time.perf_counter() - t0) * 1e3
    cpu = (time.process_time() - c0) * 1e3  # all of xatlas's threads
    vmap, idx, uvs = atlas[0]
    w, h = atlas.width, atlas.height
    s = max(w, h)
    return vmap, idx, uvs * np.array([w / s, h / s]), dt, atlas.atlas_count, cpu


def run_ffvk(bin_, path, obj, rep, pad):
    subprocess.check_call([bin_, path, obj, "--resolution", str(RES), "--padding", str(pad), "--report", rep],
                          stderr=subprocess.DEVNULL)
    return json.load(open(rep))


def score(bin_, path, out):
    subprocess.check_call([bin_, "--score", path, "--resolution", str(RES), "--report", out])
    return json.load(open(out))["metrics"]


def layout_facts(v, f, vt, ft):
    """Facts about an ffvk layout: height used, largest chart's UV-area
    share and how much of its axis-aligned bounding box it fills."""
    parent = list(range(len(vt)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for t in ft:
        a = find(t[0])
        for b in t[1:]:
            b = find(b)
            if a != b:
                parent[b] = a
    area, box = {}, {}
    for t in ft:
        p = [vt[i] for i in t]
        a2 = abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])) / 2
        r = find(t[0])
        area[r] = area.get(r, 0.0) + a2
        bx = box.setdefault(r, [1e9, 1e9, -1e9, -1e9])
        for q in p:
            bx[0], bx[1] = min(bx[0], q[0]), min(bx[1], q[1])
            bx[2], bx[3] = max(bx[2], q[0]), max(bx[3], q[1])
    total = sum(area.values()) or 1.0
    big = max(area, key=area.get)
    bx = box[big]
    bw, bh = bx[2] - bx[0], bx[3] - bx[1]
    return {"height_used": max((q[1] for q in vt), default=0.0),
            "largest_share": area[big] / total,
            "largest_bbox_fill": area[big] / max(bw * bh, 1e-12),
            "largest_aspect": max(bw, bh) / max(min(bw, bh), 1e-12)}


def one(a, name, path, pad, old=None):
    stem = os.path.join(a.out, "%s.p%d" % (name, pad))
    ours = run_ffvk(a.bin, path, stem + ".ffvk.obj", stem + ".ffvk.json", pad)
    v64, faces, vt, ft = read_obj(stem + ".ffvk.obj")
    if old is not None:
        return one_reusing(a, path, stem, pad, ours, old, v64, faces, vt, ft)
    v32, f32 = np.array(v64, dtype=np.float32), np.array(faces, dtype=np.uint32)
    vmap, idx, uvs, dt, natlas, xcpu = run_xatlas(v32, f32, pad)
    ot, xt = [ours["time_ms"]], [dt]
    oc, xc = [ours.get("cpu_ms") or float("nan")], [xcpu]
    reps = a.reps if len(faces) >= 1000 else 1
    if len(faces) > 50000:
        reps = 1  # xatlas takes minutes here
    for _ in range(reps - 1):
        rep = run_ffvk(a.bin, path, stem + ".ffvk.obj", stem + ".ffvk.json", pad)
        ot.append(rep["time_ms"])
        oc.append(rep.get("cpu_ms") or float("nan"))
        x = run_xatlas(v32, f32, pad)
        xt.append(x[3])
        xc.append(x[5])
    med = lambda xs: sorted(xs)[len(xs) // 2]
    xo = stem + ".xatlas.obj"
    with open(xo, "w") as fo:
        fo.writelines("v %r %r %r\n" % tuple(p) for p in v64)  # f64 positions: welding matches the input
        fo.writelines("vt %r %r\n" % (float(u[0]), float(u[1])) for u in uvs)
        fo.writelines("f %d/%d %d/%d %d/%d\n" % tuple(x for i in t for x in (vmap[i] + 1, i + 1)) for t in idx)
    xm = score(a.bin, xo, stem + ".xatlas.json")
    facts = layout_facts(v64, faces, vt, ft)
    if not a.keep:
        for ext in (".ffvk.obj", ".xatlas.obj", ".ffvk.json", ".xatlas.json"):
            os.remove(stem + ext)
    return {"name": name, "pad": pad, "tris": len(faces), "ffvk": ours["metrics"], "xatlas": xm,
            "t_ffvk": med(ot), "t_xatlas": med(xt), "cpu_ffvk": med(oc), "cpu_xatlas": med(xc), "reps": reps, "xatlas_atlases": natlas, "facts": facts}


def one_reusing(a, path, stem, pad, ours, old, v64, faces, vt, ft):
    """Like one(), with xatlas's metrics and times taken from an earlier
    run's result `old` (same mesh and padding): only ffvk-atlas runs, its
    timed runs interleaved with nothing else."""
    reps = a.reps if len(faces) >= 1000 else 1
    ot, oc = [ours["time_ms"]], [ours.get("cpu_ms") or float("nan")]
    for _ in range(reps - 1):
        rep = run_ffvk(a.bin, path, stem + ".ffvk.obj", stem + ".ffvk.json", pad)
        ot.append(rep["time_ms"])
        oc.append(rep.get("cpu_ms") or float("nan"))
    med = lambda xs: sorted(xs)[len(xs) // 2]
    facts = layout_facts(v64, faces, vt, ft)
    if not a.keep:
        for ext in (".ffvk.obj", ".ffvk.json"):
            os.remove(stem + ext)
    r = dict(old)
    r.update({"ffvk": ours["metrics"], "t_ffvk": med(ot), "cpu_ffvk": med(oc), "reps": reps, "facts": facts,
              "xatlas_reused": True})
    return r


TARGETS = [
    # key, label, value(r), meets(value), target text
    ("util", "utilization − xatlas (points)", lambda r: 100 * (r["ffvk"]["utilization"] - r["xatlas"]["utilization"]),
     lambda x: x >= 5.0, "≥ +5 on 90 %, ≥ 0 on all"),
    ("l2", "L2 − xatlas", lambda r: r["ffvk"]["stretch_l2"] - r["xatlas"]["stretch_l2"], lambda x: x <= 0.005,
     "≤ +0.005"),
    ("linf", "L∞ / max(1.1·xatlas, 2)", lambda r: r["ffvk"]["stretch_linf"] / max(1.1 * r["xatlas"]["stretch_linf"], 2.0),
     lambda x: x <= 1.0, "≤ 1"),
    ("seam", "seam fraction − xatlas", lambda r: r["ffvk"]["seam_fraction"] - r["xatlas"]["seam_fraction"],
     lambda x: x <= 1e-9, "≤ 0"),
    ("time", "wall time / xatlas (≥ 1k tris)", lambda r: r["t_ffvk"] / max(r["t_xatlas"], 1e-3), lambda x: x <= 1.0,
     "≤ 1"),
    ("cpu", "CPU time / xatlas (≥ 1k tris)", lambda r: r.get("cpu_ffvk", math.nan) / max(r.get("cpu_xatlas", 1.0), 1e-3),
     lambda x: x <= 1.0, "(≤ 1)"),
]


def pct(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * q
    lo = int(math.floor(k))
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def summary(results, table):
    for pad in sorted({r["pad"] for r in results}):
        rs = [r for r in results if r["pad"] == pad]
        print("\n## padding %d (%d meshes)\n" % (pad, len(rs)))
        print("| margin | worst | 10th pct (worst side) | median | best | meets | target |\n|---|---|---|---|---|---|---|")
        for key, label, val, ok, tgt in TARGETS:
            sel = [r for r in rs if key not in ("time", "cpu") or r["tris"] >= 1000]
            if key == "cpu":
                sel = [r for r in sel if not math.isnan(r.get("cpu_ffvk", math.nan))]
            xs = [val(r) for r in sel]
            # For "lower is better" margins min/p10 are the best end: report
            # the worst end first so each row reads worst → typical.
            worse_low = key == "util"
            ys = xs if worse_low else [-x for x in xs]
            f = (lambda x: x) if worse_low else (lambda x: -x)
            print("| %s | %.3g | %.3g | %.3g | %.3g | %d/%d | %s |" % (
                label, f(pct(ys, 0)), f(pct(ys, 0.1)), f(pct(ys, 0.5)), f(pct(ys, 1)),
                sum(ok(x) for x in xs), len(xs), tgt))
        bad = sum(r["ffvk"]["overlaps"] + r["ffvk"]["flips"] + r["ffvk"]["mirrored_charts"] for r in rs)
        xbad = sum(r["xatlas"]["mirrored_charts"] > 0 for r in rs)
        print("\nffvk overlaps+flips+mirrored over all meshes: %d; xatlas mirrors charts on %d/%d meshes" % (
            bad, xbad, len(rs)))
        below = [r for r in rs if TARGETS[0][2](r) < 0]
        print("below xatlas utilization: %d (%s)" % (len(below), ", ".join(
            "%s %+.1f" % (r["name"], TARGETS[0][2](r)) for r in sorted(below, key=TARGETS[0][2]))))
        for key, label, val, ok, tgt in TARGETS[1:]:
            miss = [r for r in rs if (key not in ("time", "cpu") or r["tris"] >= 1000) and not ok(val(r))]
            print("misses %s: %s" % (key, ", ".join("%s %.3g" % (r["name"], val(r)) for r in miss) or "none"))
        print("\nworst five by utilization margin:\n")
        print("| mesh | tris | util ffvk / xatlas | charts ffvk / xatlas | layout height used | largest chart: share, "
              "bbox fill, aspect |\n|---|---|---|---|---|---|")
        for r in sorted(rs, key=TARGETS[0][2])[:5]:
            fa = r["facts"]
            print("| %s | %d | %.3f / %.3f | %d / %d | %.2f | %.2f, %.2f, %.1f |" % (
                r["name"], r["tris"], r["ffvk"]["utilization"], r["xatlas"]["utilization"], r["ffvk"]["charts"],
                r["xatlas"]["charts"], fa["height_used"], fa["largest_share"], fa["largest_bbox_fill"],
                fa["largest_aspect"]))
        if table:
            print("\n| mesh | tris | util f / x | L2 f / x | L∞ f / x | seam f / x | charts f / x | ms f / x | CPU ms f / x |")
            print("|---|---|---|---|---|---|---|---|---|")
            for r in rs:
                F, X = r["ffvk"], r["xatlas"]
                print("| %s | %d | %.3f / %.3f | %.4f / %.4f | %.2f / %.2f | %.3f / %.3f | %d / %d | %.0f / %.0f | "
                      "%.0f / %.0f |" % (
                          r["name"], r["tris"], F["utilization"], X["utilization"], F["stretch_l2"], X["stretch_l2"],
                          F["stretch_linf"], X["stretch_linf"], F["seam_fraction"], X["seam_fraction"], F["charts"],
                          X["charts"], r["t_ffvk"], r["t_xatlas"], r.get("cpu_ffvk", math.nan),
                          r.get("cpu_xatlas", math.nan)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/ffvk-atlas")
    ap.add_argument("--padding", default="0,2")
    ap.add_argument("--only", default="", help="comma-separated name substrings")
    ap.add_argument("--skip", default="", help="comma-separated name substrings to leave out")
    ap.add_argument("--out", default="/tmp/ffvk-atlas-compare")
    ap.add_argument("--reps", type=int, default=3, help="interleaved timed runs per tool (meshes >= 1k tris)")
    ap.add_argument("--table", action="store_true", help="also print every mesh")
    ap.add_argument("--keep", action="store_true", help="keep the OBJ/JSON outputs")
    ap.add_argument("--summary", action="store_true", help="only reprint the summary of OUT/results.json")
    ap.add_argument("--reuse-xatlas", default="", help="results.json of an earlier run: take xatlas's metrics and "
                    "times from it (same meshes and paddings) and run only ffvk-atlas")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cache = os.path.join(a.out, "results.json")
    if a.summary:
        rs = json.load(open(cache))
        if a.only:
            rs = [r for r in rs if any(o in r["name"] for o in a.only.split(","))]
        summary(rs, a.table)
        return
    only = [s for s in a.only.split(",") if s]
    meshes = atlas_meshes.meshes(os.path.join(a.out, "meshes"), only)
    skip = [s for s in a.skip.split(",") if s]
    meshes = [(n, p) for n, p in meshes if not any(s in n for s in skip)]
    results = []
    old = {}
    if a.reuse_xatlas:
        old = {(r["name"], r["pad"]): r for r in json.load(open(a.reuse_xatlas))}
    for name, path in meshes:
        for pad in [int(p) for p in a.padding.split(",")]:
            if old and (name, pad) not in old:
                continue
            r = one(a, name, path, pad, old.get((name, pad)))
            print("%-36s p%d util %.3f/%.3f l2 %.4f/%.4f linf %.2f/%.2f seam %.3f/%.3f ms %.0f/%.0f" % (
                name, pad, r["ffvk"]["utilization"], r["xatlas"]["utilization"], r["ffvk"]["stretch_l2"],
                r["xatlas"]["stretch_l2"], r["ffvk"]["stretch_linf"], r["xatlas"]["stretch_linf"],
                r["ffvk"]["seam_fraction"], r["xatlas"]["seam_fraction"], r["t_ffvk"], r["t_xatlas"])
                + " cpu %.0f/%.0f" % (r["cpu_ffvk"], r["cpu_xatlas"]), file=sys.stderr, flush=True)
            results.append(r)
            json.dump(results, open(cache, "w"))  # after each mesh: partial runs stay usable
    summary(results, a.table)


if __name__ == "__main__":
    main()
