//! The few Xlib calls GLX needs, looked up at run time in the program's own libX11.

use std::ffi::{c_int, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

/// Xlib's XVisualInfo.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct XVisualInfo {
    /// Visual*.
    pub visual: *mut c_void,
    /// VisualID.
    pub visualid: c_ulong,
    /// Screen.
    pub screen: c_int,
    /// Depth.
    pub depth: c_int,
    /// Class (TrueColor = 4).
    pub class: c_int,
    /// Red mask.
    pub red_mask: c_ulong,
    /// Green mask.
    pub green_mask: c_ulong,
    /// Blue mask.
    pub blue_mask: c_ulong,
    /// Colormap size.
    pub colormap_size: c_int,
    /// Bits per RGB.
    pub bits_per_rgb: c_int,
}

type MatchVisualInfo = unsafe extern "C" fn(*mut c_void, c_int, c_int, c_int, *mut XVisualInfo) -> c_int;
type GetGeometry = unsafe extern "C" fn(
    *mut c_void,
    c_ulong,
    *mut c_ulong,
    *mut c_int,
    *mut c_int,
    *mut c_uint,
    *mut c_uint,
    *mut c_uint,
    *mut c_uint,
) -> c_int;

struct Xlib {
    match_visual_info: MatchVisualInfo,
    get_geometry: GetGeometry,
    _lib: libloading::Library,
}

fn xlib() -> Option<&'static Xlib> {
    static X: OnceLock<Option<Xlib>> = OnceLock::new();
    X.get_or_init(|| {
        // SAFETY: libX11's initialisers are safe to run (and it is normally loaded already
        // by the GLX program); the symbols are looked up with Xlib's documented types.
        unsafe {
            let lib = libloading::Library::new("libX11.so.6").ok()?;
            let match_visual_info = *lib.get::<MatchVisualInfo>(b"XMatchVisualInfo\0").ok()?;
            let get_geometry = *lib.get::<GetGeometry>(b"XGetGeometry\0").ok()?;
            Some(Xlib { match_visual_info, get_geometry, _lib: lib })
        }
    })
    .as_ref()
}

/// A 24-bit TrueColor visual of `screen`.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn true_colour_visual(dpy: *mut c_void, screen: c_int) -> Option<XVisualInfo> {
    let x = xlib()?;
    let mut vi = std::mem::MaybeUninit::<XVisualInfo>::zeroed();
    const TRUE_COLOR: c_int = 4;
    // SAFETY: live display (caller); `vi` is writable.
    let found = unsafe { (x.match_visual_info)(dpy, screen, 24, TRUE_COLOR, vi.as_mut_ptr()) };
    // SAFETY: zero-initialised, and filled in when found.
    (found != 0).then(|| unsafe { vi.assume_init() })
}

/// The drawable's size.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn size(dpy: *mut c_void, drawable: c_ulong) -> Option<(u32, u32)> {
    let x = xlib()?;
    let (mut root, mut px, mut py, mut w, mut h, mut border, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: live display (caller); every out-pointer is a local.
    let ok = unsafe {
        (x.get_geometry)(dpy, drawable, &mut root, &mut px, &mut py, &mut w, &mut h, &mut border, &mut depth)
    };
    (ok != 0).then_some((w, h))
}

/// A copy of `vi` in malloc'd memory: the program releases it with XFree (free()).
pub fn malloc_copy(vi: &XVisualInfo) -> *mut XVisualInfo {
    extern "C" {
        fn malloc(n: usize) -> *mut c_void;
    }
    // SAFETY: malloc has no preconditions; a NULL result is returned as is.
    let p = unsafe { malloc(std::mem::size_of::<XVisualInfo>()) }.cast::<XVisualInfo>();
    if !p.is_null() {
        // SAFETY: fresh allocation of the right size and alignment (malloc's guarantee).
        unsafe { p.write(*vi) };
    }
    p
}
