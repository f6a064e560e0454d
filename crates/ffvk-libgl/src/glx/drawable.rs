//! Which config each GLX drawable and context has: glXCreateWindow's, glXCreatePixmap's and
//! glXCreatePbuffer's config (a plain X window takes its first context's, in
//! `make_current`), glXQueryDrawable's GLX_FBCONFIG_ID and glXQueryContext's answers.

use std::ffi::{c_int, c_void};

use super::{config, tok};
use crate::current::{with_registry, Registry};

/// The GLX config of context `id` (config 1 or 2, [`config::STENCIL`] for unknown ones).
pub(super) fn context_config(r: &Registry, id: usize) -> usize {
    match r.stencil.get(&id) {
        Some(false) => config::NO_STENCIL,
        _ => config::STENCIL,
    }
}

/// One of ffvk's two configs for a GLXFBConfig handle a program passes (anything but
/// the stencil-less one is the stencil one, as `config::has_stencil` reads it).
pub(super) fn known_config(config: usize) -> usize {
    if config::has_stencil(config) {
        config::STENCIL
    } else {
        config::NO_STENCIL
    }
}

/// glXCreateWindow: the window's config is `config` from now on.
pub(super) fn create_window(win: std::ffi::c_ulong, config: usize) -> std::ffi::c_ulong {
    with_registry(|r| r.glx_configs.insert(win as usize, known_config(config)));
    win
}

/// GLX_FBCONFIG_ID of a drawable (None: not a GLX drawable yet, GLXBadDrawable).
pub(super) fn drawable_config(drawable: std::ffi::c_ulong) -> Option<usize> {
    with_registry(|r| r.glx_configs.get(&(drawable as usize)).copied())
}

/// glXQueryContext's answer for GLX_FBCONFIG_ID, GLX_RENDER_TYPE and GLX_SCREEN; Err is
/// the GLX error (GLX_BAD_CONTEXT, GLX_BAD_ATTRIBUTE).
pub(super) fn query_context(ctx: *mut c_void, attrib: c_int) -> Result<c_int, c_int> {
    const BAD_CONTEXT: c_int = 5;
    const RGBA_TYPE: c_int = 0x8014;
    const SCREEN: c_int = 0x800C;
    with_registry(|r| {
        if !r.contexts.contains_key(&(ctx as usize)) {
            return Err(BAD_CONTEXT);
        }
        match attrib {
            tok::FBCONFIG_ID => Ok(context_config(r, ctx as usize) as c_int),
            tok::RENDER_TYPE => Ok(RGBA_TYPE),
            // The screen of ffvk's configs' visuals (config::visual is asked for screen 0).
            SCREEN => Ok(0),
            _ => Err(tok::BAD_ATTRIBUTE),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::glx::{create_pbuffer, destroy_context, destroy_drawable, new_context};

    /// glXQueryContext answers the context's own config (not its share group's first),
    /// and GLX's errors for an unknown context or attribute.
    #[test]
    fn query_context_answers_the_contexts_config() {
        let a = new_context(std::ptr::null_mut(), config::STENCIL);
        let b = new_context(a, config::NO_STENCIL);
        assert_eq!(query_context(a, tok::FBCONFIG_ID), Ok(config::STENCIL as c_int));
        assert_eq!(query_context(b, tok::FBCONFIG_ID), Ok(config::NO_STENCIL as c_int));
        assert_eq!(query_context(b, tok::RENDER_TYPE), Ok(0x8014));
        assert_eq!(query_context(b, 0x800C), Ok(0), "GLX_SCREEN");
        assert_eq!(query_context(b, tok::DEPTH_SIZE), Err(tok::BAD_ATTRIBUTE));
        assert_eq!(query_context(0xdead as *mut c_void, tok::FBCONFIG_ID), Err(5), "GLX_BAD_CONTEXT");
        destroy_context(b);
        destroy_context(a);
    }

    /// Drawables keep the config they were made with (normalised to ffvk's two) until
    /// destroyed.
    #[test]
    fn drawables_keep_their_configs() {
        let pb = create_pbuffer(&[(0x8041, 4), (0x8040, 4)], config::NO_STENCIL);
        assert_eq!(drawable_config(pb), Some(config::NO_STENCIL));
        assert_eq!(create_window(0x1234, 77), 0x1234);
        assert_eq!(drawable_config(0x1234), Some(config::STENCIL), "an unknown handle is the stencil config");
        destroy_drawable(pb);
        destroy_drawable(0x1234);
        assert_eq!((drawable_config(pb), drawable_config(0x1234)), (None, None));
    }
}
