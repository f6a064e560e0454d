//! The depth and stencil buffers through the pixel paths (GL 2.1 §3.6.4, §4.3,
//! EXT_packed_depth_stencil): glReadPixels of DEPTH_COMPONENT / STENCIL_INDEX /
//! DEPTH_STENCIL in every type with the pixel transfer and pack layout, glDrawPixels of
//! stencil indices and packed depth-stencil, glCopyPixels of DEPTH / STENCIL /
//! DEPTH_STENCIL, depth- and stencil-only framebuffer objects — each sequence run by ffvk
//! and by real GL (llvmpipe), the bytes read back and the errors compared exactly.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 48;

const DEPTH_STENCIL: GLenum = 0x84F9;
const UNSIGNED_INT_24_8: GLenum = 0x84FA;
const DEPTH_STENCIL_ATTACHMENT: GLenum = 0x821A;
const STENCIL_INDEX8: GLenum = 0x8D48;

/// What a sequence observed: each read's bytes (or an error's code) in order.
type Trace = Vec<(String, Vec<u8>)>;

/// Runs `seq` on ffvk (under validation) and on llvmpipe and asserts both traces agree.
fn same_on_both(name: &str, seq: &dyn Fn(&mut dyn Gl, &mut Trace)) {
    let mut theirs = Trace::new();
    {
        let mut r = ref_gl(W, H);
        seq(&mut r, &mut theirs);
        theirs.push(("final error".into(), r.get_error().to_le_bytes().to_vec()));
    }
    let mut ours = Trace::new();
    let (mut ctx, log) = validated_context(W, H);
    seq(&mut ctx, &mut ours);
    ours.push(("final error".into(), ctx.get_error().to_le_bytes().to_vec()));
    if let Some(e) = ctx.last_backend_error() {
        panic!("{name}: ffvk backend error: {e}");
    }
    teardown(ctx, &log);
    assert_eq!(ours.len(), theirs.len(), "{name}: different number of observations");
    let mut bad = Vec::new();
    for ((what, a), (_, b)) in ours.iter().zip(&theirs) {
        // The reference's buffer may be longer (it pads the last row); GL writes `a`.
        let b = &b[..a.len().min(b.len())];
        let near = what.ends_with(NEAR) && a.len() == b.len() && near_depth(a, b);
        if a != b && !near {
            let first = a.iter().zip(b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
            bad.push(format!(
                "{what}: {} bytes vs llvmpipe {}, first difference at byte {first}: ffvk {:?} llvmpipe {:?}",
                a.len(),
                b.len(),
                &a[first.min(a.len())..(first + 8).min(a.len())],
                &b[first.min(b.len())..(first + 8).min(b.len())]
            ));
        }
    }
    assert!(bad.is_empty(), "{name}: {} observation(s) differ from llvmpipe:\n{}", bad.len(), bad.join("\n"));
}

/// Suffix of an observation of UNSIGNED_INT depths or UNSIGNED_INT_24_8 words compared
/// within one unit of the 24-bit depth (the stencil byte exactly): depths that went through
/// float fragments round differently on lavapipe and llvmpipe.
const NEAR: &str = " (depth ±1)";

fn near_depth(a: &[u8], b: &[u8]) -> bool {
    let words =
        |v: &[u8]| -> Vec<u32> { v.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect() };
    a.len().is_multiple_of(4)
        && words(a).iter().zip(words(b)).all(|(x, y)| (x & 0xFF) == (y & 0xFF) && (x >> 8).abs_diff(y >> 8) <= 1)
}

/// Reads `rect` as `format`/`ty` into the trace, then the error flag. Only the bytes GL
/// writes are compared (ffvk returns nothing after an error; the reference its buffer).
fn read(g: &mut dyn Gl, t: &mut Trace, what: &str, rect: [i32; 4], format: GLenum, ty: GLenum) {
    let px = g.read_pixels(rect[0], rect[1], rect[2], rect[3], format, ty);
    let e = g.get_error();
    t.push((format!("{what} error"), e.to_le_bytes().to_vec()));
    if e == gl::NO_ERROR {
        t.push((what.to_string(), px));
    }
}

fn error(g: &mut dyn Gl, t: &mut Trace, what: &str) {
    t.push((what.to_string(), g.get_error().to_le_bytes().to_vec()));
}

/// Depth in four bands and stencil in four other bands, by scissored clears.
fn bands(g: &mut dyn Gl) {
    g.clear_depth(1.0);
    g.clear_stencil(0);
    g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    g.enable(gl::SCISSOR_TEST);
    for (i, (d, s)) in [(0.0, 0x01), (0.25, 0x5A), (0.5, 0xA5), (0.8125, 0xFF)].into_iter().enumerate() {
        g.scissor(i as i32 * 16, 0, 16, H as i32);
        g.clear_depth(d);
        g.clear(gl::DEPTH_BUFFER_BIT);
        g.scissor(0, i as i32 * 12, W as i32, 12);
        g.clear_stencil(s);
        g.clear(gl::STENCIL_BUFFER_BIT);
    }
    g.disable(gl::SCISSOR_TEST);
}

/// A depth ramp drawn with the depth test ALWAYS: every depth value differs.
fn ramp(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::ALWAYS);
    g.begin(gl::QUADS);
    g.vertex3f(0.0, 0.0, 0.9);
    g.vertex3f(W as f32, 0.0, -0.7);
    g.vertex3f(W as f32, H as f32, -0.2);
    g.vertex3f(0.0, H as f32, 0.4);
    g.end();
    g.disable(gl::DEPTH_TEST);
}

const TYPES: [GLenum; 7] =
    [gl::UNSIGNED_BYTE, gl::BYTE, gl::UNSIGNED_SHORT, gl::SHORT, gl::UNSIGNED_INT, gl::INT, gl::FLOAT];

/// glReadPixels(DEPTH_COMPONENT) of cleared bands in every type, with PACK_ALIGNMENT,
/// ROW_LENGTH and SKIP_*, DEPTH_SCALE/BIAS, and rectangles partly outside the window.
#[test]
fn read_depth_every_type_and_layout() {
    same_on_both("read depth", &|g, t| {
        bands(g);
        for ty in TYPES {
            read(g, t, &format!("depth 0x{ty:04X}"), [6, 3, 44, 5], gl::DEPTH_COMPONENT, ty);
        }
        g.pixel_store_i(gl::PACK_ALIGNMENT, 8);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 51);
        g.pixel_store_i(gl::PACK_SKIP_ROWS, 2);
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 3);
        read(g, t, "depth ushort packed", [10, 10, 37, 4], gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT);
        read(g, t, "depth float packed", [10, 10, 37, 4], gl::DEPTH_COMPONENT, gl::FLOAT);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
        g.pixel_store_i(gl::PACK_SKIP_ROWS, 0);
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 0);
        g.pixel_transfer_f(gl::DEPTH_SCALE, 0.5);
        g.pixel_transfer_f(gl::DEPTH_BIAS, 0.25);
        for ty in [gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::UNSIGNED_INT, gl::FLOAT] {
            read(g, t, &format!("depth scaled 0x{ty:04X}"), [0, 0, 64, 2], gl::DEPTH_COMPONENT, ty);
        }
        g.pixel_transfer_f(gl::DEPTH_SCALE, 1.0);
        g.pixel_transfer_f(gl::DEPTH_BIAS, 0.0);
        // Partly outside: GL writes only the pixels inside (the others stay as they were).
        read(g, t, "depth outside", [56, 40, 4, 4], gl::DEPTH_COMPONENT, gl::FLOAT);
    });
}

/// Rasterized depths (a ramp) read as UNSIGNED_INT, UNSIGNED_SHORT and FLOAT.
#[test]
fn read_depth_of_geometry() {
    same_on_both("read ramp", &|g, t| {
        g.clear_depth(1.0);
        g.clear(gl::DEPTH_BUFFER_BIT);
        ramp(g);
        for ty in [gl::UNSIGNED_SHORT, gl::UNSIGNED_INT, gl::FLOAT] {
            read(g, t, &format!("ramp 0x{ty:04X}"), [0, 0, W as i32, H as i32], gl::DEPTH_COMPONENT, ty);
        }
    });
}

/// glReadPixels(STENCIL_INDEX) in every plain type, with
/// INDEX_SHIFT/OFFSET and MAP_STENCIL through an S_TO_S map.
#[test]
fn read_stencil_types_and_transfer() {
    same_on_both("read stencil", &|g, t| {
        bands(g);
        for ty in TYPES {
            read(g, t, &format!("stencil 0x{ty:04X}"), [5, 2, 7, 44], gl::STENCIL_INDEX, ty);
        }
        // No BITMAP: llvmpipe (Mesa 22) cannot pack stencil as GL_BITMAP (it prints
        // "Unsupported format/type" for every pixel and writes garbage).
        g.pixel_transfer_f(gl::INDEX_SHIFT, 2.0);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 3.0);
        read(g, t, "stencil shifted", [0, 0, 4, 48], gl::STENCIL_INDEX, gl::UNSIGNED_INT);
        g.pixel_transfer_f(gl::INDEX_SHIFT, -3.0);
        read(g, t, "stencil shifted right", [0, 0, 4, 48], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
        g.pixel_transfer_f(gl::INDEX_SHIFT, 0.0);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 0.0);
        let map: Vec<f32> = (0..16).map(|i| (15 - i) as f32 * 7.0).collect();
        g.pixel_map_fv(gl::PIXEL_MAP_S_TO_S, 16, &map);
        g.pixel_transfer_f(gl::MAP_STENCIL, 1.0);
        read(g, t, "stencil mapped", [0, 0, 4, 48], gl::STENCIL_INDEX, gl::UNSIGNED_SHORT);
        g.pixel_transfer_f(gl::MAP_STENCIL, 0.0);
    });
}

/// glReadPixels(DEPTH_STENCIL, UNSIGNED_INT_24_8): exact without transfer, with depth
/// scale and bias, and EXT_packed_depth_stencil's format/type errors (Mesa's order).
#[test]
fn read_packed_depth_stencil_and_errors() {
    same_on_both("read packed", &|g, t| {
        bands(g);
        ramp(g);
        read(g, t, "packed", [0, 0, W as i32, H as i32], DEPTH_STENCIL, UNSIGNED_INT_24_8);
        g.pixel_transfer_f(gl::DEPTH_SCALE, 0.5);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 1.0);
        read(g, t, "packed transfer", [8, 8, 16, 16], DEPTH_STENCIL, UNSIGNED_INT_24_8);
        g.pixel_transfer_f(gl::DEPTH_SCALE, 1.0);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 0.0);
        for (format, ty) in [
            (DEPTH_STENCIL, gl::FLOAT),
            (DEPTH_STENCIL, gl::UNSIGNED_INT),
            (gl::STENCIL_INDEX, UNSIGNED_INT_24_8),
            (gl::DEPTH_COMPONENT, UNSIGNED_INT_24_8),
            (gl::RGBA, UNSIGNED_INT_24_8),
            (gl::DEPTH_COMPONENT, gl::BITMAP),
            (gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE_3_3_2),
        ] {
            read(g, t, &format!("read 0x{format:04X}/0x{ty:04X}"), [0, 0, 1, 1], format, ty);
            g.draw_pixels(1, 1, format, ty, &[0; 16]);
            error(g, t, &format!("draw 0x{format:04X}/0x{ty:04X}"));
        }
    });
}

/// A framebuffer object with `internal` renderbuffer storage at `attachment` and, when
/// `color`, an RGBA8 colour renderbuffer.
fn fbo(g: &mut dyn Gl, internal: GLenum, attachment: GLenum, color: bool) {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let rbs = g.gen_renderbuffers(2);
    g.bind_renderbuffer(gl::RENDERBUFFER, rbs[0]);
    g.renderbuffer_storage(gl::RENDERBUFFER, internal, 40, 30);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, attachment, gl::RENDERBUFFER, rbs[0]);
    if color {
        g.bind_renderbuffer(gl::RENDERBUFFER, rbs[1]);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 40, 30);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rbs[1]);
    }
}

/// Depth and stencil reads from framebuffer objects: depth-only (no colour attachment,
/// draw and read buffer NONE: complete, drawn into with the depth test), depth-stencil,
/// stencil-only; reading a buffer the framebuffer lacks is INVALID_OPERATION.
#[test]
fn read_from_framebuffer_objects() {
    same_on_both("fbo reads", &|g, t| {
        for (what, internal, attachment, color) in [
            ("depth24 only", gl::DEPTH_COMPONENT24, gl::DEPTH_ATTACHMENT, false),
            ("depth16 + colour", gl::DEPTH_COMPONENT16, gl::DEPTH_ATTACHMENT, true),
            ("depth24_stencil8", gl::DEPTH24_STENCIL8, DEPTH_STENCIL_ATTACHMENT, true),
            ("stencil8", STENCIL_INDEX8, gl::STENCIL_ATTACHMENT, true),
        ] {
            fbo(g, internal, attachment, color);
            if !color {
                g.draw_buffer(gl::NONE);
                g.read_buffer(gl::NONE);
            }
            let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
            t.push((format!("{what} status"), status.to_le_bytes().to_vec()));
            g.viewport(0, 0, 40, 30);
            g.clear_depth(0.75);
            g.clear_stencil(0x3C);
            g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
            error(g, t, &format!("{what} clear"));
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.enable(gl::DEPTH_TEST);
            g.begin(gl::TRIANGLES);
            g.vertex3f(-1.0, -1.0, -0.5);
            g.vertex3f(1.0, -1.0, 0.0);
            g.vertex3f(-1.0, 1.0, 0.25);
            g.end();
            g.disable(gl::DEPTH_TEST);
            error(g, t, &format!("{what} draw"));
            read(g, t, &format!("{what} depth"), [0, 0, 40, 30], gl::DEPTH_COMPONENT, gl::UNSIGNED_INT);
            read(g, t, &format!("{what} stencil"), [0, 0, 40, 30], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
            read(g, t, &format!("{what} packed"), [0, 0, 40, 30], DEPTH_STENCIL, UNSIGNED_INT_24_8);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        }
    });
}

/// glDrawPixels(STENCIL_INDEX) in several types (not BITMAP: llvmpipe cannot) with the stencil write mask,
/// the scissor, pixel zoom and the index transfer, then glDrawPixels(DEPTH_STENCIL); the
/// stencil and depth buffers read back.
#[test]
fn draw_stencil_and_packed_pixels() {
    same_on_both("draw stencil", &|g, t| {
        bands(g);
        ortho_window(g, W, H);
        let idx: Vec<u8> = (0..20 * 10).map(|i| (i * 37 % 251) as u8).collect();
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        g.window_pos2i(3, 4);
        g.draw_pixels(20, 10, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &idx);
        error(g, t, "draw ubyte");
        g.stencil_mask(0x0F);
        g.window_pos2i(30, 2);
        let shorts: Vec<u8> = (0..12 * 6).flat_map(|i| ((i * 1031) as u16).to_ne_bytes()).collect();
        g.draw_pixels(12, 6, gl::STENCIL_INDEX, gl::UNSIGNED_SHORT, &shorts);
        g.stencil_mask(0xFF);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(8, 20, 9, 9);
        g.pixel_zoom(2.0, -1.5);
        g.window_pos2i(4, 30);
        let floats: Vec<u8> = (0..8 * 8).flat_map(|i| (i as f32 * 3.0).to_ne_bytes()).collect();
        g.draw_pixels(8, 8, gl::STENCIL_INDEX, gl::FLOAT, &floats);
        g.disable(gl::SCISSOR_TEST);
        g.pixel_zoom(1.0, 1.0);
        // llvmpipe applies no index shift/offset to drawn stencil indices (its textured-quad
        // path; GL 2.1 §3.6.5 would): ffvk does as it does.
        g.pixel_transfer_f(gl::INDEX_OFFSET, 200.0);
        g.window_pos2i(40, 30);
        let ints: Vec<u8> = (0..8 * 4).flat_map(|i| (i * 11 + 60u32).to_ne_bytes()).collect();
        g.draw_pixels(8, 4, gl::STENCIL_INDEX, gl::INT, &ints);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 0.0);
        error(g, t, "draw stencil");
        read(g, t, "stencil after", [0, 0, W as i32, H as i32], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
        let packed: Vec<u8> = (0..10 * 7u32)
            .flat_map(|i| ((((i * 0x3_1415) & 0xFF_FFFF) << 8) | ((i * 9) & 0xFF)).to_ne_bytes())
            .collect();
        g.window_pos2i(50, 35);
        g.draw_pixels(10, 7, DEPTH_STENCIL, UNSIGNED_INT_24_8, &packed);
        error(g, t, "draw packed");
        read(g, t, &format!("packed after{NEAR}"), [46, 30, 18, 18], DEPTH_STENCIL, UNSIGNED_INT_24_8);
    });
}

/// glCopyPixels of DEPTH (through the fragment path, depth test off), STENCIL (write mask,
/// zoom, index offset) and DEPTH_STENCIL, overlapping source and destination.
#[test]
fn copy_depth_and_stencil_pixels() {
    same_on_both("copy depth stencil", &|g, t| {
        bands(g);
        ramp(g);
        ortho_window(g, W, H);
        g.window_pos2i(20, 10);
        g.copy_pixels(0, 0, 30, 20, gl::STENCIL);
        g.stencil_mask(0xF0);
        g.pixel_zoom(1.0, 2.0);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 5.0);
        g.window_pos2i(2, 20);
        g.copy_pixels(40, 0, 12, 10, gl::STENCIL);
        g.stencil_mask(0xFF);
        g.pixel_zoom(1.0, 1.0);
        g.pixel_transfer_f(gl::INDEX_OFFSET, 0.0);
        error(g, t, "copy stencil");
        read(g, t, "stencil after", [0, 0, W as i32, H as i32], gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
        g.window_pos2i(10, 5);
        g.copy_pixels(0, 0, 30, 30, DEPTH_STENCIL);
        error(g, t, "copy packed");
        read(g, t, &format!("packed after{NEAR}"), [0, 0, W as i32, H as i32], DEPTH_STENCIL, UNSIGNED_INT_24_8);
        g.enable(gl::DEPTH_TEST);
        g.depth_func(gl::ALWAYS);
        g.window_pos2i(33, 20);
        g.copy_pixels(0, 0, 28, 28, gl::DEPTH);
        g.disable(gl::DEPTH_TEST);
        error(g, t, "copy depth");
        read(g, t, &format!("depth after{NEAR}"), [0, 0, W as i32, H as i32], gl::DEPTH_COMPONENT, gl::UNSIGNED_INT);
    });
}
