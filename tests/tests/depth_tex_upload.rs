//! Client depth data into depth textures against real GL (llvmpipe): glTexSubImage2D of
//! DEPTH_COMPONENT in every type into DEPTH_COMPONENT16/24/32 images (and DEPTH_STENCIL
//! data's depth into DEPTH24_STENCIL8), sampled; and the depth formats' errors (3D images,
//! cube maps, colour data into depth images and the reverse) as llvmpipe records them.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const DEPTH_STENCIL: GLenum = 0x84F9;
const UNSIGNED_INT_24_8: GLenum = 0x84FA;
const Q: u32 = 24;
const TYPES: [GLenum; 7] =
    [gl::UNSIGNED_BYTE, gl::BYTE, gl::UNSIGNED_SHORT, gl::SHORT, gl::UNSIGNED_INT, gl::INT, gl::FLOAT];
const W: u32 = Q * TYPES.len() as u32;
const H: u32 = Q * 4;

/// A 4×4 depth ramp in `ty` (values from 0.1 to 0.95), the bytes GL unpacks.
fn ramp(ty: GLenum) -> Vec<u8> {
    let mut out = Vec::new();
    for i in 0..16 {
        let d = 0.1 + 0.85 * i as f64 / 15.0;
        match ty {
            gl::UNSIGNED_BYTE => out.push((d * 255.0) as u8),
            gl::BYTE => out.push((d * 127.0) as i8 as u8),
            gl::UNSIGNED_SHORT => out.extend_from_slice(&((d * 65535.0) as u16).to_ne_bytes()),
            gl::SHORT => out.extend_from_slice(&((d * 32767.0) as i16).to_ne_bytes()),
            gl::UNSIGNED_INT => out.extend_from_slice(&((d * 4_294_967_295.0) as u32).to_ne_bytes()),
            gl::INT => out.extend_from_slice(&((d * 2_147_483_647.0) as i32).to_ne_bytes()),
            UNSIGNED_INT_24_8 => out.extend_from_slice(&(((d * 16_777_215.0) as u32) << 8 | 0x5A).to_ne_bytes()),
            _ => out.extend_from_slice(&(d as f32).to_ne_bytes()),
        }
    }
    out
}

/// Rows: DEPTH_COMPONENT16, 24, 32 and DEPTH24_STENCIL8 (its last column DEPTH_STENCIL
/// data); columns: the data type. Each texture is 8×8, cleared by a first full upload of
/// FLOAT 0.5 depth, then a 4×4 sub-image at (2, 3). `sub` false: no sub-image (the control).
fn scene(sub: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        let half: Vec<u8> = (0..64).flat_map(|_| 0.5f32.to_ne_bytes()).collect();
        let internals = [gl::DEPTH_COMPONENT16, gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT32, gl::DEPTH24_STENCIL8];
        for (row, internal) in internals.into_iter().enumerate() {
            for (col, ty) in TYPES.into_iter().enumerate() {
                let t = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_2D, t);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                let f = gl::DEPTH_COMPONENT;
                g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 8, 8, 0, f, gl::FLOAT, Some(&half));
                let (format, ty) = if internal == gl::DEPTH24_STENCIL8 && col == TYPES.len() - 1 {
                    (DEPTH_STENCIL, UNSIGNED_INT_24_8)
                } else {
                    (gl::DEPTH_COMPONENT, ty)
                };
                if sub {
                    g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 2, 3, 4, 4, format, ty, &ramp(ty));
                }
                let (x0, y0) = ((col as u32 * Q) as f32, (row as u32 * Q) as f32);
                tex_rect(g, x0, y0, x0 + Q as f32, y0 + Q as f32);
            }
        }
        g.disable(gl::TEXTURE_2D);
    }
}

#[test]
fn depth_sub_images_of_every_type_match_llvmpipe() {
    judge("depth_tex_upload", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// A rectangle with texture coordinates 0…1 (glRect has none).
fn tex_rect(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(u, v);
        g.vertex2f(x0 + u * (x1 - x0), y0 + v * (y1 - y0));
    }
    g.end();
}

#[test]
fn depth_format_errors_equal_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        let d = [0u8; 8 * 8 * 8 * 8];
        let t = g.gen_textures(4);
        // 3D depth images: INVALID_OPERATION after the format/type checks.
        g.bind_texture(gl::TEXTURE_3D, t[0]);
        for (internal, format, ty) in [
            (DEPTH_STENCIL, DEPTH_STENCIL, UNSIGNED_INT_24_8),
            (gl::DEPTH24_STENCIL8, DEPTH_STENCIL, UNSIGNED_INT_24_8),
            (gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::FLOAT),
            (gl::DEPTH_COMPONENT24, DEPTH_STENCIL, gl::FLOAT),
            (gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, UNSIGNED_INT_24_8),
        ] {
            g.tex_image_3d(gl::TEXTURE_3D, 0, internal as i32, 4, 4, 4, 0, format, ty, None);
            out.push(g.get_error());
        }
        // Cube maps take depth images (Mesa, as GL 3.0).
        g.bind_texture(gl::TEXTURE_CUBE_MAP, t[1]);
        for face in 0..6 {
            let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + face;
            g.tex_image_2d(target, 0, DEPTH_STENCIL as i32, 8, 8, 0, DEPTH_STENCIL, UNSIGNED_INT_24_8, None);
            out.push(g.get_error());
        }
        // Sub-images: depth data into colour, colour into depth, DEPTH_STENCIL into depth-only.
        g.bind_texture(gl::TEXTURE_2D, t[2]);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 2, 2, gl::DEPTH_COMPONENT, gl::FLOAT, &d);
        out.push(g.get_error());
        g.bind_texture(gl::TEXTURE_2D, t[3]);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24 as i32, 8, 8, 0, gl::DEPTH_COMPONENT, gl::FLOAT, None);
        for (format, ty) in [
            (gl::RGBA, gl::UNSIGNED_BYTE),
            (DEPTH_STENCIL, UNSIGNED_INT_24_8),
            (gl::DEPTH_COMPONENT, UNSIGNED_INT_24_8),
            (DEPTH_STENCIL, gl::FLOAT),
            (gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT),
        ] {
            g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 2, 2, format, ty, &d);
            out.push(g.get_error());
        }
        g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 7, 7, 2, 2, gl::DEPTH_COMPONENT, gl::FLOAT, &d);
        out.push(g.get_error());
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}
