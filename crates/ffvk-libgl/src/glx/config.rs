//! GLX's configs: RGBA8, depth 24, double-buffered, accum 16, with stencil 8 ([`STENCIL`],
//! the screen's first 24-bit TrueColor visual) and without stencil ([`NO_STENCIL`], a
//! second such visual, offered where the screen has one: X servers with GLX list many).
//!
//! The visual id tells which config an XVisualInfo is (glXCreateContext, glXGetConfig),
//! as with Mesa; the config reaches the context, whose window then has a stencil-less
//! depth buffer when it asked for no stencil (no stencil-keeping depth clears) and reports
//! GL_STENCIL_BITS 0.

use std::ffi::c_void;

use super::{tok, x11};

/// The config with an 8-bit stencil buffer (GLXFBConfig handle and GLX_FBCONFIG_ID).
pub const STENCIL: usize = 1;
/// The config without a stencil buffer.
pub const NO_STENCIL: usize = 2;

/// Whether config `id` has a stencil buffer (unknown handles are the stencil one).
pub fn has_stencil(id: usize) -> bool {
    id != NO_STENCIL
}

/// Config `id`'s value of `attrib`.
pub fn value(attrib: i32, id: usize) -> Option<i32> {
    use tok::*;
    Some(match attrib {
        USE_GL | RGBA | DOUBLEBUFFER | X_RENDERABLE => 1,
        BUFFER_SIZE => 32,
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => 8,
        DEPTH_SIZE => 24,
        STENCIL_SIZE => 8 * i32::from(has_stencil(id)),
        LEVEL | STEREO | AUX_BUFFERS | SAMPLE_BUFFERS | SAMPLES => 0,
        // 16 bits per channel, as Mesa's visuals with an accumulation buffer.
        ACCUM_RED_SIZE..=ACCUM_ALPHA_SIZE => ffvk_gl::accum::ACCUM_BITS as i32,
        X_VISUAL_TYPE => TRUE_COLOR,
        DRAWABLE_TYPE => ALL_DRAWABLES,
        // GLX_MAX_PBUFFER_WIDTH/HEIGHT/PIXELS.
        0x8016 | 0x8017 => 16384,
        0x8018 => 16384 * 16384,
        RENDER_TYPE => RGBA_BIT,
        FBCONFIG_ID => (if has_stencil(id) { STENCIL } else { NO_STENCIL }) as i32,
        _ => return None,
    })
}

/// Whether config `id` satisfies a request (minimum sizes, exact booleans).
pub fn satisfies(list: &[(i32, i32)], old_style: bool, id: usize) -> bool {
    use tok::*;
    let rgba = !old_style || list.iter().any(|&(k, _)| k == RGBA);
    let stencil = value(STENCIL_SIZE, id).unwrap_or(0);
    rgba && list.iter().all(|&(k, v)| match k {
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => v <= 8,
        DEPTH_SIZE => v <= 24,
        BUFFER_SIZE => v <= 32,
        STENCIL_SIZE => v <= stencil,
        STEREO | SAMPLE_BUFFERS | SAMPLES | AUX_BUFFERS => v <= 0,
        ACCUM_RED_SIZE..=ACCUM_ALPHA_SIZE => v <= ffvk_gl::accum::ACCUM_BITS as i32,
        DRAWABLE_TYPE => v == -1 || v & !ALL_DRAWABLES == 0,
        RENDER_TYPE => v == -1 || v & RGBA_BIT != 0,
        DOUBLEBUFFER if !old_style => v != 0 || v == -1,
        FBCONFIG_ID if !old_style => v == -1 || v as usize == id,
        _ => true,
    })
}

/// The configs of `screen` satisfying a request, in GLX's order (GLX 1.4 §3.3.3: fewer
/// stencil bits first, as Mesa sorts: a program that asks for no stencil gets none).
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn matching(dpy: *mut c_void, screen: i32, list: &[(i32, i32)], old_style: bool) -> Vec<usize> {
    // SAFETY: the caller's contract.
    let second = unsafe { x11::second_true_colour_visual(dpy, screen) }.is_some();
    [NO_STENCIL, STENCIL]
        .into_iter()
        .filter(|&id| id == STENCIL || second)
        .filter(|&id| satisfies(list, old_style, id))
        .collect()
}

/// Config `id`'s X visual on `screen`.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn visual(dpy: *mut c_void, screen: i32, id: usize) -> Option<x11::XVisualInfo> {
    // SAFETY: the caller's contract (both).
    unsafe {
        match has_stencil(id) {
            true => x11::true_colour_visual(dpy, screen),
            false => x11::second_true_colour_visual(dpy, screen),
        }
    }
}

/// The config an XVisualInfo a program passes (glXCreateContext, glXGetConfig) is:
/// the stencil-less one's visual id, else the stencil one.
///
/// # Safety
/// `dpy` is a live `Display*`; `vis` is NULL or points to an XVisualInfo.
pub unsafe fn of_visual(dpy: *mut c_void, vis: *const x11::XVisualInfo) -> usize {
    if vis.is_null() {
        return STENCIL;
    }
    // SAFETY: the caller's contract.
    let vi = unsafe { *vis };
    // SAFETY: the caller's contract.
    match unsafe { x11::second_true_colour_visual(dpy, vi.screen) } {
        Some(v) if v.visualid == vi.visualid => NO_STENCIL,
        _ => STENCIL,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_sizes_of_the_two_configs() {
        assert_eq!(value(tok::STENCIL_SIZE, STENCIL), Some(8));
        assert_eq!(value(tok::STENCIL_SIZE, NO_STENCIL), Some(0));
        assert_eq!(value(tok::FBCONFIG_ID, NO_STENCIL), Some(NO_STENCIL as i32));
        let asks = |s: i32| [(tok::RGBA, 1), (tok::STENCIL_SIZE, s)];
        assert!(satisfies(&asks(0), true, NO_STENCIL) && satisfies(&asks(0), true, STENCIL));
        assert!(!satisfies(&asks(1), true, NO_STENCIL) && satisfies(&asks(1), true, STENCIL));
        assert!(!satisfies(&[(tok::FBCONFIG_ID, 1)], false, NO_STENCIL));
    }
}
