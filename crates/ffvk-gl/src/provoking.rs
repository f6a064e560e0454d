//! glProvokingVertex (GL 3.2 / EXT_provoking_vertex): which vertex of a primitive gives
//! flat-shaded attributes.
//!
//! Assembly (`assemble.rs`) emits every triangle with GL's last-convention provoking
//! vertex last, for the pipeline's last-vertex mode. Under GL_FIRST_VERTEX_CONVENTION the
//! pipeline switches to Vulkan's first-vertex mode (so line segments need no change) and
//! [`to_first`] rotates each emitted triangle — a rotation keeps its winding and its
//! pixels — so that the first-convention provoking vertex of GL 3.2's table 2.15 comes
//! first. Quads and quad strips do not follow the convention (their last vertex
//! provokes, as in llvmpipe: [`QUADS_FOLLOW`]); a polygon's first vertex provokes in both.

use crate::cmd::Vertex;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{PrimitiveMode, ProvokingConvention};
use crate::GLenum;

/// GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION as llvmpipe answers it (measured:
/// `tests/tests/provoking.rs`).
pub(crate) const QUADS_FOLLOW: bool = false;

/// glProvokingVertex: Mesa's checks (a bad mode is INVALID_ENUM; compiled into lists).
pub(crate) fn provoking_vertex<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::ProvokingVertex(mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(mode) = ProvokingConvention::try_from(mode) else { return ctx.set_error(gl::INVALID_ENUM) };
    let first = mode == ProvokingConvention::First;
    if ctx.raster.fixed.provoking_first != first {
        ctx.raster.fixed.provoking_first = first;
        ctx.dirty();
    }
}

/// GL_PROVOKING_VERTEX of `r`.
pub(crate) fn convention(r: &crate::state::Raster) -> ProvokingConvention {
    if r.fixed.provoking_first {
        ProvokingConvention::First
    } else {
        ProvokingConvention::Last
    }
}

/// Rotates the triangles `tris` that `assemble` emitted for `mode` so that each starts with
/// its first-convention provoking vertex. Line and point primitives are left as they are.
pub(crate) fn to_first(mode: PrimitiveMode, tris: &mut [Vertex]) {
    for (i, t) in tris.chunks_exact_mut(3).enumerate() {
        match mode {
            // Emitted (a, b, c), provoking a already.
            PrimitiveMode::Triangles => {}
            // Odd strip triangles are emitted (i+1, i, i+2); vertex i provokes.
            PrimitiveMode::TriangleStrip if i % 2 == 1 => t.rotate_left(1),
            PrimitiveMode::TriangleStrip => {}
            // (0, i, i+1): vertex i provokes.
            PrimitiveMode::TriangleFan => t.rotate_left(1),
            // (i+1, i+2, 0): vertex 0 provokes.
            PrimitiveMode::Polygon => t.rotate_right(1),
            // Emitted with the quad's last vertex last; it still provokes.
            PrimitiveMode::Quads | PrimitiveMode::QuadStrip => t.rotate_right(1),
            _ => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assemble::assemble;

    fn first_ids(mode: PrimitiveMode, n: usize, flat: bool) -> Vec<usize> {
        let v: Vec<Vertex> =
            (0..n).map(|i| Vertex { position: [i as f32, 0.0, 0.0, 1.0], ..Vertex::default() }).collect();
        let mut out = Vec::new();
        assemble(mode, &v, flat, &mut out);
        to_first(mode, &mut out);
        out.chunks(3).map(|t| t[0].position[0] as usize).collect()
    }

    #[test]
    fn first_convention_of_table_2_15() {
        assert_eq!(first_ids(PrimitiveMode::Triangles, 6, true), vec![0, 3]);
        assert_eq!(first_ids(PrimitiveMode::TriangleStrip, 5, true), vec![0, 1, 2]);
        assert_eq!(first_ids(PrimitiveMode::TriangleFan, 5, true), vec![1, 2, 3]);
        assert_eq!(first_ids(PrimitiveMode::Polygon, 5, true), vec![0, 0, 0]);
        assert_eq!(first_ids(PrimitiveMode::Quads, 8, true), vec![3, 3, 7, 7]);
        assert_eq!(first_ids(PrimitiveMode::QuadStrip, 6, true), vec![3, 3, 5, 5]);
    }
}
