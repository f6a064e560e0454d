//! Vertex submission: immediate mode and client vertex arrays (glDrawArrays /
//! glDrawElements), both ending in the same primitive assembly.

use glam::Vec4;

use crate::assemble::assemble;
use crate::cmd::Vertex;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::ClientArray;
use crate::GLenum;

/// Stores a copied client array (stride in bytes → floats).
pub(crate) fn set_array(a: &mut ClientArray, size: i32, stride: i32, data: &[f32]) {
    a.size = size as usize;
    a.stride = stride as usize / 4;
    a.data.clear();
    a.data.extend_from_slice(data);
}

/// glEnable/DisableClientState.
pub(crate) fn client_state<B: Backend>(ctx: &mut GlContext<B>, array: GLenum, on: bool) {
    if ctx.in_begin() {
        return;
    }
    let c = &mut ctx.client;
    match array {
        gl::VERTEX_ARRAY => c.vertex.enabled = on,
        gl::NORMAL_ARRAY => c.normal.enabled = on,
        gl::COLOR_ARRAY => c.color.enabled = on,
        gl::TEXTURE_COORD_ARRAY => c.tex[c.active].enabled = on,
        gl::INDEX_ARRAY | gl::EDGE_FLAG_ARRAY => {}
        _ => ctx.set_error(gl::INVALID_ENUM),
    }
}

/// Assembles and records `verts` drawn with `mode`.
pub(crate) fn draw_vertices<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, verts: &[Vertex]) {
    if ctx.record(|| crate::lists::ListOp::Draw(mode, verts.to_vec())) {
        return;
    }
    let flat = ctx.raster.shade_model == crate::enums::ShadeModel::Flat;
    ctx.emit_with(|out| assemble(mode, verts, flat, out));
}

/// Draws the enabled arrays at `indices`. Arrays that are disabled take the current value;
/// an index past an array's end is skipped with INVALID_OPERATION-free behaviour (GL leaves
/// it undefined; ffvk draws nothing for the whole call and logs).
pub(crate) fn draw_indexed<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, indices: impl IntoIterator<Item = u32>) {
    let c = &ctx.client;
    if !c.vertex.enabled {
        return;
    }
    let cur = ctx.current;
    // Reuse the context's scratch array: no allocation per draw in the steady state.
    let mut verts = std::mem::take(&mut ctx.scratch);
    verts.clear();
    for i in indices {
        let i = i as usize;
        let Some(p) = c.vertex.get(i, [0.0, 0.0, 0.0, 1.0]) else {
            log::warn!("ffvk: vertex index {i} is past the end of the vertex array; draw skipped");
            ctx.scratch = verts;
            return;
        };
        let mut v = ctx.vertex_at(Vec4::from_array(p));
        if c.normal.enabled {
            let n = c.normal.get(i, [0.0; 4]).unwrap_or([0.0; 4]);
            v.normal = [n[0], n[1], n[2]];
        }
        if c.color.enabled {
            v.color = c.color.get(i, [0.0, 0.0, 0.0, 1.0]).unwrap_or(cur.color);
        }
        for (u, t) in c.tex.iter().enumerate() {
            if t.enabled {
                v.tex[u] = t.get(i, [0.0, 0.0, 0.0, 1.0]).unwrap_or(cur.tex[u]);
            }
        }
        verts.push(v);
    }
    draw_vertices(ctx, mode, &verts);
    ctx.scratch = verts;
}

/// glDrawElements with GL's index type over raw index bytes (Mesa's order of checks:
/// count, mode, framebuffer, type).
pub(crate) fn draw_elements_typed<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: GLenum,
    count: i32,
    ty: GLenum,
    bytes: &[u8],
) {
    if ctx.in_begin() {
        return;
    }
    if count < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if let Err(e) = crate::assemble::check_mode(mode) {
        return ctx.set_error(e);
    }
    // Mesa validates the draw state (the framebuffer) with the mode, before the type.
    if !ctx.draw_framebuffer_ok() {
        return;
    }
    let size = match ty {
        gl::UNSIGNED_BYTE => 1,
        gl::UNSIGNED_SHORT => 2,
        gl::UNSIGNED_INT => 4,
        _ => return ctx.set_error(gl::INVALID_ENUM),
    };
    let n = count as usize;
    if bytes.len() / size < n {
        // Real GL would read past the client's indices; refuse instead (as for pixels).
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let index = move |c: &[u8]| match c.len() {
        1 => u32::from(c[0]),
        2 => u32::from(u16::from_ne_bytes([c[0], c[1]])),
        _ => u32::from_ne_bytes([c[0], c[1], c[2], c[3]]),
    };
    draw_indexed(ctx, mode, bytes.chunks_exact(size).take(n).map(index));
}
