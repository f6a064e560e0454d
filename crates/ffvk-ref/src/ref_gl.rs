//! [`RefGl`]: context setup, teardown and the helpers the `Gl` impl builds on.

use crate::bindings as gl;
use crate::client_arrays::ClientArrays;
use crate::egl::EglContext;
use crate::error::RefError;
use crate::fbo::Framebuffer;
use crate::glu::{self, Glu};
use crate::pixel_layout::{self, PixelStore};
use crate::queries::QUERY_BUFFER_LEN;
use ffvk_gl::consts as c;
use std::borrow::Cow;
use std::ffi::CStr;
use std::marker::PhantomData;

/// Mesa driver to render the reference images with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Driver {
    /// LLVM-JIT software rasteriser (the default reference).
    Llvmpipe,
    /// Mesa's plain C reference rasteriser (slow; a second opinion).
    Softpipe,
    /// GL on Vulkan (software: lavapipe), useful to separate GL from Vulkan issues.
    Zink,
}

impl Driver {
    /// Lower-case name that this driver's GL_RENDERER starts with (also its GALLIUM_DRIVER).
    pub fn name(self) -> &'static str {
        match self {
            Driver::Llvmpipe => "llvmpipe",
            Driver::Softpipe => "softpipe",
            Driver::Zink => "zink",
        }
    }

    /// Environment that selects this driver: `LIBGL_ALWAYS_SOFTWARE=1` (stay off GPU
    /// render nodes), `GALLIUM_DRIVER`, and, unless already set, libglvnd's
    /// `__EGL_VENDOR_LIBRARY_FILENAMES` pointing at Mesa, so that a proprietary EGL vendor
    /// (which may also offer the surfaceless platform) is not picked instead.
    ///
    /// These are process-global and Mesa/libglvnd read them when the EGL display is first
    /// initialised, so they only take effect for the first display of the process (or
    /// after every [`RefGl`] has been dropped).
    fn env(self) -> Vec<(&'static str, String)> {
        let mut env = vec![("LIBGL_ALWAYS_SOFTWARE", "1".to_owned()), ("GALLIUM_DRIVER", self.name().to_owned())];
        if std::env::var_os(EGL_VENDOR_VAR).is_none() {
            if let Some(json) = MESA_EGL_VENDOR_JSON.iter().find(|p| std::path::Path::new(p).exists()) {
                env.push((EGL_VENDOR_VAR, (*json).to_owned()));
            }
        }
        env
    }
}

const EGL_VENDOR_VAR: &str = "__EGL_VENDOR_LIBRARY_FILENAMES";
const MESA_EGL_VENDOR_JSON: [&str; 2] =
    ["/usr/share/glvnd/egl_vendor.d/50_mesa.json", "/etc/glvnd/egl_vendor.d/50_mesa.json"];

/// The [`ffvk_gl::Gl`] interface on a real OpenGL compatibility context (Mesa, headless).
///
/// Rendering goes to an off-screen RGBA8 + depth24/stencil8 framebuffer of the size given
/// at creation, which stands in for a window: it stays bound for the context's lifetime,
/// and the viewport and scissor box start out covering it, as for a freshly mapped window.
///
/// `RefGl` is `!Send`: an EGL context is current on one thread. Several may live on one
/// thread; every call first makes its own context current if another one is.
pub struct RefGl {
    pub(crate) gl: Box<gl::Gl>,
    pub(crate) glu: &'static Glu,
    pub(crate) fbo: Framebuffer,
    pub(crate) arrays: ClientArrays,
    /// Copies GL might still point at after a pointer call whose outcome could not be
    /// checked (inside glBegin/glEnd); kept alive until the context goes.
    pub(crate) retired: Vec<crate::client_arrays::ClientArray>,
    /// GL_MAX_TEXTURE_COORDS: the client texture units whose arrays draws must check.
    pub(crate) max_tex_coords: u32,
    /// Set between a valid glBegin and glEnd, where GL forbids queries; used to skip the
    /// backend's own bookkeeping queries there (they would add INVALID_OPERATION errors).
    pub(crate) in_begin_end: bool,
    /// Last valid glClientActiveTexture unit, for pointer calls where GL can't be queried.
    pub(crate) client_unit_hint: usize,
    /// glPushClientAttrib snapshots of `arrays` and `client_unit_hint` (None: the entry
    /// saved no vertex arrays), so popped pointers stay valid and bounds-checked.
    pub(crate) client_stack: Vec<Option<(ClientArrays, usize)>>,
    /// glSelectBuffer / glFeedbackBuffer memory and the last results.
    pub(crate) select: crate::select::SelectBuffers,
    width: u32,
    height: u32,
    /// Declared last: the context is destroyed after the fields above are dropped.
    egl: EglContext,
    /// Raw-pointer marker: makes `RefGl` neither `Send` nor `Sync`.
    _not_send: PhantomData<*const ()>,
}

impl RefGl {
    /// Creates a context on whatever driver the environment selects, with a
    /// `width`×`height` framebuffer: llvmpipe on machines without GPU render nodes, unless
    /// `GALLIUM_DRIVER` etc. say otherwise. The environment is left untouched; for a
    /// reproducible reference on any machine use [`RefGl::new_with_driver`].
    ///
    /// Fails with a message naming the Debian packages to install when libEGL, Mesa or
    /// libGLU are missing.
    pub fn new(width: u32, height: u32) -> Result<RefGl, RefError> {
        Self::with_env(width, height, &[])
    }

    fn with_env(width: u32, height: u32, env: &[(&str, String)]) -> Result<RefGl, RefError> {
        let invalid = |reason: &str| RefError::InvalidSize { width, height, reason: reason.to_owned() };
        let (w, h) = match (i32::try_from(width), i32::try_from(height)) {
            (Ok(w), Ok(h)) if w > 0 && h > 0 => (w, h),
            _ => return Err(invalid("must be between 1 and i32::MAX")),
        };
        let glu = glu::glu()?;
        let egl = EglContext::new(env)?;
        let g = Box::new(gl::Gl::load_with(|name| egl.get_proc_address(name)));
        check_entry_points(&g)?;

        let mut max_rb = 0;
        // SAFETY: the context was made current by EglContext::new; MAX_RENDERBUFFER_SIZE
        // writes one integer into `max_rb`.
        unsafe { g.GetIntegerv(gl::MAX_RENDERBUFFER_SIZE, &mut max_rb) };
        if w > max_rb || h > max_rb {
            return Err(invalid(&format!("GL_MAX_RENDERBUFFER_SIZE is {max_rb}")));
        }
        let fbo = Framebuffer::new(&g, w, h)?;
        let mut max_tex_coords = 0;
        // SAFETY: context current; scalar arguments and one written integer. The viewport
        // and scissor box of a surfaceless context start at 0×0, unlike a window's.
        unsafe {
            g.Viewport(0, 0, w, h);
            g.Scissor(0, 0, w, h);
            g.GetIntegerv(gl::MAX_TEXTURE_COORDS, &mut max_tex_coords);
        }
        let mut rgl = RefGl {
            gl: g,
            glu,
            fbo,
            arrays: ClientArrays::default(),
            retired: Vec::new(),
            max_tex_coords: u32::try_from(max_tex_coords).unwrap_or(0).min(32),
            in_begin_end: false,
            client_unit_hint: 0,
            client_stack: Vec::new(),
            select: crate::select::SelectBuffers::default(),
            width,
            height,
            egl,
            _not_send: PhantomData,
        };
        // Scenes start with a clean error flag; setup must not leak errors into get_error.
        let mut first = None;
        for _ in 0..16 {
            // SAFETY: context current; no arguments.
            match unsafe { rgl.gl.GetError() } {
                gl::NO_ERROR => break,
                e => {
                    first.get_or_insert(e);
                }
            }
        }
        if let Some(e) = first {
            rgl.fbo.delete(&rgl.gl);
            return Err(RefError::Framebuffer(format!("GL error 0x{e:04X} during setup")));
        }
        log::debug!("ffvk-ref: {} ({}x{})", rgl.renderer(), width, height);
        Ok(rgl)
    }

    /// Like [`RefGl::new`], but first selects `driver` through Mesa's environment variables
    /// and checks that GL_RENDERER names it ("llvmpipe (LLVM …)", "softpipe",
    /// "zink (llvmpipe …)").
    ///
    /// The variables are process-global and only read when the EGL display is first
    /// initialised, so use one driver per process (per test binary); asking for a second
    /// driver while a `RefGl` on another one is alive fails with [`RefError::WrongDriver`].
    pub fn new_with_driver(width: u32, height: u32, driver: Driver) -> Result<RefGl, RefError> {
        let rgl = RefGl::with_env(width, height, &driver.env())?;
        let renderer = rgl.renderer();
        // Prefix, not substring: zink on lavapipe reports "zink (llvmpipe (LLVM ...))".
        if renderer.to_ascii_lowercase().starts_with(driver.name()) {
            Ok(rgl)
        } else {
            Err(RefError::WrongDriver { wanted: driver.name(), renderer })
        }
    }

    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub fn renderer(&self) -> String {
        self.get_string(gl::RENDERER)
    }

    /// GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
    pub fn version(&self) -> String {
        self.get_string(gl::VERSION)
    }

    /// Framebuffer width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Framebuffer height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The whole framebuffer as RGBA8, top row first (image convention, unlike GL).
    ///
    /// Pixel-pack state is reset for the read and restored afterwards, so this neither
    /// depends on nor disturbs the scene's state.
    pub fn snapshot_rgba(&mut self) -> image::RgbaImage {
        let (w, h) = (self.width, self.height);
        let row = w as usize * 4;
        let mut bytes = vec![0u8; row * h as usize];
        let saved = self.pack_store();
        self.set_pack_store(TIGHT);
        let g = self.current();
        // SAFETY: context current; with tight packing GL writes exactly w*h*4 bytes into
        // `bytes`, which is that long (w and h fit i32, checked in `new`).
        unsafe {
            g.ReadPixels(0, 0, w as i32, h as i32, gl::RGBA, gl::UNSIGNED_BYTE, bytes.as_mut_ptr().cast());
        }
        self.set_pack_store(saved);
        let flipped: Vec<u8> = bytes.chunks_exact(row).rev().flatten().copied().collect();
        image::RgbaImage::from_raw(w, h, flipped).unwrap_or_else(|| image::RgbaImage::new(w, h))
    }

    /// Level `level` of the texture bound to `target` on the active unit, as
    /// `(width, height, RGBA8 bytes)`, rows bottom-first as GL stores them
    /// (glGetTexLevelParameteriv + glGetTexImage). `(0, 0, [])` if the level is empty or
    /// the target/level is invalid (GL then records the error for `get_error`).
    pub fn get_tex_image(&mut self, target: u32, level: i32) -> (u32, u32, Vec<u8>) {
        let g = self.current();
        let (mut w, mut h) = (0, 0);
        // SAFETY: context current; each call writes one integer into a live local.
        unsafe {
            g.GetTexLevelParameteriv(target, level, gl::TEXTURE_WIDTH, &mut w);
            g.GetTexLevelParameteriv(target, level, gl::TEXTURE_HEIGHT, &mut h);
        }
        let (w, h) = (u32::try_from(w).unwrap_or(0), u32::try_from(h).unwrap_or(0));
        let Some(len) = (w as usize).checked_mul(h as usize).and_then(|n| n.checked_mul(4)) else {
            return (0, 0, Vec::new());
        };
        if len == 0 {
            return (0, 0, Vec::new());
        }
        let mut bytes = vec![0u8; len];
        let saved = self.pack_store();
        self.set_pack_store(TIGHT);
        let g = self.current();
        // SAFETY: context current; with tight packing glGetTexImage writes w*h*4 bytes of
        // RGBA8 for this level, exactly the buffer's length.
        unsafe { g.GetTexImage(target, level, gl::RGBA, gl::UNSIGNED_BYTE, bytes.as_mut_ptr().cast()) };
        self.set_pack_store(saved);
        (w, h, bytes)
    }

    // ---- helpers for the Gl impl -------------------------------------------------------

    /// The GL function table, after making this context current if another one is.
    ///
    /// Failing to make it current is logged; GL calls then hit libglvnd's no-op dispatch
    /// (nothing is current), which is harmless.
    pub(crate) fn current(&self) -> &gl::Gl {
        if let Err(e) = self.egl.ensure_current() {
            log::error!("ffvk-ref: cannot make the reference context current: {e}");
        }
        &self.gl
    }

    fn get_string(&self, name: u32) -> String {
        let g = self.current();
        // SAFETY: context current; glGetString returns null or a static NUL-terminated
        // string owned by the driver, copied out before any further GL call.
        unsafe {
            let p = g.GetString(name);
            if p.is_null() {
                String::new()
            } else {
                CStr::from_ptr(p.cast()).to_string_lossy().into_owned()
            }
        }
    }

    /// One integer state value.
    pub(crate) fn get_int(&self, pname: u32) -> i32 {
        let mut buf = [0i32; QUERY_BUFFER_LEN];
        let g = self.current();
        // SAFETY: context current; the buffer holds more values than any fixed-size
        // pname returns (the variable-length ones are never passed here).
        unsafe { g.GetIntegerv(pname, buf.as_mut_ptr()) };
        buf[0]
    }

    fn store(&self, names: [u32; 4]) -> PixelStore {
        PixelStore {
            alignment: self.get_int(names[0]),
            row_length: self.get_int(names[1]),
            skip_rows: self.get_int(names[2]),
            skip_pixels: self.get_int(names[3]),
        }
    }

    /// Current PACK_* state (for glReadPixels/glGetTexImage).
    pub(crate) fn pack_store(&self) -> PixelStore {
        self.store(PACK_NAMES)
    }

    /// Current UNPACK_* state (for uploads and glDrawPixels).
    pub(crate) fn unpack_store(&self) -> PixelStore {
        self.store(UNPACK_NAMES)
    }

    fn set_pack_store(&self, s: PixelStore) {
        let g = self.current();
        // SAFETY: context current; scalar arguments (values read back from GL or TIGHT).
        unsafe {
            g.PixelStorei(c::PACK_ALIGNMENT, s.alignment);
            g.PixelStorei(c::PACK_ROW_LENGTH, s.row_length);
            g.PixelStorei(c::PACK_SKIP_ROWS, s.skip_rows);
            g.PixelStorei(c::PACK_SKIP_PIXELS, s.skip_pixels);
        }
    }

    /// `data`, zero-padded if shorter than the bytes GL will read for this upload under
    /// the current UNPACK state (real GL would read past the caller's buffer); `None` if
    /// that size overflows `usize`.
    pub(crate) fn unpack_source<'a>(
        &self,
        data: &'a [u8],
        format: u32,
        ty: u32,
        width: i32,
        height: i32,
    ) -> Option<Cow<'a, [u8]>> {
        let need = pixel_layout::unpack_bytes(format, ty, width, height, self.unpack_store())?;
        // A hostile size (2^31 columns) must not make the reference pad gigabytes.
        const MAX_PADDED: usize = 256 << 20;
        if data.len() >= need {
            Some(Cow::Borrowed(data))
        } else {
            log::warn!("ffvk-ref: pixel data has {} bytes, GL reads {need}; padding with zeros", data.len());
            if need > MAX_PADDED {
                return None;
            }
            let mut padded = Vec::new();
            padded.try_reserve_exact(need).ok()?;
            padded.extend_from_slice(data);
            padded.resize(need, 0);
            Some(Cow::Owned(padded))
        }
    }
}

/// Tightly packed rows: what snapshot/get_tex_image read with.
const TIGHT: PixelStore = PixelStore { alignment: 1, row_length: 0, skip_rows: 0, skip_pixels: 0 };
const PACK_NAMES: [u32; 4] = [c::PACK_ALIGNMENT, c::PACK_ROW_LENGTH, c::PACK_SKIP_ROWS, c::PACK_SKIP_PIXELS];
const UNPACK_NAMES: [u32; 4] = [c::UNPACK_ALIGNMENT, c::UNPACK_ROW_LENGTH, c::UNPACK_SKIP_ROWS, c::UNPACK_SKIP_PIXELS];

/// Fails early, with a clear error, if a GL 1.2+ entry point the trait needs is missing
/// (gl_generator's stubs would otherwise panic at the first call). GL 1.0/1.1 functions
/// are exported by every libGL.
fn check_entry_points(g: &gl::Gl) -> Result<(), RefError> {
    let required = [
        ("glActiveTexture", g.ActiveTexture.is_loaded()),
        ("glClientActiveTexture", g.ClientActiveTexture.is_loaded()),
        ("glMultiTexCoord4f", g.MultiTexCoord4f.is_loaded()),
        ("glWindowPos2i", g.WindowPos2i.is_loaded()),
        ("glGetPointerv", g.GetPointerv.is_loaded()),
        ("glGetTexImage", g.GetTexImage.is_loaded()),
        ("glGetString", g.GetString.is_loaded()),
        ("glReadPixels", g.ReadPixels.is_loaded()),
    ];
    match required.iter().find(|(_, loaded)| !loaded) {
        Some((name, _)) => Err(RefError::MissingGlFunction(name)),
        None => Ok(()),
    }
}

impl Drop for RefGl {
    fn drop(&mut self) {
        // The FBO belongs to our context: make it current (another RefGl on this thread
        // may be) before deleting; the context itself is destroyed when `egl` drops.
        if let Err(e) = self.egl.ensure_current() {
            log::warn!("ffvk-ref: cannot make the context current to free the FBO: {e}");
            return;
        }
        self.fbo.delete(&self.gl);
    }
}
