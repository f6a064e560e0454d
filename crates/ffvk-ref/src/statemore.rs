//! The small state calls on real GL: colour index, glIndexPointer, texture residency,
//! glDrawBuffers, the client attribute stack (with this backend's own array copies) and
//! the imaging subset (called with plausible arguments, to measure Mesa's answer).

use std::ffi::c_void;

use ffvk_gl::{ArrayData, GLenum};

use crate::bindings as c;
use crate::client_arrays::ClientArray;
use crate::RefGl;

/// Room every imaging call may read or write (16-entry tables, 3×3 filters, RGBA bytes).
const IMAGING_BYTES: usize = 4096;

impl RefGl {
    pub(crate) fn index_pointer_impl(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        let (copy, ptr) = match data {
            ArrayData::Client(b) => {
                let elem = match ty {
                    c::UNSIGNED_BYTE => 1,
                    c::SHORT => 2,
                    c::DOUBLE => 8,
                    _ => 4,
                };
                let a = ClientArray::from_bytes(elem, stride, b);
                let p = a.ptr().cast::<c_void>();
                (Some(a), p)
            }
            ArrayData::Offset(o) => (Some(ClientArray::in_buffer()), o as *const c_void),
        };
        let g = self.current();
        // SAFETY: context current; `ptr` is an offset into the bound ARRAY_BUFFER or the
        // heap block of `copy`, kept alive below (the previous copy is retired, not freed:
        // GL keeps pointing at it when it rejects this call). RGBA draws never read it.
        unsafe { g.IndexPointer(ty, stride, ptr) };
        if let Some(old) = std::mem::replace(&mut self.arrays.index, copy) {
            self.retired.push(old);
        }
    }

    pub(crate) fn prioritize_impl(&mut self, n: i32, textures: &[u32], priorities: &[f32]) {
        let k = textures.len().min(priorities.len());
        let n = n.min(k as i32);
        let g = self.current();
        // SAFETY: context current; GL reads `n` <= both lengths values (none for n < 0).
        unsafe { g.PrioritizeTextures(n, textures.as_ptr(), priorities.as_ptr()) }
    }

    pub(crate) fn resident_impl(&mut self, n: i32, textures: &[u32]) -> bool {
        let n = n.min(textures.len() as i32);
        let mut residences = vec![0u8; textures.len().max(1)];
        let g = self.current();
        // SAFETY: context current; GL reads `n` names and writes at most `n` booleans.
        unsafe { g.AreTexturesResident(n, textures.as_ptr(), residences.as_mut_ptr()) != 0 }
    }

    pub(crate) fn draw_buffers_impl(&mut self, n: i32, bufs: &[GLenum]) {
        let n = n.min(bufs.len() as i32);
        let g = self.current();
        // SAFETY: context current; GL reads `n` <= bufs.len() buffers.
        unsafe { g.DrawBuffers(n, bufs.as_ptr()) }
    }

    pub(crate) fn push_client_impl(&mut self, mask: u32) {
        if self.in_begin_end {
            let g = self.current();
            // SAFETY: context current; scalar call (GL records INVALID_OPERATION).
            return unsafe { g.PushClientAttrib(mask) };
        }
        let before = self.get_int(c::CLIENT_ATTRIB_STACK_DEPTH);
        let g = self.current();
        // SAFETY: context current; scalar call.
        unsafe { g.PushClientAttrib(mask) };
        if self.get_int(c::CLIENT_ATTRIB_STACK_DEPTH) == before {
            return;
        }
        let arrays = mask & c::CLIENT_VERTEX_ARRAY_BIT != 0;
        self.client_stack.push(arrays.then(|| (self.arrays.clone(), self.client_unit_hint)));
    }

    pub(crate) fn pop_client_impl(&mut self) {
        if self.in_begin_end {
            let g = self.current();
            // SAFETY: context current; scalar call (GL records INVALID_OPERATION).
            return unsafe { g.PopClientAttrib() };
        }
        let before = self.get_int(c::CLIENT_ATTRIB_STACK_DEPTH);
        let g = self.current();
        // SAFETY: context current; scalar call.
        unsafe { g.PopClientAttrib() };
        if self.get_int(c::CLIENT_ATTRIB_STACK_DEPTH) == before {
            return;
        }
        if let Some(Some((arrays, unit))) = self.client_stack.pop() {
            // GL points at the saved copies again (shared with the snapshot, so alive); the
            // copies set since the push are no longer GL's.
            self.arrays = arrays;
            self.client_unit_hint = unit;
        }
    }

    /// Real GL's colour-table, histogram and minmax call named `name` (llvmpipe has no
    /// ARB_imaging and answers INVALID_OPERATION whatever the arguments, so fixed ones are
    /// passed: buffers larger than anything the call could touch).
    pub(crate) fn imaging_table_impl(&mut self, name: &str) {
        let src = [0u8; IMAGING_BYTES];
        let (fsrc, isrc) = ([1.0f32; 4], [1i32; 4]);
        let mut d1 = [0u8; IMAGING_BYTES];
        let (mut fd, mut id) = ([0f32; 16], [0i32; 16]);
        let (src, fsrc, isrc) = (src.as_ptr().cast::<c_void>(), fsrc.as_ptr(), isrc.as_ptr());
        let dst = d1.as_mut_ptr().cast::<c_void>();
        let (fdst, idst) = (fd.as_mut_ptr(), id.as_mut_ptr());
        let g = self.current();
        // SAFETY: context current; every pointer addresses a buffer larger than anything the
        // call could read or write with these sizes (16-entry RGBA tables, 3×3 RGBA filters,
        // 16-wide histograms, up to 16 parameter values).
        unsafe {
            match name {
                "glColorTable" => g.ColorTable(c::COLOR_TABLE, c::RGBA, 16, c::RGBA, c::UNSIGNED_BYTE, src),
                "glColorTableParameterfv" => g.ColorTableParameterfv(c::COLOR_TABLE, c::COLOR_TABLE_SCALE, fsrc),
                "glColorTableParameteriv" => g.ColorTableParameteriv(c::COLOR_TABLE, c::COLOR_TABLE_SCALE, isrc),
                "glCopyColorTable" => g.CopyColorTable(c::COLOR_TABLE, c::RGBA, 0, 0, 16),
                "glGetColorTable" => g.GetColorTable(c::COLOR_TABLE, c::RGBA, c::UNSIGNED_BYTE, dst),
                "glGetColorTableParameterfv" => g.GetColorTableParameterfv(c::COLOR_TABLE, c::COLOR_TABLE_SCALE, fdst),
                "glGetColorTableParameteriv" => g.GetColorTableParameteriv(c::COLOR_TABLE, c::COLOR_TABLE_WIDTH, idst),
                "glColorSubTable" => g.ColorSubTable(c::COLOR_TABLE, 0, 4, c::RGBA, c::UNSIGNED_BYTE, src),
                "glCopyColorSubTable" => g.CopyColorSubTable(c::COLOR_TABLE, 0, 0, 0, 4),
                "glHistogram" => g.Histogram(c::HISTOGRAM, 16, c::RGBA, c::FALSE),
                "glResetHistogram" => g.ResetHistogram(c::HISTOGRAM),
                "glGetHistogram" => g.GetHistogram(c::HISTOGRAM, c::FALSE, c::RGBA, c::UNSIGNED_BYTE, dst),
                "glGetHistogramParameterfv" => g.GetHistogramParameterfv(c::HISTOGRAM, c::HISTOGRAM_WIDTH, fdst),
                "glGetHistogramParameteriv" => g.GetHistogramParameteriv(c::HISTOGRAM, c::HISTOGRAM_WIDTH, idst),
                "glMinmax" => g.Minmax(c::MINMAX, c::RGBA, c::FALSE),
                "glResetMinmax" => g.ResetMinmax(c::MINMAX),
                "glGetMinmax" => g.GetMinmax(c::MINMAX, c::FALSE, c::RGBA, c::UNSIGNED_BYTE, dst),
                "glGetMinmaxParameterfv" => g.GetMinmaxParameterfv(c::MINMAX, c::MINMAX_FORMAT, fdst),
                "glGetMinmaxParameteriv" => g.GetMinmaxParameteriv(c::MINMAX, c::MINMAX_FORMAT, idst),
                _ => {}
            }
        }
    }
}
