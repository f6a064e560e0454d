//! **ffvk**: legacy fixed-function OpenGL (1.x–2.1) texturing on Vulkan.
//!
//! ```no_run
//! use ffvk::{gl, ContextExt, Gl};
//! let mut ctx = ffvk::Context::headless(256, 256).expect("Vulkan");
//! ctx.clear_color(0.0, 0.0, 0.0, 1.0);
//! ctx.clear(gl::COLOR_BUFFER_BIT);
//! ctx.begin(gl::TRIANGLES);
//! ctx.color3f(1.0, 0.0, 0.0);
//! ctx.vertex2f(-1.0, -1.0);
//! ctx.vertex2f(1.0, -1.0);
//! ctx.vertex2f(0.0, 1.0);
//! ctx.end();
//! let png = ffvk::snapshot(&mut ctx, 256, 256).expect("readback");
//! ```
//!
//! Headless is the default; [`WindowContext`] shows frames in a window (`swap_buffers`),
//! see [`window`] and `examples/glut_port.rs`.
//!
//! Coordinates follow GL: window origin bottom-left, clip z in [−1, 1], counter-clockwise
//! front faces. Internally GL window row *y* is Vulkan framebuffer row *y* (no Y flip),
//! which makes Vulkan see mirrored winding (front face CLOCKWISE) and keeps CopyTexImage,
//! ReadPixels and texture uploads free of row reversal; [`snapshot`] flips to top-first.
#![warn(missing_docs)]

pub mod files;
pub mod window;

use std::sync::{Arc, Once};

pub use ffvk_gl::consts as gl;
pub use ffvk_gl::debug::set_stderr_messages;
/// GL calls with Rust enums instead of raw `GLenum`s (`ffvk_gl::typed`), so a port needs
/// no second dependency on `ffvk-gl`.
pub use ffvk_gl::typed;
pub use ffvk_gl::{
    enum_name, error_name, ArrayData, DebugMessage, DebugSeverity, DebugSource, DebugType, Gl, GlContext,
};
pub use ffvk_render::{Renderer, Stats, UberMode};
pub use ffvk_vk::{DeviceChoice, Message, MessageLog, Severity};
/// The `image` crate [`snapshot`] returns images of (save them with `img.save("a.png")`).
pub use image;
pub use window::{PresentMode, WindowContext};

/// Errors creating, resizing or presenting a context.
///
/// `Debug` shows the message too (with its install hint), so `fn main() -> Result<(), Box<dyn
/// std::error::Error>>` and `?` print why, not just a variant name.
#[derive(thiserror::Error)]
pub enum Error {
    /// Vulkan set-up failed (no driver, no validation layer, ...).
    #[error(transparent)]
    Vulkan(#[from] ffvk_vk::VkError),
    /// Renderer set-up failed (shader compiler, ...).
    #[error(transparent)]
    Render(#[from] ffvk_render::RenderError),
    /// The framebuffer size is zero or larger than GL_MAX_VIEWPORT_DIMS.
    #[error("framebuffer size {width}x{height}: each side must be 1 to {max}")]
    Size {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The largest side (GL_MAX_VIEWPORT_DIMS).
        max: u32,
    },
}

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Vulkan(e) => write!(f, "Vulkan({e:?}): {e}"),
            Error::Render(e) => write!(f, "Render({e:?}): {e}"),
            Error::Size { .. } => write!(f, "Size: {self}"),
        }
    }
}

/// A GL context rendering with Vulkan.
pub type Context = GlContext<Renderer>;

/// How to create a context.
#[derive(Clone, Debug)]
pub struct Options {
    /// Framebuffer width.
    pub width: u32,
    /// Framebuffer height.
    pub height: u32,
    /// Run under VK_LAYER_KHRONOS_validation with synchronization validation. Default:
    /// on in debug builds or with `FFVK_VALIDATION=1`, off with `FFVK_VALIDATION=0`.
    pub validation: bool,
    /// Fail ([`ffvk_vk::VkError::NoValidationLayer`]) rather than run unvalidated when
    /// `validation` is on and the layer is not installed. Default: only with
    /// `FFVK_VALIDATION=1`; otherwise a debug build warns once (through `log`, or on stderr
    /// when no logger is installed) and runs without the layer. Tests set it.
    pub require_validation: bool,
    /// Which device (default: `FFVK_DEVICE`, else lavapipe).
    pub device: DeviceChoice,
    /// How a [`WindowContext`] presents (default FIFO, i.e. vsync); unused headless.
    pub present_mode: PresentMode,
    /// Whether the default framebuffer has a stencil buffer (default: yes). Without one
    /// (an EGL/GLX config of no stencil bits) GL_STENCIL_BITS is 0 and the depth buffer
    /// is stencil-less.
    pub stencil: bool,
}

impl Options {
    /// Defaults for a framebuffer of `width`×`height`.
    pub fn new(width: u32, height: u32) -> Self {
        let (validation, require_validation) = match std::env::var("FFVK_VALIDATION").ok().as_deref() {
            Some("0") => (false, false),
            Some(_) => (true, true),
            None => (cfg!(debug_assertions), false),
        };
        Self {
            width,
            height,
            validation,
            require_validation,
            device: DeviceChoice::from_env(),
            present_mode: PresentMode::default(),
            stencil: true,
        }
    }

    /// Defaults with validation on and mandatory (what tests use).
    pub fn validated(width: u32, height: u32) -> Self {
        Self { validation: true, require_validation: true, ..Self::new(width, height) }
    }
}

/// Creates the instance `opts` asks for, with `extensions`; without the validation layer
/// and `require_validation` off, warns once and goes on without it.
pub(crate) fn instance(opts: &Options, extensions: Vec<std::ffi::CString>) -> Result<Arc<ffvk_vk::Instance>, Error> {
    let make =
        |validation| ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions { validation, extensions: extensions.clone() });
    match make(opts.validation) {
        Err(ffvk_vk::VkError::NoValidationLayer) if opts.validation && !opts.require_validation => {
            static WARNED: Once = Once::new();
            WARNED.call_once(|| {
                let text = "ffvk: warning: VK_LAYER_KHRONOS_validation is not installed (Debian package \
                            vulkan-validationlayers); running without validation (FFVK_VALIDATION=1 makes \
                            it mandatory, FFVK_VALIDATION=0 turns it off)";
                if log::max_level() == log::LevelFilter::Off {
                    eprintln!("{text}");
                } else {
                    log::warn!("{text}");
                }
            });
            Ok(Arc::new(make(false)?))
        }
        r => Ok(Arc::new(r?)),
    }
}

/// Creates a headless context with its own instance and device.
pub fn create(opts: &Options) -> Result<Context, Error> {
    let (width, height, max) = (opts.width, opts.height, ffvk_gl::texture::MAX_TEXTURE_SIZE as u32);
    if !(1..=max).contains(&width) || !(1..=max).contains(&height) {
        return Err(Error::Size { width, height, max });
    }
    let device = ffvk_vk::Device::new(instance(opts, vec![])?, &opts.device)?;
    let fb = ffvk_render::Framebuffer { window: false, stencil: opts.stencil };
    let renderer = Renderer::with_framebuffer(&device, width, height, fb)?;
    Ok(GlContext::new(renderer))
}

/// Context creation shortcuts.
pub trait ContextExt: Sized {
    /// A headless context with default [`Options`].
    fn headless(width: u32, height: u32) -> Result<Self, Error>;
    /// The validation message log (clone it before dropping the context, then check it
    /// after: leaks are reported at device destruction).
    fn messages(&self) -> MessageLog;
}

impl ContextExt for Context {
    fn headless(width: u32, height: u32) -> Result<Self, Error> {
        create(&Options::new(width, height))
    }
    fn messages(&self) -> MessageLog {
        self.backend().device().instance().messages()
    }
}

/// Why [`snapshot`] could not read the framebuffer.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SnapshotError {
    /// The size is zero or its byte count does not fit in memory.
    #[error("snapshot of {w}x{h}: empty or too large")]
    BadSize {
        /// Requested width.
        w: u32,
        /// Requested height.
        h: u32,
    },
    /// The rectangle is larger than the framebuffer (GL leaves the pixels outside it
    /// undefined).
    #[error("snapshot of {w}x{h} is larger than the {fw}x{fh} framebuffer")]
    OutOfRange {
        /// Requested width.
        w: u32,
        /// Requested height.
        h: u32,
        /// Framebuffer width.
        fw: u32,
        /// Framebuffer height.
        fh: u32,
    },
    /// glReadPixels returned fewer bytes than `w`×`h` RGBA8 needs. The GL error it recorded
    /// (inside glBegin/glEnd, an incomplete framebuffer, out of memory) stays pending for
    /// the caller's glGetError.
    #[error("snapshot of {w}x{h}: glReadPixels returned {got} of {want} bytes (see glGetError)")]
    ShortRead {
        /// Requested width.
        w: u32,
        /// Requested height.
        h: u32,
        /// Bytes returned.
        got: usize,
        /// Bytes needed.
        want: usize,
    },
}

/// Reads a `w`×`h` colour buffer as an upright image (top row first), like a screenshot.
///
/// A readback that GL refuses (short data) is an error, never an image of black rows; so is
/// a rectangle larger than the framebuffer (GL leaves those pixels undefined).
pub fn snapshot<G: Gl + ?Sized>(gl: &mut G, w: u32, h: u32) -> Result<image::RgbaImage, SnapshotError> {
    let want = (w as usize).checked_mul(h as usize).and_then(|n| n.checked_mul(4));
    let want = match want {
        Some(n) if n > 0 && w <= i32::MAX as u32 && h <= i32::MAX as u32 => n,
        _ => return Err(SnapshotError::BadSize { w, h }),
    };
    if let Some((fw, fh)) = gl.framebuffer_size().filter(|&(fw, fh)| w > fw || h > fh) {
        return Err(SnapshotError::OutOfRange { w, h, fw, fh });
    }
    let bottom_first = read_rgba(gl, w, h);
    if bottom_first.len() != want {
        return Err(SnapshotError::ShortRead { w, h, got: bottom_first.len(), want });
    }
    flip_rows(w, h, &bottom_first).ok_or(SnapshotError::BadSize { w, h })
}

/// glReadPixels of RGBA8, bottom-first, with PACK_ALIGNMENT 4 (rows of RGBA8 are aligned).
pub fn read_rgba<G: Gl + ?Sized>(gl: &mut G, w: u32, h: u32) -> Vec<u8> {
    gl.read_pixels(0, 0, w as i32, h as i32, gl::RGBA, gl::UNSIGNED_BYTE)
}

/// Converts bottom-first RGBA8 rows (GL order) into an upright image; `None` unless
/// `bottom_first` holds exactly `w`×`h`×4 bytes.
pub fn flip_rows(w: u32, h: u32, bottom_first: &[u8]) -> Option<image::RgbaImage> {
    let row = w as usize * 4;
    if bottom_first.len() != row.checked_mul(h as usize)? {
        return None;
    }
    let mut out = Vec::with_capacity(bottom_first.len());
    for y in (0..h as usize).rev() {
        out.extend_from_slice(&bottom_first[y * row..(y + 1) * row]);
    }
    image::RgbaImage::from_raw(w, h, out)
}
