//! GL_UNPACK_SWAP_BYTES against real GL (llvmpipe): client images of packed 16- and 32-bit
//! types and of plain UNSIGNED_SHORT / UNSIGNED_INT / FLOAT elements, stored byte-swapped,
//! unpacked with swapping on by glTexImage2D, glTexImage3D, glTexSubImage3D and
//! glDrawPixels, and by glDrawPixels, glTexImage2D and glTexImage3D compiled into display
//! lists and called with swapping off (GL 2.1 §3.6.4: each element's bytes are reversed
//! before unpacking; a list unpacks at compile time).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const CELL: u32 = 16;
/// 2D image, 3D image, 3D sub-image, glDrawPixels, glDrawPixels in a list, 2D image in a
/// list, 3D image in a list.
const COLS: u32 = 7;
const W: u32 = CELL * COLS;

/// Client (format, type, element size in bytes, elements per texel) of each row.
const ROWS: [(GLenum, GLenum, usize, usize); 10] = [
    (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8, 4, 1),
    (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8_REV, 4, 1),
    (gl::RGBA, gl::UNSIGNED_INT_10_10_10_2, 4, 1),
    (gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV, 4, 1),
    (gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 2, 1),
    (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4, 2, 1),
    (gl::BGRA, gl::UNSIGNED_SHORT_1_5_5_5_REV, 2, 1),
    (gl::RGBA, gl::UNSIGNED_SHORT, 2, 4),
    (gl::RGB, gl::UNSIGNED_INT, 4, 3),
    (gl::RGBA, gl::FLOAT, 4, 4),
];
const H: u32 = CELL * ROWS.len() as u32;

/// A 4×4 image of `size`-byte elements, `per` per texel, every byte different, each
/// element's bytes reversed (the order a client of the other endianness holds). FLOAT
/// elements are values in [0, 1].
fn swapped_image(ty: GLenum, size: usize, per: usize) -> Vec<u8> {
    let mut v = Vec::new();
    for i in 0..16 * per {
        let mut e: Vec<u8> = if ty == gl::FLOAT {
            (((i * 37) % 101) as f32 / 100.0).to_ne_bytes().to_vec()
        } else {
            (0..size).map(|b| (i * 53 + b * 97 + 11) as u8).collect()
        };
        e.reverse();
        v.extend(e);
    }
    v
}

/// A textured cell quad at column `col` of row `row` (r = 0.5: the middle 3D slice).
fn cell(g: &mut dyn Gl, row: u32, col: u32) {
    let (x0, y0) = ((col * CELL) as f32, (row * CELL) as f32);
    g.begin(gl::QUADS);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord3f(s, t, 0.5);
        g.vertex2f(x0 + s * CELL as f32, y0 + t * CELL as f32);
    }
    g.end();
}

fn nearest(g: &mut dyn Gl, target: GLenum) {
    g.tex_parameter_i(target, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(target, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
}

/// Each row's image three ways; `swap` sets UNPACK_SWAP_BYTES (the control leaves it off).
fn scene(swap: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.2, 0.3, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.pixel_store_i(gl::UNPACK_SWAP_BYTES, i32::from(swap));
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        for (row, &(format, ty, size, per)) in ROWS.iter().enumerate() {
            let row = row as u32;
            let img = swapped_image(ty, size, per);
            let t = g.gen_textures(5);
            g.bind_texture(gl::TEXTURE_2D, t[0]);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 4, 4, 0, format, ty, Some(&img));
            nearest(g, gl::TEXTURE_2D);
            g.enable(gl::TEXTURE_2D);
            cell(g, row, 0);
            g.disable(gl::TEXTURE_2D);
            // 4×4×1 image: slice 0 is the image.
            g.bind_texture(gl::TEXTURE_3D, t[1]);
            g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA8 as i32, 4, 4, 1, 0, format, ty, Some(&img));
            nearest(g, gl::TEXTURE_3D);
            g.enable(gl::TEXTURE_3D);
            cell(g, row, 1);
            // 4×4×1 level of undefined texels, then the image as a sub-image.
            g.bind_texture(gl::TEXTURE_3D, t[2]);
            g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA8 as i32, 4, 4, 1, 0, format, ty, None);
            g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, format, ty, &img);
            nearest(g, gl::TEXTURE_3D);
            cell(g, row, 2);
            g.disable(gl::TEXTURE_3D);
            // The image zoomed to the cell, directly and from a list compiled now.
            g.pixel_zoom(4.0, 4.0);
            g.window_pos2i((3 * CELL) as i32, (row * CELL) as i32);
            g.draw_pixels(4, 4, format, ty, &img);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.window_pos2i((4 * CELL) as i32, (row * CELL) as i32);
            g.draw_pixels(4, 4, format, ty, &img);
            // Texture images compiled now (into textures bound now), defined at the call.
            g.bind_texture(gl::TEXTURE_2D, t[3]);
            g.bind_texture(gl::TEXTURE_3D, t[4]);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 4, 4, 0, format, ty, Some(&img));
            g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA8 as i32, 4, 4, 1, 0, format, ty, Some(&img));
            g.end_list();
            g.pixel_store_i(gl::UNPACK_SWAP_BYTES, 0);
            g.call_list(l);
            g.pixel_store_i(gl::UNPACK_SWAP_BYTES, i32::from(swap));
            g.pixel_zoom(1.0, 1.0);
            nearest(g, gl::TEXTURE_3D);
            g.enable(gl::TEXTURE_3D);
            cell(g, row, 6);
            g.disable(gl::TEXTURE_3D);
            nearest(g, gl::TEXTURE_2D);
            g.enable(gl::TEXTURE_2D);
            cell(g, row, 5);
            g.disable(gl::TEXTURE_2D);
        }
    }
}

#[test]
fn unpack_swap_bytes_matches_llvmpipe() {
    judge("unpack_swap_bytes", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// glReadPixels and glGetTexImage with PACK_SWAP_BYTES: the drawn scene and a texture read
/// back in packed and plain types of 2 and 4 bytes (and one-byte ones, which it leaves
/// alone), into client memory, as llvmpipe writes them.
#[test]
fn pack_swap_bytes_reads_as_llvmpipe() {
    const TYPES: [(GLenum, GLenum); 7] = [
        (gl::RGBA, gl::UNSIGNED_INT_8_8_8_8),
        (gl::BGRA, gl::UNSIGNED_INT_2_10_10_10_REV),
        (gl::RGB, gl::UNSIGNED_SHORT_5_6_5),
        (gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV),
        (gl::RGBA, gl::UNSIGNED_SHORT),
        (gl::RGB, gl::FLOAT),
        (gl::RGBA, gl::UNSIGNED_BYTE),
    ];
    let read = |g: &mut dyn Gl| -> Vec<(Vec<u8>, u32)> {
        scene(true)(g);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 2);
        let mut out = Vec::new();
        for swap in [1, 0] {
            g.pixel_store_i(gl::PACK_SWAP_BYTES, swap);
            for (format, ty) in TYPES {
                let px = g.read_pixels(3, 5, 13, 9, format, ty);
                out.push((px, g.get_error()));
            }
        }
        out
    };
    // glGetTexImage of the last row's 2D texture: with swapping, each element of the image
    // it writes without (whose packing is compared elsewhere) reversed.
    let (mut ctx, log) = validated_context(W, H);
    scene(true)(&mut ctx);
    for (format, ty) in TYPES {
        ctx.pixel_store_i(gl::PACK_SWAP_BYTES, 0);
        let plain = ctx.get_tex_image(gl::TEXTURE_2D, 0, format, ty, 0);
        ctx.pixel_store_i(gl::PACK_SWAP_BYTES, 1);
        let swapped = ctx.get_tex_image(gl::TEXTURE_2D, 0, format, ty, 0);
        let n = match ty {
            gl::UNSIGNED_BYTE => 1,
            gl::UNSIGNED_SHORT | gl::UNSIGNED_SHORT_5_6_5 | gl::UNSIGNED_SHORT_4_4_4_4_REV => 2,
            _ => 4,
        };
        let want: Vec<u8> = plain.chunks(n).flat_map(|e| e.iter().rev().copied()).collect();
        assert!(!plain.is_empty() && swapped == want, "glGetTexImage {ty:#x}: elements not reversed");
    }
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    let (mut ctx, log) = validated_context(W, H);
    let ours = read(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(W, H);
    let theirs = read(&mut r);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a.1, b.1, "read {i}: error");
        let far = a.0.iter().zip(&b.0).filter(|(x, y)| x.abs_diff(**y) > 1).count();
        assert!(a.0.len() == b.0.len() && far * 200 <= a.0.len(), "read {i}: {far} of {} bytes differ", a.0.len());
    }
}
