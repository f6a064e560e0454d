//! Name → address lookup behind eglGetProcAddress and glXGetProcAddress[ARB].

use std::collections::HashMap;
use std::ffi::{c_char, c_void};
use std::sync::OnceLock;

fn table() -> &'static HashMap<&'static str, usize> {
    static TABLE: OnceLock<HashMap<&'static str, usize>> = OnceLock::new();
    TABLE.get_or_init(|| {
        crate::exports::procs().into_iter().chain(crate::egl::procs()).chain(crate::glx::procs()).collect()
    })
}

/// The exported function called `name`, or its core name's (`glBindFramebufferEXT` →
/// `glBindFramebuffer`: the promoted entry points behave the same for what ffvk
/// implements). `None` for names this library does not export.
pub fn lookup(name: &str) -> Option<usize> {
    let t = table();
    t.get(name).copied().or_else(|| {
        ["ARB", "EXT", "OES"].iter().find_map(|s| name.strip_suffix(s).and_then(|stem| t.get(stem).copied()))
    })
}

/// How many entry points the library exports (GL, EGL and GLX together).
pub fn count() -> usize {
    table().len()
}

/// Looks up a C string name; NULL for NULL or unknown names.
pub unsafe fn lookup_c(name: *const c_char) -> *const c_void {
    // SAFETY: the caller passes NULL or a NUL-terminated name (the EGL/GLX contract).
    let name = unsafe { crate::ffi::c_str(name) };
    match name.as_deref().and_then(lookup) {
        Some(addr) => addr as *const c_void,
        None => std::ptr::null(),
    }
}
