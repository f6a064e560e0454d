#!/usr/bin/env python3
"""Compare ffvk-atlas against xatlas on the same meshes, scoring both with
`ffvk-atlas --score` (so both are measured by the same, independent metric).

Usage: python3 crates/ffvk-atlas/tools/compare_xatlas.py [--bin PATH]
       [--resolution 1024] [--padding 2] [--out DIR]

Meshes: a selection of /usr/share/assimp/models (apt-get install
assimp-testmodels) plus a generated torus, UV sphere and hemisphere.
xatlas gets the exact triangles that ffvk-atlas read (taken from the
ffvk-atlas output OBJ, whose positions and faces equal the input), runs
with default chart options and the same resolution/padding, and its UVs are
scaled uniformly (by max(width, height)) into the unit square.
"""
import argparse, json, math, os, subprocess, sys, time

try:
    import xatlas  # noqa: F401
except ImportError:
    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", "xatlas"])
import numpy as np
import xatlas

ASSIMP = "/usr/share/assimp/models"
REAL = ["OBJ/WusonOBJ.obj", "OBJ/spider.obj", "OBJ/regr01.obj", "STL/sphereWithHole.stl",
        "STL/3DSMaxExport.STL", "OFF/Cube.off"]


def write_obj(path, verts, faces):
    with open(path, "w") as f:
        for v in verts:
            f.write("v %r %r %r\n" % tuple(v))
        for t in faces:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def torus(R=1.0, r=0.35, n=64, m=32):
    v = [((R + r * math.cos(b)) * math.cos(a), (R + r * math.cos(b)) * math.sin(a), r * math.sin(b))
         for i in range(n) for j in range(m)
         for a, b in [(2 * math.pi * i / n, 2 * math.pi * j / m)]]
    f = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            f += [(a, b, c), (a, c, d)]
    return v, f


def sphere(n=48, m=24, hemi=False):
    rows = m // 2 if hemi else m
    v = [(0.0, 0.0, 1.0)]
    for j in range(1, rows + (1 if hemi else 0)):
        th = math.pi * j / m
        for i in range(n):
            ph = 2 * math.pi * i / n
            v.append((math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)))
    f = [(0, 1 + i, 1 + (i + 1) % n) for i in range(n)]
    nr = rows - 1 + (1 if hemi else 0)
    for j in range(nr - 1):
        for i in range(n):
            a, b = 1 + j * n + i, 1 + j * n + (i + 1) % n
            c, d = a + n, b + n
            f += [(a, c, d), (a, d, b)]
    if not hemi:
        s = len(v)
        v.append((0.0, 0.0, -1.0))
        base = 1 + (nr - 1) * n
        f += [(base + i, s, base + (i + 1) % n) for i in range(n)]
    return v, f


def read_obj(path):
    v, f = [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "f":
            f.append([int(c.split("/")[0]) - 1 for c in t[1:4]])
    return np.array(v, dtype=np.float32), np.array(f, dtype=np.uint32), v


def run_xatlas(verts32, faces, res, pad):
    atlas = xatlas.Atlas()
    atlas.add_mesh(verts32, faces)
    po = xatlas.PackOptions()
    po.resolution = res
    po.padding = pad
    t0 = time.perf_counter()
    atlas.generate(xatlas.ChartOptions(), po)
    dt = (time.perf_counter() - t0) * 1e3
    vmap, idx, uvs = atlas[0]
    w, h = atlas.width, atlas.height
    s = max(w, h)
    uvs = uvs * np.array([w / s, h / s])
    return vmap, idx, uvs, dt, atlas.atlas_count, atlas.chart_count


def score(bin_, path, res, out):
    subprocess.check_call([bin_, "--score", path, "--resolution", str(res), "--report", out])
    return json.load(open(out))["metrics"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target-atlas/release/ffvk-atlas")
    ap.add_argument("--resolution", type=int, default=1024)
    ap.add_argument("--padding", type=int, default=2)
    ap.add_argument("--out", default="/tmp/ffvk-atlas-compare")
    ap.add_argument("--reps", type=int, default=7,
                    help="timed runs per tool and mesh, interleaved; the table shows medians")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    meshes = []
    for rel in REAL:
        p = os.path.join(ASSIMP, rel)
        if os.path.exists(p):
            meshes.append((os.path.basename(rel), p))
        else:
            print("note: %s missing (apt-get install assimp-testmodels)" % p, file=sys.stderr)
    for name, (v, f) in [("torus", torus()), ("uv_sphere", sphere()), ("hemisphere", sphere(hemi=True))]:
        p = os.path.join(a.out, name + ".obj")
        write_obj(p, v, f)
        meshes.append((name, p))
    rows = []
    for name, path in meshes:
        ours_obj = os.path.join(a.out, name + ".ffvk.obj")
        rep = os.path.join(a.out, name + ".ffvk.json")
        subprocess.check_call([a.bin, path, ours_obj, "--resolution", str(a.resolution),
                               "--padding", str(a.padding), "--report", rep])
        ours = json.load(open(rep))
        v32, faces, v64 = read_obj(ours_obj)
        vmap, idx, uvs, dt, natlas, ncharts = run_xatlas(v32, faces, a.resolution, a.padding)
        # Timing: both tools alternately, medians (the machine is shared and
        # noisy; single runs vary by 1.5x).
        ot_runs, xt_runs = [ours["time_ms"]], [dt]
        for _ in range(a.reps - 1):
            subprocess.check_call([a.bin, path, ours_obj, "--resolution", str(a.resolution),
                                   "--padding", str(a.padding), "--report", rep], stderr=subprocess.DEVNULL)
            ot_runs.append(json.load(open(rep))["time_ms"])
            xt_runs.append(run_xatlas(v32, faces, a.resolution, a.padding)[3])
        med = lambda xs: sorted(xs)[len(xs) // 2]
        xo = os.path.join(a.out, name + ".xatlas.obj")
        with open(xo, "w") as f:
            for v in v64:  # original f64 positions, so welding matches the input
                f.write("v %r %r %r\n" % tuple(v))
            for uv in uvs:
                f.write("vt %r %r\n" % (float(uv[0]), float(uv[1])))
            for t in idx:
                f.write("f %d/%d %d/%d %d/%d\n" % tuple(x for i in t for x in (vmap[i] + 1, i + 1)))
        xm = score(a.bin, xo, a.resolution, os.path.join(a.out, name + ".xatlas.json"))
        om = ours["metrics"]
        rows.append((name, len(faces), om, med(ot_runs), xm, med(xt_runs), natlas))
    hdr = ("| mesh | tris | tool | charts | utilization | L2 | L∞ | seam fraction | mirrored | overlaps | flips | time ms |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|")
    print(hdr)
    for name, nt, om, ot, xm, xt, natlas in rows:
        for tool, m, t in (("ffvk-atlas", om, ot), ("xatlas" + ("" if natlas == 1 else " (%d atlases)" % natlas), xm, xt)):
            print("| %s | %d | %s | %d | %.3f | %.4f | %.3f | %.3f | %d | %d | %d | %.0f |" % (
                name, nt, tool, m["charts"], m["utilization"], m["stretch_l2"], m["stretch_linf"],
                m["seam_fraction"], m["mirrored_charts"], m["overlaps"], m["flips"], t))
    gm = lambda xs: math.exp(sum(math.log(max(x, 1e-9)) for x in xs) / len(xs))
    print("\nmean utilization: ffvk %.3f, xatlas %.3f" % (
        sum(r[2]["utilization"] for r in rows) / len(rows), sum(r[4]["utilization"] for r in rows) / len(rows)))
    print("mean L2: ffvk %.4f, xatlas %.4f" % (
        sum(r[2]["stretch_l2"] for r in rows) / len(rows), sum(r[4]["stretch_l2"] for r in rows) / len(rows)))
    print("mean seam fraction: ffvk %.3f, xatlas %.3f" % (
        sum(r[2]["seam_fraction"] for r in rows) / len(rows), sum(r[4]["seam_fraction"] for r in rows) / len(rows)))
    print("geomean time ms: ffvk %.0f, xatlas %.0f (medians of %d interleaved runs)" % (
        gm([r[3] for r in rows]), gm([r[5] for r in rows]), a.reps))
    print("time ratio ffvk / xatlas per mesh: " + ", ".join("%s %.2f" % (r[0], r[3] / r[5]) for r in rows))


if __name__ == "__main__":
    main()
