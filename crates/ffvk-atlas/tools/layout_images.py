#!/usr/bin/env python3
"""Side-by-side layout images: ffvk-atlas and xatlas on the same meshes of
the wide set (tools/atlas_meshes.py), at equal padding, for docs/ATLAS.md.

    /tmp/xa/bin/python crates/ffvk-atlas/tools/layout_images.py \
        [--bin target/release/ffvk-atlas] [--padding 0] [--size 240] \
        [--meshes NAME,...] [--out docs/images/atlas_layouts.png]

Each row is one mesh: ffvk-atlas's layout on the left, xatlas's on the
right, both drawn from the UVs of the OBJ each tool produced (xatlas's
scaled uniformly into the unit square, as compare_xatlas.py scores it),
one colour per chart (UV-connected component), with the utilization the
independent scorer (`ffvk-atlas --score`) gives.  v = 0 is the bottom row,
as texture coordinates are drawn.  The PNG is palette-coded (small).
"""
import argparse, colorsys, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import atlas_meshes  # noqa: E402
import compare_xatlas as cx  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image, ImageDraw  # noqa: E402

DEFAULT = "L_prism_h0.5,torus_R1_r0.35_64x32,torus_thin_r0.1_200x8,cylinder_n16_h2_caps,annulus_n64,WusonOBJ.obj"


def components(nvt, ft):
    parent = list(range(nvt))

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
    roots = {}
    return [roots.setdefault(find(t[0]), len(roots)) for t in ft]


def palette(n):
    # Golden-angle hues: neighbouring chart ids get distinct colours.
    cols = [(24, 24, 28)]
    for k in range(max(n, 1)):
        r, g, b = colorsys.hsv_to_rgb((k * 0.618034) % 1.0, 0.55 + 0.3 * (k % 3) / 2, 0.95 - 0.2 * (k % 2))
        cols.append((int(255 * r), int(255 * g), int(255 * b)))
    return cols


def panel(vt, ft, size):
    comp = components(len(vt), ft)
    nch = max(comp, default=-1) + 1
    img = Image.new("RGB", (size, size), (24, 24, 28))
    d = ImageDraw.Draw(img)
    cols = palette(nch)
    for t, c in zip(ft, comp):
        pts = [(vt[i][0] * size, (1.0 - vt[i][1]) * size) for i in t]
        d.polygon(pts, fill=cols[1 + c % (len(cols) - 1)])
    return img, nch


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/ffvk-atlas")
    ap.add_argument("--padding", type=int, default=0)
    ap.add_argument("--size", type=int, default=240)
    ap.add_argument("--meshes", default=DEFAULT)
    ap.add_argument("--out", default="docs/images/atlas_layouts.png")
    a = ap.parse_args()
    names = [s for s in a.meshes.split(",") if s]
    tmp = tempfile.mkdtemp(prefix="ffvk-atlas-img-")
    found = dict(atlas_meshes.meshes(os.path.join(tmp, "meshes"), names))
    rows = []
    for name in names:
        path = found.get(name) or next((p for n, p in found.items() if name in n), None)
        if path is None:
            print("no mesh %s" % name, file=sys.stderr)
            continue
        fo, fr = os.path.join(tmp, "f.obj"), os.path.join(tmp, "f.json")
        cx.run_ffvk(a.bin, path, fo, fr, a.padding)
        v64, faces, vt, ft = cx.read_obj(fo)
        v32, f32 = np.array(v64, dtype=np.float32), np.array(faces, dtype=np.uint32)
        vmap, idx, uvs, _, _, _ = cx.run_xatlas(v32, f32, a.padding)
        xo = os.path.join(tmp, "x.obj")
        with open(xo, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(p) for p in v64)
            f.writelines("vt %r %r\n" % (float(u[0]), float(u[1])) for u in uvs)
            f.writelines("f %d/%d %d/%d %d/%d\n" % tuple(x for i in t for x in (vmap[i] + 1, i + 1)) for t in idx)
        uf = cx.score(a.bin, fo, fr)["utilization"]
        ux = cx.score(a.bin, xo, os.path.join(tmp, "x.json"))["utilization"]
        pf, nf = panel(vt, ft, a.size)
        px, nx = panel([list(u) for u in uvs], [list(t) for t in idx], a.size)
        rows.append((name, len(faces), (pf, nf, uf), (px, nx, ux)))
        print("%s: ffvk %.3f (%d charts), xatlas %.3f (%d charts)" % (name, uf, nf, ux, nx), file=sys.stderr)
    gap, label = 8, 30
    s = a.size
    W = 2 * s + 3 * gap
    H = gap + len(rows) * (s + label + gap) + label
    img = Image.new("RGB", (W, H), (255, 255, 255))
    d = ImageDraw.Draw(img)
    d.text((gap, 6), "left: ffvk-atlas, right: xatlas 0.0.11", fill=(0, 0, 0))
    d.text((gap, 17), "padding %d, 1024 texels, utilization by one scorer" % a.padding, fill=(0, 0, 0))
    y = label
    for name, tris, (pf, nf, uf), (px, nx, ux) in rows:
        d.text((gap, y + 2), "%s (%d triangles)" % (name, tris), fill=(0, 0, 0))
        d.text((gap, y + 14), "ffvk %.3f, %d charts" % (uf, nf), fill=(0, 0, 0))
        d.text((2 * gap + s, y + 14), "xatlas %.3f, %d charts" % (ux, nx), fill=(0, 0, 0))
        img.paste(pf, (gap, y + label - 4))
        img.paste(px, (2 * gap + s, y + label - 4))
        y += s + label + gap
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    img.quantize(colors=128, method=Image.Quantize.MEDIANCUT).save(a.out, optimize=True)
    print("wrote %s (%d bytes)" % (a.out, os.path.getsize(a.out)), file=sys.stderr)
    for f in os.listdir(tmp):
        p = os.path.join(tmp, f)
        if os.path.isfile(p):
            os.remove(p)


if __name__ == "__main__":
    main()
