//! glGetString's answers: what ffvk really is and implements, nothing more.

use ffvk::{gl, Gl};

use crate::Ctx;

/// NUL-terminated copies of ffvk's strings ([`ffvk_gl::strings`], the one list).
fn c_strings() -> &'static [std::ffi::CString; 4] {
    static S: std::sync::OnceLock<[std::ffi::CString; 4]> = std::sync::OnceLock::new();
    S.get_or_init(|| {
        let c = |s: &str| std::ffi::CString::new(s).unwrap_or_default();
        use ffvk_gl::strings as s;
        [c(s::VENDOR), c(s::RENDERER), c(s::VERSION), c(&s::extensions())]
    })
}

/// glGetString (errors as ffvk records them: INVALID_ENUM, INVALID_OPERATION in glBegin).
pub fn get_string(c: &mut Ctx, name: u32) -> *const u8 {
    let i = match name {
        gl::VENDOR => 0,
        gl::RENDERER => 1,
        gl::VERSION => 2,
        gl::EXTENSIONS => 3,
        _ => {
            // GL_SHADING_LANGUAGE_VERSION is answered "" (and reported) by ffvk.
            return match c.gl.get_string(name) {
                Some(_) => c"".as_ptr().cast(),
                None => std::ptr::null(),
            };
        }
    };
    match c.gl.get_string(name) {
        Some(_) => c_strings()[i].as_ptr().cast(),
        None => std::ptr::null(),
    }
}
