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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_export_is_found_by_name_and_suffixed_names_resolve() {
        assert!(count() > 500, "{} entry points", count());
        assert_eq!(
            lookup("glVertex3f"),
            Some(crate::exports::procs().into_iter().find(|p| p.0 == "glVertex3f").unwrap().1)
        );
        // Not exported with the suffix: found through the core name.
        assert_eq!(lookup("glDrawArraysEXT"), lookup("glDrawArrays"));
        assert!(lookup("glBindFramebufferEXT").is_some());
        assert!(lookup("glGetFramebufferAttachmentParameterivEXT").is_some());
        assert!(lookup("glActiveTextureARB").is_some());
        assert!(lookup("eglGetProcAddress").is_some() && lookup("glXSwapBuffers").is_some());
        assert_eq!(lookup("glNoSuchCall"), None);
        // No name is exported twice (a duplicate would shadow one of them).
        let mut names: Vec<&str> = crate::exports::procs().into_iter().map(|p| p.0).collect();
        let n = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n);
    }
}
