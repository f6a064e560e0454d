//! EGL queries and the remaining small entry points.

use std::ffi::c_void;

use super::*;
use crate::current::with_registry;

/// Whether config `id` satisfies `attrib >= value` (or the exact/bitmask rules EGL
/// defines for the non-size attributes). Unknown attributes are ignored.
pub fn config_satisfies(attrib: i32, v: i32, id: usize) -> bool {
    const DONT_CARE: i32 = -1;
    if v == DONT_CARE {
        return true;
    }
    match attrib {
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => v <= 8,
        BUFFER_SIZE => v <= 32,
        DEPTH_SIZE => v <= 24,
        STENCIL_SIZE => v <= stencil_bits(id),
        SAMPLES | SAMPLE_BUFFERS => v <= 0,
        SURFACE_TYPE => v & !(PBUFFER_BIT | WINDOW_BIT) == 0,
        RENDERABLE_TYPE | CONFORMANT => v & !RENDERABLE == 0,
        CONFIG_ID => v == id as i32,
        COLOR_BUFFER_TYPE => v == RGB_BUFFER,
        _ => true,
    }
}

/// The config's EGL_RENDERABLE_TYPE: desktop GL, and the OpenGL ES 1.x bit, because
/// programs such as Debian's xscreensaver GL hacks choose their config by
/// EGL_OPENGL_ES_BIT and then bind EGL_OPENGL_API for a GL 1.3 context (Mesa's configs
/// carry both bits). ES contexts themselves are refused (eglBindAPI).
const RENDERABLE: i32 = OPENGL_BIT | 0x0001;

/// Why a context with these attributes cannot be made, if it cannot.
pub fn context_refusal(asked: &[(i64, i64)]) -> Option<String> {
    let get = |k: i32| asked.iter().find(|a| a.0 == i64::from(k)).map(|a| a.1);
    let major = get(CONTEXT_MAJOR_VERSION).unwrap_or(1);
    let minor = get(CONTEXT_MINOR_VERSION).unwrap_or(0);
    if (major, minor) > (2, 1) {
        return Some(format!("GL {major}.{minor} requested; ffvk is a GL 1.x fixed-function implementation"));
    }
    match get(CONTEXT_OPENGL_PROFILE_MASK) {
        Some(m) if m & CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT == 0 => Some("a core profile was requested".into()),
        _ => None,
    }
}

/// Stencil bits of config `id` (CONFIG_NO_STENCIL has none).
fn stencil_bits(id: usize) -> i32 {
    if id == CONFIG_NO_STENCIL {
        0
    } else {
        8
    }
}

fn config_attrib(attrib: i32, id: usize) -> Option<i32> {
    Some(match attrib {
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => 8,
        BUFFER_SIZE => 32,
        DEPTH_SIZE => 24,
        STENCIL_SIZE => stencil_bits(id),
        SAMPLES | SAMPLE_BUFFERS | NATIVE_RENDERABLE => 0,
        CONFIG_CAVEAT => NONE,
        CONFIG_ID => id as i32,
        SURFACE_TYPE => PBUFFER_BIT | WINDOW_BIT,
        RENDERABLE_TYPE | CONFORMANT => RENDERABLE,
        COLOR_BUFFER_TYPE => RGB_BUFFER,
        MAX_PBUFFER_WIDTH | MAX_PBUFFER_HEIGHT => 16384,
        MAX_PBUFFER_PIXELS => 16384 * 16384,
        _ => return None,
    })
}

macro_rules! entry {
    ($(fn $name:ident($($a:ident: $t:ty),*) -> $r:ty $body:block)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("EGL entry point `", stringify!($name), "`.")]
            pub unsafe extern "C" fn $name($($a: $t),*) -> $r $body
        )*
        /// This module's exports by name.
        pub fn procs() -> Vec<(&'static str, usize)> {
            vec![$((stringify!($name), $name as *const () as usize)),*]
        }
    };
}

entry! {
    fn eglGetConfigAttrib(dpy: *mut c_void, config: *mut c_void, attrib: i32, out: *mut i32) -> u32 {
        with_registry(|r| {
            if dpy as usize != DISPLAY {
                return fail(r, BAD_DISPLAY, FALSE);
            }
            if !is_config(config) {
                return fail(r, BAD_CONFIG, FALSE);
            }
            let native_visual = || {
                // SAFETY: the display the program gave eglGetDisplay is live (EGL's contract).
                (r.egl_native_display != 0).then(|| unsafe {
                    crate::glx::x11::true_colour_visual(r.egl_native_display as *mut c_void, 0)
                        .map_or(0, |v| v.visualid as i32)
                })
            };
            let v = if attrib == NATIVE_VISUAL_ID { native_visual().or(Some(0)) } else { config_attrib(attrib, config as usize) };
            match v {
                // SAFETY: room for one EGLint (EGL's contract).
                Some(v) => unsafe { crate::ffi::write(out, &[v]); TRUE },
                None => fail(r, BAD_ATTRIBUTE, FALSE),
            }
        })
    }
    fn eglQueryString(dpy: *mut c_void, name: i32) -> *const u8 {
        let s: &'static [u8] = match (dpy.is_null(), name) {
            (true, EXTENSIONS) => b"EGL_EXT_client_extensions EGL_EXT_platform_base EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless\0",
            (true, VERSION) => b"1.5\0",
            (false, EXTENSIONS) => b"EGL_KHR_create_context EGL_KHR_surfaceless_context\0",
            (false, VERSION) => b"1.5 ffvk\0",
            (false, VENDOR) => b"ffvk\0",
            (false, CLIENT_APIS) => b"OpenGL\0",
            _ => return with_registry(|r| fail(r, BAD_PARAMETER, std::ptr::null())),
        };
        s.as_ptr()
    }
    fn eglQuerySurface(dpy: *mut c_void, surface: *mut c_void, attrib: i32, out: *mut i32) -> u32 {
        with_registry(|r| {
            if dpy as usize != DISPLAY {
                return fail(r, BAD_DISPLAY, FALSE);
            }
            let id = surface as *const () as usize;
            let Some(&(w, h)) = r.surfaces.get(&id) else { return fail(r, BAD_SURFACE, FALSE) };
            let info = r.surface_info.get(&id).copied();
            let pbuffer = info.and_then(|s| s.largest);
            let v = match (attrib, pbuffer) {
                (WIDTH, _) => w as i32,
                (HEIGHT, _) => h as i32,
                (CONFIG_ID, _) => info.map_or(CONFIG, |s| s.config) as i32,
                // Pbuffers and windows are double-buffered (as Mesa's).
                (RENDER_BUFFER, _) => BACK_BUFFER,
                (LARGEST_PBUFFER, Some(largest)) => i32::from(largest),
                (TEXTURE_FORMAT | TEXTURE_TARGET, Some(_)) => NO_TEXTURE,
                (MIPMAP_TEXTURE, Some(_)) => 0,
                // Pbuffer attributes of a window: `out` is left as it is (EGL 1.5 §3.5.6).
                (LARGEST_PBUFFER | TEXTURE_FORMAT | TEXTURE_TARGET | MIPMAP_TEXTURE, None) => return TRUE,
                _ => return fail(r, BAD_ATTRIBUTE, FALSE),
            };
            // SAFETY: room for one EGLint.
            unsafe { crate::ffi::write(out, &[v]) };
            TRUE
        })
    }
    fn eglQueryContext(dpy: *mut c_void, ctx: *mut c_void, attrib: i32, out: *mut i32) -> u32 {
        with_registry(|r| {
            if dpy as usize != DISPLAY || !r.contexts.contains_key(&(ctx as *const () as usize)) {
                return fail(r, BAD_CONTEXT, FALSE);
            }
            let id = ctx as *const () as usize;
            let v = match attrib {
                CONFIG_ID => match r.stencil.get(&id) {
                    Some(false) => CONFIG_NO_STENCIL as i32,
                    _ => CONFIG as i32,
                },
                CONTEXT_CLIENT_TYPE => OPENGL_API as i32,
                // A context bound to a surface renders to its back buffer (EGL_NONE while
                // not current, or surfaceless).
                RENDER_BUFFER if r.current == Some(id) && r.egl_current_surfaces.0 != 0 => BACK_BUFFER,
                RENDER_BUFFER => NONE,
                _ => return fail(r, BAD_ATTRIBUTE, FALSE),
            };
            // SAFETY: room for one EGLint.
            unsafe { crate::ffi::write(out, &[v]) };
            TRUE
        })
    }
    fn eglGetCurrentContext() -> *mut c_void {
        with_registry(|r| r.current.map_or(std::ptr::null_mut(), |c| c as *mut c_void))
    }
    fn eglGetCurrentDisplay() -> *mut c_void {
        with_registry(|r| if r.current.is_some() { DISPLAY as *mut c_void } else { std::ptr::null_mut() })
    }
    fn eglGetCurrentSurface(which: i32) -> *mut c_void {
        with_registry(|r| {
            let (draw, read) = r.egl_current_surfaces;
            match which {
                DRAW => draw as *mut c_void,
                READ => read as *mut c_void,
                _ => fail(r, BAD_PARAMETER, std::ptr::null_mut()),
            }
        })
    }
    fn eglSwapInterval(_dpy: *mut c_void, _interval: i32) -> u32 {
        TRUE
    }
    fn eglWaitGL() -> u32 {
        crate::current::with_ctx("eglWaitGL", (), |c| {
            ffvk::Gl::finish(&mut c.gl);
            c.settle_window();
        });
        TRUE
    }
    fn eglWaitClient() -> u32 {
        crate::current::with_ctx("eglWaitClient", (), |c| {
            ffvk::Gl::finish(&mut c.gl);
            c.settle_window();
        });
        TRUE
    }
    fn eglWaitNative(_engine: i32) -> u32 {
        TRUE
    }
    fn eglReleaseThread() -> u32 {
        with_registry(|r| r.current = None);
        TRUE
    }
    fn eglCreateWindowSurface(dpy: *mut c_void, config: *mut c_void, win: usize, _attribs: *const i32) -> *mut c_void {
        super::window::create_surface(dpy, config, win as std::ffi::c_ulong)
    }
    fn eglCreatePlatformWindowSurface(dpy: *mut c_void, config: *mut c_void, win: *mut c_void, _attribs: *const isize) -> *mut c_void {
        // EGL_KHR_platform_x11: the native window is a pointer to the Window XID.
        // SAFETY: EGL's contract: NULL or a pointer to one Window.
        match unsafe { crate::ffi::read(win.cast::<std::ffi::c_ulong>().cast_const(), 1) } {
            Some(w) => super::window::create_surface(dpy, config, w[0]),
            None => with_registry(|r| fail(r, BAD_NATIVE_WINDOW, std::ptr::null_mut())),
        }
    }
    fn eglCreatePlatformWindowSurfaceEXT(dpy: *mut c_void, config: *mut c_void, win: *mut c_void, _attribs: *const i32) -> *mut c_void {
        // SAFETY: as eglCreatePlatformWindowSurface (the attributes are not read).
        unsafe { eglCreatePlatformWindowSurface(dpy, config, win, std::ptr::null()) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_matching_and_context_refusals() {
        let sat = |k, v| config_satisfies(k, v, CONFIG);
        assert!(sat(DEPTH_SIZE, 24) && !sat(DEPTH_SIZE, 32));
        assert!(sat(STENCIL_SIZE, 8) && !sat(STENCIL_SIZE, 16));
        assert!(sat(RENDERABLE_TYPE, OPENGL_BIT) && !sat(RENDERABLE_TYPE, 0x40));
        assert!(sat(RENDERABLE_TYPE, 0x1) && !sat(RENDERABLE_TYPE, 0x4));
        assert!(sat(SAMPLES, -1));
        assert!(
            config_satisfies(STENCIL_SIZE, 0, CONFIG_NO_STENCIL)
                && !config_satisfies(STENCIL_SIZE, 1, CONFIG_NO_STENCIL)
        );
        assert_eq!(config_attrib(STENCIL_SIZE, CONFIG_NO_STENCIL), Some(0));
        assert_eq!(config_attrib(CONFIG_ID, CONFIG_NO_STENCIL), Some(CONFIG_NO_STENCIL as i32));
        let v = |maj, min| vec![(i64::from(CONTEXT_MAJOR_VERSION), maj), (i64::from(CONTEXT_MINOR_VERSION), min)];
        assert!(context_refusal(&v(2, 1)).is_none());
        assert!(context_refusal(&v(3, 0)).is_some());
        assert!(context_refusal(&[(i64::from(CONTEXT_OPENGL_PROFILE_MASK), 1)]).is_some(), "core profile");
    }
}
