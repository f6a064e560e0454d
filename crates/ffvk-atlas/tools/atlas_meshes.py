#!/usr/bin/env python3
"""The wide evaluation set of ffvk-atlas (docs/ATLAS.md): every real triangle
surface of assimp-testmodels that the CLI reads, plus procedural families
swept over their parameters.  Everything is deterministic (fixed seeds), so
the set is fixed by this file.

    python3 crates/ffvk-atlas/tools/atlas_meshes.py OUT_DIR [--list]

writes OUT_DIR/<name>.obj for each procedural mesh and prints
`name<TAB>path` for every mesh of the set (real ones point into
/usr/share/assimp/models).  `meshes(out_dir)` is the same as a function.
"""
import math, os, random, sys

ASSIMP = "/usr/share/assimp/models"
# The real triangle surfaces of assimp-testmodels (OBJ/STL/PLY/OFF) that the
# CLI accepts; the point/line sets, empty and malformed files are left out
# (see docs/ATLAS.md).
ASSIMP_EXT = (".obj", ".stl", ".ply", ".off")
ASSIMP_SKIP = {"number_formats.obj", "issue623.ply", "pond.0.ply", "invalid.off", "point_cloud.obj",
               "testline.obj", "testpoints.obj", "points.ply"}


def weld(tris, q=1e-9):
    """Triangle soup (list of 3-tuples of points) -> (verts, faces), welding
    points that agree after rounding to q; drops triangles that collapse."""
    idx, verts, faces = {}, [], []
    for t in tris:
        f = []
        for p in t:
            k = tuple(round(c / q) for c in p)
            if k not in idx:
                idx[k] = len(verts)
                verts.append(tuple(float(c) for c in p))
            f.append(idx[k])
        if len(set(f)) == 3:
            faces.append(tuple(f))
    return verts, faces


def grid(fn, n, m, wrap_u=False, wrap_v=False):
    """Parametric surface fn(i/n, j/m) on an n x m cell grid (indices wrap
    when asked, so closed surfaces need no welding)."""
    nu, nv = (n if wrap_u else n + 1), (m if wrap_v else m + 1)
    verts = [fn(i / n, j / m) for i in range(nu) for j in range(nv)]
    faces = []
    for i in range(n):
        for j in range(m):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            faces += [(a, b, c), (a, c, d)]
    return verts, faces


def torus(R, r, n, m, bump=0.0):
    def f(u, v):
        a, b = 2 * math.pi * u, 2 * math.pi * v
        rr = r * (1 + bump * math.sin(7 * a) * math.sin(5 * b))
        return ((R + rr * math.cos(b)) * math.cos(a), (R + rr * math.cos(b)) * math.sin(a), rr * math.sin(b))
    return grid(f, n, m, True, True)


def revolve(profile, n):
    """Surface of revolution of a polyline of (radius, z) points; points
    with radius 0 are poles (fans)."""
    tris = []
    ring = lambda p, i: (p[0] * math.cos(2 * math.pi * i / n), p[0] * math.sin(2 * math.pi * i / n), p[1])
    for k in range(len(profile) - 1):
        p, q = profile[k], profile[k + 1]
        for i in range(n):
            a, b = ring(p, i), ring(p, i + 1)
            c, d = ring(q, i + 1), ring(q, i)
            if p[0] > 0:
                tris.append((a, b, c))
            if q[0] > 0:
                tris.append((a, c, d))
    return weld(tris)


def uv_sphere(n, m, hemi=False):
    rows = m // 2 if hemi else m
    prof = [(math.sin(math.pi * j / m), math.cos(math.pi * j / m)) for j in range(rows + 1)]
    prof[0] = (0.0, 1.0)
    if not hemi:
        prof[-1] = (0.0, -1.0)
    return revolve(prof, n)


def cylinder(n, h, caps, rings=None):
    rings = rings or max(1, round(h * n / (2 * math.pi)))
    side = [(1.0, h * (1 - k / rings)) for k in range(rings + 1)]
    prof = ([(0.0, h)] if caps else []) + side + ([(0.0, 0.0)] if caps else [])
    return revolve(prof, n)


def capsule(n, h, m=8):
    top = [(math.sin(math.pi / 2 * j / m), h + math.cos(math.pi / 2 * j / m)) for j in range(m + 1)]
    top[0] = (0.0, h + 1.0)
    rings = max(1, round(h * n / (2 * math.pi)))
    side = [(1.0, h * (1 - k / rings)) for k in range(1, rings)]
    bot = [(math.cos(math.pi / 2 * j / m), -math.sin(math.pi / 2 * j / m)) for j in range(m + 1)]
    bot[-1] = (0.0, -1.0)
    return revolve(top + side + bot, n)


def cone(n, h, base, rings=4):
    prof = [(0.0, h)] + [(k / rings, h * (1 - k / rings)) for k in range(1, rings + 1)]
    if base:
        prof.append((0.0, 0.0))
    return revolve(prof, n)


def annulus(n, r0=0.5, r1=1.0, rings=4):
    return revolve([(r0 + (r1 - r0) * k / rings, 0.0) for k in range(rings + 1)], n)


def icosphere(sub):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
         (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(sub):
        cache, nf = {}, []

        def mid(a, b):
            k = (min(a, b), max(a, b))
            if k not in cache:
                p = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                l = math.sqrt(sum(x * x for x in p))
                v.append(tuple(x / l for x in p))
                cache[k] = len(v) - 1
            return cache[k]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return v, f


def box_faces(ts, mapf):
    """The six faces of the cube [-1,1]^3 on the grid coordinates ts, each
    point sent through mapf, as an outward-wound triangle soup."""
    tris = []
    for axis in range(3):
        for sgn in (-1.0, 1.0):
            u_ax, v_ax = (axis + 1) % 3, (axis + 2) % 3
            if sgn < 0:
                u_ax, v_ax = v_ax, u_ax

            def P(i, j):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u_ax], p[v_ax] = sgn, ts[i], ts[j]
                return mapf(p)
            for i in range(len(ts) - 1):
                for j in range(len(ts) - 1):
                    a, b, c, d = P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)
                    tris += [(a, b, c), (a, c, d)]
    return tris


def bevel_box(bevel, steps, cells=4, size=(1.0, 1.0, 1.0)):
    """Box with edges bevelled by `bevel` (steps=1: chamfer, more: rounded);
    bevel 0 is a plain box subdivided into cells x cells per face."""
    inner = [-1 + bevel + (2 - 2 * bevel) * k / cells for k in range(cells + 1)]
    ts = ([-1 + bevel * k / steps for k in range(steps)] if bevel > 0 else []) + inner + \
         ([1 - bevel + bevel * k / steps for k in range(1, steps + 1)] if bevel > 0 else [])
    if bevel == 0:
        ts = [-1 + 2 * k / cells for k in range(cells + 1)]

    def mapf(p):
        q = [max(-1 + bevel, min(1 - bevel, c)) for c in p]
        d = [a - b for a, b in zip(p, q)]
        l = math.sqrt(sum(x * x for x in d))
        if l > 0 and steps > 1:
            q = [a + bevel * x / l for a, x in zip(q, d)]
        elif l > 0:  # chamfer: keep the flat cut through the grid points
            q = [a + x for a, x in zip(q, d)]
        return tuple(c * s for c, s in zip(q, size))
    return weld(box_faces(ts, mapf))


def prism(poly_cells, h, k=2, hk=1):
    """Extrudes a polygon made of unit grid cells (list of (x, y)) by h;
    each cell is k x k quads, walls hk quads tall."""
    cells = set(poly_cells)
    tris = []
    for (x, y) in cells:
        for i in range(k):
            for j in range(k):
                x0, y0, x1, y1 = x + i / k, y + j / k, x + (i + 1) / k, y + (j + 1) / k
                for z, up in ((h, True), (0.0, False)):
                    a, b, c, d = (x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)
                    tris += [(a, b, c), (a, c, d)] if up else [(a, c, b), (a, d, c)]
        # Walls on cell sides with no neighbour (outward winding).
        for (dx, dy) in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            if (x + dx, y + dy) in cells:
                continue
            if dx == 1:
                e0, e1 = (x + 1, y), (x + 1, y + 1)
            elif dx == -1:
                e0, e1 = (x, y + 1), (x, y)
            elif dy == 1:
                e0, e1 = (x + 1, y + 1), (x, y + 1)
            else:
                e0, e1 = (x, y), (x + 1, y)
            for i in range(k):
                s0, s1 = i / k, (i + 1) / k
                p0 = (e0[0] + (e1[0] - e0[0]) * s0, e0[1] + (e1[1] - e0[1]) * s0)
                p1 = (e0[0] + (e1[0] - e0[0]) * s1, e0[1] + (e1[1] - e0[1]) * s1)
                for j in range(hk):
                    z0, z1 = h * j / hk, h * (j + 1) / hk
                    a, b, c, d = (*p0, z0), (*p1, z0), (*p1, z1), (*p0, z1)
                    tris += [(a, b, c), (a, c, d)]
    return weld(tris)


def mobius(n=96, m=8, w=0.3):
    tris = []

    def P(u, v):
        a = 2 * math.pi * u
        s = w * (2 * v - 1)
        return ((1 + s * math.cos(a / 2)) * math.cos(a), (1 + s * math.cos(a / 2)) * math.sin(a), s * math.sin(a / 2))
    for i in range(n):
        for j in range(m):
            a, b = P(i / n, j / m), P((i + 1) / n, j / m)
            c, d = P((i + 1) / n, (j + 1) / m), P(i / n, (j + 1) / m)
            tris += [(a, b, c), (a, c, d)]
    return weld(tris, 1e-7)


def trefoil(n=240, m=16, r=0.35):
    def c(t):
        return (math.sin(t) + 2 * math.sin(2 * t), math.cos(t) - 2 * math.cos(2 * t), -math.sin(3 * t))

    def d(t, e=1e-4):
        a, b = c(t - e), c(t + e)
        return [(y - x) / (2 * e) for x, y in zip(a, b)]
    norm = lambda v: [x / math.sqrt(sum(y * y for y in v)) for x in v]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def f(u, v):
        t = 2 * math.pi * u
        T = norm(d(t))
        B = norm(cross(T, [0.0, 0.0, 1.0]))  # the knot never runs vertical
        N = cross(B, T)
        b = 2 * math.pi * v
        p = c(t)
        return tuple(p[k] + r * (math.cos(b) * N[k] + math.sin(b) * B[k]) for k in range(3))
    return grid(f, n, m, True, True)


def terrain(n, seed):
    rnd = random.Random(seed)
    waves = [(rnd.uniform(1, 6), rnd.uniform(1, 6), rnd.uniform(0, 6.3), rnd.uniform(0.02, 0.12)) for _ in range(8)]
    f = lambda u, v: (u * 4, v * 4, sum(a * math.sin(kx * u * 4 + ky * v * 4 + ph) for kx, ky, ph, a in waves))
    return grid(f, n, n)


def parts(count, seed):
    """count disconnected small boxes and tetrahedra, randomly placed,
    sized and rotated."""
    rnd = random.Random(seed)
    tris = []
    for k in range(count):
        c = [rnd.uniform(0, 20) for _ in range(3)]
        s = rnd.uniform(0.05, 0.3)
        a, b = rnd.uniform(0, 6.3), rnd.uniform(0, 6.3)
        ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)

        def X(p):
            x, y, z = p[0] * s, p[1] * s * (1 + (k % 3)), p[2] * s
            x, y = ca * x - sa * y, sa * x + ca * y
            y, z = cb * y - sb * z, sb * y + cb * z
            return (x + c[0], y + c[1], z + c[2])
        if k % 2:
            tris += box_faces([-1.0, 1.0], X)
        else:
            v = [X(p) for p in ((1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1))]
            tris += [(v[0], v[1], v[2]), (v[0], v[3], v[1]), (v[0], v[2], v[3]), (v[1], v[3], v[2])]
    return weld(tris)


L_CELLS = [(0, 0), (1, 0), (2, 0), (3, 0), (0, 1), (0, 2), (0, 3)]


def procedural():
    """(name, builder) for every procedural mesh of the set."""
    out = []
    for R, r in ((1.0, 0.35), (1.0, 0.5), (1.0, 0.2), (1.0, 0.1), (1.0, 0.05), (1.0, 0.8)):
        out.append(("torus_R%g_r%g_64x32" % (R, r), lambda R=R, r=r: torus(R, r, 64, 32)))
    out.append(("torus_r0.35_24x12", lambda: torus(1.0, 0.35, 24, 12)))
    out.append(("torus_r0.35_128x64", lambda: torus(1.0, 0.35, 128, 64)))
    out.append(("torus_thin_r0.1_200x8", lambda: torus(1.0, 0.1, 200, 8)))
    out.append(("torus_r0.3_12x6", lambda: torus(1.0, 0.3, 12, 6)))
    for n, m in ((16, 8), (48, 24), (96, 48)):
        out.append(("uv_sphere_%dx%d" % (n, m), lambda n=n, m=m: uv_sphere(n, m)))
    out.append(("hemisphere_48x24", lambda: uv_sphere(48, 24, True)))
    for s in (1, 2, 3, 4):
        out.append(("icosphere_%d" % s, lambda s=s: icosphere(s)))
    for n, h in ((16, 2.0), (64, 2.0), (32, 8.0)):
        for caps in (True, False):
            out.append(("cylinder_n%d_h%g_%s" % (n, h, "caps" if caps else "open"),
                        lambda n=n, h=h, caps=caps: cylinder(n, h, caps)))
    out.append(("capsule_n32_h2", lambda: capsule(32, 2.0)))
    out.append(("capsule_n16_h6", lambda: capsule(16, 6.0, 4)))
    out.append(("cone_n32_base", lambda: cone(32, 2.0, True)))
    out.append(("cone_n64_open", lambda: cone(64, 1.0, False, 8)))
    out.append(("annulus_n64", lambda: annulus(64)))
    out.append(("box_4x4", lambda: bevel_box(0.0, 1)))
    out.append(("box_chamfer_0.2", lambda: bevel_box(0.2, 1)))
    out.append(("box_round_0.3", lambda: bevel_box(0.3, 4)))
    out.append(("box_long_round_0.1", lambda: bevel_box(0.1, 3, 4, (3.0, 0.5, 0.5))))
    out.append(("L_prism_h0.5", lambda: prism(L_CELLS, 0.5, 2, 1)))
    out.append(("L_prism_h2", lambda: prism(L_CELLS, 2.0, 2, 4)))
    out.append(("plus_prism_h0.3", lambda: prism([(1, 0), (0, 1), (1, 1), (2, 1), (1, 2)], 0.3, 2, 1)))
    out.append(("mobius_96x8", lambda: mobius()))
    out.append(("trefoil_240x16", lambda: trefoil()))
    out.append(("terrain_64", lambda: terrain(64, 1)))
    out.append(("terrain_128", lambda: terrain(128, 2)))
    out.append(("parts_1000", lambda: parts(1000, 3)))
    out.append(("bumpy_torus_200k", lambda: torus(1.0, 0.4, 500, 200, 0.08)))
    return out


def assimp():
    found = []
    for root, _, files in os.walk(ASSIMP):
        if "invalid" in root.split(os.sep):
            continue
        for fn in sorted(files):
            if fn.lower().endswith(ASSIMP_EXT) and fn not in ASSIMP_SKIP:
                found.append(os.path.join(root, fn))
    return sorted(found)


def write_obj(path, verts, faces):
    with open(path, "w") as f:
        f.writelines("v %r %r %r\n" % tuple(v) for v in verts)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)


def meshes(out_dir, only=None):
    """[(name, path)] of the whole set, writing the procedural OBJs (once)."""
    os.makedirs(out_dir, exist_ok=True)
    res = []
    for p in assimp():
        name = os.path.relpath(p, ASSIMP).replace(os.sep, "_")
        if not only or any(o in name for o in only):
            res.append((name, p))
    for name, build in procedural():
        if only and not any(o in name for o in only):
            continue
        path = os.path.join(out_dir, name + ".obj")
        if not os.path.exists(path):
            write_obj(path, *build())
        res.append((name, path))
    return res


if __name__ == "__main__":
    for name, path in meshes(sys.argv[1] if len(sys.argv) > 1 else "/tmp/ffvk-atlas-meshes"):
        print("%s\t%s" % (name, path))
