//! polycube_demo's scene (the mesh through atlas, cube map and polycube, and the polycube's
//! wireframe): built on the CPU by [`Demo::build`], drawn into the current GL context by
//! [`Demo::draw`]. A module of its own so that `tests/tests/polycube_demo.rs` renders the
//! example's own scene under validation.

use ffvk::{gl, Gl};
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::central::{bake_cube, surface_centroid};
use ffvk_polycube::shapes::{sphere, TriMesh};
use ffvk_polycube::{
    bake_levels_from_mesh, build, relax, split_out_of_band, stretch, stripes, BuildOptions, LayoutOptions,
    SurfaceValues, TileLayout,
};
use glam::Vec3;

/// Panel edge in pixels; four panels side by side.
pub const P: u32 = 400;
pub const W: u32 = 4 * P;
pub const H: u32 = P;
const GREY: [f32; 4] = [0.5, 0.5, 0.5, 1.0];
/// Atlas texels per side and chart padding (as cm_demo's atlas mode).
pub const ATLAS: u32 = 512;
const PADDING: u32 = 4;
pub const CUBE: u32 = 128;

fn view(g: &mut dyn Gl, panel: u32) {
    g.viewport((panel * P) as i32, 0, P as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, f64::from(P) / f64::from(H), 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.4, -1.2, 2.6, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0);
}

fn rgba8(img: &[[f32; 4]]) -> Vec<u8> {
    img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
}

/// The polycube atlas's baked mip levels into the bound TEXTURE_2D, level by level.
pub fn upload_levels(g: &mut dyn Gl, levels: &[(glam::UVec2, Vec<[f32; 4]>)]) {
    for (l, (size, img)) in levels.iter().enumerate() {
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            l as i32,
            gl::RGBA as i32,
            w,
            h,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&rgba8(img)),
        );
    }
}

/// Per-corner arrays (positions, normals) of `triangles`, area-weighted vertex normals.
fn corners(positions: &[Vec3], triangles: &[[u32; 3]]) -> (Vec<f32>, Vec<f32>) {
    let mut normals = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|v| positions[v as usize]);
        for v in t {
            normals[*v as usize] += (b - a).cross(c - a);
        }
    }
    let (mut vp, mut vn) = (Vec::new(), Vec::new());
    for &v in triangles.iter().flatten() {
        vp.extend(positions[v as usize].to_array());
        vn.extend(normals[v as usize].normalize_or_zero().to_array());
    }
    (vp, vn)
}

/// The signal at barycentrics `b` of triangle `t`.
fn at(positions: &[Vec3], t: [u32; 3], b: Vec3) -> [f32; 4] {
    stripes(positions[t[0] as usize] * b.x + positions[t[1] as usize] * b.y + positions[t[2] as usize] * b.z)
}

/// Draws `n` corners of the bound arrays with unit 0's target `target` enabled.
fn draw_textured(g: &mut dyn Gl, target: u32, comps: i32, coords: &[f32], n: i32) {
    g.enable(target);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.tex_coord_pointer(comps, 0, coords);
    g.draw_arrays(gl::TRIANGLES, 0, n);
    g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.disable(target);
}

/// The comparison's non-star-shaped mesh: an ellipsoid bent by 195° around z.
pub fn banana() -> TriMesh {
    let mut m = sphere(1.0, 32, 64);
    for p in &mut m.positions {
        let (x, y, z) = (p.x, 0.28 * p.y, 0.28 * p.z);
        *p = Vec3::new((0.7 + y) * (1.7 * x).sin(), (0.7 + y) * (1.7 * x).cos(), z);
    }
    m
}

/// Everything the panels need, built on the CPU.
pub struct Demo {
    /// Triangles of the split polycube mesh.
    pub triangles: usize,
    /// Cubes of the polycube.
    pub cubes: usize,
    /// The polycube tile layout (its atlas size and index volume).
    pub layout: TileLayout,
    /// The polycube atlas's mip levels (size, texels).
    pub levels: Vec<(glam::UVec2, Vec<[f32; 4]>)>,
    /// Per-corner positions of the split mesh.
    pub vp: Vec<f32>,
    vn: Vec<f32>,
    /// Per-corner 3D texture coordinates of the split mesh.
    pub vt: Vec<f32>,
    /// Charts of the atlas.
    pub charts: usize,
    /// Sampled / allocated texels of the cube map.
    pub cube_texel_use: f64,
    baked: Vec<[f32; 4]>,
    cube: ffvk_polycube::central::CentralCube,
    ap: Vec<f32>,
    an: Vec<f32>,
    auv: Vec<f32>,
    dirs: Vec<f32>,
    wire: Vec<f32>,
}

impl Demo {
    /// Builds the polycube (the CLI's pipeline), the atlas and the cube map of `m`.
    pub fn build(m: &TriMesh) -> Result<Self, String> {
        // The CLI's pipeline: Laplacian and stretch-aware relaxation, split, stretch again.
        let fitted = build(&m.positions, &m.triangles, &BuildOptions { cells: 8 }).and_then(|mut fit| {
            relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 5, 0.5)?;
            stretch::relax_stretch(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 10)?;
            let (mut fm, _) = split_out_of_band(&fit, &m.positions, &m.triangles, 6)?;
            stretch::relax_stretch(&fit.polycube, &fm.positions, &fm.triangles, &mut fm.texcoords, 10)?;
            let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: 16, gutter: 2 })?;
            Ok((fit, fm, layout))
        });
        let (fit, fm, layout) = fitted.map_err(|e| format!("polycube: {e}"))?;
        let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
        let values = SurfaceValues::from_mesh(&fit.polycube, &layout, &fm.texcoords, &fm.triangles, |t, b| {
            at(&fm.positions, fm.triangles[t], b)
        });
        let levels = bake_levels_from_mesh(&fit.polycube, &layout, &values, |p| stripes(to_object(p)), GREY);
        let (vp, vn) = corners(&fm.positions, &fm.triangles);
        let vt: Vec<f32> = fm.triangles.iter().flatten().flat_map(|&v| fm.texcoords[v as usize].to_array()).collect();

        // The atlas of the input mesh and the single cube map, same signal.
        let raw = ffvk_atlas::io::RawMesh {
            positions: m.positions.iter().map(|p| p.to_array().map(f64::from)).collect(),
            triangles: m.triangles.clone(),
            uvs: Vec::new(),
            uv_triangles: vec![None; m.triangles.len()],
        };
        let atlas = ffvk_atlas::mesh::Mesh::new(&raw).and_then(|am| {
            ffvk_atlas::generate(
                &am,
                &ffvk_atlas::Options { resolution: ATLAS, padding: PADDING, ..Default::default() },
            )
        });
        let atlas = atlas.map_err(|e| format!("atlas: {e}"))?;
        let baked = ffvk_atlas::bake::bake(
            &atlas,
            &raw.positions,
            &raw.triangles,
            ATLAS,
            PADDING,
            |p| stripes(Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)),
            GREY,
        );
        let (ap, an) = corners(&m.positions, &m.triangles);
        let auv: Vec<f32> = atlas.corner_uv.iter().flatten().flat_map(|q| [q[0] as f32, q[1] as f32]).collect();
        let centre = surface_centroid(&m.positions, &m.triangles);
        let cube =
            bake_cube(&m.positions, &m.triangles, centre, CUBE, |t, b| at(&m.positions, m.triangles[t], b), GREY);
        let dirs: Vec<f32> =
            m.triangles.iter().flatten().flat_map(|&v| (m.positions[v as usize] - centre).to_array()).collect();

        let surface = fit.polycube.surface_mesh();
        let wire: Vec<f32> = surface
            .triangles
            .iter()
            .flat_map(|t| t.map(|v| fit.origin + surface.positions[v as usize] * fit.cell_size))
            .flat_map(|p| p.to_array())
            .collect();

        Ok(Self {
            triangles: fm.triangles.len(),
            cubes: fit.polycube.len(),
            layout,
            levels,
            vp,
            vn,
            vt,
            charts: atlas.charts,
            cube_texel_use: cube.texel_use(),
            baked: baked.texels,
            cube,
            ap,
            an,
            auv,
            dirs,
            wire,
        })
    }

    /// Draws the four panels into a `W`×`H` framebuffer; returns the textures (polycube
    /// atlas, mesh atlas, cube map).
    pub fn draw(&self, g: &mut dyn Gl) -> Vec<u32> {
        let Self { levels, layout, baked, cube, ap, an, auv, dirs, wire, vp, vn, vt, .. } = self;
        let n = vp.len() as i32 / 3;
        let tex = g.gen_textures(3);
        g.bind_texture(gl::TEXTURE_2D, tex[0]);
        upload_levels(g, levels);
        let ix = &layout.index;
        g.polycube_image(Some(&PolycubeIndex {
            origin: ix.origin.to_array(),
            dims: ix.dims.to_array(),
            texels: &ix.texels,
            tile: 16,
            gutter: 2,
            implicit_lod: false,
        }));
        g.bind_texture(gl::TEXTURE_2D, tex[1]);
        let a = ATLAS as i32;
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, a, a, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&rgba8(baked)));
        g.generate_mipmap(gl::TEXTURE_2D);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, tex[2]);
        let c = CUBE as i32;
        for (f, face) in cube.faces.iter().enumerate() {
            let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32;
            g.tex_image_2d(target, 0, gl::RGBA as i32, c, c, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&rgba8(face)));
        }
        g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
        for (target, name) in [(gl::TEXTURE_2D, tex[0]), (gl::TEXTURE_2D, tex[1]), (gl::TEXTURE_CUBE_MAP, tex[2])] {
            g.bind_texture(target, name);
            g.tex_parameter_i(target, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
            g.tex_parameter_i(target, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            g.tex_parameter_i(target, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
            g.tex_parameter_i(target, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
        }

        g.clear_color(0.1, 0.1, 0.12, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.enable(gl::DEPTH_TEST);
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.enable(gl::NORMALIZE);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::NORMAL_ARRAY);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        let light = |g: &mut dyn Gl| g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);

        // 1: the atlas; 2: the cube map (seamless filtering across faces).
        g.vertex_pointer(3, 0, ap);
        g.normal_pointer(0, an);
        let an_count = ap.len() as i32 / 3;
        view(g, 0);
        light(g);
        g.bind_texture(gl::TEXTURE_2D, tex[1]);
        draw_textured(g, gl::TEXTURE_2D, 2, auv, an_count);
        view(g, 1);
        light(g);
        g.enable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
        draw_textured(g, gl::TEXTURE_CUBE_MAP, 3, dirs, an_count);
        g.disable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
        // 3: the polycube texture.
        g.vertex_pointer(3, 0, vp);
        g.normal_pointer(0, vn);
        view(g, 2);
        light(g);
        g.bind_texture(gl::TEXTURE_2D, tex[0]);
        draw_textured(g, gl::TEXTURE_2D, 3, vt, n);
        // 4: the shaded mesh inside the polycube's wireframe.
        view(g, 3);
        light(g);
        g.draw_arrays(gl::TRIANGLES, 0, n);
        g.disable_client_state(gl::NORMAL_ARRAY);
        g.disable(gl::LIGHTING);
        g.color3f(1.0, 0.8, 0.2);
        g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        g.vertex_pointer(3, 0, wire);
        g.draw_arrays(gl::TRIANGLES, 0, wire.len() as i32 / 3);
        g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        g.disable_client_state(gl::VERTEX_ARRAY);

        tex
    }
}
