//! Polygon mode LINE / POINT on quads, quad strips and polygons, and on triangles with a
//! GL_FALSE edge flag: GL draws only the boundary edges (or the vertices) of the original
//! polygon whose starting vertex has its edge flag set, never the diagonals of the
//! triangles it is split into (GL 2.1 §3.5.4, §2.6.2). Vulkan's
//! polygon mode would outline each triangle, so these polygons are turned into line or
//! point lists on the CPU, after the facing decision (culling) made per polygon from the
//! current transform, as GL makes it in window coordinates.

use glam::{Mat4, Vec4};

use crate::cmd::{Prim, Vertex};
use crate::enums::{Face, FrontFace, PolygonMode, PrimitiveMode};

/// glEdgeFlag (allowed between glBegin and glEnd): each vertex carries the flag, and an
/// edge (LINE) or vertex (POINT) whose starting vertex has GL_FALSE is not drawn for
/// independent triangles, quads, quad strips (as llvmpipe) and polygons (GL 2.1 §2.6.2).
/// Triangle strips and fans keep every edge (drawn by the GPU's polygon mode).
pub(crate) fn edge_flag<B: crate::context::Backend>(ctx: &mut crate::context::GlContext<B>, flag: bool) {
    // Set while compiling too, as glColor: the list's vertices take it (glEndList of a
    // GL_COMPILE list restores the current values).
    ctx.record(|| crate::lists::ListOp::EdgeFlag(flag));
    ctx.current.edge_flag = flag;
}

/// Facing and culling of the polygons of a draw.
#[derive(Clone, Copy, Debug)]
pub struct Facing {
    /// Projection × modelview.
    pub mvp: Mat4,
    /// glFrontFace.
    pub front_face: FrontFace,
    /// glCullFace when GL_CULL_FACE is on.
    pub cull: Option<Face>,
}

impl Facing {
    /// Whether the polygon `v` (object coordinates) is front-facing: the sign of its
    /// window-space area (GL 2.1 eq. 2.6; the viewport scale is positive in x and y).
    pub(crate) fn front(&self, v: &[Vertex]) -> bool {
        let p: Vec<_> = v
            .iter()
            .map(|v| {
                let c = self.mvp * Vec4::from_array(v.position);
                (c.x / c.w, c.y / c.w)
            })
            .collect();
        let twice_area: f32 =
            (0..p.len()).map(|i| p[i].0 * p[(i + 1) % p.len()].1 - p[(i + 1) % p.len()].0 * p[i].1).sum();
        (twice_area > 0.0) == (self.front_face == FrontFace::Ccw)
    }

    pub(crate) fn culled(&self, v: &[Vertex]) -> bool {
        match self.cull {
            None => false,
            Some(Face::FrontAndBack) => true,
            Some(Face::Front) => self.front(v),
            Some(Face::Back) => !self.front(v),
        }
    }
}

/// The polygons (vertex indices in GL order, provoking vertex) of a quads / quad strip /
/// polygon draw; None for other modes.
fn polygons(mode: PrimitiveMode, n: usize) -> Option<Vec<(Vec<usize>, usize)>> {
    Some(match mode {
        PrimitiveMode::Quads => (0..n / 4).map(|q| ((4 * q..4 * q + 4).collect(), 4 * q + 3)).collect(),
        // Quad i of a strip is (2i, 2i+1, 2i+3, 2i+2); its provoking vertex is 2i+3.
        PrimitiveMode::QuadStrip => {
            (0..n.saturating_sub(2) / 2).map(|i| (vec![2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2], 2 * i + 3)).collect()
        }
        PrimitiveMode::Polygon if n >= 3 => vec![((0..n).collect(), 0)],
        PrimitiveMode::Triangles => (0..n / 3).map(|t| ((3 * t..3 * t + 3).collect(), 3 * t + 2)).collect(),
        PrimitiveMode::Polygon => Vec::new(),
        _ => return None,
    })
}

/// Emits the boundary edges (LINE) or vertices (POINT) of the polygons of `v` that are
/// not culled; `flat`: every emitted vertex takes the provoking vertex's colour. Returns
/// None when `mode` is not a quad or polygon mode (the caller assembles triangles).
#[cfg(test)]
pub fn outline(
    mode: PrimitiveMode,
    v: &[Vertex],
    pm: PolygonMode,
    facing: &Facing,
    flat: bool,
    out: &mut Vec<Vertex>,
) -> Option<Prim> {
    outline_offset(mode, v, None, pm, facing, flat, None, out)
}

/// [`outline`] with the polygon offset of `pm` applied to each polygon's edges or points;
/// `back`: the vertices back-facing polygons take (two-sided lighting lit on the CPU).
#[allow(clippy::too_many_arguments)]
pub(crate) fn outline_offset(
    mode: PrimitiveMode,
    v: &[Vertex],
    back: Option<&[Vertex]>,
    pm: PolygonMode,
    facing: &Facing,
    flat: bool,
    offsets: Option<&Offsets>,
    out: &mut Vec<Vertex>,
) -> Option<Prim> {
    let polys = polygons(mode, v.len())?;
    // Quad strips too (GL 2.1 leaves them out; llvmpipe applies each quad's flags in the
    // vertex order of `polygons`, measured in tests/tests/edge_flags.rs).
    for (idx, provoking) in polys {
        let mut pv: Vec<Vertex> = idx.iter().map(|&i| v[i]).collect();
        if facing.culled(&pv) {
            continue;
        }
        if let Some(b) = back.filter(|_| !facing.front(&pv)) {
            pv = idx.iter().map(|&i| b[i]).collect();
        }
        let first = out.len();
        let at = idx.iter().position(|&i| i == provoking).unwrap_or(0);
        outline_one(&pv, at, pm, true, flat, out);
        if let Some(o) = offsets {
            o.apply(pm, &pv, &mut out[first..]);
        }
    }
    Some(if pm == PolygonMode::Point { Prim::Points } else { Prim::Lines })
}

/// The boundary edges (LINE) or vertices (POINT) of one polygon `p` (vertices in GL
/// order; `flags`: its edge flags hide edges and points); `flat`: each takes the colour
/// of `p[provoking]`.
pub(crate) fn outline_one(
    p: &[Vertex],
    provoking: usize,
    pm: PolygonMode,
    flags: bool,
    flat: bool,
    out: &mut Vec<Vertex>,
) -> Prim {
    let shown = |i: usize| !flags || p[i].edge_flag != 0;
    let take = |i: usize| {
        let mut x = p[i];
        if flat {
            x.color = p[provoking].color;
            x.secondary = p[provoking].secondary;
        }
        x
    };
    let n = p.len();
    match pm {
        PolygonMode::Point => {
            out.extend((0..n).filter(|&i| shown(i)).map(take));
            Prim::Points
        }
        _ => {
            for k in (0..n).filter(|&k| shown(k)) {
                out.extend_from_slice(&[take(k), take((k + 1) % n)]);
            }
            Prim::Lines
        }
    }
}

/// GL's polygon offset for the edges and points of LINE / POINT polygons, applied on
/// the CPU (Vulkan biases only polygons, and these are drawn as lines and points):
/// o = m·factor + r·units per polygon (GL 2.1 §3.5.5), m the polygon's largest window-
/// space depth slope, r 2⁻²⁴; the vertices move along clip z by o in window depth.
pub(crate) struct Offsets {
    /// (factor, units) for POINT and LINE polygons where that offset is enabled.
    modes: [Option<(f32, f32)>; 2],
    mvp: Mat4,
    inv: Mat4,
    viewport: [f32; 4],
    depth_range: [f32; 2],
}

impl Offsets {
    /// The offsets of `ctx`'s current state.
    pub(crate) fn of<B: crate::context::Backend>(ctx: &crate::context::GlContext<B>) -> Self {
        let b = &ctx.raster.blend_ext;
        let get = |m: PolygonMode| b.depth_bias(m).map(|[u, f]| (f32::from_bits(f), f32::from_bits(u)));
        let t = &ctx.transform;
        let mvp = t.projection.top() * t.modelview.top();
        Self {
            modes: [get(PolygonMode::Point), get(PolygonMode::Line)],
            mvp,
            inv: mvp.inverse(),
            viewport: t.viewport.map(|v| v as f32),
            depth_range: t.depth_range,
        }
    }

    /// Whether any LINE or POINT offset is enabled.
    pub(crate) fn any(&self) -> bool {
        self.modes.iter().any(Option::is_some)
    }

    /// Offsets `out` (the edges or points of polygon `poly`, drawn in mode `pm`).
    pub(crate) fn apply(&self, pm: PolygonMode, poly: &[Vertex], out: &mut [Vertex]) {
        let Some((factor, units)) = (match pm {
            PolygonMode::Point => self.modes[0],
            PolygonMode::Line => self.modes[1],
            PolygonMode::Fill => None,
        }) else {
            return;
        };
        if !self.inv.is_finite() || poly.len() < 3 {
            return;
        }
        let [vx, vy, vw, vh] = self.viewport;
        let [n, f] = self.depth_range;
        let win = |v: &Vertex| {
            let c = self.mvp * Vec4::from_array(v.position);
            let d = c.truncate() / c.w;
            glam::Vec3::new(vx + (d.x + 1.0) * vw / 2.0, vy + (d.y + 1.0) * vh / 2.0, n + (d.z + 1.0) * (f - n) / 2.0)
        };
        let (p0, p1, p2) = (win(&poly[0]), win(&poly[1]), win(&poly[2]));
        let (e1, e2) = (p1 - p0, p2 - p0);
        let c = e1.x * e2.y - e1.y * e2.x;
        let m = if c != 0.0 {
            let a = e1.y * e2.z - e1.z * e2.y;
            let b = e1.z * e2.x - e1.x * e2.z;
            (a / c).abs().max((b / c).abs())
        } else {
            0.0
        };
        let o = m * factor + units / (1u32 << 24) as f32;
        if !o.is_finite() || f == n {
            return;
        }
        // Window depth o is 2o/(f-n) in NDC, times w in clip coordinates.
        let dz_ndc = 2.0 * o / (f - n);
        for v in out {
            let clip = self.mvp * Vec4::from_array(v.position);
            let moved = self.inv * (clip + Vec4::new(0.0, 0.0, dz_ndc * clip.w, 0.0));
            v.position = moved.to_array();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> Vec<Vertex> {
        [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
            .iter()
            .enumerate()
            .map(|(i, p)| Vertex {
                position: [p[0], p[1], 0.0, 1.0],
                color: [i as f32; 4],
                edge_flag: 1,
                ..Vertex::default()
            })
            .collect()
    }

    #[test]
    fn quads_outline_without_diagonal_and_cull() {
        let f = Facing { mvp: Mat4::IDENTITY, front_face: FrontFace::Ccw, cull: None };
        let mut out = Vec::new();
        assert_eq!(outline(PrimitiveMode::Quads, &quad(), PolygonMode::Line, &f, false, &mut out), Some(Prim::Lines));
        let ids: Vec<f32> = out.iter().map(|v| v.color[0]).collect();
        assert_eq!(ids, [0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 0.0]);
        out.clear();
        let back = Facing { cull: Some(Face::Back), ..f };
        outline(PrimitiveMode::Quads, &quad(), PolygonMode::Line, &back, true, &mut out);
        assert!(out.iter().all(|v| v.color[0] == 3.0), "flat: the provoking vertex's colour");
        out.clear();
        let front = Facing { cull: Some(Face::Front), ..f };
        outline(PrimitiveMode::Quads, &quad(), PolygonMode::Point, &front, false, &mut out);
        assert!(out.is_empty(), "a CCW quad is front-facing and culled");
        assert_eq!(outline(PrimitiveMode::TriangleStrip, &quad(), PolygonMode::Line, &f, false, &mut out), None);
    }

    #[test]
    fn edge_flags_hide_the_edges_they_start() {
        let f = Facing { mvp: Mat4::IDENTITY, front_face: FrontFace::Ccw, cull: None };
        let mut v = quad();
        v[1].edge_flag = 0;
        let mut out = Vec::new();
        outline(PrimitiveMode::Quads, &v, PolygonMode::Line, &f, false, &mut out);
        let ids: Vec<f32> = out.iter().map(|v| v.color[0]).collect();
        assert_eq!(ids, [0.0, 1.0, 2.0, 3.0, 3.0, 0.0]);
        out.clear();
        outline(PrimitiveMode::Polygon, &v, PolygonMode::Point, &f, false, &mut out);
        assert_eq!(out.iter().map(|v| v.color[0]).collect::<Vec<_>>(), [0.0, 2.0, 3.0]);
        out.clear();
        outline(PrimitiveMode::QuadStrip, &v, PolygonMode::Point, &f, false, &mut out);
        assert_eq!(out.len(), 3, "quad strips apply the flags, as llvmpipe");
    }
}
