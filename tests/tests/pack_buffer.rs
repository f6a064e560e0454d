//! glReadPixels into a pixel pack buffer (GL 2.1 §4.3.2, ARB_pixel_buffer_object) against
//! real GL (llvmpipe): the pointer is an offset into the bound GL_PIXEL_PACK_BUFFER; an
//! image that does not fit from the offset, an offset that is not a multiple of the
//! type's size and a mapped buffer are INVALID_OPERATION (after the size, format and
//! type errors, and never for an empty rectangle); only the pixels are written, the bytes
//! PACK_SKIP_* and PACK_ALIGNMENT step over keep what they held. Colour, depth and
//! stencil reads; each sequence's errors and the buffer's whole store compared exactly.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 32;
const H: u32 = 32;
/// The pack buffer's size.
const SIZE: usize = 256;

/// What a sequence observed, in order.
type Trace = Vec<(String, Vec<u8>)>;

/// Runs `seq` on ffvk (under validation) and on llvmpipe and asserts both traces agree.
fn same_on_both(name: &str, seq: &dyn Fn(&mut dyn Gl, &mut Trace)) {
    let mut theirs = Trace::new();
    {
        let mut r = ref_gl(W, H);
        seq(&mut r, &mut theirs);
    }
    let mut ours = Trace::new();
    let (mut ctx, log) = validated_context(W, H);
    seq(&mut ctx, &mut ours);
    if let Some(e) = ctx.last_backend_error() {
        panic!("{name}: ffvk backend error: {e}");
    }
    teardown(ctx, &log);
    assert_eq!(ours.len(), theirs.len(), "{name}: different number of observations");
    let bad: Vec<String> = ours
        .iter()
        .zip(&theirs)
        .filter(|((_, a), (_, b))| a != b)
        .map(|((what, a), (_, b))| {
            let first = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
            let at = |v: &[u8]| v[first.min(v.len())..(first + 8).min(v.len())].to_vec();
            format!("{what}: first difference at byte {first}: ffvk {:?} llvmpipe {:?}", at(a), at(b))
        })
        .collect();
    assert!(bad.is_empty(), "{name}: {} observation(s) differ from llvmpipe:\n{}", bad.len(), bad.join("\n"));
}

/// Colour in four vertical bands, depth and stencil in four horizontal ones.
fn bands(g: &mut dyn Gl) {
    g.enable(gl::SCISSOR_TEST);
    let colours = [[0.1, 0.2, 0.3, 0.4], [0.9, 0.5, 0.0, 1.0], [0.0, 1.0, 0.6, 0.2], [0.7, 0.7, 0.1, 0.8]];
    for (i, c) in colours.into_iter().enumerate() {
        g.scissor(i as i32 * 8, 0, 8, H as i32);
        g.clear_color(c[0], c[1], c[2], c[3]);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.scissor(0, i as i32 * 8, W as i32, 8);
        g.clear_depth([0.0, 0.5, 0.75, 1.0][i]);
        g.clear_stencil([0x01, 0x5A, 0xA5, 0xFF][i]);
        g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    }
    g.disable(gl::SCISSOR_TEST);
}

/// A pack buffer of [`SIZE`] bytes 0xA0, 0xA1, … bound to PIXEL_PACK_BUFFER.
fn pack_buffer(g: &mut dyn Gl) -> u32 {
    let b = g.gen_buffers(1)[0];
    g.bind_buffer(gl::PIXEL_PACK_BUFFER, b);
    let fill: Vec<u8> = (0..SIZE).map(|i| 0xA0u8.wrapping_add(i as u8)).collect();
    g.buffer_data(gl::PIXEL_PACK_BUFFER, SIZE as isize, Some(&fill), gl::STREAM_READ);
    b
}

/// glReadPixels of `rect` into the pack buffer at `offset`; the error, then the store.
#[allow(clippy::too_many_arguments)]
fn read(g: &mut dyn Gl, t: &mut Trace, what: &str, rect: [i32; 4], format: GLenum, ty: GLenum, offset: usize) {
    g.read_pixels_to_pack_buffer(rect[0], rect[1], rect[2], rect[3], format, ty, offset);
    t.push((format!("{what} error"), g.get_error().to_le_bytes().to_vec()));
    let size = g.get_buffer_parameter_i(gl::PIXEL_PACK_BUFFER, gl::BUFFER_SIZE) as isize;
    t.push((format!("{what} store"), g.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, size)));
}

const UNSIGNED_INT_24_8: GLenum = 0x84FA;
const DEPTH_STENCIL: GLenum = 0x84F9;

/// Colour reads: fitting, one byte too far, exactly to the end (the last row's padding
/// not counted), a misaligned offset, the layout's skipped bytes kept.
#[test]
fn read_pixels_into_pack_buffer_colour() {
    same_on_both("colour", &|g, t| {
        bands(g);
        pack_buffer(g);
        read(g, t, "4x4 RGBA at 0", [2, 2, 4, 4], gl::RGBA, gl::UNSIGNED_BYTE, 0);
        read(g, t, "4x4 RGBA at 200", [2, 2, 4, 4], gl::RGBA, gl::UNSIGNED_BYTE, 200);
        // RGB 5x2, alignment 4: rows of 16 bytes, the image ends at byte 31.
        read(g, t, "5x2 RGB to the end", [5, 6, 5, 2], gl::RGB, gl::UNSIGNED_BYTE, SIZE - 31);
        read(g, t, "5x2 RGB one past", [5, 6, 5, 2], gl::RGB, gl::UNSIGNED_BYTE, SIZE - 30);
        read(g, t, "ushort at 1", [0, 0, 2, 2], gl::RGBA, gl::UNSIGNED_SHORT, 1);
        read(g, t, "ushort at 2", [0, 0, 2, 2], gl::RGBA, gl::UNSIGNED_SHORT, 2);
        read(g, t, "float at 6", [0, 0, 2, 2], gl::RGBA, gl::FLOAT, 6);
        read(g, t, "565 at 3", [0, 0, 2, 2], gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 3);
        read(g, t, "565 at 4", [6, 0, 4, 2], gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 4);
        read(g, t, "8888_REV at 12", [6, 0, 4, 2], gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, 12);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 8);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 7);
        g.pixel_store_i(gl::PACK_SKIP_ROWS, 1);
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 2);
        read(g, t, "skips and padding", [6, 3, 4, 3], gl::RGB, gl::UNSIGNED_BYTE, 16);
        read(g, t, "skips too far", [6, 3, 4, 3], gl::RGB, gl::UNSIGNED_BYTE, SIZE - 60);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 4);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
        g.pixel_store_i(gl::PACK_SKIP_ROWS, 0);
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 0);
        read(g, t, "partly outside", [28, 30, 4, 4], gl::RGBA, gl::UNSIGNED_BYTE, 64);
    });
}

/// Error order: size and format/type errors before the buffer's; an empty rectangle
/// checks nothing of the buffer; a mapped buffer; a buffer of no bytes.
#[test]
fn read_pixels_into_pack_buffer_errors() {
    same_on_both("errors", &|g, t| {
        bands(g);
        pack_buffer(g);
        read(g, t, "negative width, too far", [0, 0, -1, 4], gl::RGBA, gl::UNSIGNED_BYTE, 1000);
        read(g, t, "bad format, too far", [0, 0, 4, 4], 0x1234, gl::UNSIGNED_BYTE, 1000);
        read(g, t, "bad pair, too far", [0, 0, 4, 4], gl::RGBA, gl::UNSIGNED_SHORT_5_6_5, 1000);
        read(g, t, "empty, too far", [0, 0, 0, 4], gl::RGBA, gl::UNSIGNED_BYTE, 1000);
        read(g, t, "empty, misaligned", [0, 0, 4, 0], gl::RGBA, gl::FLOAT, 3);
        read(g, t, "huge", [0, 0, 100_000, 100_000], gl::RGBA, gl::UNSIGNED_BYTE, 0);
        let _ = g.map_buffer(gl::PIXEL_PACK_BUFFER, gl::READ_ONLY);
        t.push(("map error".into(), g.get_error().to_le_bytes().to_vec()));
        g.read_pixels_to_pack_buffer(0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        t.push(("mapped error".into(), g.get_error().to_le_bytes().to_vec()));
        let _ = g.unmap_buffer(gl::PIXEL_PACK_BUFFER, None);
        read(g, t, "unmapped", [0, 0, 2, 2], gl::RGBA, gl::UNSIGNED_BYTE, 0);
        g.buffer_data(gl::PIXEL_PACK_BUFFER, 0, None, gl::STREAM_READ);
        read(g, t, "empty buffer, empty rect", [0, 0, 0, 0], gl::RGBA, gl::UNSIGNED_BYTE, 0);
        read(g, t, "empty buffer", [0, 0, 1, 1], gl::RGBA, gl::UNSIGNED_BYTE, 0);
        // Unbound: the pointer is client memory again (none here: the result is dropped).
        g.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
        g.read_pixels_to_pack_buffer(0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        t.push(("unbound error".into(), g.get_error().to_le_bytes().to_vec()));
    });
}

/// Depth and stencil reads into the buffer, fitting and too far.
#[test]
fn read_pixels_into_pack_buffer_depth_stencil() {
    same_on_both("depth and stencil", &|g, t| {
        bands(g);
        pack_buffer(g);
        read(g, t, "depth ushort", [3, 5, 4, 6], gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT, 8);
        read(g, t, "depth float too far", [3, 5, 4, 6], gl::DEPTH_COMPONENT, gl::FLOAT, 200);
        read(g, t, "depth uint misaligned", [3, 5, 4, 6], gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 2);
        read(g, t, "stencil ubyte", [3, 5, 5, 6], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, 101);
        read(g, t, "stencil too far", [3, 5, 5, 6], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, SIZE - 25);
        read(g, t, "depth-stencil", [3, 5, 2, 6], DEPTH_STENCIL, UNSIGNED_INT_24_8, 160);
        read(g, t, "depth-stencil misaligned", [3, 5, 2, 2], DEPTH_STENCIL, UNSIGNED_INT_24_8, 162);
    });
}
