#!/usr/bin/env python3
"""Interleaved CPU-time comparison of two ffvk-atlas builds and xatlas on the
wide evaluation set's meshes with >= 1,000 triangles (the time target's
meshes), and whether the two builds write the same OBJ bytes.

Usage: python3 crates/ffvk-atlas/tools/time_ab.py --old OLD_BIN --new NEW_BIN
       [--padding 0,2] [--only SUBSTR,...] [--reps 3] [--out DIR]

Each repetition runs old, new and xatlas back to back on one mesh, so the
three see the same machine load; the table gives medians of processor time
(ffvk-atlas: `cpu_ms` of its report; xatlas: `time.process_time()` around
`Atlas.generate`, as in compare_xatlas.py) and the ratios.
"""
import argparse, filecmp, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import atlas_meshes  # noqa: E402
import compare_xatlas as cx  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--padding", default="0,2")
    ap.add_argument("--only", default="")
    ap.add_argument("--skip", default="200k")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--out", default="/tmp/ffvk-atlas-ab")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    only = [s for s in a.only.split(",") if s]
    skip = [s for s in a.skip.split(",") if s]
    med = lambda xs: sorted(xs)[len(xs) // 2]
    print("| mesh | pad | tris | old CPU ms | new CPU ms | xatlas CPU ms | new / old | new / xatlas | same OBJ |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, path in atlas_meshes.meshes(os.path.join(a.out, "meshes"), only):
        if any(s in name for s in skip):
            continue
        for pad in [int(p) for p in a.padding.split(",")]:
            stem = os.path.join(a.out, "%s.p%d" % (name, pad))
            rep = cx.run_ffvk(a.new, path, stem + ".new.obj", stem + ".new.json", pad)
            v64, faces, _, _ = cx.read_obj(stem + ".new.obj")
            if len(faces) < 1000:
                break
            v32, f32 = np.array(v64, dtype=np.float32), np.array(faces, dtype=np.uint32)
            old, new, xa = [], [rep["cpu_ms"]], []
            for i in range(a.reps):
                old.append(cx.run_ffvk(a.old, path, stem + ".old.obj", stem + ".old.json", pad)["cpu_ms"])
                if i:
                    new.append(cx.run_ffvk(a.new, path, stem + ".new.obj", stem + ".new.json", pad)["cpu_ms"])
                xa.append(cx.run_xatlas(v32, f32, pad)[5])
            same = filecmp.cmp(stem + ".old.obj", stem + ".new.obj", shallow=False)
            o, n, x = med(old), med(new), med(xa)
            print("| %s | %d | %d | %.0f | %.0f | %.0f | %.2f | %.2f | %s |" % (
                name, pad, len(faces), o, n, x, n / max(o, 1), n / max(x, 1e-3), "yes" if same else "no"), flush=True)


if __name__ == "__main__":
    main()
