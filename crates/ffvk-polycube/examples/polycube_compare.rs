//! The polycube and single-cube-map rows of docs/POLYCUBE.md's comparison: for a sphere, a
//! torus and a bent (non-star-shaped) banana, the true map of each representation (every
//! triangle subdivided 4×, corners sent through the projection) scored as Sander's
//! L2 / L∞ stretch (normalized: a uniform scale scores 1), mean angle error and flips, plus
//! the texel use (sampled ÷ allocated) of the polycube and of the cube map. Writes the
//! meshes as OBJ to the directory given (for the atlas rows: `ffvk-atlas IN OUT --report`);
//! further closed meshes can follow as OBJ files (e.g. the Collada duck, converted).
//!
//! `cargo run --release -p ffvk-polycube --example polycube_compare -- /tmp/pc [MESH.obj…]`
//!
//! `PC_STRETCH=K` / `PC_STRETCH_AFTER=K`: sweeps of `stretch::relax_stretch` before / after
//! splitting (docs/POLYCUBE.md's rows: 10 and 10, as the CLI; unset: Laplacian only).
//! `PC_LAYOUTS=S:G,…`: texel use of other tile sizes and gutters, with their bounds.

use ffvk_polycube::shapes::{sphere, torus, TriMesh};
use ffvk_polycube::{build, relax, split_out_of_band, BuildOptions, LayoutOptions, TileLayout};
use glam::Vec3;

/// A capsule-like ellipsoid bent by 195° around the z axis: not star-shaped.
fn banana() -> TriMesh {
    let mut m = sphere(1.0, 32, 64);
    let (k, rb) = (1.7f32, 0.7f32);
    for p in &mut m.positions {
        let (x, y, z) = (p.x, 0.28 * p.y, 0.28 * p.z);
        *p = Vec3::new((rb + y) * (k * x).sin(), (rb + y) * (k * x).cos(), z);
    }
    m
}

#[derive(Default)]
struct Stretch {
    sum_sq: f64,
    max: f64,
    area3: f64,
    area_map: f64,
    angle: f64,
    angles: usize,
    flips: usize,
    triangles: usize,
}

impl Stretch {
    /// Adds the map of mesh triangle `p` to mapped triangle `q` (both 3D; the mapped one
    /// lies on the polycube / cube surface), oriented by the surface normal `n_map`.
    fn add(&mut self, p: [Vec3; 3], q: [Vec3; 3], n_map: Vec3) {
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let a3 = 0.5 * e1.cross(e2).length() as f64;
        let cq = (q[1] - q[0]).cross(q[2] - q[0]);
        let am = 0.5 * cq.length() as f64;
        self.triangles += 1;
        if a3 < 1e-12 {
            return;
        }
        if cq.dot(n_map) < 0.0 {
            self.flips += 1;
        }
        // Local frame of the mesh triangle; J maps it to 3D on the mapped triangle.
        let x = e1.normalize();
        let y = e1.cross(e2).cross(x).normalize();
        let (u1, u2, v2) = (e1.dot(x), e2.dot(x), e2.dot(y));
        // Columns: d q / d u, d q / d v.
        let du = (q[1] - q[0]) / u1;
        let dv = ((q[2] - q[0]) - du * u2) / v2;
        let (a, b, c) = (du.dot(du) as f64, du.dot(dv) as f64, dv.dot(dv) as f64);
        let root = ((a - c).powi(2) + 4.0 * b * b).sqrt();
        let (s1, s2) = (((a + c + root) / 2.0).sqrt(), ((a + c - root) / 2.0).max(0.0).sqrt());
        self.sum_sq += a3 * (s1 * s1 + s2 * s2) / 2.0;
        self.max = self.max.max(s1);
        self.area3 += a3;
        self.area_map += am;
        for i in 0..3 {
            let ang = |t: [Vec3; 3]| {
                let (d1, d2) = (t[(i + 1) % 3] - t[i], t[(i + 2) % 3] - t[i]);
                d1.angle_between(d2) as f64
            };
            if am > 1e-12 {
                self.angle += (ang(p) - ang(q)).abs();
                self.angles += 1;
            }
        }
    }

    /// (L2, L∞, mean angle error in degrees, flips).
    fn finish(&self) -> (f64, f64, f64, usize) {
        let scale = (self.area_map / self.area3).sqrt();
        let l2 = (self.sum_sq / self.area3).sqrt() / scale;
        (l2, self.max / scale, (self.angle / self.angles.max(1) as f64).to_degrees(), self.flips)
    }
}

/// Splits each triangle into 4 (the true map is evaluated at the sub-triangles' corners).
fn subdivide<T: Copy + std::ops::Add<Output = T> + std::ops::Mul<f32, Output = T>>(t: [T; 3]) -> [[T; 3]; 4] {
    let m = |a: T, b: T| (a + b) * 0.5;
    let (ab, bc, ca) = (m(t[0], t[1]), m(t[1], t[2]), m(t[2], t[0]));
    [[t[0], ab, ca], [ab, t[1], bc], [ca, bc, t[2]], [ab, bc, ca]]
}

/// Central projection from `c` onto the axis-aligned cube of half size 1: point and the
/// outward normal of its face.
fn cube_project(p: Vec3, c: Vec3) -> (Vec3, Vec3) {
    let d = p - c;
    let a = d.abs();
    let m = a.max_element().max(1e-12);
    let n = if a.x >= a.y && a.x >= a.z {
        Vec3::X * d.x.signum()
    } else if a.y >= a.z {
        Vec3::Y * d.y.signum()
    } else {
        Vec3::Z * d.z.signum()
    };
    (d / m, n)
}

fn run(name: &str, m: &TriMesh, dir: &std::path::Path, (stretch, after): (usize, usize)) {
    let mut obj = String::new();
    for p in &m.positions {
        obj.push_str(&format!("v {} {} {}\n", p.x, p.y, p.z));
    }
    for t in &m.triangles {
        obj.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
    }
    std::fs::write(dir.join(format!("{name}.obj")), obj).expect("write obj");
    let mut fit = build(&m.positions, &m.triangles, &BuildOptions { cells: 8 }).expect("polycube");
    let t0 = std::time::Instant::now();
    relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 5, 0.5).expect("relax");
    if stretch > 0 {
        let r = ffvk_polycube::stretch::relax_stretch(
            &fit.polycube,
            &m.positions,
            &m.triangles,
            &mut fit.texcoords,
            stretch,
        )
        .expect("stretch");
        println!(
            "{name}: stretch relaxation ({stretch} sweeps, {} moves): L2 {:.4} -> {:.4}, flips {} -> {}, out of band {} -> {}",
            r.moves, r.l2_before, r.l2_after, r.flips_before, r.flips_after, r.outside_before, r.outside_after
        );
    }
    println!("{name}: relaxation {:.0} ms", t0.elapsed().as_secs_f64() * 1e3);
    let (mut fm, split) = split_out_of_band(&fit, &m.positions, &m.triangles, 6).expect("split");
    if after > 0 {
        let r = ffvk_polycube::stretch::relax_stretch(
            &fit.polycube,
            &fm.positions,
            &fm.triangles,
            &mut fm.texcoords,
            after,
        )
        .expect("stretch");
        println!(
            "{name}: after splitting ({after} sweeps, {} moves): L2 {:.4} -> {:.4}, flips {} -> {}, out of band {} -> {}",
            r.moves, r.l2_before, r.l2_after, r.flips_before, r.flips_after, r.outside_before, r.outside_after
        );
    }
    let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: 16, gutter: 2 }).expect("layout");
    let pc = &fit.polycube;
    let mut poly = Stretch::default();
    let mut misses = 0;
    for t in &fm.triangles {
        let p = t.map(|v| fm.positions[v as usize]);
        let tc = t.map(|v| fm.texcoords[v as usize]);
        for (sp, stc) in subdivide(p).into_iter().zip(subdivide(tc)) {
            let hits = stc.map(|c| pc.project(c));
            let Some(q) = hits.iter().map(|h| h.map(|h| h.surface)).collect::<Option<Vec<_>>>() else {
                misses += 1;
                continue;
            };
            let q = [q[0], q[1], q[2]];
            // Orientation reference: the mesh normal (the polycube surface follows it).
            let n = (sp[1] - sp[0]).cross(sp[2] - sp[0]);
            poly.add(sp, q, n);
        }
    }
    let c = m.positions.iter().copied().sum::<Vec3>() / m.positions.len() as f32;
    let mut cube = Stretch::default();
    for t in &m.triangles {
        let p = t.map(|v| m.positions[v as usize]);
        for sp in subdivide(p) {
            let proj = sp.map(|v| cube_project(v, c));
            let q = proj.map(|(q, _)| q);
            // A fold: the projected triangle faces against the cube face it lands on.
            cube.add(sp, q, proj[0].1);
        }
    }
    let (pl2, plinf, pang, pflip) = poly.finish();
    let (cl2, clinf, cang, cflip) = cube.finish();
    println!(
        "{name}: {} tris in, polycube {} cubes, {} tris out (+{} vertices, {} out of band, {misses} sub-triangles off the surface)",
        m.triangles.len(),
        pc.len(),
        fm.triangles.len(),
        split.added_vertices,
        split.outside_after
    );
    println!(
        "  polycube: L2 {pl2:.3}  Linf {plinf:.2}  angle {pang:.2} deg  flips {pflip}/{}  texel use {:.3}  atlas {}x{}",
        poly.triangles,
        layout.texel_use(pc),
        layout.size.x,
        layout.size.y
    );
    // PC_LAYOUTS="S:G,…": texel use of other tile sizes and gutters, beside two bounds —
    // every tile full (S² / (S + 2G)²) and every unused quadrant packed by another patch's
    // quadrants (used quadrants × (S/2)² over whole tiles that hold them).
    if let Ok(list) = std::env::var("PC_LAYOUTS") {
        let quarters: usize =
            layout.patches.iter().map(|p| ffvk_polycube::project::quarter_maps(p.config.class).len()).sum();
        let tiles: u32 = layout.patches.iter().map(|p| p.config.class.patch_tiles()).sum();
        println!(
            "  quadrants: {quarters} used of {} allocated ({:.3})",
            4 * tiles,
            quarters as f64 / (4 * tiles) as f64
        );
        for sg in list.split(',') {
            let Some((s, g)) =
                sg.split_once(':').and_then(|(s, g)| Some((s.parse::<u32>().ok()?, g.parse::<u32>().ok()?)))
            else {
                continue;
            };
            let l = TileLayout::new(pc, LayoutOptions { tile: s, gutter: g }).expect("layout");
            let full = (s * s) as f64 / ((s + 2 * g) * (s + 2 * g)) as f64;
            let packed = quarters as f64 * (s * s / 4) as f64
                / (quarters.div_ceil(4) as f64 * ((s + 2 * g) * (s + 2 * g)) as f64);
            println!(
                "  S {s} G {g}: texel use {:.3}  atlas {}x{}  bound full tiles {full:.3}  bound quadrants packed {packed:.3}  gutter protects level {:?}",
                l.texel_use(pc),
                l.size.x,
                l.size.y,
                l.gutter_protects_up_to_level()
            );
        }
    }
    // Texel use of the cube map: texels whose direction from the centroid meets the mesh
    // (64² faces; the rest is never sampled).
    let used = ffvk_polycube::central::bake_cube(&m.positions, &m.triangles, c, 64, |_, _| [1.0; 4], [0.0; 4]);
    println!(
        "  cube map: L2 {cl2:.3}  Linf {clinf:.2}  angle {cang:.2} deg  folds {cflip}/{}  texel use {:.3}",
        cube.triangles,
        used.texel_use()
    );
}

/// A closed mesh from an OBJ file (`v` and `f` lines; polygons fanned), for the real meshes
/// of the comparison (the Collada duck converted to OBJ).
fn read_obj(path: &std::path::Path) -> TriMesh {
    let text = std::fs::read_to_string(path).expect("read mesh");
    let mut m = TriMesh::default();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("v") => {
                let c: Vec<f32> = w.take(3).map(|x| x.parse().expect("vertex coordinate")).collect();
                m.positions.push(Vec3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let f: Vec<u32> = w
                    .map(|x| x.split('/').next().and_then(|i| i.parse::<u32>().ok()).expect("face index") - 1)
                    .collect();
                for k in 1..f.len().saturating_sub(1) {
                    m.triangles.push([f[0], f[k], f[k + 1]]);
                }
            }
            _ => {}
        }
    }
    m
}

fn main() {
    // PC_STRETCH=K: sweeps of stretch-aware relaxation after the Laplacian one (default
    // 0 = the Laplacian relaxation alone, for the before/after rows).
    // PC_STRETCH_AFTER=K: sweeps of it again on the split mesh.
    let sweeps = |v: &str| std::env::var(v).ok().and_then(|s| s.parse().ok()).unwrap_or(0);
    let stretch = (sweeps("PC_STRETCH"), sweeps("PC_STRETCH_AFTER"));
    let dir = std::path::PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "/tmp/polycube_compare".into()));
    std::fs::create_dir_all(&dir).expect("output dir");
    run("sphere", &sphere(1.0, 32, 64), &dir, stretch);
    run("torus", &torus(1.0, 0.4, 64, 32), &dir, stretch);
    run("banana", &banana(), &dir, stretch);
    // Further closed meshes from OBJ files (about 2 units across, as the signal expects).
    for path in std::env::args().skip(2) {
        let path = std::path::PathBuf::from(path);
        let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        run(&name, &read_obj(&path), &dir, stretch);
    }
}
