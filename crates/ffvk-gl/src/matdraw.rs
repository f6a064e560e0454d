//! glMaterial between glBegin and glEnd (GL 2.1 §2.14.2): each call changes the material
//! of the vertices that follow it, so one primitive is lit with several materials.
//!
//! ffvk's shaders read the material from the draw's uniforms, one per draw. A primitive
//! whose glBegin/glEnd (or whose display list's glBegin/glEnd) holds glMaterial calls is
//! lit here on the CPU instead, vertex by vertex with the material in effect at that
//! vertex (`cpu_vertex.rs`, the formulas of `glsl/lighting.glsl`), and drawn unlit with
//! those colours: one draw per primitive however many materials it has (programs call
//! glMaterial between nearly every vertex), and primitives without such calls keep the
//! GPU path. With two-sided lighting each polygon takes the front or the back colours of
//! its vertices by the sign of its window-space area, as GL decides facing; points and
//! lines take the front colours.

use glam::{Vec3, Vec4};

use crate::assemble::assemble;
use crate::cmd::{Prim, Vertex};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::cpu_vertex::VertexStage;
use crate::enums::{PrimitiveMode, ShadeModel};
use crate::state::Material;
use crate::GLenum;

/// One validated glMaterial call inside a primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MaterialChange {
    /// Index of the vertex it precedes (it applies to that vertex and the ones after).
    pub at: u32,
    /// Faces: bit 0 front, bit 1 back.
    pub faces: u8,
    /// The property (GL_AMBIENT … GL_COLOR_INDEXES).
    pub pname: GLenum,
    /// Its value (SHININESS in x; COLOR_INDEXES in xyz).
    pub value: Vec4,
}

impl MaterialChange {
    /// Writes the change into `mats` (front, back).
    pub(crate) fn apply(&self, mats: &mut [Material; 2]) {
        let v = self.value;
        for (f, m) in mats.iter_mut().enumerate() {
            if self.faces >> f & 1 == 0 {
                continue;
            }
            match self.pname {
                gl::AMBIENT => m.ambient = v,
                gl::DIFFUSE => m.diffuse = v,
                gl::SPECULAR => m.specular = v,
                gl::EMISSION => m.emission = v,
                gl::AMBIENT_AND_DIFFUSE => {
                    m.ambient = v;
                    m.diffuse = v;
                }
                gl::SHININESS => m.shininess = v.x,
                _ => m.color_indexes = [v.x, v.y, v.z],
            }
        }
    }
}

/// Whether `mode` draws polygons (facing applies).
fn polygons(mode: PrimitiveMode) -> bool {
    !matches!(mode, PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop)
}

/// glEnd of a primitive that had glMaterial calls (`start`: the materials before the
/// first of them): compiled into a list being built, then drawn.
pub(crate) fn end<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    changes: &[MaterialChange],
    start: [Material; 2],
) {
    if ctx.record_draw_materials(mode, verts, changes) {
        return;
    }
    draw(ctx, mode, verts, changes, start, false);
}

/// Draws `verts` lit vertex by vertex: the materials start as `start` and `changes`
/// apply from their vertex on. `listed`: executed from a display list (its quads split
/// as lists split them, `vertex::draw_listed`).
pub(crate) fn draw<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    changes: &[MaterialChange],
    start: [Material; 2],
    listed: bool,
) {
    if !ctx.lighting.enabled || ctx.select.diverts() {
        // Unlit, materials change nothing; selection and feedback light with the
        // primitive's last material (reported).
        if ctx.select.diverts() && ctx.lighting.enabled {
            ctx.report(format_args!(
                "glMaterial between glBegin and glEnd: GL_FEEDBACK colours use the primitive's last material"
            ));
        }
        return crate::vertex::draw_unrecorded(ctx, mode, verts, listed);
    }
    let (front, back) = light(ctx, mode, verts, changes, start);
    ctx.prelit = true;
    ctx.dirty();
    if back.is_empty() {
        crate::vertex::draw_unrecorded(ctx, mode, &front, listed);
    } else {
        // Facing is decided on the CPU: per face inside a cube capture.
        crate::capture::each_face(ctx, |ctx| {
            two_sided(ctx, mode, &front, &back, listed);
            true
        });
    }
    ctx.prelit = false;
    ctx.dirty();
}

/// `verts` lit on the CPU, each with the materials in effect at it (`start`, then
/// `changes` from their vertex on): the front-lit vertices and, with two-sided lighting
/// of polygons, the back-lit ones (empty otherwise).
pub(crate) fn light<B: Backend>(
    ctx: &GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    changes: &[MaterialChange],
    start: [Material; 2],
) -> (Vec<Vertex>, Vec<Vertex>) {
    let stage = VertexStage::new(ctx);
    let two_side = ctx.lighting.two_side && polygons(mode);
    let mut mats = start;
    let mut next = changes.iter().peekable();
    let mut front = Vec::with_capacity(verts.len());
    let mut back = Vec::with_capacity(if two_side { verts.len() } else { 0 });
    for (i, v) in verts.iter().enumerate() {
        while let Some(c) = next.next_if(|c| c.at as usize <= i) {
            c.apply(&mut mats);
        }
        let [f, b] = stage.lit(v, &mats);
        front.push(with_colors(v, f));
        if two_side {
            back.push(with_colors(v, b));
        }
    }
    (front, back)
}

/// `v` with the lit primary and secondary colours.
fn with_colors(v: &Vertex, (primary, secondary): (Vec4, Vec3)) -> Vertex {
    Vertex { color: primary.to_array(), secondary: secondary.to_array(), ..*v }
}

/// Polygons of two-sided lighting: assembled into triangles, each taking the back
/// colours where it faces back.
fn two_sided<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, front: &[Vertex], back: &[Vertex], listed: bool) {
    let flat = ctx.raster.shade_model == ShadeModel::Flat;
    // Outlined polygons (LINE/POINT on quads and polygons, edge flags, per-face modes)
    // take each polygon's front or back colours on the CPU as well.
    if crate::vertex::cpu_polygons_sided(ctx, mode, front, Some(back), flat, listed || flat) {
        return;
    }
    let r = &ctx.raster;
    let flat = listed || flat;
    let t = &ctx.transform;
    let facing = crate::edges::Facing {
        mvp: t.projection.top() * t.modelview.top(),
        front_face: r.fixed.front_face,
        cull: None,
    };
    let mut back_tris = Vec::new();
    assemble(mode, back, flat, &mut back_tris);
    let provoking_first = r.fixed.provoking_first;
    if provoking_first {
        crate::provoking::to_first(mode, &mut back_tris);
    }
    ctx.emit_with(|out| {
        let first = out.len();
        let prim = assemble(mode, front, flat, out);
        if provoking_first {
            crate::provoking::to_first(mode, &mut out[first..]);
        }
        if prim == Prim::Triangles {
            for (tri, b) in out[first..].chunks_exact_mut(3).zip(back_tris.chunks_exact(3)) {
                if !facing.front(tri) {
                    tri.copy_from_slice(b);
                }
            }
        }
        prim
    });
}
