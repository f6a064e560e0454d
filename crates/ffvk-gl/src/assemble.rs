//! GL primitive assembly into triangle, line and point lists.
//!
//! Quads, quad strips and polygons are split as llvmpipe splits them (measured against
//! it: every quad along its q0–q2 diagonal), and each triangle's last vertex is GL's
//! provoking vertex (the quad's last vertex, the polygon's first), since the Vulkan side
//! runs in last-vertex provoking mode. The one conflict: a flat-shaded GL_QUADS quad's
//! provoking vertex q3 is not in triangle (q0,q1,q2), so flat quads split along q1–q3
//! instead; colours are exact, only texture coordinates of non-parallelogram quads
//! interpolate across the other diagonal.

use crate::cmd::{Prim, Vertex};
use crate::consts as gl;
use crate::enums::PrimitiveMode;
use crate::GLenum;

/// Validates a primitive mode as Mesa does: GL_PATCHES (0xE) is a known mode that needs a
/// tessellation shader (INVALID_OPERATION). The GL 3.2 adjacency modes (0xA..=0xD) are
/// valid in Mesa's compatibility profile but not implemented by ffvk (INVALID_ENUM).
pub fn check_mode(mode: GLenum) -> Result<PrimitiveMode, GLenum> {
    match PrimitiveMode::try_from(mode) {
        Ok(m) => Ok(m),
        Err(_) if mode == 0xE => Err(gl::INVALID_OPERATION),
        Err(_) => Err(gl::INVALID_ENUM),
    }
}

/// Decomposes `v` drawn with `mode` into `out` (`flat`: SHADE_MODEL is FLAT, or a draw
/// from a display list — quads then split along q1–q3); returns the primitive class.
pub fn assemble(mode: PrimitiveMode, v: &[Vertex], flat: bool, out: &mut Vec<Vertex>) -> Prim {
    let n = v.len();
    out.reserve(output_len(mode, n));
    let mut tri = |a: usize, b: usize, c: usize| out.extend_from_slice(&[v[a], v[b], v[c]]);
    match mode {
        PrimitiveMode::Triangles => {
            for i in (0..n / 3 * 3).step_by(3) {
                tri(i, i + 1, i + 2);
            }
            Prim::Triangles
        }
        PrimitiveMode::TriangleStrip => {
            for i in 0..n.saturating_sub(2) {
                let odd = i & 1;
                tri(i + odd, i + 1 - odd, i + 2);
            }
            Prim::Triangles
        }
        PrimitiveMode::TriangleFan => {
            for i in 1..n.saturating_sub(1) {
                tri(0, i, i + 1);
            }
            Prim::Triangles
        }
        PrimitiveMode::Quads => {
            for i in (0..n / 4 * 4).step_by(4) {
                if flat {
                    tri(i, i + 1, i + 3);
                    tri(i + 1, i + 2, i + 3);
                } else {
                    tri(i, i + 1, i + 2);
                    tri(i, i + 2, i + 3);
                }
            }
            Prim::Triangles
        }
        PrimitiveMode::QuadStrip => {
            // Quad i is (2i, 2i+1, 2i+3, 2i+2); its provoking vertex 2i+3 ends both triangles.
            let mut i = 0;
            while i + 3 < n {
                tri(i, i + 1, i + 3);
                tri(i + 2, i, i + 3);
                i += 2;
            }
            Prim::Triangles
        }
        PrimitiveMode::Polygon => {
            for i in 0..n.saturating_sub(2) {
                tri(i + 1, i + 2, 0);
            }
            Prim::Triangles
        }
        PrimitiveMode::Lines => {
            out.extend_from_slice(&v[..n / 2 * 2]);
            Prim::Lines
        }
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            for i in 0..n.saturating_sub(1) {
                out.extend_from_slice(&[v[i], v[i + 1]]);
            }
            if mode == PrimitiveMode::LineLoop && n >= 2 {
                out.extend_from_slice(&[v[n - 1], v[0]]);
            }
            Prim::Lines
        }
        PrimitiveMode::Points => {
            out.extend_from_slice(v);
            Prim::Points
        }
    }
}

/// [`assemble`], except that with GL_LINE_STIPPLE on a line strip or loop stays one strip
/// (GL continues the stipple pattern along it; a Vulkan line list would restart it at
/// every segment). A loop repeats its first vertex at the end.
pub fn assemble_stippled(mode: PrimitiveMode, v: &[Vertex], flat: bool, stipple: bool, out: &mut Vec<Vertex>) -> Prim {
    match mode {
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop if stipple => {
            if v.len() < 2 {
                return Prim::LineStrip;
            }
            out.extend_from_slice(v);
            if mode == PrimitiveMode::LineLoop {
                out.push(v[0]);
            }
            Prim::LineStrip
        }
        _ => assemble(mode, v, flat, out),
    }
}

/// Vertices [`assemble`] emits for `n` input vertices.
fn output_len(mode: PrimitiveMode, n: usize) -> usize {
    match mode {
        PrimitiveMode::Triangles => n / 3 * 3,
        PrimitiveMode::TriangleStrip | PrimitiveMode::TriangleFan | PrimitiveMode::Polygon => n.saturating_sub(2) * 3,
        PrimitiveMode::Quads => n / 4 * 6,
        PrimitiveMode::QuadStrip => n.saturating_sub(2) / 2 * 6,
        PrimitiveMode::Lines => n / 2 * 2,
        PrimitiveMode::LineStrip => n.saturating_sub(1) * 2,
        PrimitiveMode::LineLoop => n * 2,
        PrimitiveMode::Points => n,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn verts(n: usize) -> Vec<Vertex> {
        (0..n).map(|i| Vertex { position: [i as f32, 0.0, 0.0, 1.0], ..Vertex::default() }).collect()
    }

    fn ids(v: &[Vertex]) -> Vec<usize> {
        v.iter().map(|v| v.position[0] as usize).collect()
    }

    #[test]
    fn quads_split_like_llvmpipe_with_last_provoking() {
        let mut out = Vec::new();
        assert_eq!(assemble(PrimitiveMode::Quads, &verts(4), true, &mut out), Prim::Triangles);
        assert_eq!(ids(&out), vec![0, 1, 3, 1, 2, 3]);
        out.clear();
        assemble(PrimitiveMode::Quads, &verts(4), false, &mut out);
        assert_eq!(ids(&out), vec![0, 1, 2, 0, 2, 3]);
    }

    #[test]
    fn strips_fans_polygons_loops() {
        let mut out = Vec::new();
        assemble(PrimitiveMode::TriangleStrip, &verts(5), false, &mut out);
        assert_eq!(ids(&out), vec![0, 1, 2, 2, 1, 3, 2, 3, 4]);
        out.clear();
        assemble(PrimitiveMode::QuadStrip, &verts(6), false, &mut out);
        assert_eq!(ids(&out), vec![0, 1, 3, 2, 0, 3, 2, 3, 5, 4, 2, 5]);
        out.clear();
        assemble(PrimitiveMode::Polygon, &verts(5), false, &mut out);
        assert_eq!(ids(&out), vec![1, 2, 0, 2, 3, 0, 3, 4, 0]);
        out.clear();
        assert_eq!(assemble(PrimitiveMode::LineLoop, &verts(3), false, &mut out), Prim::Lines);
        assert_eq!(ids(&out), vec![0, 1, 1, 2, 2, 0]);
        out.clear();
        assemble(PrimitiveMode::Triangles, &verts(5), false, &mut out);
        assert_eq!(out.len(), 3, "incomplete triangles are dropped");
    }
}
