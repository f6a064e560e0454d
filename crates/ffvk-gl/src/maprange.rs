//! ARB_map_buffer_range: glMapBufferRange and glFlushMappedBufferRange, copy-in/copy-out
//! like glMapBuffer (`buffers.rs`): the mapping is a copy of the range; glUnmapBuffer
//! writes what the program left in it back at the range's offset when the mapping was
//! made with MAP_WRITE_BIT, and glFlushMappedBufferRange writes a sub-range back at once.
//! Like the other buffer calls they are never compiled into display lists.

use crate::buffers::bound;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::BufferAccess;
use crate::{GLbitfield, GLenum};

/// A buffer's current mapping: GL_BUFFER_MAP_OFFSET, GL_BUFFER_MAP_LENGTH and
/// GL_BUFFER_ACCESS_FLAGS (all 0 while unmapped, GL's initial values).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct MapRange {
    /// Byte offset of the mapping in the store.
    pub(crate) offset: usize,
    /// Bytes mapped.
    pub(crate) length: usize,
    /// The MAP_*_BIT flags of the mapping.
    pub(crate) flags: GLbitfield,
}

impl MapRange {
    /// The mapping glMapBuffer makes: the whole store, flags from its access (Mesa's
    /// translation).
    pub(crate) fn whole(access: BufferAccess, length: usize) -> Self {
        let flags = match access {
            BufferAccess::ReadOnly => gl::MAP_READ_BIT,
            BufferAccess::WriteOnly => gl::MAP_WRITE_BIT,
            BufferAccess::ReadWrite => gl::MAP_READ_BIT | gl::MAP_WRITE_BIT,
        };
        Self { offset: 0, length, flags }
    }

    /// Whether the program's writes reach the store.
    pub(crate) fn writes(&self) -> bool {
        self.flags & gl::MAP_WRITE_BIT != 0
    }
}

/// The bits ARB_map_buffer_range (and ARB_buffer_storage, which Mesa exposes beside it)
/// allow in `access`.
const ALLOWED: GLbitfield = gl::MAP_READ_BIT
    | gl::MAP_WRITE_BIT
    | gl::MAP_INVALIDATE_RANGE_BIT
    | gl::MAP_INVALIDATE_BUFFER_BIT
    | gl::MAP_FLUSH_EXPLICIT_BIT
    | gl::MAP_UNSYNCHRONIZED_BIT
    | gl::MAP_PERSISTENT_BIT
    | gl::MAP_COHERENT_BIT;

/// Why the bits of `access` contradict each other (Mesa's order), or None.
fn access_error(access: GLbitfield) -> Option<(GLenum, &'static str)> {
    let rw = gl::MAP_READ_BIT | gl::MAP_WRITE_BIT;
    let no_read = gl::MAP_INVALIDATE_RANGE_BIT | gl::MAP_INVALIDATE_BUFFER_BIT | gl::MAP_UNSYNCHRONIZED_BIT;
    Some(if access & !ALLOWED != 0 {
        (gl::INVALID_VALUE, "access has bits ARB_map_buffer_range does not define")
    } else if access & rw == 0 {
        (gl::INVALID_OPERATION, "access has neither MAP_READ_BIT nor MAP_WRITE_BIT")
    } else if access & gl::MAP_READ_BIT != 0 && access & no_read != 0 {
        (gl::INVALID_OPERATION, "MAP_READ_BIT with an INVALIDATE or UNSYNCHRONIZED bit")
    } else if access & gl::MAP_FLUSH_EXPLICIT_BIT != 0 && access & gl::MAP_WRITE_BIT == 0 {
        (gl::INVALID_OPERATION, "MAP_FLUSH_EXPLICIT_BIT without MAP_WRITE_BIT")
    } else {
        return None;
    })
}

/// glMapBufferRange: a copy of `[offset, offset + length)` of the bound store.
pub(crate) fn map_range<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    offset: isize,
    length: isize,
    access: GLbitfield,
) -> Option<Vec<u8>> {
    if ctx.in_begin() {
        return None;
    }
    // Mesa's order: target, bound, offset, length, access bits, range, mapped, then the
    // bits the store's BUFFER_STORAGE_FLAGS must allow.
    let o = bound(ctx, target)?;
    let (size, mapped) = (o.data.len(), o.mapped);
    let err = if offset < 0 {
        Some((gl::INVALID_VALUE, "offset < 0"))
    } else if length < 0 {
        Some((gl::INVALID_VALUE, "length < 0"))
    } else if length == 0 {
        Some((gl::INVALID_OPERATION, "length is 0"))
    } else if let Some(e) = access_error(access) {
        Some(e)
    } else if (offset as usize).checked_add(length as usize).is_none_or(|end| end > size) {
        Some((gl::INVALID_VALUE, "offset + length is beyond the buffer's size"))
    } else if mapped {
        Some((gl::INVALID_OPERATION, "the buffer is already mapped"))
    } else if access & (gl::MAP_PERSISTENT_BIT | gl::MAP_COHERENT_BIT) != 0 {
        // Only glBufferStorage's immutable stores may be mapped persistently; ffvk has none.
        Some((gl::INVALID_OPERATION, "MAP_PERSISTENT/COHERENT_BIT on a store not made by glBufferStorage"))
    } else {
        None
    };
    if let Some((e, why)) = err {
        ctx.set_error_why(e, format_args!("{why}"));
        return None;
    }
    let (offset, length) = (offset as usize, length as usize);
    let copy = crate::alloc::try_zeroed(length);
    let Some(mut copy) = copy else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return None;
    };
    let o = bound(ctx, target)?;
    copy.copy_from_slice(&o.data[offset..offset + length]);
    o.mapped = true;
    o.access = match access & (gl::MAP_READ_BIT | gl::MAP_WRITE_BIT) {
        gl::MAP_READ_BIT => BufferAccess::ReadOnly,
        gl::MAP_WRITE_BIT => BufferAccess::WriteOnly,
        _ => BufferAccess::ReadWrite,
    };
    o.map = MapRange { offset, length, flags: access };
    Some(copy)
}

/// glFlushMappedBufferRange: `[offset, offset + length)` of the mapping (relative to its
/// start) reaches the store now; `mapping` is the program's copy of the whole mapping.
pub(crate) fn flush_range<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    offset: isize,
    length: isize,
    mapping: Option<&[u8]>,
) {
    if ctx.in_begin() {
        return;
    }
    // Mesa's order: target, bound, offset, length, mapped, FLUSH_EXPLICIT, range.
    let Some(o) = bound(ctx, target) else { return };
    let map = o.map;
    let mapped = o.mapped;
    let err = if offset < 0 {
        Some((gl::INVALID_VALUE, "offset < 0"))
    } else if length < 0 {
        Some((gl::INVALID_VALUE, "length < 0"))
    } else if !mapped {
        Some((gl::INVALID_OPERATION, "the buffer is not mapped"))
    } else if map.flags & gl::MAP_FLUSH_EXPLICIT_BIT == 0 {
        Some((gl::INVALID_OPERATION, "the mapping was made without MAP_FLUSH_EXPLICIT_BIT"))
    } else if (offset as usize).checked_add(length as usize).is_none_or(|end| end > map.length) {
        Some((gl::INVALID_VALUE, "offset + length is beyond the mapped range"))
    } else {
        None
    };
    if let Some((e, why)) = err {
        return ctx.set_error_why(e, format_args!("{why}"));
    }
    let (offset, length) = (offset as usize, length as usize);
    let Some(src) = mapping.and_then(|m| m.get(offset..offset + length)) else { return };
    let Some(o) = bound(ctx, target) else { return };
    let at = map.offset + offset;
    o.data[at..at + length].copy_from_slice(src);
}
