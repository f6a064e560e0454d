//! GL 1.5 buffer objects: glGenBuffers … glGetBufferParameteriv.
//!
//! A buffer's store is CPU memory owned by the context. Vertex arrays that point into an
//! ARRAY_BUFFER and indices in an ELEMENT_ARRAY_BUFFER are read from it at draw time, the
//! way client arrays are, and pulled into the frame's vertex stream with them; so
//! glBufferSubData between draws needs no synchronisation. None of these calls is compiled
//! into a display list (GL 2.1 §5.4: they are client or object state).
//!
//! glMapBuffer is copy-in/copy-out for the Rust API: [`map`] returns a copy of the store
//! and marks the buffer mapped; [`unmap`] takes back what the program wrote (for
//! WRITE_ONLY and READ_WRITE maps). The C library (ffvk-libgl) keeps that copy alive and
//! hands its address to the program.

use std::collections::HashMap;

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{BufferAccess, BufferParam, BufferTarget, BufferUsage};
use crate::GLenum;

/// One buffer object.
#[derive(Clone, Debug)]
pub(crate) struct BufferObject {
    /// The data store (BUFFER_SIZE = its length).
    pub(crate) data: Vec<u8>,
    /// GL_BUFFER_USAGE.
    pub(crate) usage: BufferUsage,
    /// GL_BUFFER_ACCESS (READ_WRITE until first mapped, as GL's initial value).
    pub(crate) access: BufferAccess,
    /// GL_BUFFER_MAPPED.
    pub(crate) mapped: bool,
    /// The mapping's range (GL_BUFFER_MAP_OFFSET, GL_BUFFER_MAP_LENGTH) and
    /// GL_BUFFER_ACCESS_FLAGS (ARB_map_buffer_range; 0 while unmapped).
    pub(crate) map: crate::maprange::MapRange,
}

impl BufferObject {
    /// The object's parameters without its store.
    fn clone_meta(&self) -> Self {
        Self { data: Vec::new(), ..*self }
    }
}

impl Default for BufferObject {
    fn default() -> Self {
        Self {
            data: Vec::new(),
            usage: BufferUsage::StaticDraw,
            access: BufferAccess::ReadWrite,
            mapped: false,
            map: crate::maprange::MapRange::default(),
        }
    }
}

/// Buffer names, objects and the four binding points.
#[derive(Clone, Debug, Default)]
pub(crate) struct Buffers {
    /// Generated names; `None` until first bound (glIsBuffer is false until then).
    objects: HashMap<u32, Option<BufferObject>>,
    next_name: u32,
    /// GL_ARRAY_BUFFER_BINDING.
    pub(crate) array: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub(crate) element: u32,
    /// GL_PIXEL_PACK_BUFFER_BINDING.
    pub(crate) pack: u32,
    /// GL_PIXEL_UNPACK_BUFFER_BINDING.
    pub(crate) unpack: u32,
}

impl Buffers {
    /// The store of buffer `name` (None for 0 or a name without an object).
    pub(crate) fn data(&self, name: u32) -> Option<&[u8]> {
        self.objects.get(&name)?.as_ref().map(|o| o.data.as_slice())
    }

    /// The store of buffer `name`, writable (glGetTexImage into a pack buffer).
    pub(crate) fn data_mut(&mut self, name: u32) -> Option<&mut Vec<u8>> {
        self.objects.get_mut(&name)?.as_mut().map(|o| &mut o.data)
    }

    /// Whether `name` is a buffer that is mapped (a draw must not read it: INVALID_OPERATION).
    pub(crate) fn is_mapped(&self, name: u32) -> bool {
        self.objects.get(&name).and_then(Option::as_ref).is_some_and(|o| o.mapped)
    }

    fn binding(&mut self, t: BufferTarget) -> &mut u32 {
        match t {
            BufferTarget::ArrayBuffer => &mut self.array,
            BufferTarget::ElementArrayBuffer => &mut self.element,
            BufferTarget::PixelPackBuffer => &mut self.pack,
            BufferTarget::PixelUnpackBuffer => &mut self.unpack,
        }
    }
}

/// The object bound to `target` for a call that needs one: INVALID_ENUM for an unknown
/// target, INVALID_OPERATION when 0 is bound.
pub(crate) fn bound<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) -> Option<&mut BufferObject> {
    let Ok(t) = BufferTarget::try_from(target) else {
        ctx.set_error(gl::INVALID_ENUM);
        return None;
    };
    let name = *ctx.buffers.binding(t);
    if name == 0 {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("no buffer object is bound to the target"));
        return None;
    }
    ctx.buffers.objects.get_mut(&name).and_then(Option::as_mut)
}

/// glGenBuffers.
pub(crate) fn gen<B: Backend>(ctx: &mut GlContext<B>, n: i32) -> Vec<u32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    if n < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return Vec::new();
    }
    let n = n as usize;
    let b = &mut ctx.buffers;
    let names = crate::alloc::room_for(b.objects.len(), n)
        .then(|| crate::alloc::try_with_capacity(n, crate::alloc::MAX_NAMES))
        .flatten()
        .filter(|_| b.objects.try_reserve(n).is_ok());
    let Some(mut names) = names else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    };
    while names.len() < n {
        b.next_name = b.next_name.wrapping_add(1).max(1);
        if let std::collections::hash_map::Entry::Vacant(e) = b.objects.entry(b.next_name) {
            e.insert(None);
            names.push(b.next_name);
        }
    }
    names
}

/// glDeleteBuffers: unused names and 0 are ignored; a deleted buffer is unbound from every
/// binding point and from the vertex arrays that point into it (GL 2.1 §2.9).
pub(crate) fn delete<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    if ctx.in_begin() {
        return;
    }
    for &n in names.iter().filter(|&&n| n != 0) {
        if ctx.buffers.objects.remove(&n).is_none() {
            continue;
        }
        let b = &mut ctx.buffers;
        for bind in [&mut b.array, &mut b.element, &mut b.pack, &mut b.unpack] {
            if *bind == n {
                *bind = 0;
            }
        }
        ctx.client.for_each_array(|a| a.unbind_buffer(n));
    }
}

/// glIsBuffer.
pub(crate) fn is<B: Backend>(ctx: &mut GlContext<B>, name: u32) -> bool {
    if ctx.in_begin() {
        return false;
    }
    ctx.buffers.objects.get(&name).is_some_and(Option::is_some)
}

/// glBindBuffer: a new name gets an object on first bind (a name never generated too, as
/// GL 2.1 allows).
pub(crate) fn bind<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, name: u32) {
    if ctx.in_begin() {
        return;
    }
    let Ok(t) = BufferTarget::try_from(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    if name != 0 {
        let slot = ctx.buffers.objects.entry(name).or_insert(None);
        slot.get_or_insert_with(BufferObject::default);
    }
    *ctx.buffers.binding(t) = name;
}

/// glBufferData (`data` None = undefined contents, zeros here).
pub(crate) fn data<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    size: isize,
    data: Option<&[u8]>,
    usage: GLenum,
) {
    if ctx.in_begin() {
        return;
    }
    // Mesa's order: target, bound, size, usage.
    if bound(ctx, target).is_none() {
        return;
    }
    if size < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Ok(usage) = BufferUsage::try_from(usage) else { return ctx.set_error(gl::INVALID_ENUM) };
    let size = size as usize;
    if data.is_some_and(|d| d.len() < size) {
        // C would read past the program's data; refuse rather than invent bytes.
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("size {size} exceeds the data given"));
    }
    let Some(store) = crate::alloc::try_zeroed(size) else { return ctx.set_error(gl::OUT_OF_MEMORY) };
    let Some(o) = ctx.buffers_bound_mut(target) else { return };
    // GL 2.1 §2.9.1: glBufferData on a mapped buffer unmaps it first.
    o.mapped = false;
    o.access = BufferAccess::ReadWrite;
    o.map = crate::maprange::MapRange::default();
    o.data = store;
    if let Some(d) = data {
        o.data.copy_from_slice(&d[..size]);
    }
    o.usage = usage;
}

/// The range `[offset, offset + len)` of the bound store for a sub-data call, with GL's
/// errors (INVALID_VALUE outside the store, INVALID_OPERATION while mapped — for a write,
/// as Mesa, only while the mapping overlaps the range).
fn range<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    offset: isize,
    len: isize,
    write: bool,
) -> Option<&mut [u8]> {
    // Mesa's order: target, bound, then the range.
    let o = bound(ctx, target)?;
    let size = o.data.len();
    let (m, end) = (o.map, offset.saturating_add(len).max(0) as usize);
    let apart = write && (end <= m.offset || offset.max(0) as usize >= m.offset + m.length);
    let mapped = o.mapped && !apart;
    if offset < 0 || len < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return None;
    }
    let (offset, len) = (offset as usize, len as usize);
    let end = offset.checked_add(len).filter(|&e| e <= size);
    match end {
        None => {
            ctx.set_error(gl::INVALID_VALUE);
            None
        }
        Some(_) if mapped => {
            ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the buffer is mapped"));
            None
        }
        Some(end) => ctx.buffers_bound_mut(target).map(|o| &mut o.data[offset..end]),
    }
}

impl<B: Backend> GlContext<B> {
    /// The object bound to `target` (no error recorded).
    fn buffers_bound_mut(&mut self, target: GLenum) -> Option<&mut BufferObject> {
        let t = BufferTarget::try_from(target).ok()?;
        let name = *self.buffers.binding(t);
        self.buffers.objects.get_mut(&name).and_then(Option::as_mut)
    }
}

/// glBufferSubData.
pub(crate) fn sub_data<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, offset: isize, data: &[u8]) {
    if ctx.in_begin() {
        return;
    }
    let len = isize::try_from(data.len()).unwrap_or(isize::MAX);
    if let Some(dst) = range(ctx, target, offset, len, true) {
        dst.copy_from_slice(data);
    }
}

/// glGetBufferSubData.
pub(crate) fn get_sub_data<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, offset: isize, size: isize) -> Vec<u8> {
    if ctx.in_begin() {
        return Vec::new();
    }
    range(ctx, target, offset, size, false).map(|s| s.to_vec()).unwrap_or_default()
}

/// glMapBuffer: a copy of the store (see the module docs).
pub(crate) fn map<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, access: GLenum) -> Option<Vec<u8>> {
    if ctx.in_begin() {
        return None;
    }
    // Mesa's order: access, target, bound, mapped.
    let Ok(access) = BufferAccess::try_from(access) else {
        ctx.set_error(gl::INVALID_ENUM);
        return None;
    };
    let o = bound(ctx, target)?;
    if o.mapped {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the buffer is already mapped"));
        return None;
    }
    o.mapped = true;
    o.access = access;
    o.map = crate::maprange::MapRange::whole(access, o.data.len());
    Some(o.data.clone())
}

/// glUnmapBuffer: `written` is what the program left in the mapping (ignored for a
/// READ_ONLY map); returns GL's TRUE (the store is never lost here).
pub(crate) fn unmap<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, written: Option<&[u8]>) -> bool {
    if ctx.in_begin() {
        return false;
    }
    let Some(o) = bound(ctx, target) else { return false };
    if !o.mapped {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the buffer is not mapped"));
        return false;
    }
    o.mapped = false;
    let map = std::mem::take(&mut o.map);
    if let (true, Some(w)) = (map.writes(), written) {
        let n = w.len().min(map.length);
        o.data[map.offset..map.offset + n].copy_from_slice(&w[..n]);
        if w.len() != map.length {
            ctx.report(format_args!(
                "glUnmapBuffer: {} bytes written back into a mapping of {}; the rest is unchanged",
                w.len(),
                map.length
            ));
        }
    }
    true
}

/// glGetBufferParameteriv.
pub(crate) fn parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> i32 {
    if ctx.in_begin() {
        return 0;
    }
    // Mesa's order: target, bound, pname.
    let Some(o) = bound(ctx, target) else { return 0 };
    let size = o.data.len();
    let o = o.clone_meta();
    let Ok(p) = BufferParam::try_from(pname) else {
        ctx.set_error(gl::INVALID_ENUM);
        return 0;
    };
    match p {
        BufferParam::Size => i32::try_from(size).unwrap_or(i32::MAX),
        BufferParam::Usage => o.usage.gl() as i32,
        BufferParam::Access => o.access.gl() as i32,
        BufferParam::Mapped => i32::from(o.mapped),
        BufferParam::AccessFlags => o.map.flags as i32,
        BufferParam::MapOffset => i32::try_from(o.map.offset).unwrap_or(i32::MAX),
        BufferParam::MapLength => i32::try_from(o.map.length).unwrap_or(i32::MAX),
    }
}
