//! Per-face polygon modes (glPolygonMode with FRONT ≠ BACK): GL decides each polygon's
//! facing from its window-space area and rasterises it with that face's mode, FILL, LINE
//! (its boundary edges) or POINT (its vertices) (GL 2.1 §3.5.4–3.5.6). A Vulkan pipeline
//! has one polygon mode, so such a draw is split on the CPU: each polygon becomes
//! triangles, edges or points, and consecutive polygons of one kind go into one draw (GL's
//! drawing order is kept). The triangles are drawn in FILL mode (POLYGON_OFFSET_FILL
//! applies to them as to any filled polygon); the edges and points of LINE/POINT
//! polygons get their polygon offset on the CPU (`edges::offset`), as Vulkan biases
//! only polygons.

use crate::assemble::assemble;
use crate::cmd::{Prim, Vertex};
use crate::context::{Backend, GlContext};
use crate::edges::Facing;
use crate::enums::{PolygonMode, PrimitiveMode};

/// The polygon modes that apply ([front, back]): a culled face's mode does not matter,
/// so it is the other face's (llvmpipe then draws as with one mode; the pipeline's
/// polygon mode is the front one).
pub(crate) fn effective(r: &crate::state::Raster) -> [PolygonMode; 2] {
    match (r.cull_enabled, r.cull_face, r.fixed.polygon_mode) {
        (true, crate::enums::Face::Front, [_, b]) => [b, b],
        (true, crate::enums::Face::Back, [f, _]) => [f, f],
        (_, _, pm) => pm,
    }
}

/// One polygon of a draw: its vertices in GL order, the provoking vertex's index among
/// them, its triangles when filled, and whether its edge flags apply.
struct Polygon {
    verts: Vec<Vertex>,
    provoking: usize,
    fill: Vec<Vertex>,
    flags: bool,
}

/// The polygons of `v` drawn with `mode` (`flat_split`: quads split as flat shading and
/// display lists split them, `assemble`); None for points and lines.
/// `first`: GL_FIRST_VERTEX_CONVENTION (fill triangles start with the provoking vertex).
fn polygons(mode: PrimitiveMode, v: &[Vertex], flat_split: bool, first: bool) -> Option<Vec<Polygon>> {
    let n = v.len();
    let sub = |m: PrimitiveMode, s: &[Vertex], order: &[usize], provoking: usize, flags: bool| {
        let mut fill = Vec::new();
        assemble(m, s, flat_split, &mut fill);
        if first {
            crate::provoking::to_first(m, &mut fill);
        }
        Polygon { verts: order.iter().map(|&i| s[i]).collect(), provoking, fill, flags }
    };
    Some(match mode {
        PrimitiveMode::Triangles => {
            let p = if first { 0 } else { 2 };
            v.chunks_exact(3).map(|t| sub(PrimitiveMode::Triangles, t, &[0, 1, 2], p, true)).collect()
        }
        PrimitiveMode::Quads => {
            v.chunks_exact(4).map(|q| sub(PrimitiveMode::Quads, q, &[0, 1, 2, 3], 3, true)).collect()
        }
        // Quad i of a strip is (2i, 2i+1, 2i+3, 2i+2); its provoking vertex is 2i+3.
        PrimitiveMode::QuadStrip => (0..n.saturating_sub(2) / 2)
            .map(|i| sub(PrimitiveMode::QuadStrip, &v[2 * i..2 * i + 4], &[0, 1, 3, 2], 2, true))
            .collect(),
        PrimitiveMode::Polygon if n >= 3 => {
            vec![sub(PrimitiveMode::Polygon, v, &(0..n).collect::<Vec<_>>(), 0, true)]
        }
        PrimitiveMode::Polygon => Vec::new(),
        // Strips and fans: each assembled triangle (winding made consistent, provoking
        // vertex last), every edge shown.
        PrimitiveMode::TriangleStrip | PrimitiveMode::TriangleFan => {
            let mut tris = Vec::new();
            assemble(mode, v, flat_split, &mut tris);
            let p = if first {
                crate::provoking::to_first(mode, &mut tris);
                0
            } else {
                2
            };
            tris.chunks_exact(3).map(|t| sub(PrimitiveMode::Triangles, t, &[0, 1, 2], p, false)).collect()
        }
        PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            return None
        }
    })
}

/// Draws `verts` with the per-face modes `pm` ([front, back]); false when `mode` has no
/// polygons (nothing drawn). `back`: the vertices back-facing polygons take (two-sided
/// lighting lit on the CPU). `flat`: SHADE_MODEL is FLAT (outlines take the provoking
/// vertex's colour); `flat_split`: quads split as `assemble` does for flat and listed
/// draws.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    back: Option<&[Vertex]>,
    pm: [PolygonMode; 2],
    facing: &Facing,
    flat: bool,
    flat_split: bool,
) -> bool {
    // llvmpipe splits filled quads along q1–q3 whenever a face is unfilled (measured:
    // `tests/tests/polygon_faces.rs`), as in flat shading.
    let _ = flat_split;
    let first = ctx.raster.fixed.provoking_first;
    let Some(polys) = polygons(mode, verts, true, first) else { return false };
    // The back-lit polygons, one for one with `polys` (the same positions).
    let mut backs = back.and_then(|b| polygons(mode, b, true, first)).map(Vec::into_iter);
    let offsets = crate::edges::Offsets::of(ctx);
    let mut run: (Prim, Vec<Vertex>) = (Prim::Triangles, Vec::new());
    let saved = ctx.raster.fixed.polygon_mode;
    // The triangles of FILL polygons are drawn filled whatever the other face's mode.
    ctx.raster.fixed.polygon_mode = [PolygonMode::Fill; 2];
    ctx.dirty();
    for p in polys {
        let b = backs.as_mut().and_then(Iterator::next);
        if facing.culled(&p.verts) {
            continue;
        }
        let front = facing.front(&p.verts);
        let p = match b {
            Some(b) if !front => b,
            _ => p,
        };
        let m = pm[usize::from(!front)];
        let (prim, out) = match m {
            PolygonMode::Fill => (Prim::Triangles, p.fill),
            PolygonMode::Line | PolygonMode::Point => {
                let mut out = Vec::new();
                let prim = crate::edges::outline_one(&p.verts, p.provoking, m, p.flags, flat, &mut out);
                offsets.apply(m, &p.verts, &mut out);
                (prim, out)
            }
        };
        if prim != run.0 && !run.1.is_empty() {
            let (k, vs) = std::mem::replace(&mut run, (prim, Vec::new()));
            ctx.emit_with(|o| {
                o.extend_from_slice(&vs);
                k
            });
        }
        run.0 = prim;
        run.1.extend_from_slice(&out);
    }
    if !run.1.is_empty() {
        let (k, vs) = run;
        ctx.emit_with(|o| {
            o.extend_from_slice(&vs);
            k
        });
    }
    ctx.raster.fixed.polygon_mode = saved;
    ctx.dirty();
    true
}
