//! Bounds on allocations whose size comes from the program (GL 2.1 §2.5: a command that
//! cannot get the memory it needs records OUT_OF_MEMORY and has no other effect). Sizes are
//! checked against a cap before anything is reserved, and reservations are fallible, so a
//! hostile count or image size can neither abort the process nor exhaust memory.

/// Most names one glGen* call creates, and most live objects of one kind (textures,
/// framebuffers, renderbuffers): about 1 M, far beyond any real program.
pub(crate) const MAX_NAMES: usize = 1 << 20;

/// Most bytes of one client-side pixel buffer ffvk allocates (glReadPixels results,
/// unpacked images): 1 GiB, an 16384² RGBA8 image.
pub(crate) const MAX_CLIENT_BYTES: usize = 1 << 30;

/// An empty vector with room for `n` items, or None when `n` is over `cap` or the
/// reservation fails.
pub(crate) fn try_with_capacity<T>(n: usize, cap: usize) -> Option<Vec<T>> {
    if n > cap {
        return None;
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    Some(v)
}

/// `n` zero bytes, or None when `n` is over [`MAX_CLIENT_BYTES`] or memory is short.
pub(crate) fn try_zeroed(n: usize) -> Option<Vec<u8>> {
    let mut v = try_with_capacity(n, MAX_CLIENT_BYTES)?;
    v.resize(n, 0);
    Some(v)
}

/// Whether a map of `len` live objects may take `n` more.
pub(crate) fn room_for(len: usize, n: usize) -> bool {
    len.checked_add(n).is_some_and(|t| t <= MAX_NAMES)
}
