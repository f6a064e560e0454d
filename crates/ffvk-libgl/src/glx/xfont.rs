//! glXUseXFont: display lists of glBitmap glyphs from an X font (GLX 1.4 §3.3.9). Each
//! glyph is drawn by the X server into a depth-1 pixmap and read back with XGetImage;
//! metrics come from XQueryFont (origin (−lbearing, descent − 1), advance = width, as the
//! glXUseXFont manual page specifies).

use std::ffi::{c_char, c_int, c_short, c_uint, c_ulong, c_ushort, c_void};
use std::sync::OnceLock;

use ffvk::{gl, Gl};

/// Xlib's XCharStruct.
#[repr(C)]
#[derive(Clone, Copy)]
struct CharStruct {
    lbearing: c_short,
    rbearing: c_short,
    width: c_short,
    ascent: c_short,
    descent: c_short,
    attributes: c_ushort,
}

/// Xlib's XFontStruct.
#[repr(C)]
struct FontStruct {
    ext_data: *mut c_void,
    fid: c_ulong,
    direction: c_uint,
    min_char_or_byte2: c_uint,
    max_char_or_byte2: c_uint,
    min_byte1: c_uint,
    max_byte1: c_uint,
    all_chars_exist: c_int,
    default_char: c_uint,
    n_properties: c_int,
    properties: *mut c_void,
    min_bounds: CharStruct,
    max_bounds: CharStruct,
    per_char: *const CharStruct,
    ascent: c_int,
    descent: c_int,
}

/// The head of Xlib's XImage and its function table (only `destroy_image` and
/// `get_pixel` are called).
#[repr(C)]
struct Image {
    width: c_int,
    height: c_int,
    xoffset: c_int,
    format: c_int,
    data: *mut c_char,
    byte_order: c_int,
    bitmap_unit: c_int,
    bitmap_bit_order: c_int,
    bitmap_pad: c_int,
    depth: c_int,
    bytes_per_line: c_int,
    bits_per_pixel: c_int,
    red_mask: c_ulong,
    green_mask: c_ulong,
    blue_mask: c_ulong,
    obdata: *mut c_char,
    create_image: *const c_void,
    destroy_image: unsafe extern "C" fn(*mut Image) -> c_int,
    get_pixel: unsafe extern "C" fn(*mut Image, c_int, c_int) -> c_ulong,
}

type Dpy = *mut c_void;

struct Calls {
    query_font: unsafe extern "C" fn(Dpy, c_ulong) -> *mut FontStruct,
    free_font_info: unsafe extern "C" fn(*mut *mut c_char, *mut FontStruct, c_int) -> c_int,
    root: unsafe extern "C" fn(Dpy) -> c_ulong,
    create_pixmap: unsafe extern "C" fn(Dpy, c_ulong, c_uint, c_uint, c_uint) -> c_ulong,
    free_pixmap: unsafe extern "C" fn(Dpy, c_ulong) -> c_int,
    create_gc: unsafe extern "C" fn(Dpy, c_ulong, c_ulong, *mut c_void) -> *mut c_void,
    free_gc: unsafe extern "C" fn(Dpy, *mut c_void) -> c_int,
    set_font: unsafe extern "C" fn(Dpy, *mut c_void, c_ulong) -> c_int,
    set_foreground: unsafe extern "C" fn(Dpy, *mut c_void, c_ulong) -> c_int,
    fill_rectangle: unsafe extern "C" fn(Dpy, c_ulong, *mut c_void, c_int, c_int, c_uint, c_uint) -> c_int,
    draw_string: unsafe extern "C" fn(Dpy, c_ulong, *mut c_void, c_int, c_int, *const c_char, c_int) -> c_int,
    get_image: unsafe extern "C" fn(Dpy, c_ulong, c_int, c_int, c_uint, c_uint, c_ulong, c_int) -> *mut Image,
    _lib: libloading::Library,
}

fn calls() -> Option<&'static Calls> {
    static C: OnceLock<Option<Calls>> = OnceLock::new();
    C.get_or_init(|| {
        // SAFETY: libX11 (already loaded by the GLX program); the symbols are looked up
        // with Xlib's documented types.
        unsafe {
            let lib = libloading::Library::new("libX11.so.6").ok()?;
            macro_rules! sym {
                ($n:literal) => {
                    *lib.get(concat!($n, "\0").as_bytes()).ok()?
                };
            }
            Some(Calls {
                query_font: sym!("XQueryFont"),
                free_font_info: sym!("XFreeFontInfo"),
                root: sym!("XDefaultRootWindow"),
                create_pixmap: sym!("XCreatePixmap"),
                free_pixmap: sym!("XFreePixmap"),
                create_gc: sym!("XCreateGC"),
                free_gc: sym!("XFreeGC"),
                set_font: sym!("XSetFont"),
                set_foreground: sym!("XSetForeground"),
                fill_rectangle: sym!("XFillRectangle"),
                draw_string: sym!("XDrawString"),
                get_image: sym!("XGetImage"),
                _lib: lib,
            })
        }
    })
    .as_ref()
}

/// The metrics of glyph `c` (None: the font has no such glyph).
///
/// # Safety
/// `fs` is a live XFontStruct.
unsafe fn glyph(fs: &FontStruct, c: c_uint) -> Option<CharStruct> {
    let (byte1, byte2) = (c >> 8, c & 0xff);
    let index = if fs.min_byte1 == 0 && fs.max_byte1 == 0 {
        if c < fs.min_char_or_byte2 || c > fs.max_char_or_byte2 {
            return None;
        }
        c - fs.min_char_or_byte2
    } else {
        if byte1 < fs.min_byte1 || byte1 > fs.max_byte1 || byte2 < fs.min_char_or_byte2 || byte2 > fs.max_char_or_byte2
        {
            return None;
        }
        let cols = fs.max_char_or_byte2 - fs.min_char_or_byte2 + 1;
        (byte1 - fs.min_byte1) * cols + byte2 - fs.min_char_or_byte2
    };
    if fs.per_char.is_null() {
        return Some(fs.max_bounds);
    }
    // SAFETY: per_char holds one entry per character of the font's range (Xlib).
    let ch = unsafe { *fs.per_char.add(index as usize) };
    let empty = ch.lbearing == 0 && ch.rbearing == 0 && ch.width == 0 && ch.ascent == 0 && ch.descent == 0;
    (!empty).then_some(ch)
}

/// The glyph's bitmap: rows bottom-first, each `(w + 7) / 8` bytes, most significant bit
/// first (glBitmap's layout with UNPACK_LSB_FIRST false and alignment 1).
///
/// # Safety
/// `dpy` is live and `font` a font on it.
unsafe fn glyph_bits(x: &Calls, dpy: Dpy, font: c_ulong, c: c_uint, ch: &CharStruct) -> Vec<u8> {
    let w = (ch.rbearing - ch.lbearing).max(0) as u32;
    let h = (ch.ascent + ch.descent).max(0) as u32;
    let row = w.div_ceil(8);
    let mut bits = vec![0u8; (row * h) as usize];
    // SAFETY: live display (caller); every object made here is freed here.
    unsafe {
        let pm = (x.create_pixmap)(dpy, (x.root)(dpy), row * 8, h, 1);
        let gc = (x.create_gc)(dpy, pm, 0, std::ptr::null_mut());
        (x.set_foreground)(dpy, gc, 0);
        (x.fill_rectangle)(dpy, pm, gc, 0, 0, row * 8, h);
        (x.set_foreground)(dpy, gc, 1);
        (x.set_font)(dpy, gc, font);
        let text: [c_char; 2] = [(c >> 8) as c_char, c as c_char];
        // Two-byte fonts take the XChar2b; one-byte ones the low byte.
        if c > 0xff {
            draw_string16(dpy, pm, gc, -i32::from(ch.lbearing), i32::from(ch.ascent), &text);
        } else {
            (x.draw_string)(dpy, pm, gc, -i32::from(ch.lbearing), i32::from(ch.ascent), text[1..].as_ptr(), 1);
        }
        const XY_PIXMAP: c_int = 1;
        let img = (x.get_image)(dpy, pm, 0, 0, row * 8, h, 1, XY_PIXMAP);
        if !img.is_null() {
            for y in 0..h {
                for px in 0..w {
                    if ((*img).get_pixel)(img, px as c_int, y as c_int) != 0 {
                        bits[((h - 1 - y) * row + px / 8) as usize] |= 0x80 >> (px % 8);
                    }
                }
            }
            ((*img).destroy_image)(img);
        }
        (x.free_gc)(dpy, gc);
        (x.free_pixmap)(dpy, pm);
    }
    bits
}

/// XDrawString16 of one XChar2b (looked up only for two-byte fonts).
///
/// # Safety
/// As [`glyph_bits`].
unsafe fn draw_string16(dpy: Dpy, d: c_ulong, gc: *mut c_void, x: c_int, y: c_int, ch: &[c_char; 2]) {
    type Draw16 = unsafe extern "C" fn(Dpy, c_ulong, *mut c_void, c_int, c_int, *const c_char, c_int) -> c_int;
    static F: OnceLock<Option<(Draw16, libloading::Library)>> = OnceLock::new();
    // SAFETY: as `calls`.
    let f = F.get_or_init(|| unsafe {
        let lib = libloading::Library::new("libX11.so.6").ok()?;
        let f = *lib.get::<Draw16>(b"XDrawString16\0").ok()?;
        Some((f, lib))
    });
    if let Some((f, _)) = f {
        // SAFETY: the caller's contract; XChar2b is two bytes (byte1, byte2).
        unsafe { f(dpy, d, gc, x, y, ch.as_ptr(), 1) };
    }
}

/// glXUseXFont's work on the current context: lists `list_base`.. of `count` glyphs from
/// `first`. The unpack state is set for the bitmaps and restored.
///
/// # Safety
/// `dpy` is the live display the context is current on, `font` a font on it.
pub unsafe fn use_x_font(c: &mut crate::Ctx, dpy: Dpy, font: c_ulong, first: c_int, count: c_int, list_base: c_int) {
    let Some(x) = calls() else {
        return crate::current::report_once("glXUseXFont: libX11 lacks the font calls");
    };
    // SAFETY: the caller's contract.
    let fs = unsafe { (x.query_font)(dpy, font) };
    if fs.is_null() {
        return crate::current::report_once("glXUseXFont: not a font (BadFont)");
    }
    // UNPACK_SWAP_BYTES is left alone: ffvk never swaps (a set value is reported).
    const PNAMES: [u32; 5] = [
        gl::UNPACK_LSB_FIRST,
        gl::UNPACK_ROW_LENGTH,
        gl::UNPACK_SKIP_ROWS,
        gl::UNPACK_SKIP_PIXELS,
        gl::UNPACK_ALIGNMENT,
    ];
    let saved: Vec<i32> = PNAMES.iter().map(|&p| c.gl.get_integer_v(p).first().copied().unwrap_or(0)).collect();
    for (&p, v) in PNAMES.iter().zip([0, 0, 0, 0, 1]) {
        c.gl.pixel_store_i(p, v);
    }
    // SAFETY: XQueryFont's result, freed below.
    let fsr = unsafe { &*fs };
    for i in 0..count.max(0) {
        let code = (first + i) as c_uint;
        // SAFETY: a live XFontStruct.
        let found = unsafe { glyph(fsr, code) };
        let ch = found.unwrap_or(fsr.max_bounds);
        let (w, h) = (i32::from(ch.rbearing - ch.lbearing), i32::from(ch.ascent + ch.descent));
        c.gl.new_list((list_base + i) as u32, gl::COMPILE);
        let advance = f32::from(ch.width);
        if found.is_some() && w > 0 && h > 0 {
            // SAFETY: the caller's contract.
            let bits = unsafe { glyph_bits(x, dpy, font, code, &ch) };
            // The manual page's origin: (−lbearing, descent − 1), as llvmpipe places it.
            let origin = (-f32::from(ch.lbearing), f32::from(ch.descent) - 1.0);
            c.gl.bitmap(w, h, origin.0, origin.1, advance, 0.0, Some(&bits));
        } else {
            c.gl.bitmap(0, 0, 0.0, 0.0, advance, 0.0, None);
        }
        c.gl.end_list();
    }
    for (&p, v) in PNAMES.iter().zip(saved) {
        c.gl.pixel_store_i(p, v);
    }
    // SAFETY: XQueryFont's result, freed once.
    unsafe { (x.free_font_info)(std::ptr::null_mut(), fs, 1) };
}
