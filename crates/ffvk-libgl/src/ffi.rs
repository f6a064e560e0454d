//! The few raw-pointer reads and writes the C ABI needs, in one place.

use std::ffi::{c_char, CStr};

/// Copies `n` elements from `p`, or `None` for NULL.
///
/// # Safety
/// `p` is NULL or points at `n` readable, initialised elements (the caller's GL contract).
pub unsafe fn read<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, and the caller guarantees `n` readable elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) }.to_vec())
}

/// Borrows `n` bytes at `p`, or `None` for NULL.
///
/// # Safety
/// `p` is NULL or points at `n` readable bytes that stay valid for `'a`.
pub unsafe fn bytes<'a>(p: *const u8, n: usize) -> Option<&'a [u8]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, and the caller guarantees `n` readable bytes.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Copies `src` to `dst` (nothing for NULL).
///
/// # Safety
/// `dst` is NULL or points at `src.len()` writable elements.
pub unsafe fn write<T: Copy>(dst: *mut T, src: &[T]) {
    if !dst.is_null() {
        // SAFETY: non-null, room for `src.len()` elements per the caller; Rust's `src`
        // cannot overlap C memory the caller handed us for output.
        unsafe { std::ptr::copy_nonoverlapping(src.as_ptr(), dst, src.len()) }
    }
}

/// A C string as UTF-8 (lossy), or `None` for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub unsafe fn c_str(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated per the caller.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}
