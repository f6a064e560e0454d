//! The contact sheet: every mode of the demo in one labelled grid.
//!
//! One cell per mode, each the default state with one thing changed (the first cell is the
//! default), rendered at the run's size with a label strip underneath.

use ffvk::Gl;
use image::{Rgba, RgbaImage};

use crate::font;
use crate::scene::{self, Scene};
use crate::state::{AtlasBake, DemoState, EnvKind, MapMode, Shape, MIN_FILTERS};

/// Cells per row.
pub const COLUMNS: u32 = 4;
/// Animation time of every cell.
const CELL_TIME: f32 = 0.0;

/// The modes shown: (label, state). Includes the mesh when one was loaded.
pub fn cells(base: &DemoState) -> Vec<(String, DemoState)> {
    let mut out = vec![("default: static cube".to_string(), base.clone())];
    let mut with = |label: &str, f: &dyn Fn(&mut DemoState)| {
        let mut s = base.clone();
        f(&mut s);
        out.push((label.to_string(), s));
    };
    let mut shapes = vec![Shape::Torus, Shape::Cube, Shape::Teapot];
    if base.has_mesh {
        shapes.push(Shape::Mesh);
    }
    for shape in shapes {
        with(shape.name(), &|s| s.shape = shape);
    }
    with("normal map", &|s| s.map_mode = MapMode::Normal);
    with("repeat", &|s| s.repeat = true);
    with("texmat -1", &|s| s.negate = true);
    // A bias shows with a mipmapped filter (the default's trilinear).
    with("bias +2", &|s| s.lod_bias = 2.0);
    for (i, (_, name)) in MIN_FILTERS.iter().enumerate().filter(|&(i, _)| i != base.filter) {
        with(name, &|s| s.filter = i);
    }
    with("dynamic cube", &|s| s.env = EnvKind::Dynamic);
    with("sphere map", &|s| s.env = EnvKind::Sphere);
    with("dual paraboloid", &|s| s.env = EnvKind::DualParaboloid);
    with("orbit", &|s| {
        s.yaw += 90.0;
        s.pitch = 40.0;
    });
    // The atlas cells use the torus (charts and seams on a genus-1 surface) and the static
    // sky (the six dynamic passes would not show on them). The last two cells are the pair
    // "atlas vs cube map": one checkerboard through the atlas UVs, one through NORMAL_MAP
    // texgen, so they share a row.
    let atlas = |s: &mut DemoState, bake| {
        s.shape = Shape::Torus;
        s.env = EnvKind::Static;
        s.atlas = true;
        s.bake = bake;
    };
    with("atlas normals: torus", &|s| atlas(s, AtlasBake::Normals));
    with("atlas checker: torus", &|s| atlas(s, AtlasBake::Checker));
    with("cube checker: torus", &|s| {
        s.shape = Shape::Torus;
        s.env = EnvKind::Static;
        s.map_mode = MapMode::Normal;
        s.checker_cube = true;
    });
    // The third representation: ffvk's polycube texture (an extension, not GL) inside the
    // wireframe of its cubes, next to the atlas and cube-map cells.
    with("polycube: torus", &|s| {
        s.shape = Shape::Torus;
        s.env = EnvKind::Static;
        s.polycube = true;
    });
    out
}

/// The representations of one shape's texture in a row (docs/POLYCUBE.md), all showing
/// one 3D signal on the mesh (`ffvk_polycube::stripes`): its `ffvk-atlas` atlas (the
/// signal baked at each texel's mesh point, dilated into the gutter), a single cube map
/// (texture coordinate = position − centroid, the signal where each direction leaves the
/// mesh: no seams, but only star-shaped shapes map one to one) and its polycube texture
/// (no seams, the signal at the mesh points, baked per mip level) inside the wireframe of
/// its cubes. Rows: the torus and the mesh when one was loaded (e.g. a non-star-shaped
/// closed mesh; the teapot is not one closed surface, so it has no polycube).
pub fn representation_cells(base: &DemoState) -> Vec<(String, DemoState)> {
    let mut shapes = vec![Shape::Torus];
    if base.has_mesh {
        shapes.push(Shape::Mesh);
    }
    let mut out = Vec::new();
    for shape in shapes {
        let mut s = base.clone();
        s.shape = shape;
        s.env = EnvKind::Static;
        // Close-ups (as the environment-map sheet's): the textures, not the sky, fill the cell.
        s.zoom = 2.2;
        let name = shape.name();
        let mut atlas = s.clone();
        (atlas.atlas, atlas.atlas_signal) = (true, true);
        out.push((format!("atlas: {name}"), atlas));
        let mut cube = s.clone();
        cube.central_cube = true;
        out.push((format!("cube map: {name}"), cube));
        let mut poly = s;
        poly.polycube = true;
        out.push((format!("polycube + cubes: {name}"), poly));
    }
    out
}

/// Columns of the representations sheet (atlas, cube map, polycube).
pub const REPRESENTATION_COLUMNS: u32 = 3;

/// Renders the representations comparison ([`representation_cells`]).
pub fn render_representations(
    g: &mut dyn Gl,
    scene: &Scene,
    state: &DemoState,
) -> Result<RgbaImage, ffvk::SnapshotError> {
    let base = DemoState::new(state.width, state.height, state.cube_size, state.has_mesh);
    render_cells(g, scene, state, representation_cells(&base), REPRESENTATION_COLUMNS)
}

/// The environment-map comparison (docs/ENVMAPS.md), close-ups of the reflector: the
/// static environment as cube map and as sphere map (top row), the moving scene as dynamic
/// cube map and as dual-paraboloid maps (bottom row), each from the start view and from
/// the side, where the sphere map's rim and the paraboloids' seam face the camera.
pub fn envmap_cells(base: &DemoState) -> Vec<(String, DemoState)> {
    let pairs = [
        [(EnvKind::Static, "cube map"), (EnvKind::Sphere, "sphere map")],
        [(EnvKind::Dynamic, "dynamic cube"), (EnvKind::DualParaboloid, "dual paraboloid")],
    ];
    let mut out = Vec::new();
    for pair in pairs {
        for (view, yaw, pitch) in [("", 0.0, base.pitch), (", behind", 180.0, base.pitch)] {
            for (env, name) in pair {
                let mut s = base.clone();
                (s.env, s.yaw, s.pitch, s.zoom) = (env, yaw, pitch, 2.2);
                out.push((format!("{name}{view}"), s));
            }
        }
    }
    out
}

/// Columns of the environment-map sheet (one per map).
pub const ENVMAP_COLUMNS: u32 = 4;

/// Label scale for a cell width (2× on large cells so labels stay legible).
fn label_scale(cell_w: u32) -> u32 {
    if cell_w >= 400 {
        2
    } else {
        1
    }
}

/// Height of the label strip under each cell.
pub fn strip_height(cell_w: u32) -> u32 {
    font::GLYPH_H * label_scale(cell_w) + 4
}

/// Sheet size for `n` cells of `w`×`h`: (columns, rows, width, height).
pub fn layout(n: u32, w: u32, h: u32) -> (u32, u32, u32, u32) {
    layout_in(COLUMNS, n, w, h)
}

/// [`layout`] with `columns` cells per row.
pub fn layout_in(columns: u32, n: u32, w: u32, h: u32) -> (u32, u32, u32, u32) {
    let cols = columns.min(n.max(1));
    let rows = n.div_ceil(cols).max(1);
    (cols, rows, cols * w, rows * (h + strip_height(w)))
}

/// Renders every cell with `g` (which must have `state`'s framebuffer size).
pub fn render(g: &mut dyn Gl, scene: &Scene, state: &DemoState) -> Result<RgbaImage, ffvk::SnapshotError> {
    let base = DemoState::new(state.width, state.height, state.cube_size, state.has_mesh);
    render_cells(g, scene, state, cells(&base), COLUMNS)
}

/// Renders the environment-map comparison ([`envmap_cells`]).
pub fn render_envmaps(g: &mut dyn Gl, scene: &Scene, state: &DemoState) -> Result<RgbaImage, ffvk::SnapshotError> {
    let base = DemoState::new(state.width, state.height, state.cube_size, state.has_mesh);
    render_cells(g, scene, state, envmap_cells(&base), ENVMAP_COLUMNS)
}

fn render_cells(
    g: &mut dyn Gl,
    scene: &Scene,
    state: &DemoState,
    cells: Vec<(String, DemoState)>,
    columns: u32,
) -> Result<RgbaImage, ffvk::SnapshotError> {
    let (w, h) = (state.width, state.height);
    let (cols, _, sheet_w, sheet_h) = layout_in(columns, cells.len() as u32, w, h);
    let strip = strip_height(w);
    let mut sheet = RgbaImage::from_pixel(sheet_w, sheet_h, Rgba([24, 24, 28, 255]));
    let mut cube_defined = state.cube_defined;
    for (i, (label, mut cell)) in cells.into_iter().enumerate() {
        cell.cube_defined = cube_defined;
        scene::draw_frame(g, scene, &cell, CELL_TIME);
        if cell.env.renders_cube() {
            cube_defined = true;
        }
        let img = ffvk::snapshot(g, w, h)?;
        let (x, y) = ((i as u32 % cols) * w, (i as u32 / cols) * (h + strip));
        image::imageops::replace(&mut sheet, &img, i64::from(x), i64::from(y));
        let scale = label_scale(w);
        font::draw_text(&mut sheet, x + 2, y + h + 2, &label, [235, 235, 235, 255], scale);
    }
    Ok(sheet)
}
