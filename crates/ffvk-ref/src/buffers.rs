//! GL 1.5 buffer objects, typed and interleaved arrays, element buffers, glCallLists and
//! glGetString on real GL, with the memory GL touches sized or owned here.

use crate::client_arrays::{ArrayKind, ClientArray};
use crate::RefGl;
use ffvk_gl::consts as c;
use ffvk_gl::{ArrayData, GLenum};
use std::ffi::{c_void, CStr};

/// Bytes of one index of `ty` (None: not an index type; GL rejects the draw first).
fn index_size(ty: GLenum) -> Option<usize> {
    match ty {
        c::UNSIGNED_BYTE => Some(1),
        c::UNSIGNED_SHORT => Some(2),
        c::UNSIGNED_INT => Some(4),
        _ => None,
    }
}

impl RefGl {
    /// glGenBuffers.
    pub(crate) fn gen_buffers_impl(&mut self, n: i32) -> Vec<u32> {
        if n == 0 {
            return Vec::new();
        }
        let mut v = vec![0u32; n.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; GL writes `n` names into `v` (nothing for n < 0).
        unsafe { g.GenBuffers(n, v.as_mut_ptr()) };
        v
    }

    /// glDeleteBuffers; arrays GL unbinds then point at nothing GL owns, so their copies
    /// become empty (draws with them are refused).
    pub(crate) fn delete_buffers_impl(&mut self, names: &[u32]) {
        let g = self.current();
        // SAFETY: context current; pointer and count describe `names`.
        unsafe { g.DeleteBuffers(names.len() as i32, names.as_ptr()) };
        if self.in_begin_end {
            return;
        }
        let fixed = [
            (ArrayKind::Vertex, c::VERTEX_ARRAY_BUFFER_BINDING),
            (ArrayKind::Normal, c::NORMAL_ARRAY_BUFFER_BINDING),
            (ArrayKind::Color, c::COLOR_ARRAY_BUFFER_BINDING),
            (ArrayKind::Secondary, c::SECONDARY_COLOR_ARRAY_BUFFER_BINDING),
            (ArrayKind::FogCoord, c::FOG_COORDINATE_ARRAY_BUFFER_BINDING),
            (ArrayKind::EdgeFlag, c::EDGE_FLAG_ARRAY_BUFFER_BINDING),
        ];
        for (kind, pname) in fixed {
            if self.get_int(pname) == 0 && self.arrays.capacity(kind) == usize::MAX {
                self.arrays.set(kind, ClientArray::from_bytes(0, 0, &[]));
            }
        }
        let saved = self.get_int(c::CLIENT_ACTIVE_TEXTURE);
        for unit in 0..self.max_tex_coords {
            let g = self.current();
            // SAFETY: context current; `unit` is below GL_MAX_TEXTURE_COORDS.
            unsafe { g.ClientActiveTexture(c::TEXTURE0 + unit) };
            let kind = ArrayKind::TexCoord(unit as usize);
            if self.get_int(c::TEXTURE_COORD_ARRAY_BUFFER_BINDING) == 0 && self.arrays.capacity(kind) == usize::MAX {
                self.arrays.set(kind, ClientArray::from_bytes(0, 0, &[]));
            }
        }
        let g = self.current();
        // SAFETY: context current; restores the unit GL reported.
        unsafe { g.ClientActiveTexture(saved as u32) };
    }

    /// glBufferData (`data` shorter than `size` is padded with zeros, so GL never reads past it).
    pub(crate) fn buffer_data_impl(&mut self, target: GLenum, size: isize, data: Option<&[u8]>, usage: GLenum) {
        let padded: Option<Vec<u8>> = match data {
            Some(d) if size > 0 && d.len() < size as usize => {
                let mut v = d.to_vec();
                v.resize(size as usize, 0);
                Some(v)
            }
            _ => None,
        };
        let ptr: *const c_void = match (&padded, data) {
            (Some(p), _) => p.as_ptr().cast(),
            (None, Some(d)) => d.as_ptr().cast(),
            (None, None) => std::ptr::null(),
        };
        let g = self.current();
        // SAFETY: context current; `ptr` is null or addresses at least `size` bytes.
        unsafe { g.BufferData(target, size, ptr, usage) };
    }

    /// glBufferSubData.
    pub(crate) fn buffer_sub_data_impl(&mut self, target: GLenum, offset: isize, data: &[u8]) {
        let g = self.current();
        // SAFETY: context current; pointer and size describe `data`.
        unsafe { g.BufferSubData(target, offset, data.len() as isize, data.as_ptr().cast()) };
    }

    /// glGetBufferSubData into a vector of `size` bytes.
    pub(crate) fn get_buffer_sub_data_impl(&mut self, target: GLenum, offset: isize, size: isize) -> Vec<u8> {
        let mut v = vec![0u8; size.clamp(0, 1 << 30) as usize];
        let ok = self.sub_range_ok(target, offset, size);
        let g = self.current();
        // SAFETY: context current; `v` holds `size` bytes (GL writes none on error; a
        // size past 1 GiB is passed as that cap, which GL then checks against the store).
        unsafe {
            g.GetBufferSubData(target, offset, if size < 0 { size } else { v.len() as isize }, v.as_mut_ptr().cast())
        };
        if !ok {
            v.clear();
        }
        v
    }

    /// Whether glGetBufferSubData(target, offset, size) is valid (asked without raising
    /// errors of its own: the binding first, the store's values only when one is bound).
    fn sub_range_ok(&self, target: GLenum, offset: isize, size: isize) -> bool {
        let binding = match target {
            c::ARRAY_BUFFER => c::ARRAY_BUFFER_BINDING,
            c::ELEMENT_ARRAY_BUFFER => c::ELEMENT_ARRAY_BUFFER_BINDING,
            c::PIXEL_PACK_BUFFER => c::PIXEL_PACK_BUFFER_BINDING,
            c::PIXEL_UNPACK_BUFFER => c::PIXEL_UNPACK_BUFFER_BINDING,
            _ => return false,
        };
        if self.in_begin_end || self.get_int(binding) == 0 || offset < 0 || size < 0 {
            return false;
        }
        let len = self.buffer_param(target, c::BUFFER_SIZE) as isize;
        offset.checked_add(size).is_some_and(|e| e <= len) && self.buffer_param(target, c::BUFFER_MAPPED) == 0
    }

    /// glMapBuffer: the mapping's bytes, copied; the buffer stays mapped.
    pub(crate) fn map_buffer_impl(&mut self, target: GLenum, access: GLenum) -> Option<Vec<u8>> {
        let g = self.current();
        // SAFETY: context current; a scalar call returning GL's pointer (or null).
        let p = unsafe { g.MapBuffer(target, access) };
        if p.is_null() {
            return None;
        }
        let n = self.buffer_param(target, c::BUFFER_SIZE).max(0) as usize;
        if access == c::WRITE_ONLY {
            // Reading a write-only mapping is not allowed; its contents are undefined.
            return Some(vec![0; n]);
        }
        // SAFETY: GL mapped `n` readable bytes at `p` until glUnmapBuffer.
        Some(unsafe { std::slice::from_raw_parts(p.cast::<u8>(), n) }.to_vec())
    }

    /// glUnmapBuffer, writing `written` into the mapping first.
    pub(crate) fn unmap_buffer_impl(&mut self, target: GLenum, written: Option<&[u8]>) -> bool {
        if let Some(w) = written {
            let mut p: *mut c_void = std::ptr::null_mut();
            let mapped = self.buffer_param(target, c::BUFFER_MAPPED) != 0;
            // The mapping's own length and flags: glMapBufferRange maps part of the store.
            let writes = self.buffer_param(target, c::BUFFER_ACCESS_FLAGS) as u32 & c::MAP_WRITE_BIT != 0;
            let n = self.buffer_param(target, c::BUFFER_MAP_LENGTH).max(0) as usize;
            let g = self.current();
            // SAFETY: context current; GL writes one pointer.
            unsafe { g.GetBufferPointerv(target, c::BUFFER_MAP_POINTER, (&mut p as *mut *mut c_void).cast_const()) };
            if mapped && writes && !p.is_null() {
                let k = w.len().min(n);
                // SAFETY: GL mapped `n` writable bytes at `p`; `k` <= `n`.
                unsafe { std::ptr::copy_nonoverlapping(w.as_ptr(), p.cast::<u8>(), k) };
            }
        }
        let g = self.current();
        // SAFETY: context current; scalar call.
        unsafe { g.UnmapBuffer(target) != 0 }
    }

    /// glGetBufferParameteriv for one value.
    pub(crate) fn buffer_param(&self, target: GLenum, pname: GLenum) -> i32 {
        let mut v = 0;
        let g = self.current();
        // SAFETY: context current; one integer written (none on error).
        unsafe { g.GetBufferParameteriv(target, pname, &mut v) };
        v
    }

    /// glDrawElements with indices in the bound ELEMENT_ARRAY_BUFFER at `offset`: the
    /// indices are read back to check the client arrays cover them.
    pub(crate) fn draw_elements_offset(&mut self, mode: GLenum, count: i32, ty: GLenum, offset: usize) {
        let bound = !self.in_begin_end && self.get_int(c::ELEMENT_ARRAY_BUFFER_BINDING) != 0;
        let (Some(size), true, true) = (index_size(ty), count >= 0, bound) else {
            // GL rejects the count or type first, or (no buffer) would read an address:
            // a count-0 draw keeps GL's mode/type checks and reads nothing.
            let g = self.current();
            let n = if bound { count } else { count.min(0) };
            // SAFETY: context current; GL records its error or draws nothing, reading no index.
            return unsafe { g.DrawElements(mode, n, ty, std::ptr::null()) };
        };
        let want = (count as usize).saturating_mul(size);
        let bytes = self.get_buffer_sub_data_impl(c::ELEMENT_ARRAY_BUFFER, offset as isize, want as isize);
        let n = (bytes.len() / size).min(count as usize);
        let max = bytes
            .chunks_exact(size)
            .take(n)
            .map(|b| match size {
                1 => u64::from(b[0]),
                2 => u64::from(u16::from_ne_bytes([b[0], b[1]])),
                _ => u64::from(u32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
            })
            .max();
        self.checked_draw_elements_at(mode, ty, offset as *const c_void, n, max)
    }

    /// glInterleavedArrays: client blocks are copied per array through the typed pointer
    /// calls' bookkeeping, after GL itself set the enables (so GL's own layout rules hold).
    pub(crate) fn interleaved_impl(&mut self, format: GLenum, stride: i32, data: ArrayData<'_>) {
        let layout = ffvk_gl::enums::InterleavedFormat::try_from(format).map(|f| f.layout());
        let (Ok(l), true) = (layout, stride >= 0) else {
            let g = self.current();
            // SAFETY: context current; GL rejects the format or stride before reading.
            return unsafe { g.InterleavedArrays(format, stride, std::ptr::null()) };
        };
        // Let GL set its enables from a null block, then point each array as GL would.
        let g = self.current();
        // SAFETY: context current; no draw happens here, the pointers are replaced below.
        unsafe { g.InterleavedArrays(format, stride, std::ptr::null()) };
        let (pc, pn, pv, packed) = l.offsets();
        let s = if stride == 0 { packed as i32 } else { stride };
        let at = |by: usize| match data {
            ArrayData::Client(b) => ArrayData::Client(b.get(by..).unwrap_or(&[])),
            ArrayData::Offset(o) => ArrayData::Offset(o + by),
        };
        if l.tex > 0 {
            self.set_array_data(ArrayKind::TexCoord(0), l.tex as i32, c::FLOAT, s, at(0));
        }
        if l.color > 0 {
            let ty = if l.color_ubyte { c::UNSIGNED_BYTE } else { c::FLOAT };
            self.set_array_data(ArrayKind::Color, l.color as i32, ty, s, at(pc));
        }
        if l.normal {
            self.set_array_data(ArrayKind::Normal, 3, c::FLOAT, s, at(pn));
        }
        self.set_array_data(ArrayKind::Vertex, l.vertex as i32, c::FLOAT, s, at(pv));
    }

    /// glGetPointerv (the address GL holds: RefGl's own copy unless a buffer is bound).
    pub(crate) fn get_pointer_impl(&mut self, pname: GLenum, binding: GLenum) -> Option<usize> {
        let mut p: *mut c_void = std::ptr::null_mut();
        let g = self.current();
        // SAFETY: context current; GL writes one pointer (none for an invalid pname).
        unsafe { g.GetPointerv(pname, (&mut p as *mut *mut c_void).cast_const()) };
        if binding == 0 || self.in_begin_end {
            return None;
        }
        (p.is_null() || self.get_int(binding) != 0).then_some(p as usize)
    }

    /// glGetString.
    pub(crate) fn get_string_impl(&mut self, name: GLenum) -> Option<String> {
        let g = self.current();
        // SAFETY: context current; GL returns a static NUL-terminated string or null.
        let p = unsafe { g.GetString(name) };
        // SAFETY: non-null pointers from glGetString are NUL-terminated and live as long
        // as the context.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p.cast()) }.to_string_lossy().into_owned())
    }

    /// glCallLists (GL reads `n` names of `ty` from `lists`; fewer given ones are padded).
    pub(crate) fn call_lists_impl(&mut self, n: i32, ty: GLenum, lists: &[u8]) {
        let per = ffvk_gl::enums::ListNameType::try_from(ty).map_or(0, |t| t.bytes());
        let mut v = lists.to_vec();
        v.resize((n.max(0) as usize * per).max(v.len()), 0);
        let g = self.current();
        // SAFETY: context current; `v` holds at least `n` names of `ty`.
        unsafe { g.CallLists(n, ty, v.as_ptr().cast()) };
    }

    /// glGetBooleanv.
    pub(crate) fn get_boolean_impl(&mut self, pname: GLenum) -> Vec<bool> {
        let n = self.get_float_v_impl(pname).len();
        let mut buf = [0u8; 32];
        let g = self.current();
        // SAFETY: context current; no pname returns more than 16 values (32 bytes).
        unsafe { g.GetBooleanv(pname, buf.as_mut_ptr()) };
        buf[..n.min(32)].iter().map(|&b| b != 0).collect()
    }

    /// glGetDoublev.
    pub(crate) fn get_double_impl(&mut self, pname: GLenum) -> Vec<f64> {
        let n = self.get_float_v_impl(pname).len();
        let mut buf = [0f64; 32];
        let g = self.current();
        // SAFETY: context current; no pname returns more than 16 values.
        unsafe { g.GetDoublev(pname, buf.as_mut_ptr()) };
        buf[..n.min(32)].to_vec()
    }
}
