//! GL call dispatch: trace call → [`Gl`] method, one table per area.
//!
//! Each area module has a `dispatch` function that matches the (suffix-free)
//! GL name and returns `Ok(None)` for names outside its area, so the tables
//! stay small and the chain in [`gl_call`] reads as the coverage list.

pub mod arrays;
pub mod buffers;
pub mod convolution;
pub mod eval;
pub mod fbo;
pub mod immediate;
pub mod lists;
pub mod pbo;
pub mod pixels;
pub mod query;
pub mod state;
pub mod statemore;
pub mod texture;
pub mod transform;

use ffvk_gl::{consts as gl, GLenum, Gl};

use crate::args::{Args, Result};
use crate::names::Names;

/// What became of one call.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Outcome {
    /// Replayed through the `Gl` trait.
    Done,
    /// Accepted without effect on the image (queries, debug markers, ...).
    Harmless,
    /// ffvk cannot replay it; the label is what the coverage report lists
    /// (the call's name, or the name with a reason, e.g. a buffer-object form).
    Unsupported(String),
    /// glGetError: the value the trace recorded and the one ffvk returned.
    ErrorCheck {
        /// Recorded in the trace.
        traced: GLenum,
        /// Returned by ffvk.
        ours: GLenum,
    },
    /// A state query executed on ffvk and compared with the trace's output:
    /// `None` when the answers agree (or the value is the driver's own).
    QueryCheck(Option<query::QueryMismatch>),
}

/// One attachment of a framebuffer object (enough to size snapshots).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Attachment {
    /// A texture image: trace texture name, image target, level.
    Texture(u32, GLenum, i32),
    /// A renderbuffer: trace name.
    Renderbuffer(u32),
}

/// Per-context bookkeeping the replayer needs besides ffvk's own state: name
/// maps, and what is needed to size snapshots and bound client-array draws.
#[derive(Debug, Default)]
pub struct GlState {
    /// Trace → ffvk names.
    pub names: Names,
    /// Active texture unit index (0-based).
    pub active_unit: u32,
    /// Texture bound per (unit, TEXTURE_2D | TEXTURE_CUBE_MAP), trace names.
    pub bound_textures: std::collections::HashMap<(u32, GLenum), u32>,
    /// Image sizes per (trace texture, image target, level).
    pub tex_sizes: std::collections::HashMap<(u32, GLenum, i32), (i32, i32)>,
    /// Bound renderbuffer (trace name).
    pub bound_renderbuffer: u32,
    /// Renderbuffer sizes (trace names).
    pub rb_sizes: std::collections::HashMap<u32, (i32, i32)>,
    /// Bound draw framebuffer (trace name; 0 = default).
    pub draw_framebuffer: u32,
    /// Colour attachment 0 per framebuffer (trace names).
    pub fb_color: std::collections::HashMap<u32, Attachment>,
    /// glListBase.
    pub list_base: u32,
    /// Pack pixel-store values the program changed (restored around snapshots).
    pub pack_store: std::collections::HashMap<GLenum, i32>,
    /// Buffer bindings (trace names) and live mappings.
    pub buffers: buffers::Bound,
    /// Client arrays: state per array (for bounding glDrawArrays).
    pub arrays: arrays::ClientArrays,
    /// Default framebuffer size (clips glReadPixels to what exists).
    pub default_size: (i32, i32),
    /// Between a successful glBegin and its glEnd (while a list is compiled: the list's
    /// own glBegin).
    pub in_begin: bool,
    /// The primitives of lists: see [`lists::Prims`].
    pub list_prims: lists::Prims,
    /// The program's pending GL error, taken out of the context before a
    /// snapshot (whose readback must not change it) and handed to the
    /// trace's next glGetError.
    pub saved_error: GLenum,
    /// Bookkeeping saved by each glPushClientAttrib ffvk took.
    pub client_stack: Vec<statemore::SavedClient>,
}

impl GlState {
    /// Notes a colour attachment of the bound draw framebuffer for `fbo_size`: attachment 0,
    /// or another of COLOR_ATTACHMENT1…7 while 0 has none (a framebuffer drawing into
    /// attachment 1 only has its size).
    pub fn note_color(&mut self, attachment: u32, a: Attachment) {
        if attachment == gl::COLOR_ATTACHMENT0 {
            self.fb_color.insert(self.draw_framebuffer, a);
        } else if (gl::COLOR_ATTACHMENT0 + 1..gl::COLOR_ATTACHMENT0 + 8).contains(&attachment) {
            self.fb_color.entry(self.draw_framebuffer).or_insert(a);
        }
    }

    /// Size of the bound draw framebuffer: the FBO's colour attachment when
    /// known, else the default framebuffer's.
    pub fn target_size(&self) -> (i32, i32) {
        self.fbo_size().unwrap_or(self.default_size)
    }

    /// Size of the image attached as colour 0 of the bound draw framebuffer,
    /// or `None` for the default framebuffer (or an FBO we cannot size).
    pub fn fbo_size(&self) -> Option<(i32, i32)> {
        if self.draw_framebuffer == 0 {
            return None;
        }
        match self.fb_color.get(&self.draw_framebuffer)? {
            Attachment::Texture(t, target, level) => self.tex_sizes.get(&(*t, *target, *level)).copied(),
            Attachment::Renderbuffer(r) => self.rb_sizes.get(r).copied(),
        }
    }
}

/// GL names with the vendor suffix dropped (`glBindFramebufferEXT` →
/// `glBindFramebuffer`): the promoted entry points behave the same for
/// everything ffvk implements.
pub fn base_name(name: &str) -> &str {
    for suffix in ["ARB", "EXT", "OES", "MESA", "KHR"] {
        if let Some(stem) = name.strip_suffix(suffix) {
            return stem;
        }
    }
    name
}

/// Calls accepted without replay: they only read state or annotate.
pub fn is_harmless(name: &str) -> bool {
    const EXACT: &[&str] = &[
        "glGetString",
        "glGetStringi",
        "glGetIntegerv",
        "glGetFloatv",
        "glGetPolygonStipple",
        "glGetDoublev",
        "glGetBooleanv",
        "glGetPointerv",
        "glIsEnabled",
        "glIsTexture",
        "glIsList",
        "glIsFramebuffer",
        "glIsRenderbuffer",
        "glGetRenderbufferParameteriv",
        "glPushDebugGroup",
        "glPopDebugGroup",
        "glObjectLabel",
        "glObjectPtrLabel",
        "glDebugMessageInsert",
        "glDebugMessageControl",
        "glDebugMessageCallback",
        "glStringMarkerGREMEDY",
        "glInsertEventMarker",
        "glPushGroupMarker",
        "glPopGroupMarker",
        "glLabelObject",
        "glGetDebugMessageLog",
        "glGetObjectLabel",
    ];
    // glGetTexLevelParameteriv, glGetLightfv, glGetMaterialfv, glGetTexEnviv, ...
    let getter = name.starts_with("glGet") && name != "glGetError";
    EXACT.contains(&name) || getter
}

/// One area's dispatch function: `Ok(None)` for names outside the area.
pub type AreaFn = fn(&str, &Args, &mut dyn Gl, &mut GlState) -> Result<Option<Outcome>>;

/// Replays one GL call on `g`. `name` is the suffix-free name.
#[cfg(test)]
pub fn gl_call(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Outcome> {
    gl_call_hinted(name, &mut None, a, g, st)
}

/// The areas, in the order [`gl_call`] asks them.
const AREAS: [AreaFn; 12] = [
    query::dispatch,
    state::dispatch,
    statemore::dispatch,
    transform::dispatch,
    immediate::dispatch,
    arrays::dispatch,
    lists::dispatch,
    texture::dispatch,
    pixels::dispatch,
    fbo::dispatch,
    buffers::dispatch,
    eval::dispatch,
];

/// [`gl_call`] with a memo of the area that took this name before: areas
/// decide by the name alone, so the replayer keeps one per signature and the
/// call goes straight to its area instead of through every table before it.
/// A stale hint costs one extra lookup, never a wrong dispatch.
pub fn gl_call_hinted(
    name: &str,
    hint: &mut Option<u8>,
    a: &Args,
    g: &mut dyn Gl,
    st: &mut GlState,
) -> Result<Outcome> {
    if let Some(i) = *hint {
        if let Some(out) = AREAS[usize::from(i)](name, a, g, st)? {
            return Ok(out);
        }
        *hint = None;
    }
    if name == "glGetError" {
        let traced = a.ret_i64().map(|v| v as GLenum);
        let pending = g.get_error();
        // GL keeps only the first error: while one saved by a snapshot is
        // pending, later ones would not have been recorded. Between Begin
        // and End glGetError returns 0 (and is itself an error).
        let ours = if !st.in_begin && st.saved_error != gl::NO_ERROR {
            std::mem::replace(&mut st.saved_error, gl::NO_ERROR)
        } else {
            pending
        };
        return Ok(match traced {
            Ok(traced) => Outcome::ErrorCheck { traced, ours },
            // An incomplete final call: nothing to compare.
            Err(_) => Outcome::Done,
        });
    }
    for (i, area) in AREAS.iter().enumerate() {
        if let Some(out) = area(name, a, g, st)? {
            *hint = Some(i as u8);
            return Ok(out);
        }
    }
    if is_harmless(name) {
        // Queries are answered by ffvk too when the program checks them
        // against errors: glIsEnabled etc. have no side effects, so skipping
        // them changes nothing.
        return Ok(Outcome::Harmless);
    }
    Ok(Outcome::Unsupported(name.to_string()))
}

/// Unsupported with a reason (same call name, distinct coverage entry).
pub fn unsupported_because(a: &Args, why: &str) -> Outcome {
    Outcome::Unsupported(format!("{} ({why})", a.call.name))
}

/// Index of texture unit `unit` (GL_TEXTUREi).
pub fn unit_index(unit: GLenum) -> u32 {
    unit.wrapping_sub(gl::TEXTURE0)
}
