//! Host memory that buffers can be bound to (VK_EXT_external_memory_host,
//! [`crate::Buffer::import_host`]): the device reads and writes the very bytes a program
//! (or another process, through a shared-memory segment) sees.

use std::alloc::Layout;

/// Host memory a buffer can be bound to (VK_EXT_external_memory_host): the device then
/// reads and writes these very bytes, e.g. a shared-memory segment another process reads.
///
/// # Safety
/// `ptr()` is the same address for the object's whole life, valid for reads and writes
/// of `len()` bytes until the object is dropped, aligned to and `len()` a multiple of
/// [`crate::Caps::host_import_align`], and not freed or remapped while the object lives.
/// While the device writes it (until the submission that wrote it completed), the host
/// may not write it.
pub unsafe trait HostMemory: Send + Sync + 'static {
    /// Start of the memory.
    fn ptr(&self) -> *mut u8;
    /// Size in bytes.
    fn len(&self) -> usize;
    /// Whether the memory is empty (never, for an importable allocation).
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The object itself, for its owner to recognise it (downcast).
    fn as_any(&self) -> &dyn std::any::Any;
}

/// Zeroed heap memory of a given alignment, importable where the alignment is the
/// device's [`crate::Caps::host_import_align`] (tests, and hosts without shared memory).
pub struct AlignedHostMemory {
    ptr: *mut u8,
    layout: Layout,
}

// SAFETY: plain owned heap memory; access goes through `HostMemory`'s contract.
unsafe impl Send for AlignedHostMemory {}
// SAFETY: as above (no interior state besides the bytes).
unsafe impl Sync for AlignedHostMemory {}

impl AlignedHostMemory {
    /// `len` bytes (rounded up to a multiple of `align`, a power of two) aligned to
    /// `align`; None when the size is 0, the alignment invalid or memory runs out.
    pub fn new(len: usize, align: usize) -> Option<Self> {
        let layout = Layout::from_size_align(len.checked_next_multiple_of(align.max(1))?, align.max(1)).ok()?;
        if layout.size() == 0 {
            return None;
        }
        // SAFETY: non-zero size.
        let ptr = unsafe { std::alloc::alloc_zeroed(layout) };
        (!ptr.is_null()).then_some(Self { ptr, layout })
    }
}

// SAFETY: the allocation is fixed, `layout.size()` bytes aligned as asked, freed only in drop.
unsafe impl HostMemory for AlignedHostMemory {
    fn ptr(&self) -> *mut u8 {
        self.ptr
    }
    fn len(&self) -> usize {
        self.layout.size()
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

impl Drop for AlignedHostMemory {
    fn drop(&mut self) {
        // SAFETY: allocated in `new` with this layout.
        unsafe { std::alloc::dealloc(self.ptr, self.layout) };
    }
}
