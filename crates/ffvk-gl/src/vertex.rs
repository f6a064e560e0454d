//! Vertex submission: immediate mode (glBegin/glEnd and the current attributes) and
//! client vertex arrays (the pointer calls, glDrawArrays / glDrawElements), both ending in
//! the same primitive assembly.

use glam::Vec4;

use crate::arrays::Which;
use crate::assemble::assemble_stippled;
use crate::cmd::{Prim, Vertex};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::PrimitiveMode;
use crate::lists::{set_tex, AttrMask, SET_COLOR, SET_EDGE_FLAG, SET_FOG_COORD, SET_NORMAL, SET_SECONDARY};
use crate::{ArrayData, GLenum, Gl};

/// A FLOAT client array as bytes (the `&[f32]` pointer calls).
fn float_bytes(data: &[f32]) -> Vec<u8> {
    data.iter().flat_map(|f| f.to_ne_bytes()).collect()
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
        gl::INDEX_ARRAY => c.index.enabled = on,
        gl::SECONDARY_COLOR_ARRAY => c.extra.secondary.enabled = on,
        gl::FOG_COORDINATE_ARRAY => c.extra.fog.enabled = on,
        gl::EDGE_FLAG_ARRAY => c.extra.edge.enabled = on,
        _ => ctx.set_error(gl::INVALID_ENUM),
    }
}

/// Assembles and records `verts` drawn with `mode` (immediate mode: a list being compiled
/// keeps the attributes it set itself).
pub(crate) fn draw_vertices<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex]) {
    draw_vertices_from(ctx, mode, verts, 0, false)
}

/// [`draw_vertices`] where enabled arrays supplied the attributes in `from_arrays`;
/// `indexed`: a glDrawElements-family draw, whose quads llvmpipe splits along q1–q3 (the
/// triangles sharing the provoking vertex, as in lists) also in smooth shading (measured:
/// `tests/tests/buffers.rs::quads_split_as_real_gl_in_every_draw`).
fn draw_vertices_from<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    from_arrays: AttrMask,
    indexed: bool,
) {
    if ctx.record_draw(mode, verts, from_arrays) {
        return;
    }
    draw_now(ctx, mode, verts, indexed)
}

/// The draw of `verts` once recorded (or not compiled): `listed` draws as a display list
/// executes it ([`draw_listed`]), otherwise as immediate mode does.
pub(crate) fn draw_unrecorded<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex], listed: bool) {
    if listed {
        listed_now(ctx, mode, verts)
    } else {
        draw_now(ctx, mode, verts, false)
    }
}

/// [`assemble_stippled`] with the triangles rotated for `first` (GL_FIRST_VERTEX_CONVENTION).
fn assemble_provoking(
    mode: PrimitiveMode,
    verts: &[Vertex],
    flat: bool,
    stipple: bool,
    first: bool,
    out: &mut Vec<Vertex>,
) -> crate::cmd::Prim {
    let start = out.len();
    let prim = assemble_stippled(mode, verts, flat, stipple, out);
    if first {
        crate::provoking::to_first(mode, &mut out[start..]);
    }
    prim
}

fn draw_now<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex], indexed: bool) {
    // GL_SELECT / GL_FEEDBACK: the primitives go to the CPU path, nothing is drawn.
    if ctx.select.diverts() {
        return crate::feedback::primitive(ctx, mode, verts);
    }
    let flat = indexed || ctx.raster.shade_model == crate::enums::ShadeModel::Flat;
    if cpu_polygons(ctx, mode, verts, flat, flat) {
        return;
    }
    let stipple = ctx.raster.lines.stipple;
    let first = ctx.raster.fixed.provoking_first;
    ctx.emit_with(|out| assemble_provoking(mode, verts, flat, stipple, first, out));
}

/// A draw executed from a display list. Mesa compiles a listed GL_QUADS quad as the two
/// triangles that share its provoking vertex (q1–q3 diagonal, measured on llvmpipe), in
/// smooth shading too, where immediate mode splits along q0–q2.
pub(crate) fn draw_listed<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex]) {
    if ctx.record_draw(mode, verts, 0) {
        return;
    }
    listed_now(ctx, mode, verts)
}

fn listed_now<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex]) {
    if ctx.select.diverts() {
        return crate::feedback::primitive(ctx, mode, verts);
    }
    let flat = ctx.raster.shade_model == crate::enums::ShadeModel::Flat;
    if cpu_polygons(ctx, mode, verts, flat, true) {
        return;
    }
    let stipple = ctx.raster.lines.stipple;
    let first = ctx.raster.fixed.provoking_first;
    ctx.emit_with(|out| assemble_provoking(mode, verts, true, stipple, first, out));
}

/// Polygons rasterised through the CPU front end: quads, quad strips and polygons in
/// polygon mode LINE or POINT are outlined (no triangulation diagonals), and so are
/// independent triangles with a GL_FALSE edge flag (the edges it starts are hidden), with
/// their LINE/POINT polygon offset applied on the CPU; per-face modes (FRONT ≠ BACK) of
/// any polygon primitive are split by facing (`polymode.rs`). Returns true when drawn.
/// `flat`: outlines take the provoking vertex's colour; `flat_split`: quads split as flat
/// and listed draws split them.
fn cpu_polygons<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    flat: bool,
    flat_split: bool,
) -> bool {
    cpu_polygons_sided(ctx, mode, verts, None, flat, flat_split)
}

/// [`cpu_polygons`] where `back` (two-sided lighting lit on the CPU, `matdraw.rs`) holds
/// the back-lit `verts`: each back-facing polygon takes those. Colours the rasteriser
/// would choose (two-sided lighting by facing, flat lighting by the provoking vertex)
/// cannot follow polygons drawn as lines and points, so such draws are lit on the CPU
/// here first.
pub(crate) fn cpu_polygons_sided<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    verts: &[Vertex],
    back: Option<&[Vertex]>,
    flat: bool,
    flat_split: bool,
) -> bool {
    use crate::enums::PolygonMode;
    let r = &ctx.raster;
    let pm = crate::polymode::effective(r);
    if pm == [PolygonMode::Fill; 2] {
        return false;
    }
    let hidden_edge = mode == PrimitiveMode::Triangles && verts.iter().any(|v| v.edge_flag == 0);
    let outlined =
        hidden_edge || matches!(mode, PrimitiveMode::Quads | PrimitiveMode::QuadStrip | PrimitiveMode::Polygon);
    let polygonal = !matches!(
        mode,
        PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop
    );
    let per_face = pm[0] != pm[1] && polygonal;
    if !(outlined || per_face) {
        return false;
    }
    if let Some(c) = ctx.capture {
        if c.paraboloid.is_some() {
            ctx.report(format_args!(
                "glPolygonMode LINE/POINT (or per-face modes) on polygons inside a paraboloid capture draws the \
                 triangulation's diagonals (and edges a GL_FALSE edge flag hides) too, every polygon in the front mode"
            ));
            return false;
        }
        if c.face.is_none() {
            // Facing and outlines are decided per face, each face drawn on its own.
            return crate::capture::each_face(ctx, |ctx| cpu_polygons_sided(ctx, mode, verts, back, flat, flat_split));
        }
    }
    let l = &ctx.lighting;
    let lit_by_raster = l.enabled && !ctx.prelit && (l.two_side || r.shade_model == crate::enums::ShadeModel::Flat);
    if lit_by_raster {
        let (front, back) = crate::matdraw::light(ctx, mode, verts, &[], ctx.lighting.material);
        ctx.prelit = true;
        ctx.dirty();
        let back = (!back.is_empty()).then_some(&back[..]);
        let drawn = cpu_polygons_sided(ctx, mode, &front, back, flat, flat_split);
        ctx.prelit = false;
        ctx.dirty();
        return drawn;
    }
    let t = &ctx.transform;
    let facing = crate::edges::Facing {
        mvp: t.projection.top() * t.modelview.top(),
        front_face: r.fixed.front_face,
        cull: r.cull_enabled.then_some(r.cull_face),
    };
    if per_face {
        return crate::polymode::draw(ctx, mode, verts, back, pm, &facing, flat, flat_split);
    }
    let offsets = crate::edges::Offsets::of(ctx);
    let offsets = offsets.any().then_some(offsets);
    // Outlined triangles take their last vertex's colour; under the first-vertex
    // convention rotate each (edges keep their flags) so that its first vertex is last.
    let rotate = |v: &[Vertex]| -> Vec<Vertex> { v.chunks_exact(3).flat_map(|t| [t[1], t[2], t[0]]).collect() };
    let rotated: Option<(Vec<Vertex>, Option<Vec<Vertex>>)> =
        (flat && mode == PrimitiveMode::Triangles && ctx.raster.fixed.provoking_first)
            .then(|| (rotate(verts), back.map(rotate)));
    let (verts, back) = match &rotated {
        Some((v, b)) => (&v[..], b.as_deref()),
        None => (verts, back),
    };
    ctx.emit_with(|out| {
        crate::edges::outline_offset(mode, verts, back, pm[0], &facing, flat, offsets.as_ref(), out)
            .unwrap_or(Prim::Lines)
    });
    true
}

/// Draws the enabled arrays at `indices`. Arrays that are disabled take the current value;
/// an index past an array's end is skipped with INVALID_OPERATION-free behaviour (GL leaves
/// it undefined; ffvk draws nothing for the whole call and logs).
pub(crate) fn draw_indexed<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: PrimitiveMode,
    indexed: bool,
    indices: impl IntoIterator<Item = u32>,
) {
    // Inside a list's glBegin (GL_COMPILE): GL's error is compiled, whatever the arrays.
    if ctx.immediate.mode.is_some() && ctx.compile_only() {
        ctx.record(|| crate::lists::ListOp::NotInBegin);
        return;
    }
    crate::arrays::report_mapped(ctx);
    let (c, bufs) = (&ctx.client, &ctx.buffers);
    if !c.vertex.enabled {
        // No vertices, but GL still compiles the call (its glBegin/glEnd pair, GL 2.1
        // §5.4): executed inside the caller's glBegin it is that glBegin's error.
        if ctx.compiling() {
            ctx.record_draw(mode, &[], 0);
        }
        return;
    }
    let cur = ctx.current;
    let mut from_arrays = 0;
    if c.color.enabled {
        from_arrays |= SET_COLOR;
    }
    if c.normal.enabled {
        from_arrays |= SET_NORMAL;
    }
    for (u, t) in c.tex.iter().enumerate() {
        if t.enabled {
            from_arrays |= set_tex(u);
        }
    }
    let (sec, fog) = (&c.extra.secondary, &c.extra.fog);
    if sec.enabled {
        from_arrays |= SET_SECONDARY;
    }
    if fog.enabled {
        from_arrays |= SET_FOG_COORD;
    }
    let edge = &c.extra.edge;
    if edge.enabled {
        from_arrays |= SET_EDGE_FLAG;
    }
    // Reuse the context's scratch array: no allocation per draw in the steady state.
    let mut verts = std::mem::take(&mut ctx.scratch);
    verts.clear();
    for i in indices {
        let i = i as usize;
        let Some(p) = c.vertex.get(i, [0.0, 0.0, 0.0, 1.0], bufs) else {
            ctx.report(format_args!("vertex index {i} is past the end of the vertex array; draw skipped"));
            ctx.scratch = verts;
            return;
        };
        let mut v = ctx.vertex_at(Vec4::from_array(p));
        if c.normal.enabled {
            let n = c.normal.get(i, [0.0; 4], bufs).unwrap_or([0.0; 4]);
            v.normal = [n[0], n[1], n[2]];
        }
        if c.color.enabled {
            v.color = c.color.get(i, [0.0, 0.0, 0.0, 1.0], bufs).unwrap_or(cur.color);
        }
        for (u, t) in c.tex.iter().enumerate() {
            if t.enabled {
                v.tex[u] = t.get(i, [0.0, 0.0, 0.0, 1.0], bufs).unwrap_or(cur.tex[u]);
            }
        }
        if sec.enabled {
            let s = sec.get(i, cur.secondary, bufs).unwrap_or(cur.secondary);
            v.secondary = [s[0], s[1], s[2]];
        }
        if fog.enabled {
            v.fog_coord = fog.get(i, [cur.fog_coord; 4], bufs).map_or(cur.fog_coord, |f| f[0]);
        }
        if edge.enabled {
            v.edge_flag = edge.get(i, [0.0; 4], bufs).map_or(cur.edge_flag, |e| e[0] != 0.0) as u32;
        }
        verts.push(v);
    }
    draw_vertices_from(ctx, mode, &verts, from_arrays, indexed);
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
    if ctx.refuse_in_begin() {
        return;
    }
    if count < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let mode = match crate::assemble::check_mode(mode) {
        Ok(m) => m,
        Err(e) => return mode_error(ctx, mode, e),
    };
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
    draw_indexed(ctx, mode, true, bytes.chunks_exact(size).take(n).map(index));
}

/// glBegin.
pub(crate) fn begin<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    // A glBegin nested in a list's glBegin: the error is compiled.
    if ctx.refuse_in_begin() {
        return;
    }
    // Mesa's order: an unknown mode, the draw framebuffer (checked at glBegin; the
    // primitive is then not begun), then GL_PATCHES' INVALID_OPERATION.
    let valid = crate::assemble::check_mode(mode);
    if valid == Err(gl::INVALID_ENUM) {
        // Compiled, the error is the list's (and, COMPILE_AND_EXECUTE, now too).
        if ctx.record(|| crate::lists::ListOp::BadBegin(mode)) {
            return;
        }
        return mode_error(ctx, mode, gl::INVALID_ENUM);
    }
    if !ctx.draw_framebuffer_ok() {
        return;
    }
    let mode = match valid {
        Ok(m) => m,
        Err(e) => return ctx.set_error(e),
    };
    ctx.immediate.mode = Some(mode);
    ctx.immediate.vertices.clear();
    ctx.immediate.materials.clear();
}

/// glEnd.
pub(crate) fn end<B: Backend>(ctx: &mut GlContext<B>) {
    let Some(mode) = ctx.immediate.mode.take() else {
        // Compiled without the list's own glBegin, it ends whatever primitive is open when
        // the list executes (GL_COMPILE: no error now).
        if ctx.record(|| crate::lists::ListOp::End) {
            return;
        }
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glEnd without glBegin"));
    };
    let verts = std::mem::take(&mut ctx.immediate.vertices);
    if ctx.immediate.materials.is_empty() {
        crate::vertex::draw_vertices(ctx, mode, &verts);
    } else {
        let (changes, start) = (std::mem::take(&mut ctx.immediate.materials), ctx.immediate.material_start);
        crate::matdraw::end(ctx, mode, &verts, &changes, start);
        ctx.immediate.materials = changes;
        ctx.immediate.materials.clear();
    }
    ctx.immediate.vertices = verts;
}

/// glVertex2f.
pub(crate) fn vertex2f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32) {
    ctx.vertex4f(x, y, 0.0, 1.0)
}

/// glVertex3f.
pub(crate) fn vertex3f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    ctx.vertex4f(x, y, z, 1.0)
}

/// glVertex4f.
pub(crate) fn vertex4f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32, w: f32) {
    // Outside Begin/End a vertex is ignored (GL leaves it undefined; Mesa drops it), but
    // a list compiles it: the list may be called between glBegin and glEnd.
    if ctx.immediate.mode.is_some() {
        let v = ctx.vertex_at(Vec4::new(x, y, z, w));
        ctx.immediate.vertices.push(v);
    } else {
        ctx.record(|| crate::lists::ListOp::Vertex([x, y, z, w]));
    }
}

/// glNormal3f.
pub(crate) fn normal3f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    ctx.record(|| crate::lists::ListOp::Normal([x, y, z]));
    ctx.current.normal = [x, y, z];
}

/// glColor3f.
pub(crate) fn color3f<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32) {
    ctx.color4f(r, g, b, 1.0)
}

/// glColor4f.
pub(crate) fn color4f<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32, a: f32) {
    ctx.record(|| crate::lists::ListOp::Color([r, g, b, a]));
    ctx.current.color = [r, g, b, a];
}

/// glColor4ub.
pub(crate) fn color4ub<B: Backend>(ctx: &mut GlContext<B>, r: u8, g: u8, b: u8, a: u8) {
    ctx.record(|| crate::lists::ListOp::Color([r, g, b, a].map(|c| c as f32 / 255.0)));
    ctx.current.color = [r, g, b, a].map(|c| c as f32 / 255.0);
}

/// glTexCoord1f.
pub(crate) fn tex_coord1f<B: Backend>(ctx: &mut GlContext<B>, s: f32) {
    ctx.record(|| crate::lists::ListOp::TexCoord(0, [s, 0.0, 0.0, 1.0]));
    ctx.current.tex[0] = [s, 0.0, 0.0, 1.0];
}

/// glTexCoord2f.
pub(crate) fn tex_coord2f<B: Backend>(ctx: &mut GlContext<B>, s: f32, t: f32) {
    ctx.record(|| crate::lists::ListOp::TexCoord(0, [s, t, 0.0, 1.0]));
    ctx.current.tex[0] = [s, t, 0.0, 1.0];
}

/// glTexCoord3f.
pub(crate) fn tex_coord3f<B: Backend>(ctx: &mut GlContext<B>, s: f32, t: f32, r: f32) {
    ctx.record(|| crate::lists::ListOp::TexCoord(0, [s, t, r, 1.0]));
    ctx.current.tex[0] = [s, t, r, 1.0];
}

/// glTexCoord4f.
pub(crate) fn tex_coord4f<B: Backend>(ctx: &mut GlContext<B>, s: f32, t: f32, r: f32, q: f32) {
    ctx.record(|| crate::lists::ListOp::TexCoord(0, [s, t, r, q]));
    ctx.current.tex[0] = [s, t, r, q];
}

/// glMultiTexCoord4f.
pub(crate) fn multi_tex_coord4f<B: Backend>(ctx: &mut GlContext<B>, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
    // Mesa takes the unit as `target & 7` and never raises an error here (ffvk has all
    // eight units, so every such index exists).
    let i = (unit & 7) as usize;
    ctx.record(|| crate::lists::ListOp::TexCoord(i, [s, t, r, q]));
    ctx.current.tex[i] = [s, t, r, q];
}

/// glEnableClientState.
pub(crate) fn enable_client_state<B: Backend>(ctx: &mut GlContext<B>, array: GLenum) {
    crate::vertex::client_state(ctx, array, true)
}

/// glDisableClientState.
pub(crate) fn disable_client_state<B: Backend>(ctx: &mut GlContext<B>, array: GLenum) {
    crate::vertex::client_state(ctx, array, false)
}

/// glVertexPointer (FLOAT client data).
pub(crate) fn vertex_pointer<B: Backend>(ctx: &mut GlContext<B>, size: i32, stride: i32, data: &[f32]) {
    let b = float_bytes(data);
    crate::arrays::pointer(ctx, Which::Vertex, size, gl::FLOAT, stride, ArrayData::Client(&b))
}

/// glNormalPointer (FLOAT client data).
pub(crate) fn normal_pointer<B: Backend>(ctx: &mut GlContext<B>, stride: i32, data: &[f32]) {
    let b = float_bytes(data);
    crate::arrays::pointer(ctx, Which::Normal, 3, gl::FLOAT, stride, ArrayData::Client(&b))
}

/// glColorPointer (FLOAT client data).
pub(crate) fn color_pointer<B: Backend>(ctx: &mut GlContext<B>, size: i32, stride: i32, data: &[f32]) {
    let b = float_bytes(data);
    crate::arrays::pointer(ctx, Which::Color, size, gl::FLOAT, stride, ArrayData::Client(&b))
}

/// glTexCoordPointer (FLOAT client data).
pub(crate) fn tex_coord_pointer<B: Backend>(ctx: &mut GlContext<B>, size: i32, stride: i32, data: &[f32]) {
    let b = float_bytes(data);
    crate::arrays::pointer(ctx, Which::TexCoord, size, gl::FLOAT, stride, ArrayData::Client(&b))
}

/// glClientActiveTexture.
pub(crate) fn client_active_texture<B: Backend>(ctx: &mut GlContext<B>, unit: GLenum) {
    if ctx.in_begin() {
        return;
    }
    let i = unit.wrapping_sub(gl::TEXTURE0) as usize;
    if i >= crate::state::UNITS {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    ctx.client.active = i;
}

/// Records `e` for a draw mode `check_mode` refused; the caller's location names the GL call.
#[track_caller]
fn mode_error<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, e: GLenum) {
    ctx.set_error_why(e, format_args!("mode {} is not a primitive mode", crate::debug::mode_label(mode)))
}

/// glDrawArrays.
pub(crate) fn draw_arrays<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, first: i32, count: i32) {
    if ctx.refuse_in_begin() {
        return;
    }
    if first < 0 || count < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let mode = match crate::assemble::check_mode(mode) {
        Ok(m) => m,
        Err(e) => return mode_error(ctx, mode, e),
    };
    // Mesa checks the framebuffer for every valid draw, empty ones included.
    if !ctx.draw_framebuffer_ok() {
        return;
    }
    crate::vertex::draw_indexed(ctx, mode, false, first as u32..(first as u32).saturating_add(count as u32));
}

/// glDrawElements (GL_UNSIGNED_INT indices).
pub(crate) fn draw_elements_u32<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, indices: &[u32]) {
    if ctx.refuse_in_begin() {
        return;
    }
    let mode = match crate::assemble::check_mode(mode) {
        Ok(m) => m,
        Err(e) => return ctx.set_error(e),
    };
    if !ctx.draw_framebuffer_ok() {
        return;
    }
    crate::vertex::draw_indexed(ctx, mode, true, indices.iter().copied());
}

/// glDrawElements (GL_UNSIGNED_SHORT indices).
pub(crate) fn draw_elements_u16<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, indices: &[u16]) {
    if ctx.refuse_in_begin() {
        return;
    }
    let mode = match crate::assemble::check_mode(mode) {
        Ok(m) => m,
        Err(e) => return ctx.set_error(e),
    };
    if !ctx.draw_framebuffer_ok() {
        return;
    }
    crate::vertex::draw_indexed(ctx, mode, true, indices.iter().map(|&i| i as u32));
}

/// glRect: glBegin(POLYGON), the four corners at z = 0, glEnd (GL 2.1 §2.11), so a list
/// compiles it as that polygon; inside glBegin/glEnd it is INVALID_OPERATION.
pub(crate) fn rect<B: Backend>(ctx: &mut GlContext<B>, x1: f32, y1: f32, x2: f32, y2: f32) {
    // Inside a list's glBegin the error is compiled (the nested glBegin's).
    if ctx.refuse_in_begin() {
        return;
    }
    ctx.begin(gl::POLYGON);
    for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
        ctx.vertex4f(x, y, 0.0, 1.0);
    }
    ctx.end();
}
