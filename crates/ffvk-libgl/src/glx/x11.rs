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

/// `xcb_get_geometry_reply_t` (xproto.h).
#[repr(C)]
struct GeometryReply {
    response_type: u8,
    depth: u8,
    sequence: u16,
    length: u32,
    root: u32,
    x: i16,
    y: i16,
    width: u16,
    height: u16,
    border_width: u16,
    pad: [u8; 2],
}

type XcbConnection = unsafe extern "C" fn(*mut c_void) -> *mut c_void;
type XcbGetGeometry = unsafe extern "C" fn(*mut c_void, u32) -> c_uint;
type XcbGetGeometryReply = unsafe extern "C" fn(*mut c_void, c_uint, *mut *mut c_void) -> *mut GeometryReply;

/// The XCB side of the program's connection: a geometry request whose reply is collected
/// later, so a swap does not wait for a round trip to the X server.
struct Xcb {
    connection: XcbConnection,
    get_geometry: XcbGetGeometry,
    get_geometry_reply: XcbGetGeometryReply,
    _libs: (libloading::Library, libloading::Library),
}

type CreateImage = unsafe extern "C" fn(
    *mut c_void,
    *mut c_void,
    c_uint,
    c_int,
    c_int,
    *mut u8,
    c_uint,
    c_uint,
    c_int,
    c_int,
) -> *mut c_void;
type PutImage = unsafe extern "C" fn(
    *mut c_void,
    c_ulong,
    *mut c_void,
    *mut c_void,
    c_int,
    c_int,
    c_int,
    c_int,
    c_uint,
    c_uint,
) -> c_int;
type CreateGc = unsafe extern "C" fn(*mut c_void, c_ulong, c_ulong, *mut c_void) -> *mut c_void;
type FreeGc = unsafe extern "C" fn(*mut c_void, *mut c_void) -> c_int;
type Free = unsafe extern "C" fn(*mut c_void) -> c_int;
type Sync = unsafe extern "C" fn(*mut c_void, c_int) -> c_int;

/// What writing a pixmap takes.
struct Images {
    create_image: CreateImage,
    put_image: PutImage,
    create_gc: CreateGc,
    free_gc: FreeGc,
    free: Free,
    sync: Sync,
}

struct Xlib {
    match_visual_info: MatchVisualInfo,
    get_geometry: GetGeometry,
    images: Option<Images>,
    xcb: Option<Xcb>,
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
            let images = (|| {
                Some(Images {
                    create_image: *lib.get::<CreateImage>(b"XCreateImage\0").ok()?,
                    put_image: *lib.get::<PutImage>(b"XPutImage\0").ok()?,
                    create_gc: *lib.get::<CreateGc>(b"XCreateGC\0").ok()?,
                    free_gc: *lib.get::<FreeGc>(b"XFreeGC\0").ok()?,
                    free: *lib.get::<Free>(b"XFree\0").ok()?,
                    sync: *lib.get::<Sync>(b"XSync\0").ok()?,
                })
            })();
            let xcb = (|| {
                let x11_xcb = libloading::Library::new("libX11-xcb.so.1").ok()?;
                let xcb = libloading::Library::new("libxcb.so.1").ok()?;
                Some(Xcb {
                    connection: *x11_xcb.get::<XcbConnection>(b"XGetXCBConnection\0").ok()?,
                    get_geometry: *xcb.get::<XcbGetGeometry>(b"xcb_get_geometry\0").ok()?,
                    get_geometry_reply: *xcb.get::<XcbGetGeometryReply>(b"xcb_get_geometry_reply\0").ok()?,
                    _libs: (x11_xcb, xcb),
                })
            })();
            Some(Xlib { match_visual_info, get_geometry, images, xcb, _lib: lib })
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

/// A second 24-bit TrueColor visual of `screen` with the channel masks of
/// [`true_colour_visual`]'s (X servers with GLX list many), for the stencil-less GLX
/// config: its visual id tells glXCreateContext and glXGetConfig which config a
/// program's XVisualInfo is. None when the screen has only one.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn second_true_colour_visual(dpy: *mut c_void, screen: c_int) -> Option<XVisualInfo> {
    type GetVisualInfo =
        unsafe extern "C" fn(*mut c_void, std::ffi::c_long, *mut XVisualInfo, *mut c_int) -> *mut XVisualInfo;
    const SCREEN_DEPTH_CLASS: std::ffi::c_long = 0x2 | 0x4 | 0x8;
    let x = xlib()?;
    let free = x.images.as_ref()?.free;
    // SAFETY: the caller's contract.
    let first = unsafe { true_colour_visual(dpy, screen) }?;
    let mut template = XVisualInfo { visual: std::ptr::null_mut(), visualid: 0, ..first };
    let mut n: c_int = 0;
    // SAFETY: Xlib's documented type; live display (caller); the template and count are
    // writable; the list (n entries, or NULL) is XFree'd below after copying one entry.
    unsafe {
        let f = *x._lib.get::<GetVisualInfo>(b"XGetVisualInfo\0").ok()?;
        let list = f(dpy, SCREEN_DEPTH_CLASS, &mut template, &mut n);
        if list.is_null() {
            return None;
        }
        let found = std::slice::from_raw_parts(list, n.max(0) as usize)
            .iter()
            .find(|v| {
                v.visualid != first.visualid
                    && (v.red_mask, v.green_mask, v.blue_mask) == (first.red_mask, first.green_mask, first.blue_mask)
            })
            .copied();
        free(list.cast());
        found
    }
}

/// The drawable's size.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn size(dpy: *mut c_void, drawable: c_ulong) -> Option<(u32, u32)> {
    // SAFETY: the caller's contract.
    unsafe { geometry(dpy, drawable) }.map(|g| (g.0, g.1))
}

/// XSync(dpy, False): the X server has done every request sent so far (glXWaitX).
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn sync(dpy: *mut c_void) {
    if let Some(i) = xlib().and_then(|x| x.images.as_ref()) {
        // SAFETY: the caller's contract.
        unsafe { (i.sync)(dpy, 0) };
    }
}

/// Writes bottom-first RGBA8 `rgba` (`w`×`h`) into a 24- or 32-bit TrueColor pixmap;
/// false when the pixmap is of another kind or Xlib lacks the calls.
///
/// # Safety
/// `dpy` is a live `Display*` and `pixmap` a drawable on it.
pub unsafe fn put_rgba(dpy: *mut c_void, pixmap: c_ulong, w: u32, h: u32, rgba: &[u8]) -> bool {
    let Some(i) = xlib().and_then(|x| x.images.as_ref()) else { return false };
    // SAFETY: the caller's contract.
    let (Some((pw, ph, depth)), Some(vi)) = (unsafe { geometry(dpy, pixmap) }, unsafe { true_colour_visual(dpy, 0) })
    else {
        return false;
    };
    let (w, h) = (w.min(pw), h.min(ph));
    if !(depth == 24 || depth == 32) || rgba.len() < (w * h * 4) as usize || w == 0 || h == 0 {
        return false;
    }
    // Top-first 32-bit pixels in the visual's channel positions (its masks; BGRX on
    // every little-endian server).
    let shift = |mask: c_ulong| mask.trailing_zeros();
    let (rs, gs, bs) = (shift(vi.red_mask), shift(vi.green_mask), shift(vi.blue_mask));
    let mut data: Vec<u8> = Vec::with_capacity((w * h * 4) as usize);
    for y in (0..h as usize).rev() {
        for px in rgba[y * w as usize * 4..(y + 1) * w as usize * 4].chunks_exact(4) {
            let v = (u32::from(px[0]) << rs) | (u32::from(px[1]) << gs) | (u32::from(px[2]) << bs);
            data.extend_from_slice(&v.to_ne_bytes());
        }
    }
    const Z_PIXMAP: c_int = 2;
    // SAFETY: live display (caller); the image describes `data`, which outlives the
    // XPutImage call; the XImage struct (not `data`) is released with XFree.
    unsafe {
        let image = (i.create_image)(dpy, vi.visual, depth, Z_PIXMAP, 0, data.as_mut_ptr(), w, h, 32, 0);
        if image.is_null() {
            return false;
        }
        let gc = (i.create_gc)(dpy, pixmap, 0, std::ptr::null_mut());
        (i.put_image)(dpy, pixmap, gc, image, 0, 0, 0, 0, w, h);
        (i.free_gc)(dpy, gc);
        (i.free)(image);
        // The image's memory is ours: the request must be sent before it is dropped.
        (i.sync)(dpy, 0);
    }
    true
}

/// The drawable's size and depth.
///
/// # Safety
/// `dpy` is a live `Display*`.
unsafe fn geometry(dpy: *mut c_void, drawable: c_ulong) -> Option<(u32, u32, u32)> {
    let x = xlib()?;
    let (mut root, mut px, mut py, mut w, mut h, mut border, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: live display (caller); every out-pointer is a local.
    let ok = unsafe {
        (x.get_geometry)(dpy, drawable, &mut root, &mut px, &mut py, &mut w, &mut h, &mut border, &mut depth)
    };
    (ok != 0).then_some((w, h, depth))
}

/// A drawable-size query in flight: sent with [`request_size`], answered by [`SizeRequest::reply`].
pub struct SizeRequest {
    /// Xlib's `Display*` the request went on.
    dpy: *mut c_void,
    drawable: c_ulong,
    /// XCB's sequence number of the request (None: no XCB, the reply is a synchronous query).
    sequence: Option<c_uint>,
}

/// Sends a GetGeometry request for `drawable` without waiting for the reply.
///
/// # Safety
/// `dpy` is a live `Display*`, still live when the reply is collected.
pub unsafe fn request_size(dpy: *mut c_void, drawable: c_ulong) -> SizeRequest {
    let sequence = xlib().and_then(|x| x.xcb.as_ref()).map(|xcb| {
        // SAFETY: live display (caller); XGetXCBConnection returns its XCB connection, on
        // which XCB requests may be interleaved with Xlib's (the Xlib/XCB contract).
        unsafe { (xcb.get_geometry)((xcb.connection)(dpy), drawable as u32) }
    });
    SizeRequest { dpy, drawable, sequence }
}

impl SizeRequest {
    /// The drawable's size (waits for the reply if it has not arrived yet).
    pub fn reply(self) -> Option<(u32, u32)> {
        extern "C" {
            fn free(p: *mut c_void);
        }
        let (Some(seq), Some(xcb)) = (self.sequence, xlib().and_then(|x| x.xcb.as_ref())) else {
            // SAFETY: live display (request_size's contract).
            return unsafe { size(self.dpy, self.drawable) };
        };
        let mut error: *mut c_void = std::ptr::null_mut();
        // SAFETY: the cookie came from xcb_get_geometry on this connection and is collected
        // once; reply and error are malloc'd by XCB and freed here.
        unsafe {
            let reply = (xcb.get_geometry_reply)((xcb.connection)(self.dpy), seq, &mut error);
            if !error.is_null() {
                free(error);
            }
            if reply.is_null() {
                return None;
            }
            let wh = ((*reply).width as u32, (*reply).height as u32);
            free(reply.cast());
            Some(wh)
        }
    }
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

/// The name of `dpy`'s display (XDisplayString), to open a second connection to it.
///
/// # Safety
/// `dpy` is a live `Display*`.
pub unsafe fn display_name(dpy: *mut c_void) -> Option<std::ffi::CString> {
    type DisplayString = unsafe extern "C" fn(*mut c_void) -> *const std::ffi::c_char;
    let x = xlib()?;
    // SAFETY: Xlib's documented type; the string belongs to the display and is copied.
    unsafe {
        let f = *x._lib.get::<DisplayString>(b"XDisplayString\0").ok()?;
        let s = f(dpy);
        (!s.is_null()).then(|| std::ffi::CStr::from_ptr(s).to_owned())
    }
}
