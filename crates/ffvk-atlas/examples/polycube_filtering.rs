//! The filtering rows of docs/POLYCUBE.md: the same 3D procedural signal on the same closed
//! mesh through (a) an ffvk-atlas texture atlas, (b) the polycube as the 2004 program samples
//! it (no gutter, implicit derivatives of the 2D address) and (c) the polycube with gutters
//! and analytic gradients — each rendered through ffvk at 4 distances (the object filling
//! the view, then 2, 4 and 8 times farther) with LINEAR_MIPMAP_LINEAR, against a 16×
//! (4×4 per pixel) supersampled CPU evaluation of the signal.
//!
//! `cargo run -p ffvk-atlas --example polycube_filtering -- [sphere|torus|banana|MESH.obj ...]`
//! (default: the sphere, torus and bent banana of the comparison table; files: OBJ, PLY,
//! OFF, STL, closed). `PCF_SAVE=DIR` also writes each render and its error (×8, band
//! pixels tinted blue) as PNG; `PCF_GUTTER=G` changes the gutter of (c) (default 2);
//! `PCF_STRETCH=K` the sweeps of stretch-aware relaxation (default 10, as the CLI).
//!
//! Reference per representation: the function its texture stores, evaluated per sample —
//! for the atlas the signal at the mesh point, for the polycube the signal at the polycube
//! surface point the sample's 3D coordinate projects to (`Polycube::project`; the bake
//! evaluates the signal there) — so the error measures filtering, not the bake. Error per
//! pixel: mean |render − reference| over R, G, B in 8-bit units, over pixels whose 16
//! samples all hit the mesh and do not straddle an occlusion edge. Band: pixels within 2
//! pixels (Chebyshev) of a border of the representation's own charts (atlas: chart ids;
//! polycube: the tile a sample's look-up lands in — cell and, for 2-tile patches, tile);
//! interior: the rest. Seam visibility = band error ÷ interior error.

use ffvk::{gl, Gl};
use ffvk_atlas::io::RawMesh;
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::shapes::{sphere, torus, TriMesh};
use ffvk_polycube::{build, relax, split_out_of_band, stretch, BuildOptions, LayoutOptions, Polycube, TileLayout};
use glam::{Mat4, UVec2, Vec2, Vec3};
use std::process::ExitCode;

/// View edge in pixels (square): at the farthest distance a cell of the 8-cell polycubes
/// still spans ≈ 12 pixels, so the 2-pixel bands leave an interior.
const W: usize = 800;
/// Samples per pixel along each axis of the reference.
const SS: usize = 4;
/// Background of texels no chart covers: the signal's mean, so bleeding costs least.
const GREY: [f32; 4] = [0.5, 0.5, 0.5, 1.0];
const TILE: u32 = 16;
/// Gutter of (c), the CLI's default; `PCF_GUTTER=G` overrides it.
const GUTTER: u32 = 2;
const CELLS: u32 = 8;
const FOVY: f32 = 40.0;

/// The CLI's signal (`ffvk-atlas polycube`): smooth stripes in three directions.
fn signal(p: Vec3) -> [f32; 4] {
    let w = |d: Vec3| 0.5 + 0.5 * (d.dot(p) * std::f32::consts::TAU).sin();
    [w(Vec3::new(2.0, 0.5, 0.0)), w(Vec3::new(0.0, 2.0, 0.7)), w(Vec3::new(0.6, 0.0, 2.0)), 1.0]
}

/// The comparison's non-star-shaped mesh (examples/polycube_compare.rs in ffvk-polycube).
fn banana() -> TriMesh {
    let mut m = sphere(1.0, 32, 64);
    for p in &mut m.positions {
        let (x, y, z) = (p.x, 0.28 * p.y, 0.28 * p.z);
        *p = Vec3::new((0.7 + y) * (1.7 * x).sin(), (0.7 + y) * (1.7 * x).cos(), z);
    }
    m
}

fn read(path: &str) -> Result<TriMesh, String> {
    let raw = ffvk_atlas::io::read_mesh(path.as_ref()).map_err(|e| e.to_string())?;
    let mesh = ffvk_atlas::mesh::Mesh::new(&raw).map_err(|e| e.to_string())?;
    Ok(TriMesh {
        positions: mesh.positions.iter().map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)).collect(),
        triangles: mesh.triangles.iter().map(|t| t.map(|v| mesh.weld[v as usize])).collect(),
    })
}

type Levels = Vec<(UVec2, Vec<[f32; 4]>)>;

/// A representation ready to draw: un-indexed corners, their texture coordinates and what
/// the CPU needs for the reference and the band.
struct Rep {
    name: &'static str,
    positions: Vec<Vec3>,
    /// Per corner, 2 (atlas) or 3 (polycube) components.
    coords: Vec<Vec3>,
    comps: i32,
    levels: Levels,
    index: Option<(TileLayout, bool)>,
}

/// Box-filtered mip chain (GL level sizes: halved, rounded down, at least 1).
fn box_chain(size: UVec2, level0: Vec<[f32; 4]>) -> Levels {
    let mut levels = vec![(size, level0)];
    while let Some((s, img)) = levels.last().filter(|(s, _)| s.x > 1 || s.y > 1) {
        let n = (*s / 2).max(UVec2::ONE);
        let mut out = Vec::with_capacity((n.x * n.y) as usize);
        for y in 0..n.y {
            for x in 0..n.x {
                let mut acc = [0.0f32; 4];
                for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                    let (sx, sy) = ((2 * x + dx).min(s.x - 1), (2 * y + dy).min(s.y - 1));
                    for (a, v) in acc.iter_mut().zip(img[(sy * s.x + sx) as usize]) {
                        *a += 0.25 * v;
                    }
                }
                out.push(acc);
            }
        }
        levels.push((n, out));
    }
    levels
}

/// (a): ffvk-atlas charts (padding 2), the signal baked at texel centres, the gutter
/// dilated from the nearest chart texel, box-filtered mips. Also returns chart per triangle.
fn atlas(m: &TriMesh, res: u32) -> Result<(Rep, Vec<u32>), String> {
    let raw = RawMesh {
        positions: m.positions.iter().map(|p| p.to_array().map(f64::from)).collect(),
        triangles: m.triangles.clone(),
        uvs: Vec::new(),
        uv_triangles: vec![None; m.triangles.len()],
    };
    let am = ffvk_atlas::mesh::Mesh::new(&raw).map_err(|e| e.to_string())?;
    let opt = ffvk_atlas::Options { resolution: res, padding: 2, ..Default::default() };
    let a = ffvk_atlas::generate(&am, &opt).map_err(|e| e.to_string())?;
    let n = res as usize;
    let mut value = vec![GREY; n * n];
    let mut label = vec![0u32; n * n];
    for ((t, uv), &chart) in m.triangles.iter().zip(&a.corner_uv).zip(&a.face_chart) {
        if chart == u32::MAX {
            continue;
        }
        let p = uv.map(|q| [q[0] * n as f64, q[1] * n as f64]);
        let e = |a: [f64; 2], b: [f64; 2], q: [f64; 2]| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        let area = e(p[0], p[1], p[2]);
        let corner = t.map(|v| m.positions[v as usize]);
        let mut put = |x: i64, y: i64, w: [f64; 3], only_empty: bool| {
            let i = y as usize * n + x as usize;
            if only_empty && label[i] != 0 {
                return;
            }
            let pos = corner[0] * w[0] as f32 + corner[1] * w[1] as f32 + corner[2] * w[2] as f32;
            value[i] = signal(pos);
            label[i] = i as u32 + 1;
        };
        // Slivers whose footprint holds no texel centre still cover their texels.
        ffvk_atlas::raster::conservative_rows(p, n as i64, n as i64, |y, x0, x1| {
            for x in x0..=x1 {
                put(x, y, [1.0 / 3.0; 3], true);
            }
        });
        if area == 0.0 {
            continue;
        }
        ffvk_atlas::raster::centres(p, n as i64, n as i64, |x, y| {
            let q = [x as f64 + 0.5, y as f64 + 0.5];
            put(x, y, [e(p[1], p[2], q) / area, e(p[2], p[0], q) / area, e(p[0], p[1], q) / area], false);
        });
    }
    ffvk_atlas::raster::dilate(&mut label, n, n, 2);
    for i in 0..n * n {
        if label[i] != 0 && label[i] != i as u32 + 1 {
            value[i] = value[label[i] as usize - 1];
        }
    }
    let mut positions = Vec::new();
    let mut coords = Vec::new();
    for (t, uv) in m.triangles.iter().zip(&a.corner_uv) {
        for k in 0..3 {
            positions.push(m.positions[t[k] as usize]);
            coords.push(Vec3::new(uv[k][0] as f32, uv[k][1] as f32, 0.0));
        }
    }
    let levels = box_chain(UVec2::splat(res), value);
    Ok((Rep { name: "atlas", positions, coords, comps: 2, levels, index: None }, a.face_chart))
}

/// Perspective view of the bounding sphere from a fixed direction, `scale` times farther
/// than where it fills the view.
fn view(centre: Vec3, radius: f32, scale: f32) -> Mat4 {
    let d = radius / (0.5 * FOVY.to_radians()).sin() * scale;
    let eye = centre + Vec3::new(0.45, -0.75, 1.0).normalize() * d;
    let proj = Mat4::perspective_rh_gl(FOVY.to_radians(), 1.0, (d - 1.5 * radius).max(0.01), d + 1.5 * radius);
    proj * Mat4::look_at_rh(eye, centre, Vec3::Y)
}

/// Per reference sample: the triangle hit (u32::MAX: none) and its perspective-correct
/// barycentric coordinates.
struct Samples {
    tri: Vec<u32>,
    bary: Vec<Vec3>,
}

/// CPU rasterization of `positions` (un-indexed corners) at SS×SS samples per pixel, GL's
/// window mapping (y up), depth test LESS.
fn rasterize(positions: &[Vec3], mvp: Mat4) -> Samples {
    let n = W * SS;
    let mut tri = vec![u32::MAX; n * n];
    let mut bary = vec![Vec3::ZERO; n * n];
    let mut depth = vec![f32::INFINITY; n * n];
    for (t, c) in positions.chunks_exact(3).enumerate() {
        let clip = [c[0], c[1], c[2]].map(|p| mvp * p.extend(1.0));
        if clip.iter().any(|v| v.w <= 1e-6) {
            continue;
        }
        let win =
            clip.map(|v| Vec3::new((v.x / v.w + 1.0) * 0.5 * n as f32, (v.y / v.w + 1.0) * 0.5 * n as f32, v.z / v.w));
        let e = |a: Vec3, b: Vec3, q: Vec2| (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
        let area = e(win[0], win[1], win[2].truncate());
        if area.abs() < 1e-12 {
            continue;
        }
        let lo = win.iter().fold(Vec2::splat(f32::INFINITY), |m, v| m.min(v.truncate()));
        let hi = win.iter().fold(Vec2::splat(f32::NEG_INFINITY), |m, v| m.max(v.truncate()));
        let (x0, y0) = ((lo.x - 0.5).ceil().max(0.0) as usize, (lo.y - 0.5).ceil().max(0.0) as usize);
        let (x1, y1) = ((hi.x - 0.5).floor().min(n as f32 - 1.0), (hi.y - 0.5).floor().min(n as f32 - 1.0));
        if x1 < 0.0 || y1 < 0.0 {
            continue;
        }
        for y in y0..=y1 as usize {
            for x in x0..=x1 as usize {
                let q = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                let l = Vec3::new(e(win[1], win[2], q), e(win[2], win[0], q), e(win[0], win[1], q)) / area;
                if l.min_element() < 0.0 {
                    continue;
                }
                let z = l.x * win[0].z + l.y * win[1].z + l.z * win[2].z;
                let i = y * n + x;
                if z >= depth[i] {
                    continue;
                }
                depth[i] = z;
                tri[i] = t as u32;
                let pc = l / Vec3::new(clip[0].w, clip[1].w, clip[2].w);
                bary[i] = pc / (pc.x + pc.y + pc.z);
            }
        }
    }
    Samples { tri, bary }
}

/// Per pixel of the view: reference colour (None: not scored) and band membership.
struct Reference {
    colour: Vec<Option<[f32; 3]>>,
    band: Vec<bool>,
    /// Surface extent of the pixel (largest sample distance from the samples' mean, object
    /// units): the same for every representation of the mesh, it separates the filter
    /// footprint (distance, grazing angle) from the seams.
    footprint: Vec<f32>,
}

/// Evaluates `eval(triangle, barycentrics) -> (colour, border id, 3D point)` per sample
/// and reduces to pixels.
fn reference(s: &Samples, eval: impl Fn(usize, Vec3) -> Option<([f32; 3], u64, Vec3)>) -> Reference {
    let n = W * SS;
    let mut colour = vec![None; W * W];
    let mut id = vec![u64::MAX; W * W];
    let mut mixed = vec![false; W * W];
    let mut span = vec![0.0f32; W * W];
    for py in 0..W {
        for px in 0..W {
            let (mut acc, mut ids, mut pts) = ([0.0f32; 3], Vec::new(), Vec::new());
            for j in 0..SS {
                for i in 0..SS {
                    let k = (py * SS + j) * n + px * SS + i;
                    let t = s.tri[k];
                    let Some((c, b, p)) = (t != u32::MAX).then(|| eval(t as usize, s.bary[k])).flatten() else {
                        continue;
                    };
                    for (a, v) in acc.iter_mut().zip(c) {
                        *a += v;
                    }
                    ids.push(b);
                    pts.push(p);
                }
            }
            let at = py * W + px;
            if let Some(&first) = ids.first() {
                id[at] = ids[ids.len() / 2];
                mixed[at] = ids.iter().any(|&b| b != first);
            }
            if pts.len() == SS * SS {
                colour[at] = Some(acc.map(|a| a / (SS * SS) as f32));
                let mean = pts.iter().sum::<Vec3>() / pts.len() as f32;
                span[at] = pts.iter().map(|p| p.distance(mean)).fold(0.0, f32::max);
            }
        }
    }
    // Occlusion edges: a pixel whose samples spread far beyond the typical footprint.
    let mut spans: Vec<f32> = span.iter().copied().filter(|&v| v > 0.0).collect();
    spans.sort_by(f32::total_cmp);
    let median = spans.get(spans.len() / 2).copied().unwrap_or(0.0);
    for (c, &sp) in colour.iter_mut().zip(&span) {
        if sp > 6.0 * median {
            *c = None;
        }
    }
    // Chart borders between covered pixels (the silhouette is no chart border).
    let mut border = mixed;
    for y in 0..W {
        for x in 0..W {
            let a = id[y * W + x];
            for (dx, dy) in [(1, 0), (0, 1)] {
                let (xx, yy) = (x + dx, y + dy);
                if xx < W && yy < W && a != u64::MAX && id[yy * W + xx] != u64::MAX && id[yy * W + xx] != a {
                    border[y * W + x] = true;
                    border[yy * W + xx] = true;
                }
            }
        }
    }
    let mut band = vec![false; W * W];
    for y in 0..W {
        for x in 0..W {
            if border[y * W + x] {
                for yy in y.saturating_sub(2)..(y + 3).min(W) {
                    for xx in x.saturating_sub(2)..(x + 3).min(W) {
                        band[yy * W + xx] = true;
                    }
                }
            }
        }
    }
    Reference { colour, band, footprint: span }
}

/// Errors of one render (8-bit units).
struct Score {
    all: f64,
    band: f64,
    interior: f64,
    pixels: usize,
    band_pixels: usize,
    /// Band ÷ interior with the pixels matched by footprint: per footprint bucket (half an
    /// octave) with at least 20 interior pixels, band mean ÷ interior mean, averaged over
    /// the band pixels. Where cells are small on screen (grazing angles, far away), the
    /// band holds most pixels, and those have large footprints — errors any filter makes.
    matched: Option<f64>,
}

fn score(img: &ffvk::image::RgbaImage, r: &Reference) -> Score {
    let (mut all, mut band, mut inner) = ((0.0, 0usize), (0.0, 0usize), (0.0, 0usize));
    let mut buckets: std::collections::BTreeMap<i32, [(f64, usize); 2]> = Default::default();
    for y in 0..W {
        for x in 0..W {
            let i = y * W + x;
            let Some(c) = r.colour[i] else { continue };
            let p = img.get_pixel(x as u32, (W - 1 - y) as u32).0;
            let e = (0..3).map(|k| (f64::from(p[k]) - f64::from(c[k]) * 255.0).abs()).sum::<f64>() / 3.0;
            all = (all.0 + e, all.1 + 1);
            let part = if r.band[i] { &mut band } else { &mut inner };
            *part = (part.0 + e, part.1 + 1);
            let b = (2.0 * r.footprint[i].max(1e-9).log2()).floor() as i32;
            let slot = &mut buckets.entry(b).or_default()[usize::from(r.band[i])];
            *slot = (slot.0 + e, slot.1 + 1);
        }
    }
    let m = |(s, k): (f64, usize)| if k == 0 { 0.0 } else { s / k as f64 };
    let (mut wsum, mut n) = (0.0, 0usize);
    for [i, b] in buckets.values() {
        if i.1 >= 20 && b.1 > 0 && i.0 > 0.0 {
            wsum += b.1 as f64 * m(*b) / m(*i);
            n += b.1;
        }
    }
    Score {
        all: m(all),
        band: m(band),
        interior: m(inner),
        pixels: all.1,
        band_pixels: band.1,
        matched: (n * 2 > band.1).then(|| wsum / n as f64),
    }
}

/// Draws `rep` with view `mvp` through ffvk and reads the image back.
fn render(g: &mut dyn Gl, rep: &Rep, mvp: Mat4) -> Result<ffvk::image::RgbaImage, String> {
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, tex);
    for (l, (size, img)) in rep.levels.iter().enumerate() {
        let bytes: Vec<u8> = img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, l as i32, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&bytes));
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    if let Some((layout, implicit_lod)) = &rep.index {
        let ix = &layout.index;
        g.polycube_image(Some(&PolycubeIndex {
            origin: ix.origin.to_array(),
            dims: ix.dims.to_array(),
            texels: &ix.texels,
            tile: layout.options.tile,
            gutter: layout.options.gutter,
            implicit_lod: *implicit_lod,
        }));
    }
    g.viewport(0, 0, W as i32, W as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_matrix_f(&mvp.to_cols_array());
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    let vp: Vec<f32> = rep.positions.iter().flat_map(|p| p.to_array()).collect();
    let vt: Vec<f32> = rep.coords.iter().flat_map(|c| c.to_array()[..rep.comps as usize].to_vec()).collect();
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(3, 0, &vp);
    g.tex_coord_pointer(rep.comps, 0, &vt);
    g.draw_arrays(gl::TRIANGLES, 0, rep.positions.len() as i32);
    g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.disable_client_state(gl::VERTEX_ARRAY);
    g.disable(gl::TEXTURE_2D);
    let img = ffvk::snapshot(g, W as u32, W as u32).map_err(|e| e.to_string())?;
    g.delete_textures(&[tex]);
    match g.get_error() {
        gl::NO_ERROR => Ok(img),
        e => Err(format!("GL error {}", ffvk::error_name(e))),
    }
}

fn run(g: &mut dyn Gl, name: &str, m: &TriMesh) -> Result<(), String> {
    let e = |e: ffvk_polycube::PolycubeError| e.to_string();
    let mut fit = build(&m.positions, &m.triangles, &BuildOptions { cells: CELLS }).map_err(e)?;
    relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 5, 0.5).map_err(e)?;
    // The CLI's stretch-aware relaxation before and after splitting (`PCF_STRETCH=K`
    // sweeps, default the CLI's 10; 0 = Laplacian relaxation only).
    let sweeps = std::env::var("PCF_STRETCH").ok().and_then(|s| s.parse().ok()).unwrap_or(10);
    stretch::relax_stretch(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, sweeps).map_err(e)?;
    let (mut fm, _) = split_out_of_band(&fit, &m.positions, &m.triangles, 6).map_err(e)?;
    stretch::relax_stretch(&fit.polycube, &fm.positions, &fm.triangles, &mut fm.texcoords, sweeps).map_err(e)?;
    let pc: &Polycube = &fit.polycube;
    let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
    let corners = |v: &[Vec3]| -> Vec<Vec3> { fm.triangles.iter().flatten().map(|&i| v[i as usize]).collect() };
    let gutter_c = std::env::var("PCF_GUTTER").ok().and_then(|g| g.parse().ok()).unwrap_or(GUTTER);
    let mut reps = Vec::new();
    for (rname, gutter, implicit) in [("polycube 2004", 0, true), ("polycube", gutter_c, false)] {
        let layout = TileLayout::new(pc, LayoutOptions { tile: TILE, gutter }).map_err(e)?;
        let levels = layout.bake_levels(pc, |p| signal(to_object(p)), GREY);
        let (positions, coords) = (corners(&fm.positions), corners(&fm.texcoords));
        reps.push(Rep { name: rname, positions, coords, comps: 3, levels, index: Some((layout, implicit)) });
    }
    // The atlas gets as many texels as the gutter polycube's atlas.
    let pc_size = reps[1].levels[0].0;
    let pc_use = reps[1].index.as_ref().map_or(0.0, |(l, _)| l.texel_use(pc));
    let res = ((f64::from(pc_size.x * pc_size.y)).sqrt() / 8.0).round() as u32 * 8;
    let (a, face_chart) = atlas(m, res)?;
    reps.insert(0, a);
    println!(
        "{name}: {} triangles ({} after splitting), {} cubes; atlas {res}², polycube atlas {}×{} (G = {gutter_c}, texel use {pc_use:.3}), {}×{} (G = 0)",
        m.triangles.len(),
        fm.triangles.len(),
        pc.len(),
        pc_size.x,
        pc_size.y,
        reps[1].levels[0].0.x,
        reps[1].levels[0].0.y,
    );
    let (lo, hi) =
        m.positions.iter().fold((Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)), |(l, h), p| (l.min(*p), h.max(*p)));
    let (centre, radius) = ((lo + hi) * 0.5, (hi - lo).length() * 0.5);
    println!(
        "| mesh | distance | repr. | pixels | band | error | band error | interior error | band ÷ interior | matched |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for k in 0..4 {
        let mvp = view(centre, radius, (1 << k) as f32);
        let mut ratios = Vec::new();
        for rep in &reps {
            let s = rasterize(&rep.positions, mvp);
            let r = if rep.comps == 2 {
                reference(&s, |t, b| {
                    let c = &rep.positions[3 * t..3 * t + 3];
                    let p = c[0] * b.x + c[1] * b.y + c[2] * b.z;
                    let v = signal(p);
                    Some(([v[0], v[1], v[2]], u64::from(face_chart[t]), p))
                })
            } else {
                reference(&s, |t, b| {
                    let c = &rep.coords[3 * t..3 * t + 3];
                    let tc = c[0] * b.x + c[1] * b.y + c[2] * b.z;
                    let hit = pc.project(tc)?;
                    let v = signal(to_object(hit.surface));
                    let tiles = pc.vertex_config(hit.patch.cell).map_or(1, |cfg| cfg.class.patch_tiles());
                    let tile = (hit.patch.uv.x.floor().max(0.0) as u32).min(tiles - 1);
                    let cell = (hit.patch.cell + 512).as_uvec3();
                    let id = (u64::from(cell.x) << 40)
                        | (u64::from(cell.y) << 28)
                        | (u64::from(cell.z) << 16)
                        | u64::from(tile);
                    let p = c[0] * b.x + c[1] * b.y + c[2] * b.z;
                    Some(([v[0], v[1], v[2]], id, p))
                })
            };
            let img = render(g, rep, mvp)?;
            let sc = score(&img, &r);
            // No interior left (every pixel within 2 pixels of a border): no ratio.
            let ratio = (sc.interior > 0.0).then(|| sc.band / sc.interior);
            ratios.push((ratio, sc.matched));
            let show = |r: Option<f64>| r.map_or("–".to_string(), |r| format!("{r:.2}"));
            println!(
                "| {name} | {} | {} | {} | {:.0} % | {:.2} | {:.2} | {:.2} | {} | {} |",
                1 << k,
                rep.name,
                sc.pixels,
                100.0 * sc.band_pixels as f64 / sc.pixels.max(1) as f64,
                sc.all,
                sc.band,
                sc.interior,
                show(ratio),
                show(sc.matched)
            );
            if let Ok(dir) = std::env::var("PCF_SAVE") {
                let file = format!("{dir}/{name}_{}_{}.png", 1 << k, rep.name.replace(' ', "_"));
                img.save(&file).map_err(|e| format!("{file}: {e}"))?;
                // Error ×8, band pixels tinted blue.
                let err = ffvk::image::RgbaImage::from_fn(W as u32, W as u32, |x, y| {
                    let i = (W - 1 - y as usize) * W + x as usize;
                    let p = img.get_pixel(x, y).0;
                    let e = r.colour[i]
                        .map_or(0.0, |c| (0..3).map(|k| (f32::from(p[k]) - c[k] * 255.0).abs()).sum::<f32>() / 3.0);
                    let v = (8.0 * e).min(255.0) as u8;
                    ffvk::image::Rgba([v, v, if r.band[i] { v.max(60) } else { v }, 255])
                });
                let file = format!("{dir}/{name}_{}_{}_err.png", 1 << k, rep.name.replace(' ', "_"));
                err.save(&file).map_err(|e| format!("{file}: {e}"))?;
            }
        }
        let verdict = |p: Option<f64>, a: Option<f64>| match (p, a) {
            (Some(p), Some(a)) if p <= 0.5 * a => format!("{p:.2} ≤ half of the atlas's {a:.2}: met"),
            (Some(p), Some(a)) => format!("{p:.2} > half of the atlas's {a:.2}: missed"),
            _ => "not measurable (no interior)".into(),
        };
        let verdict =
            format!("{}; footprint-matched {}", verdict(ratios[2].0, ratios[0].0), verdict(ratios[2].1, ratios[0].1));
        println!("  distance {}: polycube seam visibility {verdict}", 1 << k);
    }
    Ok(())
}

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() {
        args = ["sphere", "torus", "banana"].map(String::from).to_vec();
    }
    let mut meshes: Vec<(String, TriMesh)> = Vec::new();
    for f in &args {
        let m = match f.as_str() {
            "sphere" => Ok(sphere(1.0, 32, 64)),
            "torus" => Ok(torus(1.0, 0.4, 64, 32)),
            "banana" => Ok(banana()),
            _ => read(f),
        };
        match m {
            Ok(m) => meshes.push((f.rsplit('/').next().unwrap_or(f).to_string(), m)),
            Err(e) => {
                eprintln!("{f}: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    let mut ctx = match ffvk::create(&ffvk::Options::new(W as u32, W as u32)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("ffvk: {e}");
            return ExitCode::FAILURE;
        }
    };
    for (name, m) in &meshes {
        if let Err(e) = run(&mut ctx, name, m) {
            eprintln!("{name}: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
