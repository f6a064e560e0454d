//! Texture and buffer API calls piglit and ported programs use, against real GL
//! (llvmpipe): glMapBufferRange / glFlushMappedBufferRange (access bits, errors, the
//! mapping's state, write-back of the range, a VBO filled through mapped ranges), and
//! glGetTexImage (every target, levels, formats and types of GL 2.1 including packed and
//! signed types, LUMINANCE/INTENSITY semantics, PACK_* state, pack buffers, errors in
//! Mesa's order).

use std::cell::RefCell;

use ffvk::{gl, ArrayData, Gl};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 64;

thread_local! {
    static TRACE: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

fn log(s: String) {
    TRACE.with(|t| t.borrow_mut().push(s));
}

/// Records glGetError under `what`.
fn e(g: &mut dyn Gl, what: &str) {
    let v = g.get_error();
    log(format!("{what}: {v:#x}"));
}

/// Runs `prog` on llvmpipe and on ffvk (under validation) and compares the logs step by step.
fn parity(name: &str, prog: &dyn Fn(&mut dyn Gl)) {
    let run = |g: &mut dyn Gl| {
        TRACE.with(|t| t.borrow_mut().clear());
        prog(g);
        e(g, "end");
        TRACE.with(|t| std::mem::take(&mut *t.borrow_mut()))
    };
    let theirs = run(&mut ref_gl(W, H));
    let (mut ctx, msgs) = validated_context(W, H);
    let ours = run(&mut ctx);
    teardown(ctx, &msgs);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a, b, "{name}: step {i} differs (ffvk left, llvmpipe right)");
    }
    assert_eq!(ours.len(), theirs.len(), "{name}: trace lengths");
}

fn map_state(g: &mut dyn Gl, what: &str) {
    let p: Vec<i32> = [gl::BUFFER_MAPPED, gl::BUFFER_ACCESS_FLAGS, gl::BUFFER_MAP_OFFSET, gl::BUFFER_MAP_LENGTH]
        .iter()
        .map(|&p| g.get_buffer_parameter_i(gl::ARRAY_BUFFER, p))
        .collect();
    log(format!("{what}: mapped/flags/offset/length {p:?}"));
}

#[test]
fn map_buffer_range_errors_and_state_match_real_gl() {
    parity("map range", &|g| {
        let _ = g.map_buffer_range(gl::ARRAY_BUFFER, 0, 4, gl::MAP_READ_BIT);
        e(g, "nothing bound");
        let _ = g.map_buffer_range(0x1234, 0, 4, gl::MAP_READ_BIT);
        e(g, "bad target");
        let b = g.gen_buffers(1);
        g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
        let data: Vec<u8> = (0..32).collect();
        g.buffer_data(gl::ARRAY_BUFFER, 32, Some(&data), gl::DYNAMIC_DRAW);
        map_state(g, "initial");
        let r = gl::MAP_READ_BIT;
        let w = gl::MAP_WRITE_BIT;
        for (what, off, len, access) in [
            ("negative offset", -1, 4, r),
            ("negative length", 0, -4, r),
            ("zero length", 0, 0, r),
            ("unknown bit", 0, 4, r | 0x100),
            ("no read or write", 0, 4, gl::MAP_INVALIDATE_RANGE_BIT),
            ("read + invalidate range", 0, 4, r | gl::MAP_INVALIDATE_RANGE_BIT),
            ("read + invalidate buffer", 0, 4, r | gl::MAP_INVALIDATE_BUFFER_BIT),
            ("read + unsynchronized", 0, 4, r | gl::MAP_UNSYNCHRONIZED_BIT),
            ("flush explicit without write", 0, 4, r | gl::MAP_FLUSH_EXPLICIT_BIT),
            ("past the end", 30, 4, r),
            ("persistent on a mutable store", 0, 4, r | gl::MAP_PERSISTENT_BIT),
            ("coherent on a mutable store", 0, 4, r | gl::MAP_PERSISTENT_BIT | gl::MAP_COHERENT_BIT),
            ("negative offset and bad bit", -1, 4, 0x100),
            ("zero length and no bits", 0, 0, 0),
            ("bad bit and past the end", 30, 4, r | 0x100),
        ] {
            let m = g.map_buffer_range(gl::ARRAY_BUFFER, off, len, access);
            log(format!("{what}: {:?}", m.map(|v| v.len())));
            e(g, what);
        }
        map_state(g, "after errors");
        // A read mapping of part of the store returns those bytes.
        let m = g.map_buffer_range(gl::ARRAY_BUFFER, 4, 8, r);
        log(format!("read map: {m:?}"));
        map_state(g, "read mapped");
        let _ = g.map_buffer_range(gl::ARRAY_BUFFER, 0, 4, r);
        e(g, "already mapped");
        let _ = g.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY);
        e(g, "glMapBuffer while range-mapped");
        g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 0, 4, m.as_deref());
        e(g, "flush without FLUSH_EXPLICIT");
        g.buffer_sub_data(gl::ARRAY_BUFFER, 0, &[1]);
        e(g, "sub data while mapped");
        log(format!("unmap: {}", g.unmap_buffer(gl::ARRAY_BUFFER, m.as_deref())));
        map_state(g, "unmapped");
        // A write mapping writes back at its offset; the rest of the store is unchanged.
        let m = g.map_buffer_range(gl::ARRAY_BUFFER, 8, 8, w | gl::MAP_INVALIDATE_RANGE_BIT);
        e(g, "write map");
        map_state(g, "write mapped");
        log(format!("buffer access {:#x}", g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::BUFFER_ACCESS)));
        if let Some(mut m) = m {
            m.iter_mut().enumerate().for_each(|(i, b)| *b = 100 + i as u8);
            log(format!("unmap: {}", g.unmap_buffer(gl::ARRAY_BUFFER, Some(&m))));
        }
        log(format!("store: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 32)));
        // Explicit flushes: errors, then a flushed sub-range reaches the store at once.
        let m =
            g.map_buffer_range(gl::ARRAY_BUFFER, 16, 16, w | gl::MAP_FLUSH_EXPLICIT_BIT | gl::MAP_UNSYNCHRONIZED_BIT);
        e(g, "flush-explicit map");
        if let Some(mut m) = m {
            m.iter_mut().enumerate().for_each(|(i, b)| *b = 200 + i as u8);
            for (what, off, len) in
                [("flush negative offset", -1, 2), ("flush negative length", 0, -1), ("flush past the mapping", 10, 8)]
            {
                g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, off, len, Some(&m));
                e(g, what);
            }
            g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 4, 4, Some(&m));
            e(g, "flush ok");
            g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 16, 0, Some(&m));
            e(g, "flush empty at the end");
            log(format!("unmap: {}", g.unmap_buffer(gl::ARRAY_BUFFER, Some(&m))));
        }
        log(format!("store: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 16, 16)));
        g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 0, 4, None);
        e(g, "flush unmapped");
        map_state(g, "end");
    });
}

/// Quads whose vertices are written through glMapBufferRange (unsynchronized, each draw's
/// range after the last, as piglit's vbo-map-unsync) or, for the control, left in place.
fn map_range_scene(mapped: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.viewport(0, 0, W as i32, H as i32);
        g.clear_color(0.1, 0.1, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        let quad = |x0: f32, y0: f32, s: f32| -> Vec<u8> {
            [(x0, y0), (x0 + s, y0), (x0 + s, y0 + s), (x0, y0 + s)]
                .iter()
                .flat_map(|&(x, y)| [x, y].into_iter().flat_map(f32::to_ne_bytes))
                .collect()
        };
        let b = g.gen_buffers(1);
        g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
        let first = quad(4.0, 4.0, 16.0);
        let mut store = first.clone();
        store.resize(4 * first.len(), 0);
        g.buffer_data(gl::ARRAY_BUFFER, store.len() as isize, Some(&store), gl::STREAM_DRAW);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Offset(0));
        g.color3f(1.0, 0.5, 0.2);
        g.draw_arrays(gl::QUADS, 0, 4);
        for i in 1..4 {
            let n = first.len();
            if mapped {
                let access = gl::MAP_WRITE_BIT | gl::MAP_UNSYNCHRONIZED_BIT | gl::MAP_INVALIDATE_RANGE_BIT;
                let flush = i == 2;
                let access = if flush { access | gl::MAP_FLUSH_EXPLICIT_BIT } else { access };
                if let Some(mut m) = g.map_buffer_range(gl::ARRAY_BUFFER, (i * n) as isize, n as isize, access) {
                    m.copy_from_slice(&quad(4.0 + 20.0 * i as f32, 4.0 + 14.0 * i as f32, 14.0));
                    if flush {
                        g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 0, n as isize, Some(&m));
                    }
                    g.unmap_buffer(gl::ARRAY_BUFFER, Some(&m));
                }
            }
            g.color3f(0.2, 1.0 - 0.2 * i as f32, 0.3 * i as f32);
            g.draw_arrays(gl::QUADS, (4 * i) as i32, 4);
        }
        g.disable_client_state(gl::VERTEX_ARRAY);
    }
}

#[test]
fn vertices_written_through_mapped_ranges_draw_as_real_gl() {
    judge("map_buffer_range", W, H, Tolerance::DEFAULT, &map_range_scene(true), &map_range_scene(false));
}

/// Texels of a `w`×`h`(×`d`) RGBA8 image with distinct channels.
fn texels(w: usize, h: usize, d: usize, seed: u8) -> Vec<u8> {
    (0..w * h * d)
        .flat_map(|i| {
            let i = i as u32 * 37 + u32::from(seed) * 11;
            [(i % 251) as u8, (i * 7 % 253) as u8, (i * 13 % 241) as u8, (255 - i % 200) as u8]
        })
        .collect()
}

/// glGetTexImage of `target` for each of `pairs`, logged with the error it leaves.
fn read_all(g: &mut dyn Gl, what: &str, target: u32, level: i32, pairs: &[(u32, u32)]) {
    for &(format, ty) in pairs {
        let v = g.get_tex_image(target, level, format, ty, 0);
        let err = g.get_error();
        log(format!("{what} level {level} {format:#x}/{ty:#x}: {err:#x} {v:?}"));
    }
}

/// Every colour format with UNSIGNED_BYTE, every type with RGBA, and the packed types.
const PAIRS: &[(u32, u32)] = &[
    (gl::RGBA, gl::UNSIGNED_BYTE),
    (gl::RGB, gl::UNSIGNED_BYTE),
    (gl::BGRA, gl::UNSIGNED_BYTE),
    (gl::BGR, gl::UNSIGNED_BYTE),
    (gl::RED, gl::UNSIGNED_BYTE),
    (gl::GREEN, gl::UNSIGNED_BYTE),
    (gl::BLUE, gl::UNSIGNED_BYTE),
    (gl::ALPHA, gl::UNSIGNED_BYTE),
    (gl::LUMINANCE, gl::UNSIGNED_BYTE),
    (gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE),
    (gl::RGBA, gl::FLOAT),
    (gl::RGBA, gl::UNSIGNED_SHORT),
    (gl::RGBA, gl::UNSIGNED_INT),
    (gl::RGBA, gl::BYTE),
    (gl::RGBA, gl::SHORT),
    (gl::RGBA, gl::INT),
    (gl::LUMINANCE, gl::FLOAT),
    (gl::RGB, gl::UNSIGNED_BYTE_3_3_2),
    (gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV),
    (gl::RGB, gl::UNSIGNED_SHORT_5_6_5),
    (gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV),
    (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4),
    (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV),
    (gl::RGBA, gl::UNSIGNED_SHORT_5_5_5_1),
    (gl::BGRA, gl::UNSIGNED_SHORT_1_5_5_5_REV),
    (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8),
    (gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV),
    (gl::RGBA, gl::UNSIGNED_INT_10_10_10_2),
    (gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV),
];

#[test]
fn get_tex_image_formats_and_types_match_real_gl() {
    parity("get tex image formats", &|g| {
        let t = g.gen_textures(1);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        let px = texels(3, 2, 1, 1);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 3, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        read_all(g, "rgba", gl::TEXTURE_2D, 0, PAIRS);
        // Each base format returns table 6.1's values (L, I → R; G = B = 0).
        for internal in [gl::RGB, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::ALPHA, gl::INTENSITY] {
            g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 3, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
            let pairs = [
                (gl::RGBA, gl::UNSIGNED_BYTE),
                (gl::LUMINANCE, gl::UNSIGNED_BYTE),
                (gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE),
                (gl::ALPHA, gl::UNSIGNED_BYTE),
                (gl::RGB, gl::FLOAT),
            ];
            read_all(g, &format!("internal {internal:#x}"), gl::TEXTURE_2D, 0, &pairs);
        }
    });
}

#[test]
fn get_tex_image_targets_levels_and_pack_state_match_real_gl() {
    parity("get tex image targets", &|g| {
        let t = g.gen_textures(4);
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        // 2D with a mipmap chain (levels 0..3 of 8×4), one level read per pack layout.
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        for (level, (w, h)) in [(8, 4), (4, 2), (2, 1), (1, 1)].into_iter().enumerate() {
            let px = texels(w, h, 1, level as u8);
            g.tex_image_2d(
                gl::TEXTURE_2D,
                level as i32,
                gl::RGBA as i32,
                w as i32,
                h as i32,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&px),
            );
        }
        for level in 0..5 {
            read_all(g, "2d", gl::TEXTURE_2D, level, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
        }
        for (pname, v) in
            [(gl::PACK_ALIGNMENT, 8), (gl::PACK_ROW_LENGTH, 11), (gl::PACK_SKIP_ROWS, 2), (gl::PACK_SKIP_PIXELS, 3)]
        {
            g.pixel_store_i(pname, v);
            read_all(g, &format!("2d pack {pname:#x}={v}"), gl::TEXTURE_2D, 1, &[(gl::RGB, gl::UNSIGNED_BYTE)]);
        }
        for pname in [gl::PACK_ALIGNMENT, gl::PACK_ROW_LENGTH, gl::PACK_SKIP_ROWS, gl::PACK_SKIP_PIXELS] {
            g.pixel_store_i(pname, if pname == gl::PACK_ALIGNMENT { 4 } else { 0 });
        }
        // 1D.
        g.bind_texture(gl::TEXTURE_1D, t[1]);
        g.tex_image_1d(
            gl::TEXTURE_1D,
            0,
            gl::RGBA as i32,
            8,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(8, 1, 1, 5)),
        );
        g.tex_image_1d(
            gl::TEXTURE_1D,
            1,
            gl::LUMINANCE as i32,
            4,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(4, 1, 1, 6)),
        );
        read_all(g, "1d", gl::TEXTURE_1D, 0, &[(gl::RGBA, gl::UNSIGNED_BYTE), (gl::BGR, gl::UNSIGNED_BYTE)]);
        read_all(g, "1d", gl::TEXTURE_1D, 1, &[(gl::RGBA, gl::UNSIGNED_BYTE), (gl::LUMINANCE, gl::UNSIGNED_BYTE)]);
        // 3D: every slice, then with PACK_IMAGE_HEIGHT and PACK_SKIP_IMAGES.
        g.bind_texture(gl::TEXTURE_3D, t[2]);
        g.tex_image_3d(
            gl::TEXTURE_3D,
            0,
            gl::RGBA as i32,
            4,
            2,
            3,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(4, 2, 3, 7)),
        );
        g.tex_image_3d(
            gl::TEXTURE_3D,
            1,
            gl::RGB as i32,
            2,
            1,
            1,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(2, 1, 1, 8)),
        );
        read_all(g, "3d", gl::TEXTURE_3D, 0, &[(gl::RGBA, gl::UNSIGNED_BYTE), (gl::RED, gl::UNSIGNED_BYTE)]);
        read_all(g, "3d", gl::TEXTURE_3D, 1, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
        g.pixel_store_i(gl::PACK_IMAGE_HEIGHT, 3);
        g.pixel_store_i(gl::PACK_SKIP_IMAGES, 1);
        read_all(g, "3d image height 3 skip 1", gl::TEXTURE_3D, 0, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
        g.pixel_store_i(gl::PACK_IMAGE_HEIGHT, 0);
        g.pixel_store_i(gl::PACK_SKIP_IMAGES, 0);
        // Cube faces, each its own image.
        g.bind_texture(gl::TEXTURE_CUBE_MAP, t[3]);
        for f in 0..6 {
            let px = texels(2, 2, 1, 20 + f as u8);
            g.tex_image_2d(
                gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
                0,
                gl::RGBA as i32,
                2,
                2,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&px),
            );
        }
        for f in 0..6 {
            read_all(g, "cube", gl::TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
        }
        // The default 2D object without an image: nothing, no error.
        g.bind_texture(gl::TEXTURE_2D, 0);
        read_all(g, "default 2d", gl::TEXTURE_2D, 0, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
    });
}

#[test]
fn get_tex_image_errors_and_pack_buffers_match_real_gl() {
    parity("get tex image errors", &|g| {
        let t = g.gen_textures(1);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            4,
            4,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(4, 4, 1, 3)),
        );
        let rgba = gl::RGBA;
        let ub = gl::UNSIGNED_BYTE;
        for (what, target, level, format, ty) in [
            ("cube map target", gl::TEXTURE_CUBE_MAP, 0, rgba, ub),
            ("proxy target", gl::PROXY_TEXTURE_2D, 0, rgba, ub),
            ("bad target", 0x1234, 0, rgba, ub),
            ("negative level", gl::TEXTURE_2D, -1, rgba, ub),
            ("level 15", gl::TEXTURE_2D, 15, rgba, ub),
            ("3d level 12", gl::TEXTURE_3D, 12, rgba, ub),
            ("level without image", gl::TEXTURE_2D, 3, rgba, ub),
            ("bad format", gl::TEXTURE_2D, 0, 0x1234, ub),
            ("bad type", gl::TEXTURE_2D, 0, rgba, 0x1234),
            ("bitmap type", gl::TEXTURE_2D, 0, rgba, gl::BITMAP),
            ("RGBA with 5_6_5", gl::TEXTURE_2D, 0, rgba, gl::UNSIGNED_SHORT_5_6_5),
            ("RGB with 4_4_4_4", gl::TEXTURE_2D, 0, gl::RGB, gl::UNSIGNED_SHORT_4_4_4_4),
            ("LUMINANCE with 8_8_8_8", gl::TEXTURE_2D, 0, gl::LUMINANCE, gl::UNSIGNED_INT_8_8_8_8),
            ("depth of a colour image", gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT),
            ("stencil of a colour image", gl::TEXTURE_2D, 0, gl::STENCIL_INDEX, ub),
            ("depth-stencil of a colour image", gl::TEXTURE_2D, 0, 0x84F9, 0x84FA),
            ("24_8 with RGBA", gl::TEXTURE_2D, 0, rgba, 0x84FA),
            ("bad target and level", 0x1234, -1, rgba, ub),
            ("bad level and format", gl::TEXTURE_2D, 99, 0x1234, ub),
            ("bad format, no image", gl::TEXTURE_2D, 5, 0x1234, ub),
            ("mismatch, no image", gl::TEXTURE_2D, 5, gl::DEPTH_COMPONENT, gl::FLOAT),
        ] {
            // Only the error: llvmpipe's side hands back its scratch buffer either way.
            let _ = g.get_tex_image(target, level, format, ty, 0);
            e(g, what);
        }
        // Into a pixel pack buffer at an offset; too small and mapped buffers are errors.
        let b = g.gen_buffers(1);
        g.bind_buffer(gl::PIXEL_PACK_BUFFER, b[0]);
        g.buffer_data(gl::PIXEL_PACK_BUFFER, 100, Some(&[0xEE; 100]), gl::STREAM_READ);
        let v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, ub, 20);
        log(format!("into pbo: {} bytes returned", v.len()));
        e(g, "pbo at 20");
        log(format!("pbo: {:?}", g.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, 100)));
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 1);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 5);
        let _ = g.get_tex_image(gl::TEXTURE_2D, 0, gl::LUMINANCE, ub, 2);
        e(g, "pbo luminance with skip");
        log(format!("pbo: {:?}", g.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, 100)));
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 0);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
        let _ = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, ub, 40);
        e(g, "pbo too small");
        let _ = g.map_buffer(gl::PIXEL_PACK_BUFFER, gl::READ_ONLY);
        let _ = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, ub, 0);
        e(g, "pbo mapped");
        g.unmap_buffer(gl::PIXEL_PACK_BUFFER, None);
        g.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
        g.begin(gl::TRIANGLES);
        let _ = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, ub, 0);
        g.end();
        e(g, "inside begin/end");
    });
}

/// A texture read back with glGetTexImage and uploaded again as another texture, drawn:
/// the pixels of the round trip (LUMINANCE of an RGBA image is R, as Mesa returns it).
fn round_trip_scene(read_back: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.viewport(0, 0, W as i32, H as i32);
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        let t = g.gen_textures(2);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            8,
            8,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(8, 8, 1, 9)),
        );
        let lum = if read_back {
            g.get_tex_image(gl::TEXTURE_2D, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, 0)
        } else {
            vec![128; 64]
        };
        g.bind_texture(gl::TEXTURE_2D, t[1]);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::LUMINANCE as i32, 8, 8, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, Some(&lum));
        for tex in [t[0], t[1]] {
            g.bind_texture(gl::TEXTURE_2D, tex);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        }
        g.enable(gl::TEXTURE_2D);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        window_quad(g, 0.0, 0.0, 32.0, 64.0);
        g.bind_texture(gl::TEXTURE_2D, t[1]);
        window_quad(g, 32.0, 0.0, 64.0, 64.0);
        g.disable(gl::TEXTURE_2D);
    }
}

#[test]
fn texture_round_trip_through_get_tex_image_draws_as_real_gl() {
    judge("get_tex_image_round_trip", W, H, Tolerance::DEFAULT, &round_trip_scene(true), &round_trip_scene(false));
}

#[test]
fn tex_storage_errors_state_and_images_match_real_gl() {
    parity("tex storage", &|g| {
        let t = g.gen_textures(4);
        let lp = |g: &mut dyn Gl, target: u32, what: &str| {
            let v: Vec<i32> = (0..4)
                .map(|l| {
                    g.get_tex_level_parameter_i(target, l, gl::TEXTURE_WIDTH) * 1000
                        + g.get_tex_level_parameter_i(target, l, gl::TEXTURE_HEIGHT)
                })
                .collect();
            let imm =
                [gl::TEXTURE_IMMUTABLE_FORMAT, gl::TEXTURE_IMMUTABLE_LEVELS].map(|p| g.get_tex_parameter_iv(target, p));
            log(format!("{what}: levels {v:?} immutable {imm:?}"));
        };
        g.bind_texture(gl::TEXTURE_2D, 0);
        g.tex_storage_2d(gl::TEXTURE_2D, 1, gl::RGBA8, 4, 4);
        e(g, "texture 0");
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        lp(g, gl::TEXTURE_2D, "before");
        for (what, target, levels, internal, w, h) in [
            ("bad target", gl::TEXTURE_3D, 1, gl::RGBA8, 4, 4),
            ("unsized format", gl::TEXTURE_2D, 1, gl::RGBA, 4, 4),
            ("bad format", gl::TEXTURE_2D, 1, 0x1234, 4, 4),
            ("zero width", gl::TEXTURE_2D, 1, gl::RGBA8, 0, 4),
            ("zero levels", gl::TEXTURE_2D, 0, gl::RGBA8, 4, 4),
            ("too many levels for the size", gl::TEXTURE_2D, 4, gl::RGBA8, 4, 4),
            ("levels beyond the maximum", gl::TEXTURE_2D, 16, gl::RGBA8, 4, 4),
            ("zero levels and bad format", gl::TEXTURE_2D, 0, 0x1234, 4, 4),
            ("too big", gl::TEXTURE_2D, 1, gl::RGBA8, 1 << 20, 4),
        ] {
            g.tex_storage_2d(target, levels, internal, w, h);
            e(g, what);
        }
        g.tex_image_2d(gl::TEXTURE_2D, 2, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_storage_2d(gl::TEXTURE_2D, 3, gl::RGBA8, 8, 4);
        e(g, "storage 8x4, 3 levels");
        lp(g, gl::TEXTURE_2D, "after");
        g.tex_storage_2d(gl::TEXTURE_2D, 1, gl::RGBA8, 8, 4);
        e(g, "storage again");
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        e(g, "glTexImage2D of an immutable texture");
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, -1, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        e(g, "glTexImage2D with a bad size of an immutable texture");
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, 8, 4, 0);
        e(g, "glCopyTexImage2D of an immutable texture");
        g.tex_sub_image_2d(gl::TEXTURE_2D, 1, 0, 0, 4, 2, gl::RGBA, gl::UNSIGNED_BYTE, &texels(4, 2, 1, 4));
        e(g, "glTexSubImage2D of a level");
        read_all(g, "storage", gl::TEXTURE_2D, 1, &[(gl::RGBA, gl::UNSIGNED_BYTE)]);
        g.generate_mipmap(gl::TEXTURE_2D);
        e(g, "glGenerateMipmap");
        // 1D, 3D, cube maps, a sized luminance format and the proxies.
        g.bind_texture(gl::TEXTURE_1D, t[1]);
        g.tex_storage_1d(gl::TEXTURE_1D, 3, gl::LUMINANCE8, 8);
        e(g, "1d");
        lp(g, gl::TEXTURE_1D, "1d");
        g.tex_storage_1d(gl::TEXTURE_2D, 1, gl::RGBA8, 8);
        e(g, "1d with a 2d target");
        g.bind_texture(gl::TEXTURE_3D, t[2]);
        g.tex_storage_3d(gl::TEXTURE_3D, 2, gl::RGB8, 4, 4, 2);
        e(g, "3d");
        lp(g, gl::TEXTURE_3D, "3d");
        log(format!("3d depth of level 1: {}", g.get_tex_level_parameter_i(gl::TEXTURE_3D, 1, gl::TEXTURE_DEPTH)));
        g.bind_texture(gl::TEXTURE_CUBE_MAP, t[3]);
        g.tex_storage_2d(gl::TEXTURE_CUBE_MAP, 2, gl::RGBA8, 4, 8);
        e(g, "cube not square");
        g.tex_storage_2d(gl::TEXTURE_CUBE_MAP, 2, gl::RGBA8, 4, 4);
        e(g, "cube");
        lp(g, gl::TEXTURE_CUBE_MAP_NEGATIVE_Z, "cube -z");
        g.tex_storage_2d(gl::PROXY_TEXTURE_2D, 2, gl::RGBA8, 16, 16);
        e(g, "proxy");
        lp(g, gl::PROXY_TEXTURE_2D, "proxy");
        g.tex_storage_2d(gl::PROXY_TEXTURE_2D, 1, gl::RGBA8, 1 << 20, 16);
        e(g, "proxy too big");
        lp(g, gl::PROXY_TEXTURE_2D, "proxy too big");
        g.delete_textures(&t);
        let t = g.gen_textures(1);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        lp(g, gl::TEXTURE_2D, "new object");
    });
}

#[test]
fn get_tex_image_depth_stencil_pairs_error_as_real_gl() {
    parity("get tex image depth-stencil types", &|g| {
        let t = g.gen_textures(1);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            2,
            2,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels(2, 2, 1, 2)),
        );
        for (what, format, ty) in [
            ("DEPTH_STENCIL with FLOAT", 0x84F9, gl::FLOAT),
            ("RGBA with FLOAT_32_UNSIGNED_INT_24_8_REV", gl::RGBA, 0x8DAD),
            ("DEPTH_STENCIL with FLOAT_32_UNSIGNED_INT_24_8_REV of a colour image", 0x84F9, 0x8DAD),
            ("DEPTH_COMPONENT with 24_8", gl::DEPTH_COMPONENT, 0x84FA),
        ] {
            let _ = g.get_tex_image(gl::TEXTURE_2D, 0, format, ty, 0);
            e(g, what);
        }
    });
}
