//! Client vertex arrays and array draws: GL gets pointers to RefGl's own copies, and a
//! draw is only forwarded when every enabled array covers the vertices it will read.

use crate::client_arrays::{gl_accepts, ArrayKind, ClientArray};
use crate::RefGl;
use ffvk_gl::consts as c;
use ffvk_gl::ArrayData;
use std::ffi::c_void;

impl RefGl {
    /// Client texture unit (0-based) that glTexCoordPointer currently targets.
    fn client_unit(&self) -> usize {
        usize::try_from(self.get_int(c::CLIENT_ACTIVE_TEXTURE) - c::TEXTURE0 as i32).unwrap_or(0)
    }

    /// Copies `data`, points GL's `kind` array at the copy, and keeps whichever copy GL
    /// ends up holding (GL keeps its old pointer when it rejects the call).
    pub(crate) fn set_array(&mut self, kind: ArrayKind, size: i32, stride: i32, data: &[f32]) {
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
        self.set_array_data(kind, size, c::FLOAT, stride, ArrayData::Client(&bytes))
    }

    /// [`Self::set_array`] for any type, from client bytes or an ARRAY_BUFFER offset.
    pub(crate) fn set_array_data(&mut self, kind: ArrayKind, size: i32, ty: u32, stride: i32, data: ArrayData<'_>) {
        let kind = match kind {
            ArrayKind::TexCoord(_) if !self.in_begin_end => ArrayKind::TexCoord(self.client_unit()),
            other => other,
        };
        let comp = match ty {
            c::BYTE | c::UNSIGNED_BYTE => 1,
            c::SHORT | c::UNSIGNED_SHORT => 2,
            c::DOUBLE => 8,
            _ => 4,
        };
        let elem = usize::try_from(size).unwrap_or(0) * comp;
        let (array, ptr) = match data {
            ArrayData::Client(b) => {
                let a = ClientArray::from_bytes(elem, stride, b);
                let p = a.ptr().cast::<c_void>();
                (a, p)
            }
            // An offset is only an offset with a buffer bound; otherwise GL would take it
            // as an address, so it gets a null pointer and an empty array (draws refused).
            ArrayData::Offset(o) if !self.in_begin_end && self.get_int(c::ARRAY_BUFFER_BINDING) != 0 => {
                (ClientArray::in_buffer(), o as *const c_void)
            }
            ArrayData::Offset(_) => (ClientArray::from_bytes(elem, stride, &[]), std::ptr::null()),
        };
        // Client bytes are client memory even while an ARRAY_BUFFER is bound (the trait's
        // meaning): GL gets them with the binding set to 0 for the call.
        let rebind = match data {
            ArrayData::Client(_) if !self.in_begin_end => self.get_int(c::ARRAY_BUFFER_BINDING) as u32,
            _ => 0,
        };
        if rebind != 0 {
            let g = self.current();
            // SAFETY: context current; scalar call.
            unsafe { g.BindBuffer(c::ARRAY_BUFFER, 0) };
        }
        let g = self.current();
        // SAFETY: context current; `ptr` addresses `array`'s heap block, which is stored in
        // `self.arrays` below (or `retired`) for as long as GL may dereference it, or is an
        // offset into the bound ARRAY_BUFFER (GL reads the buffer, not client memory).
        unsafe {
            match kind {
                ArrayKind::Vertex => g.VertexPointer(size, ty, stride, ptr),
                ArrayKind::Normal => g.NormalPointer(ty, stride, ptr),
                ArrayKind::Color => g.ColorPointer(size, ty, stride, ptr),
                ArrayKind::TexCoord(_) => g.TexCoordPointer(size, ty, stride, ptr),
                ArrayKind::Secondary => g.SecondaryColorPointer(size, ty, stride, ptr),
                ArrayKind::FogCoord => g.FogCoordPointer(ty, stride, ptr),
                ArrayKind::EdgeFlag => g.EdgeFlagPointer(stride, ptr),
            }
        }
        if rebind != 0 {
            let g = self.current();
            // SAFETY: context current; restores the binding.
            unsafe { g.BindBuffer(c::ARRAY_BUFFER, rebind) };
        }
        let held = if self.in_begin_end {
            // Queries are errors inside glBegin/glEnd: trust the spec's rules, but keep
            // the copy we think GL dropped alive too, in case it did not.
            None
        } else {
            let pname = match kind {
                ArrayKind::Vertex => c::VERTEX_ARRAY_POINTER,
                ArrayKind::Normal => c::NORMAL_ARRAY_POINTER,
                ArrayKind::Color => c::COLOR_ARRAY_POINTER,
                ArrayKind::TexCoord(_) => c::TEXTURE_COORD_ARRAY_POINTER,
                ArrayKind::Secondary => c::SECONDARY_COLOR_ARRAY_POINTER,
                ArrayKind::FogCoord => c::FOG_COORDINATE_ARRAY_POINTER,
                ArrayKind::EdgeFlag => c::EDGE_FLAG_ARRAY_POINTER,
            };
            let mut got: *mut c_void = std::ptr::null_mut();
            let g = self.current();
            // SAFETY: context current; GL writes one pointer into `got`.
            unsafe { g.GetPointerv(pname, (&mut got as *mut *mut c_void).cast_const()) };
            Some(got.cast_const() == ptr)
        };
        match held {
            Some(true) => self.arrays.set(kind, array),
            Some(false) => {} // rejected (GL raised the error): GL still holds the old copy
            None if gl_accepts(kind, size, stride) => {
                if let Some(old) = self.arrays.take(kind) {
                    self.retired.push(old);
                }
                self.arrays.set(kind, array);
            }
            None => self.retired.push(array),
        }
    }

    /// Whether a draw reading vertices `0..vertices` stays inside every enabled array.
    /// Whether every enabled array covers `vertices` vertices, outside glBegin/glEnd.
    pub(crate) fn checked_arrays_cover(&self, vertices: usize) -> bool {
        !self.in_begin_end && self.arrays_cover(vertices)
    }

    fn arrays_cover(&self, vertices: usize) -> bool {
        let g = self.current();
        // SAFETY: context current; scalar queries and client-unit switches only.
        let is_enabled = |cap| unsafe { g.IsEnabled(cap) } != 0;
        let fixed = [
            (c::VERTEX_ARRAY, ArrayKind::Vertex),
            (c::NORMAL_ARRAY, ArrayKind::Normal),
            (c::COLOR_ARRAY, ArrayKind::Color),
            (c::SECONDARY_COLOR_ARRAY, ArrayKind::Secondary),
            (c::FOG_COORDINATE_ARRAY, ArrayKind::FogCoord),
            (c::EDGE_FLAG_ARRAY, ArrayKind::EdgeFlag),
        ];
        for (cap, kind) in fixed {
            if is_enabled(cap) && self.arrays.capacity(kind) < vertices {
                log::warn!("ffvk-ref: {kind:?} array too short for {vertices} vertices; draw skipped");
                return false;
            }
        }
        // RGBA draws do not use the index array, but GL may fetch it: it must be covered too.
        let index = self.arrays.index.as_ref().map_or(0, |a| a.vertex_capacity());
        if is_enabled(c::INDEX_ARRAY) && index < vertices {
            log::warn!("ffvk-ref: index array too short for {vertices} vertices; draw skipped");
            return false;
        }
        let saved = self.get_int(c::CLIENT_ACTIVE_TEXTURE);
        let mut ok = true;
        for unit in 0..self.max_tex_coords {
            // SAFETY: context current; `unit` is below GL_MAX_TEXTURE_COORDS.
            unsafe { g.ClientActiveTexture(c::TEXTURE0 + unit) };
            let kind = ArrayKind::TexCoord(unit as usize);
            if is_enabled(c::TEXTURE_COORD_ARRAY) && self.arrays.capacity(kind) < vertices {
                log::warn!("ffvk-ref: {kind:?} array too short for {vertices} vertices; draw skipped");
                ok = false;
                break;
            }
        }
        // SAFETY: context current; restores the unit GL reported.
        unsafe { g.ClientActiveTexture(saved as u32) };
        ok
    }

    /// glDrawArrays, refused (as a count-0 draw, so GL still validates `mode`) when it
    /// would read past a client array.
    pub(crate) fn checked_draw_arrays(&mut self, mode: u32, first: i32, count: i32) {
        // Negative counts are GL's INVALID_VALUE and zero draws nothing: no reads either way.
        // Mesa does not reject a negative `first`, so that must never reach it with count > 0.
        let safe =
            count <= 0 || (!self.in_begin_end && first >= 0 && self.arrays_cover(first as usize + count as usize));
        let count = if safe { count } else { 0 };
        let first = if safe { first } else { 0 };
        let g = self.current();
        // SAFETY: context current; every enabled array covers first..first+count (checked
        // above, or count is 0), and those arrays are RefGl's live copies.
        unsafe { g.DrawArrays(mode, first, count) };
    }

    /// glDrawElements with `ty` indices at `indices` (`len` of them, largest `max_index`)
    /// in client memory: an ELEMENT_ARRAY_BUFFER bound meanwhile is unbound around the
    /// draw, so GL takes the pointer as the client address the trait means.
    pub(crate) fn checked_draw_elements(
        &mut self,
        mode: u32,
        ty: u32,
        indices: *const c_void,
        len: usize,
        max_index: Option<u64>,
    ) {
        let bound = if self.in_begin_end { 0 } else { self.get_int(c::ELEMENT_ARRAY_BUFFER_BINDING) as u32 };
        if bound != 0 {
            let g = self.current();
            // SAFETY: context current; scalar call.
            unsafe { g.BindBuffer(c::ELEMENT_ARRAY_BUFFER, 0) };
        }
        self.checked_draw_elements_at(mode, ty, indices, len, max_index);
        if bound != 0 {
            let g = self.current();
            // SAFETY: context current; restores the binding.
            unsafe { g.BindBuffer(c::ELEMENT_ARRAY_BUFFER, bound) };
        }
    }

    /// glDrawElements with `indices` as GL takes them (an address, or an offset into the
    /// bound element buffer).
    pub(crate) fn checked_draw_elements_at(
        &mut self,
        mode: u32,
        ty: u32,
        indices: *const c_void,
        len: usize,
        max_index: Option<u64>,
    ) {
        let count = i32::try_from(len).unwrap_or(i32::MAX);
        let safe = match max_index {
            None => true,
            Some(max) => {
                !self.in_begin_end
                    && usize::try_from(max).ok().and_then(|m| m.checked_add(1)).is_some_and(|n| self.arrays_cover(n))
            }
        };
        let count = if safe { count } else { 0 };
        let g = self.current();
        // SAFETY: context current; `indices` points at `len` >= `count` indices of type
        // `ty` that outlive the call (GL reads them during it, also when compiling a list),
        // and every enabled array covers index `max_index`.
        unsafe { g.DrawElements(mode, count, ty, indices) };
    }
}
