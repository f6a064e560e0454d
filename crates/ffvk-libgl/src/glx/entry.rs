//! The exported GLX entry points (see the parent module for what they support).

use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void};

use super::{attribs, config, tok, x11};
use crate::current::{report_once, with_registry};
use crate::ffi;

macro_rules! entry {
    ($(fn $name:ident($($a:ident: $t:ty),*) -> $r:ty $body:block)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("GLX entry point `", stringify!($name), "`.")]
            pub unsafe extern "C" fn $name($($a: $t),*) -> $r $body
        )*
        /// The GLX exports by name.
        pub fn procs() -> Vec<(&'static str, usize)> {
            vec![$((stringify!($name), $name as *const () as usize)),*]
        }
    };
}

/// Config `id`'s visual, malloc'd for the program.
fn visual(dpy: *mut c_void, screen: c_int, id: usize) -> *mut x11::XVisualInfo {
    // SAFETY: GLX's contract: a live display.
    match unsafe { config::visual(dpy, screen, id) } {
        Some(vi) => x11::malloc_copy(&vi),
        None => {
            report_once("GLX: the X screen has no 24-bit TrueColor visual");
            std::ptr::null_mut()
        }
    }
}

entry! {
    fn glXGetProcAddress(name: *const c_char) -> *const c_void {
        // SAFETY: GLX's contract.
        unsafe { super::proc_address(name) }
    }
    fn glXGetProcAddressARB(name: *const c_char) -> *const c_void {
        // SAFETY: GLX's contract.
        unsafe { super::proc_address(name) }
    }
    fn glXQueryExtension(_dpy: *mut c_void, error_base: *mut c_int, event_base: *mut c_int) -> c_int {
        // SAFETY: NULL or room for one int each.
        unsafe {
            ffi::write(error_base, &[0]);
            ffi::write(event_base, &[0]);
        }
        1
    }
    fn glXQueryVersion(_dpy: *mut c_void, major: *mut c_int, minor: *mut c_int) -> c_int {
        // SAFETY: NULL or room for one int each.
        unsafe {
            ffi::write(major, &[1]);
            ffi::write(minor, &[4]);
        }
        1
    }
    fn glXQueryExtensionsString(_dpy: *mut c_void, _screen: c_int) -> *const c_char {
        EXTENSIONS.as_ptr().cast()
    }
    fn glXQueryServerString(_dpy: *mut c_void, _screen: c_int, name: c_int) -> *const c_char {
        client_string(name)
    }
    fn glXGetClientString(_dpy: *mut c_void, name: c_int) -> *const c_char {
        client_string(name)
    }
    fn glXChooseVisual(dpy: *mut c_void, screen: c_int, list: *const c_int) -> *mut x11::XVisualInfo {
        // SAFETY: GLX's contract (None-terminated).
        let asked = unsafe { attribs(list, true) };
        // SAFETY: a live display.
        let Some(&id) = unsafe { config::matching(dpy, screen, &asked, true) }.first() else {
            report_once("glXChooseVisual: no visual matches (ffvk has RGBA8, depth 24, stencil 0 or 8, accum 16, no multisample)");
            return std::ptr::null_mut();
        };
        visual(dpy, screen, id)
    }
    fn glXGetConfig(dpy: *mut c_void, vis: *mut x11::XVisualInfo, attrib: c_int, value: *mut c_int) -> c_int {
        // SAFETY: a live display; `vis` is NULL or the program's XVisualInfo.
        let id = unsafe { config::of_visual(dpy, vis) };
        match config::value(attrib, id) {
            // SAFETY: room for one int.
            Some(v) => unsafe { ffi::write(value, &[v]); 0 },
            None => tok::BAD_ATTRIBUTE,
        }
    }
    fn glXChooseFBConfig(dpy: *mut c_void, screen: c_int, list: *const c_int, n: *mut c_int) -> *mut usize {
        // SAFETY: GLX's contract (None-terminated).
        let asked = unsafe { attribs(list, false) };
        // SAFETY: a live display.
        let ids = unsafe { config::matching(dpy, screen, &asked, false) };
        // SAFETY: room for one int.
        unsafe { ffi::write(n, &[ids.len() as c_int]) };
        config_list(&ids)
    }
    fn glXGetFBConfigs(dpy: *mut c_void, screen: c_int, n: *mut c_int) -> *mut usize {
        // SAFETY: a live display.
        let ids = unsafe { config::matching(dpy, screen, &[], false) };
        // SAFETY: room for one int.
        unsafe { ffi::write(n, &[ids.len() as c_int]) };
        config_list(&ids)
    }
    fn glXGetFBConfigAttrib(dpy: *mut c_void, cfg: *mut c_void, attrib: c_int, value: *mut c_int) -> c_int {
        let v = if attrib == tok::VISUAL_ID {
            // SAFETY: a live display.
            unsafe { config::visual(dpy, 0, cfg as usize) }.map(|vi| vi.visualid as c_int)
        } else {
            config::value(attrib, cfg as usize)
        };
        match v {
            // SAFETY: room for one int.
            Some(v) => unsafe { ffi::write(value, &[v]); 0 },
            None => tok::BAD_ATTRIBUTE,
        }
    }
    fn glXGetVisualFromFBConfig(dpy: *mut c_void, cfg: *mut c_void) -> *mut x11::XVisualInfo {
        visual(dpy, 0, cfg as usize)
    }
    fn glXCreateContext(dpy: *mut c_void, vis: *mut x11::XVisualInfo, share: *mut c_void, _direct: c_int) -> *mut c_void {
        // SAFETY: a live display; `vis` is NULL or the program's XVisualInfo.
        super::new_context(share, unsafe { config::of_visual(dpy, vis) })
    }
    fn glXCreateNewContext(_dpy: *mut c_void, cfg: *mut c_void, _ty: c_int, share: *mut c_void, _direct: c_int) -> *mut c_void {
        super::new_context(share, cfg as usize)
    }
    fn glXCreateContextAttribsARB(_dpy: *mut c_void, cfg: *mut c_void, share: *mut c_void, _direct: c_int, list: *const c_int) -> *mut c_void {
        // SAFETY: GLX's contract (None-terminated).
        let asked = unsafe { attribs(list, false) };
        // GLX_CONTEXT_{MAJOR,MINOR}_VERSION_ARB and _PROFILE_MASK_ARB → the EGL tokens
        // (the profile bits are the same).
        let egl: Vec<(i64, i64)> = asked
            .into_iter()
            .filter_map(|(k, v)| {
                let k = match k {
                    0x2091 => crate::egl::CONTEXT_MAJOR_VERSION,
                    0x2092 => crate::egl::CONTEXT_MINOR_VERSION,
                    0x9126 => crate::egl::CONTEXT_OPENGL_PROFILE_MASK,
                    _ => return None,
                };
                Some((i64::from(k), i64::from(v)))
            })
            .collect();
        if let Some(why) = crate::egl::context_refusal(&egl) {
            report_once(&format!("glXCreateContextAttribsARB: {why}"));
            return std::ptr::null_mut();
        }
        super::new_context(share, cfg as usize)
    }
    fn glXDestroyContext(_dpy: *mut c_void, ctx: *mut c_void) -> c_int {
        super::destroy_context(ctx);
        0
    }
    fn glXMakeCurrent(dpy: *mut c_void, drawable: c_ulong, ctx: *mut c_void) -> c_int {
        // SAFETY: GLX's contract.
        unsafe { super::make_current("glXMakeCurrent", dpy, drawable, drawable, ctx) }
    }
    fn glXMakeContextCurrent(dpy: *mut c_void, draw: c_ulong, read: c_ulong, ctx: *mut c_void) -> c_int {
        // SAFETY: GLX's contract.
        unsafe { super::make_current("glXMakeContextCurrent", dpy, draw, read, ctx) }
    }
    fn glXMakeCurrentReadSGI(dpy: *mut c_void, draw: c_ulong, read: c_ulong, ctx: *mut c_void) -> c_int {
        // SAFETY: GLX's contract.
        unsafe { super::make_current("glXMakeCurrentReadSGI", dpy, draw, read, ctx) }
    }
    fn glXSwapBuffers(dpy: *mut c_void, drawable: c_ulong) -> c_int {
        super::swap(dpy, drawable);
        0
    }
    fn glXCreateWindow(_dpy: *mut c_void, cfg: *mut c_void, win: c_ulong, _list: *const c_int) -> c_ulong {
        super::drawable::create_window(win, cfg as usize)
    }
    fn glXDestroyWindow(_dpy: *mut c_void, win: c_ulong) -> c_int {
        super::destroy_drawable(win);
        0
    }
    fn glXQueryDrawable(dpy: *mut c_void, drawable: c_ulong, attrib: c_int, value: *mut c_int) -> () {
        const WIDTH: c_int = 0x801D;
        const HEIGHT: c_int = 0x801E;
        const PRESERVED_CONTENTS: c_int = 0x801B;
        const LARGEST_PBUFFER: c_int = 0x801C;
        const FBCONFIG_ID: c_int = 0x8013;
        const SWAP_INTERVAL: c_int = 0x20F1;
        const MAX_SWAP_INTERVAL: c_int = 0x20F2;
        // SAFETY: GLX's contract: a live display.
        let size = unsafe { super::drawable_size(dpy, drawable) }.unwrap_or((0, 0));
        let v = match attrib {
            WIDTH => size.0 as c_int,
            HEIGHT => size.1 as c_int,
            FBCONFIG_ID => match super::drawable::drawable_config(drawable) {
                Some(id) => id as c_int,
                None => return report_once("glXQueryDrawable(GLX_FBCONFIG_ID): not a GLX drawable (GLXBadDrawable)"),
            },
            // FIFO presents only: interval 1 (glXSwapInterval reports other requests).
            SWAP_INTERVAL | MAX_SWAP_INTERVAL => 1,
            // What Mesa and the X server answer for every drawable, whatever a pbuffer's
            // attribute list asked (measured: `glx_queries.c`).
            PRESERVED_CONTENTS => 1,
            LARGEST_PBUFFER => 0,
            _ => return report_once(&format!("glXQueryDrawable: attribute 0x{attrib:04X} is not supported")),
        };
        // SAFETY: room for one value.
        unsafe { ffi::write(value, &[v]) }
    }
    fn glXQueryContext(_dpy: *mut c_void, ctx: *mut c_void, attrib: c_int, value: *mut c_int) -> c_int {
        match super::drawable::query_context(ctx, attrib) {
            // SAFETY: room for one int.
            Ok(v) => unsafe { ffi::write(value, &[v]); 0 },
            Err(e) => e,
        }
    }
    fn glXCreatePbuffer(_dpy: *mut c_void, cfg: *mut c_void, list: *const c_int) -> c_ulong {
        // SAFETY: GLX's contract (None-terminated).
        super::create_pbuffer(&unsafe { attribs(list, false) }, cfg as usize)
    }
    fn glXCreateGLXPbufferSGIX(_dpy: *mut c_void, cfg: *mut c_void, w: c_uint, h: c_uint, _list: *const c_int) -> c_ulong {
        super::create_pbuffer(&[(0x8041, w.min(1 << 30) as c_int), (0x8040, h.min(1 << 30) as c_int)], cfg as usize)
    }
    fn glXDestroyPbuffer(_dpy: *mut c_void, pbuf: c_ulong) -> () {
        super::destroy_drawable(pbuf)
    }
    fn glXCreateGLXPixmap(dpy: *mut c_void, vis: *mut x11::XVisualInfo, pixmap: c_ulong) -> c_ulong {
        // SAFETY: GLX's contract: a live display; `vis` is NULL or the program's XVisualInfo.
        unsafe { super::create_pixmap(dpy, pixmap, config::of_visual(dpy, vis)) }
    }
    fn glXCreatePixmap(dpy: *mut c_void, cfg: *mut c_void, pixmap: c_ulong, _list: *const c_int) -> c_ulong {
        // SAFETY: GLX's contract: a live display.
        unsafe { super::create_pixmap(dpy, pixmap, cfg as usize) }
    }
    fn glXDestroyGLXPixmap(_dpy: *mut c_void, pixmap: c_ulong) -> () {
        super::destroy_drawable(pixmap)
    }
    fn glXDestroyPixmap(_dpy: *mut c_void, pixmap: c_ulong) -> () {
        super::destroy_drawable(pixmap)
    }
    fn glXUseXFont(font: c_ulong, first: c_int, count: c_int, list_base: c_int) -> () {
        let dpy = with_registry(|r| r.glx_drawable.1) as *mut c_void;
        crate::current::with_ctx("glXUseXFont", (), |c| {
            // SAFETY: the display the context is current on is live (GLX's contract).
            unsafe { super::xfont::use_x_font(c, dpy, font, first, count, list_base) }
        })
    }
    fn glXIsDirect(_dpy: *mut c_void, _ctx: *mut c_void) -> c_int {
        1
    }
    fn glXGetCurrentContext() -> *mut c_void {
        with_registry(|r| r.current.map_or(std::ptr::null_mut(), |c| c as *mut c_void))
    }
    fn glXGetCurrentDrawable() -> c_ulong {
        with_registry(|r| r.glx_drawable.0)
    }
    fn glXGetCurrentReadDrawable() -> c_ulong {
        with_registry(|r| r.glx_read)
    }
    fn glXGetCurrentReadDrawableSGI() -> c_ulong {
        with_registry(|r| r.glx_read)
    }
    fn glXGetCurrentDisplay() -> *mut c_void {
        with_registry(|r| r.glx_drawable.1 as *mut c_void)
    }
    fn glXWaitGL() -> c_int {
        crate::current::with_ctx("glXWaitGL", (), |c| {
            ffvk::Gl::finish(&mut c.gl);
            c.update_pixmap();
            c.settle_window();
        });
        0
    }
    fn glXWaitX() -> c_int {
        let dpy = with_registry(|r| r.glx_drawable.1);
        if dpy != 0 {
            // SAFETY: the current display is live while a context is current on it.
            unsafe { x11::sync(dpy as *mut c_void) };
        }
        0
    }
    fn glXSwapIntervalEXT(_dpy: *mut c_void, _drawable: c_ulong, interval: c_int) -> c_int {
        swap_interval(interval)
    }
    fn glXSwapIntervalMESA(interval: c_int) -> c_int {
        swap_interval(interval)
    }
    fn glXSwapIntervalSGI(interval: c_int) -> c_int {
        swap_interval(interval)
    }
}

const EXTENSIONS: &[u8] =
    b"GLX_ARB_get_proc_address GLX_ARB_create_context GLX_ARB_create_context_profile GLX_EXT_swap_control GLX_MESA_swap_control GLX_SGI_swap_control GLX_SGI_make_current_read\0";

fn client_string(name: c_int) -> *const c_char {
    let s: &'static [u8] = match name {
        tok::VENDOR => b"ffvk\0",
        tok::VERSION => b"1.4 ffvk\0",
        tok::EXTENSIONS => EXTENSIONS,
        _ => return std::ptr::null(),
    };
    s.as_ptr().cast()
}

/// A malloc'd GLXFBConfig array of `ids` (the program XFree()s it); NULL when empty.
fn config_list(ids: &[usize]) -> *mut usize {
    extern "C" {
        fn malloc(n: usize) -> *mut c_void;
    }
    if ids.is_empty() {
        return std::ptr::null_mut();
    }
    // SAFETY: malloc has no preconditions.
    let p = unsafe { malloc(std::mem::size_of_val(ids)) }.cast::<usize>();
    if !p.is_null() {
        // SAFETY: fresh allocation of `ids.len()` pointer-sized elements.
        unsafe { p.copy_from_nonoverlapping(ids.as_ptr(), ids.len()) };
    }
    p
}

/// Swaps always wait for vertical blank (FIFO): other intervals are reported.
fn swap_interval(interval: c_int) -> c_int {
    if interval != 1 {
        report_once(&format!("glXSwapInterval({interval}): ffvk presents with FIFO (interval 1) only"));
    }
    0
}
