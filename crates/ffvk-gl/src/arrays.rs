//! Vertex arrays of every GL type, in client memory or buffer objects (GL 1.1–1.5):
//! the typed pointer calls, glInterleavedArrays, glArrayElement, glDrawRangeElements,
//! glMultiDraw*, glGetPointerv and the array queries of glGet (GL 2.1 table 6.6–6.8).
//!
//! None of these is compiled into a display list except what they draw: a draw compiles
//! the vertices it dereferences (GL 2.1 §5.4), through [`crate::vertex`].

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{ArrayType, IndexType, InterleavedFormat};
use crate::state::ClientArray;
use crate::{ArrayData, GLenum};

/// Which fixed-function array a pointer call sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Which {
    Vertex,
    Normal,
    Color,
    /// The client-active unit's texture coordinates.
    TexCoord,
    /// GL_SECONDARY_COLOR_ARRAY (GL 1.4).
    Secondary,
    /// GL_FOG_COORDINATE_ARRAY (GL 1.4).
    FogCoord,
    /// GL_EDGE_FLAG_ARRAY (GLboolean bytes).
    EdgeFlag,
}

impl Which {
    /// GL 2.1 table 2.4: sizes and types each array takes.
    fn accepts(self, size: i32, ty: ArrayType) -> (bool, bool) {
        use ArrayType as T;
        let ty_ok = match self {
            Which::Vertex | Which::TexCoord => matches!(ty, T::Short | T::Int | T::Float | T::Double),
            Which::Normal => matches!(ty, T::Byte | T::Short | T::Int | T::Float | T::Double),
            Which::Color | Which::Secondary => true,
            Which::FogCoord => matches!(ty, T::Float | T::Double),
            Which::EdgeFlag => ty == T::UnsignedByte,
        };
        let size_ok = match self {
            Which::Vertex => (2..=4).contains(&size),
            Which::Normal => size == 3,
            Which::Color => (3..=4).contains(&size),
            Which::TexCoord => (1..=4).contains(&size),
            // Mesa takes 3 or 4 (GL 2.1 says 3; the fourth is never read).
            Which::Secondary => (3..=4).contains(&size),
            Which::FogCoord | Which::EdgeFlag => size == 1,
        };
        (ty_ok, size_ok)
    }
}

fn array<B: Backend>(ctx: &mut GlContext<B>, which: Which) -> &mut ClientArray {
    let c = &mut ctx.client;
    match which {
        Which::Vertex => &mut c.vertex,
        Which::Normal => &mut c.normal,
        Which::Color => &mut c.color,
        Which::TexCoord => &mut c.tex[c.active],
        Which::Secondary => &mut c.extra.secondary,
        Which::FogCoord => &mut c.extra.fog,
        Which::EdgeFlag => &mut c.extra.edge,
    }
}

/// gl*Pointer: Mesa's order of checks (stride, type, size), then the array takes the
/// layout and, for an offset, the current ARRAY_BUFFER binding.
pub(crate) fn pointer<B: Backend>(
    ctx: &mut GlContext<B>,
    which: Which,
    size: i32,
    ty: GLenum,
    stride: i32,
    data: ArrayData<'_>,
) {
    if ctx.in_begin() {
        return;
    }
    if stride < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Ok(t) = ArrayType::try_from(ty) else { return ctx.set_error(gl::INVALID_ENUM) };
    let (ty_ok, size_ok) = which.accepts(size, t);
    if !ty_ok {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if !size_ok {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let bound = ctx.buffers.array;
    if let (ArrayData::Offset(o), 0) = (data, bound) {
        ctx.report(format_args!(
            "array pointer {o:#x} given as an offset with no ARRAY_BUFFER bound: the array reads nothing"
        ));
    }
    let a = array(ctx, which);
    a.size = size as usize;
    a.ty = t;
    a.stride = stride as usize;
    a.normalized = matches!(which, Which::Normal | Which::Color | Which::Secondary);
    a.client.clear();
    match data {
        ArrayData::Client(b) => {
            a.buffer = 0;
            a.offset = 0;
            a.client.extend_from_slice(b);
        }
        ArrayData::Offset(o) => {
            a.buffer = bound;
            a.offset = o;
        }
    }
}

/// Offsets `data` by `by` bytes (an interleaved block's components).
fn advance(data: ArrayData<'_>, by: usize) -> ArrayData<'_> {
    match data {
        ArrayData::Client(b) => ArrayData::Client(b.get(by..).unwrap_or(&[])),
        ArrayData::Offset(o) => ArrayData::Offset(o.saturating_add(by)),
    }
}

/// glInterleavedArrays (GL 2.1 §2.8: enables exactly the arrays of the format, for the
/// client-active texture unit, and sets their pointers).
pub(crate) fn interleaved<B: Backend>(ctx: &mut GlContext<B>, format: GLenum, stride: i32, data: ArrayData<'_>) {
    if ctx.in_begin() {
        return;
    }
    if stride < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Ok(f) = InterleavedFormat::try_from(format) else { return ctx.set_error(gl::INVALID_ENUM) };
    let l = f.layout();
    let (pc, pn, pv, packed) = l.offsets();
    let stride = if stride == 0 { packed as i32 } else { stride };
    let unit = ctx.client.active;
    let c = &mut ctx.client;
    c.tex[unit].enabled = l.tex > 0;
    c.color.enabled = l.color > 0;
    c.normal.enabled = l.normal;
    c.vertex.enabled = true;
    if l.tex > 0 {
        pointer(ctx, Which::TexCoord, l.tex as i32, gl::FLOAT, stride, data);
    }
    if l.color > 0 {
        let ty = if l.color_ubyte { gl::UNSIGNED_BYTE } else { gl::FLOAT };
        pointer(ctx, Which::Color, l.color as i32, ty, stride, advance(data, pc));
    }
    if l.normal {
        pointer(ctx, Which::Normal, 3, gl::FLOAT, stride, advance(data, pn));
    }
    pointer(ctx, Which::Vertex, l.vertex as i32, gl::FLOAT, stride, advance(data, pv));
}

/// Reports a draw that reads a mapped buffer: GL 2.1 leaves it undefined (Mesa draws
/// without an error); ffvk draws the store as it was when mapped, since the mapping is a
/// copy until glUnmapBuffer.
pub(crate) fn report_mapped<B: Backend>(ctx: &mut GlContext<B>) {
    let b = &ctx.buffers;
    let c = &ctx.client;
    let arrays = [&c.vertex, &c.normal, &c.color].into_iter().chain(c.tex.iter());
    let arrays = arrays.chain([&c.extra.secondary, &c.extra.fog, &c.extra.edge]);
    let mapped = arrays.filter(|a| a.enabled && a.buffer != 0).any(|a| b.is_mapped(a.buffer));
    if mapped {
        ctx.report(format_args!(
            "a draw reads a mapped buffer: it sees the contents of glMapBuffer time, not the writes since"
        ));
    }
}

/// glArrayElement: the enabled arrays' element `i` as the attribute calls, vertex last
/// (so a list being compiled records them and a glBegin/glEnd pair collects the vertex).
pub(crate) fn array_element<B: Backend>(ctx: &mut GlContext<B>, i: i32) {
    if i < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let i = i as usize;
    let (c, b) = (&ctx.client, &ctx.buffers);
    let normal = c.normal.enabled.then(|| c.normal.get(i, [0.0; 4], b)).flatten();
    let color = c.color.enabled.then(|| c.color.get(i, [0.0, 0.0, 0.0, 1.0], b)).flatten();
    let tex: Vec<(usize, [f32; 4])> = (0..c.tex.len())
        .filter(|&u| c.tex[u].enabled)
        .filter_map(|u| Some((u, c.tex[u].get(i, [0.0, 0.0, 0.0, 1.0], b)?)))
        .collect();
    let (sec, fog) = (&c.extra.secondary, &c.extra.fog);
    let secondary = sec.enabled.then(|| sec.get(i, [0.0, 0.0, 0.0, 1.0], b)).flatten();
    let fog = fog.enabled.then(|| fog.get(i, [0.0; 4], b)).flatten();
    let edge = &c.extra.edge;
    let edge = edge.enabled.then(|| edge.get(i, [0.0; 4], b)).flatten();
    let vertex = c.vertex.enabled.then(|| c.vertex.get(i, [0.0, 0.0, 0.0, 1.0], b));
    if let Some(None) = vertex {
        return ctx.report(format_args!("glArrayElement({i}) is past the end of the vertex array; skipped"));
    }
    if let Some(n) = normal {
        crate::vertex::normal3f(ctx, n[0], n[1], n[2]);
    }
    if let Some(c) = color {
        crate::vertex::color4f(ctx, c[0], c[1], c[2], c[3]);
    }
    for (u, t) in tex {
        crate::vertex::multi_tex_coord4f(ctx, gl::TEXTURE0 + u as u32, t[0], t[1], t[2], t[3]);
    }
    if let Some(s) = secondary {
        crate::seccolor::secondary_color3f(ctx, s[0], s[1], s[2]);
    }
    if let Some(f) = fog {
        crate::seccolor::fog_coord_f(ctx, f[0]);
    }
    if let Some(e) = edge {
        crate::edges::edge_flag(ctx, e[0] != 0.0);
    }
    if let Some(Some(p)) = vertex {
        crate::vertex::vertex4f(ctx, p[0], p[1], p[2], p[3]);
    }
}

/// glDrawElements' index bytes: the client's, or the bound ELEMENT_ARRAY_BUFFER's from the
/// offset (None, reported, when no element buffer is bound).
pub(crate) fn index_bytes<'a, B: Backend>(ctx: &'a mut GlContext<B>, indices: ArrayData<'a>) -> Option<&'a [u8]> {
    match indices {
        ArrayData::Client(b) => Some(b),
        ArrayData::Offset(o) => {
            let e = ctx.buffers.element;
            if e == 0 {
                ctx.report(format_args!("indices at offset {o:#x} with no ELEMENT_ARRAY_BUFFER bound; draw skipped"));
                return None;
            }
            if ctx.buffers.is_mapped(e) {
                ctx.report(format_args!("the element buffer is mapped: indices of glMapBuffer time are drawn"));
            }
            Some(ctx.buffers.data(e).map_or(&[][..], |d| d.get(o..).unwrap_or(&[])))
        }
    }
}

/// glDrawElements from client bytes or the element buffer.
pub(crate) fn draw_elements<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: GLenum,
    count: i32,
    ty: GLenum,
    indices: ArrayData<'_>,
) {
    if let ArrayData::Client(b) = indices {
        return crate::vertex::draw_elements_typed(ctx, mode, count, ty, b);
    }
    // The element buffer's bytes are copied out so the draw can borrow the context.
    let Some(bytes) = index_bytes(ctx, indices) else { return };
    let n = count.max(0) as usize;
    let take = IndexType::try_from(ty).map_or(0, |t| match t {
        IndexType::UnsignedByte => 1,
        IndexType::UnsignedShort => 2,
        IndexType::UnsignedInt => 4,
    });
    let bytes = bytes[..bytes.len().min(n.saturating_mul(take))].to_vec();
    crate::vertex::draw_elements_typed(ctx, mode, count, ty, &bytes)
}

/// glDrawRangeElements.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw_range_elements<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: GLenum,
    start: u32,
    end: u32,
    count: i32,
    ty: GLenum,
    indices: ArrayData<'_>,
) {
    if ctx.refuse_in_begin() {
        return;
    }
    if end < start {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    draw_elements(ctx, mode, count, ty, indices)
}

/// glMultiDrawArrays: every count is checked before anything is drawn (as Mesa).
pub(crate) fn multi_draw_arrays<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, first: &[i32], count: &[i32]) {
    if ctx.refuse_in_begin() {
        return;
    }
    let n = first.len().min(count.len());
    if count[..n].iter().any(|&c| c < 0) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    for (&f, &c) in first.iter().zip(count) {
        crate::vertex::draw_arrays(ctx, mode, f, c);
    }
}

/// glMultiDrawElements.
pub(crate) fn multi_draw_elements<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: GLenum,
    count: &[i32],
    ty: GLenum,
    indices: &[ArrayData<'_>],
) {
    if ctx.refuse_in_begin() {
        return;
    }
    let n = count.len().min(indices.len());
    if count[..n].iter().any(|&c| c < 0) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    for (&c, &i) in count.iter().zip(indices) {
        draw_elements(ctx, mode, c, ty, i);
    }
}

/// glGetPointerv.
pub(crate) fn get_pointer<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum) -> Option<usize> {
    if ctx.in_begin() {
        return None;
    }
    let c = &ctx.client;
    let a = match pname {
        gl::VERTEX_ARRAY_POINTER => &c.vertex,
        gl::NORMAL_ARRAY_POINTER => &c.normal,
        gl::COLOR_ARRAY_POINTER => &c.color,
        gl::TEXTURE_COORD_ARRAY_POINTER => &c.tex[c.active],
        gl::SECONDARY_COLOR_ARRAY_POINTER => &c.extra.secondary,
        gl::FOG_COORDINATE_ARRAY_POINTER => &c.extra.fog,
        gl::EDGE_FLAG_ARRAY_POINTER => &c.extra.edge,
        // Arrays and buffers ffvk accepts but never reads: their pointers stay GL's 0.
        gl::INDEX_ARRAY_POINTER | gl::FEEDBACK_BUFFER_POINTER | gl::SELECTION_BUFFER_POINTER => return Some(0),
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            return None;
        }
    };
    (a.buffer != 0 || a.client.is_empty()).then_some(a.offset)
}

/// The array and buffer-binding values of glGet (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let c = &ctx.client;
    let b = &ctx.buffers;
    let t = &c.tex[c.active];
    let one = |v: usize| Some(vec![v as f32]);
    let ty = |a: &ClientArray| Some(vec![a.ty.gl() as f32]);
    match pname {
        gl::ARRAY_BUFFER_BINDING => one(b.array as usize),
        gl::ELEMENT_ARRAY_BUFFER_BINDING => one(b.element as usize),
        gl::PIXEL_PACK_BUFFER_BINDING => one(b.pack as usize),
        gl::PIXEL_UNPACK_BUFFER_BINDING => one(b.unpack as usize),
        gl::VERTEX_ARRAY_BUFFER_BINDING => one(c.vertex.buffer as usize),
        gl::NORMAL_ARRAY_BUFFER_BINDING => one(c.normal.buffer as usize),
        gl::COLOR_ARRAY_BUFFER_BINDING => one(c.color.buffer as usize),
        gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING => one(t.buffer as usize),
        gl::VERTEX_ARRAY_SIZE => one(c.vertex.size),
        gl::VERTEX_ARRAY_TYPE => ty(&c.vertex),
        gl::VERTEX_ARRAY_STRIDE => one(c.vertex.stride),
        gl::NORMAL_ARRAY_TYPE => ty(&c.normal),
        gl::NORMAL_ARRAY_STRIDE => one(c.normal.stride),
        gl::COLOR_ARRAY_SIZE => one(c.color.size),
        gl::COLOR_ARRAY_TYPE => ty(&c.color),
        gl::COLOR_ARRAY_STRIDE => one(c.color.stride),
        gl::TEXTURE_COORD_ARRAY_SIZE => one(t.size),
        gl::TEXTURE_COORD_ARRAY_TYPE => ty(t),
        gl::TEXTURE_COORD_ARRAY_STRIDE => one(t.stride),
        gl::LIST_BASE => Some(vec![ctx.lists.base as f32]),
        // llvmpipe's values (Mesa's defaults for a driver without a preference).
        gl::MAX_ELEMENTS_VERTICES | gl::MAX_ELEMENTS_INDICES => one(MAX_ELEMENTS),
        _ => None,
    }
}

/// GL_MAX_ELEMENTS_VERTICES / INDICES (checked against llvmpipe by a test).
const MAX_ELEMENTS: usize = 3000;
