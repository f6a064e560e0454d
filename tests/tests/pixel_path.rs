//! The pixel path of GL 2.1 §3.6–3.7 and §4.3: glDrawPixels through the per-fragment
//! operations (depth test at the raster z, DEPTH_COMPONENT images, stencil, alpha, blend,
//! fog), glPixelZoom, glPixelTransfer and glPixelMap (DrawPixels, ReadPixels, TexImage,
//! CopyPixels), glCopyPixels and glBitmap, each compared with real GL (llvmpipe), plus the
//! state and errors of those calls.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 96;
const H: u32 = 72;

/// A w×h RGBA image with distinct rows and columns.
fn image(w: usize, h: usize, seed: u32) -> Vec<u8> {
    (0..w * h)
        .flat_map(|i| {
            let (x, y) = ((i % w) as u32, (i / w) as u32);
            [(x * 37 + seed * 11) as u8, (y * 53 + seed * 5) as u8, ((x ^ y) * 29 + 40) as u8, (160 + x * 3) as u8]
        })
        .collect()
}

fn background(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.15, 0.3, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// A quad at object z `z` (under `ortho_window`, depth 0.5 − z / 2).
fn quad_at(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex3f(x, y, z);
    }
    g.end();
}

/// DrawPixels with the depth test against a quad: in front of it where the raster z is
/// smaller, hidden where it is larger. Control: depth test off.
#[test]
fn draw_pixels_depth_test_at_raster_z() {
    let s = |test: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.enable(gl::DEPTH_TEST);
            g.color3f(0.9, 0.8, 0.1);
            quad_at(g, 20.0, 10.0, 70.0, 60.0, 0.0);
            if !test {
                g.disable(gl::DEPTH_TEST);
            }
            let img = image(30, 20, 1);
            // In front (depth 0.25), then behind (depth 0.75) the quad (depth 0.5).
            g.raster_pos3f(5.0, 5.0, 0.5);
            g.draw_pixels(30, 20, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            g.raster_pos3f(50.0, 40.0, -0.5);
            g.draw_pixels(30, 20, gl::RGBA, gl::UNSIGNED_BYTE, &img);
        }
    };
    judge("draw_pixels_depth", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// GL_DEPTH_COMPONENT DrawPixels writes depth (colour = raster colour); a quad drawn after
/// with the depth test shows the written depths. Control: colour masked off, no depth.
#[test]
fn draw_pixels_depth_component() {
    let s = |write: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.enable(gl::DEPTH_TEST);
            g.depth_func(gl::ALWAYS);
            let (w, h) = (40usize, 30usize);
            let d: Vec<u8> = (0..w * h).flat_map(|i| (((i % w) as f32 / w as f32) * 0.8 + 0.1).to_ne_bytes()).collect();
            g.color3f(0.2, 0.9, 0.4);
            g.window_pos2i(10, 10);
            if write {
                g.draw_pixels(w as i32, h as i32, gl::DEPTH_COMPONENT, gl::FLOAT, &d);
            }
            g.depth_func(gl::LESS);
            g.color3f(1.0, 0.3, 0.2);
            quad_at(g, 0.0, 0.0, 96.0, 72.0, 0.0);
        }
    };
    judge("draw_pixels_depth_component", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Stencil, alpha test and blending on DrawPixels fragments. Control: none of them.
#[test]
fn draw_pixels_stencil_alpha_blend() {
    let s = |ops: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.enable(gl::STENCIL_TEST);
            g.stencil_func(gl::ALWAYS, 1, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
            g.color_mask(false, false, false, false);
            quad_at(g, 30.0, 0.0, 60.0, 72.0, 0.0);
            g.color_mask(true, true, true, true);
            if ops {
                g.stencil_func(gl::NOTEQUAL, 1, 0xFF);
                g.enable(gl::ALPHA_TEST);
                g.alpha_func(gl::GREATER, 0.7);
            } else {
                g.disable(gl::STENCIL_TEST);
            }
            let img = image(80, 30, 2);
            g.window_pos2i(8, 4);
            g.draw_pixels(80, 30, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            g.disable(gl::ALPHA_TEST);
            if ops {
                g.enable(gl::BLEND);
                g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            }
            g.window_pos2i(8, 38);
            g.draw_pixels(80, 30, gl::RGBA, gl::UNSIGNED_BYTE, &img);
        }
    };
    judge("draw_pixels_stencil_alpha_blend", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Fog on DrawPixels and glBitmap fragments (Mesa fogs them with coordinate 0, not the
/// raster distance GL 2.1 §3.10 names: LINEAR from −10 to 10 halves every image).
/// Control: fog off.
#[test]
fn draw_pixels_fog() {
    let s = |fog: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            if fog {
                g.enable(gl::FOG);
            }
            g.fog_i(gl::FOG_MODE, gl::LINEAR as i32);
            g.fog_f(gl::FOG_START, -10.0);
            g.fog_f(gl::FOG_END, 10.0);
            g.fog_fv(gl::FOG_COLOR, &[0.8, 0.8, 0.8, 1.0]);
            let img = image(30, 24, 3);
            g.raster_pos3f(-0.9, -0.6, -2.0);
            g.draw_pixels(30, 24, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            g.raster_pos3f(0.0, -0.5, -8.0);
            g.draw_pixels(30, 24, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            g.color3f(1.0, 0.0, 0.0);
            g.raster_pos3f(-3.0, 2.0, -9.0);
            g.bitmap(16, 16, 0.0, 0.0, 0.0, 0.0, Some(&[0xF0; 64]));
        }
    };
    judge("draw_pixels_fog", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glPixelZoom: enlarging, shrinking and mirrored (negative) zoom of DrawPixels, GL's
/// pixel-centre rule. Control: zoom 1. (Fractional zooms other than 0.5 are left out:
/// llvmpipe's textured quad picks source pixels off GL's rule there, measured: positive
/// fractional y zoom samples half a pixel high, x ties at pixel centres fall either way.)
#[test]
fn pixel_zoom_draw_pixels() {
    let s = |zoom: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            let img = image(12, 9, 4);
            for (x, y, zx, zy) in [
                (2, 2, 2.0, 2.0),
                (40, 3, 3.0, 2.0),
                (90, 30, -2.0, 1.0),
                (40, 70, 2.0, -3.0),
                (60, 40, 0.5, 0.5),
                (94, 70, -1.0, -1.0),
            ] {
                if zoom {
                    g.pixel_zoom(zx, zy);
                }
                g.window_pos2i(x, y);
                g.draw_pixels(12, 9, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            }
        }
    };
    judge("pixel_zoom", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glCopyPixels of COLOR: overlapping source and destination, zoom, and the fragment
/// operations (blend). Control: no copies.
#[test]
fn copy_pixels_color() {
    let s = |copy: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            let img = image(30, 20, 5);
            g.window_pos2i(4, 4);
            g.draw_pixels(30, 20, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            if !copy {
                return;
            }
            // Overlapping: 10 pixels right, 6 up, over its own source.
            g.window_pos2i(14, 10);
            g.copy_pixels(4, 4, 30, 20, gl::COLOR);
            g.pixel_zoom(1.5, -1.0);
            g.window_pos2i(50, 70);
            g.copy_pixels(4, 4, 20, 16, gl::COLOR);
            g.pixel_zoom(1.0, 1.0);
            g.enable(gl::BLEND);
            g.blend_func(gl::ONE, gl::ONE);
            g.window_pos2i(60, 5);
            g.copy_pixels(4, 4, 30, 20, gl::COLOR);
        }
    };
    judge("copy_pixels", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glBitmap: raster colour latched at glRasterPos, origin and move, NULL to move only,
/// UNPACK_LSB_FIRST, alignment, row length and skips, in a display list. Control: MSB
/// first and no skips.
#[test]
fn bitmap_unpack_and_raster_advance() {
    let s = |store: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            let bits: Vec<u8> = (0..256u32).map(|i| ((i * 73) ^ (i >> 1)) as u8).collect();
            g.color3f(1.0, 0.8, 0.2);
            g.window_pos2i(4, 60);
            // The colour after glRasterPos does not change the raster colour.
            g.color3f(0.0, 0.0, 1.0);
            for _ in 0..4 {
                g.bitmap(13, 9, 1.0, 2.0, 15.0, -3.0, Some(&bits));
            }
            g.bitmap(0, 0, 0.0, 0.0, 0.0, -20.0, None);
            g.raster_pos3f(4.0, 30.0, 0.0);
            if store {
                g.pixel_store_i(gl::UNPACK_LSB_FIRST, 1);
                g.pixel_store_i(gl::UNPACK_ALIGNMENT, 2);
                g.pixel_store_i(gl::UNPACK_ROW_LENGTH, 21);
                g.pixel_store_i(gl::UNPACK_SKIP_ROWS, 2);
                g.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 5);
            }
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.bitmap(17, 11, 0.0, 0.0, 20.0, 2.0, Some(&bits));
            g.end_list();
            g.pixel_store_i(gl::UNPACK_LSB_FIRST, 0);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 4);
            g.pixel_store_i(gl::UNPACK_ROW_LENGTH, 0);
            g.pixel_store_i(gl::UNPACK_SKIP_ROWS, 0);
            g.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 0);
            g.call_list(l);
            g.call_list(l);
            g.call_list(l);
            g.bitmap(17, 11, 0.0, 0.0, 20.0, 2.0, Some(&bits));
        }
    };
    judge("bitmap_unpack", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glBitmap fragments at the raster z through the depth test and blending. Control:
/// depth test off.
#[test]
fn bitmap_fragment_ops() {
    let s = |test: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.enable(gl::DEPTH_TEST);
            g.color3f(0.3, 0.7, 0.9);
            quad_at(g, 10.0, 10.0, 86.0, 62.0, 0.0);
            if !test {
                g.disable(gl::DEPTH_TEST);
            }
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            let bits = [0xAAu8, 0x55, 0xFF, 0x0F].repeat(32);
            g.color4f(1.0, 0.2, 0.2, 0.6);
            g.raster_pos3f(2.0, 2.0, 0.5);
            g.bitmap(32, 32, 0.0, 0.0, 0.0, 0.0, Some(&bits));
            g.raster_pos3f(50.0, 30.0, -0.5);
            g.bitmap(32, 32, 0.0, 0.0, 0.0, 0.0, Some(&bits));
        }
    };
    judge("bitmap_fragment_ops", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glPixelTransfer scale/bias on DrawPixels and CopyPixels; scale/bias and glPixelMap colour
/// maps on TexImage. Control: the identity transfer. (Colour maps on DrawPixels are left
/// out: llvmpipe applies them in a shader that truncates the index and leaves blue and
/// alpha unmapped, measured; ffvk applies GL's rule there as Mesa's CPU paths do for
/// TexImage and ReadPixels.)
#[test]
fn pixel_transfer_and_maps() {
    let s = |xfer: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            let img = image(24, 16, 6);
            let scale_bias = |g: &mut dyn Gl, on: bool| {
                let (s, b) = if on { (0.5, 0.25) } else { (1.0, 0.0) };
                g.pixel_transfer_f(gl::RED_SCALE, s);
                g.pixel_transfer_f(gl::GREEN_BIAS, b);
                g.pixel_transfer_f(gl::BLUE_SCALE, if on { -1.0 } else { 1.0 });
                g.pixel_transfer_f(gl::BLUE_BIAS, if on { 1.0 } else { 0.0 });
                g.pixel_transfer_f(gl::ALPHA_SCALE, if on { 2.0 } else { 1.0 });
            };
            scale_bias(g, xfer);
            g.window_pos2i(2, 2);
            g.draw_pixels(24, 16, gl::RGBA, gl::UNSIGNED_BYTE, &img);
            g.window_pos2i(30, 2);
            g.draw_pixels(24, 16, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, &img);
            // Through a texture image, with the colour maps.
            if xfer {
                g.pixel_transfer_f(gl::MAP_COLOR, 1.0);
                g.pixel_map_fv(gl::PIXEL_MAP_R_TO_R, 4, &[0.0, 0.9, 0.3, 1.0]);
                g.pixel_map_usv(gl::PIXEL_MAP_G_TO_G, 3, &[65535, 0, 30000]);
                g.pixel_map_fv(gl::PIXEL_MAP_B_TO_B, 2, &[0.2, 0.7]);
                g.pixel_map_uiv(gl::PIXEL_MAP_A_TO_A, 2, &[u32::MAX, u32::MAX / 3]);
            }
            g.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                16,
                16,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&img[..16 * 16 * 4]),
            );
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.pixel_transfer_f(gl::MAP_COLOR, 0.0);
            scale_bias(g, false);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.begin(gl::QUADS);
            for (s, t, x, y) in
                [(0.0, 0.0, 60.0, 2.0), (1.0, 0.0, 92.0, 2.0), (1.0, 1.0, 92.0, 34.0), (0.0, 1.0, 60.0, 34.0)]
            {
                g.tex_coord2f(s, t);
                g.vertex2f(x, y);
            }
            g.end();
            g.disable(gl::TEXTURE_2D);
            // Through glCopyPixels.
            scale_bias(g, xfer);
            g.window_pos2i(4, 40);
            g.copy_pixels(2, 2, 50, 16, gl::COLOR);
            // The snapshot is read with glReadPixels: through the identity transfer.
            scale_bias(g, false);
        }
    };
    judge("pixel_transfer", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glCopyTexImage2D (into RGBA and LUMINANCE) and glCopyTexSubImage2D take the copy
/// through the pixel transfer, as glCopyPixels does (GL 2.1 §3.8.2): RED_SCALE/BIAS,
/// GREEN_BIAS and MAP_COLOR with R/G/B/A maps; each texture drawn with REPLACE. Control:
/// the identity transfer (the copy as it was before).
#[test]
fn copy_tex_image_through_the_transfer() {
    let s = |xfer: bool| {
        move |g: &mut dyn Gl| {
            background(g);
            g.window_pos2i(2, 2);
            g.draw_pixels(24, 16, gl::RGBA, gl::UNSIGNED_BYTE, &image(24, 16, 3));
            g.window_pos2i(2, 18);
            g.draw_pixels(24, 16, gl::RGBA, gl::UNSIGNED_BYTE, &image(24, 16, 9));
            let tex = g.gen_textures(3);
            let nearest = |g: &mut dyn Gl| {
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            };
            // The sub-image's texture is defined before the transfer is set.
            g.bind_texture(gl::TEXTURE_2D, tex[2]);
            g.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                16,
                16,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&image(16, 16, 1)),
            );
            nearest(g);
            if xfer {
                g.pixel_transfer_f(gl::RED_SCALE, 0.5);
                g.pixel_transfer_f(gl::RED_BIAS, 0.3);
                g.pixel_transfer_f(gl::GREEN_BIAS, -0.2);
                g.pixel_transfer_f(gl::MAP_COLOR, 1.0);
                g.pixel_map_fv(gl::PIXEL_MAP_G_TO_G, 4, &[0.0, 0.9, 0.3, 1.0]);
                g.pixel_map_fv(gl::PIXEL_MAP_B_TO_B, 2, &[0.8, 0.1]);
                g.pixel_map_fv(gl::PIXEL_MAP_A_TO_A, 2, &[1.0, 1.0]);
                g.pixel_map_fv(gl::PIXEL_MAP_R_TO_R, 3, &[0.1, 1.0, 0.5]);
            }
            g.bind_texture(gl::TEXTURE_2D, tex[0]);
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 2, 2, 16, 16, 0);
            nearest(g);
            g.bind_texture(gl::TEXTURE_2D, tex[1]);
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::LUMINANCE, 6, 10, 16, 16, 0);
            nearest(g);
            g.bind_texture(gl::TEXTURE_2D, tex[2]);
            g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 4, 2, 3, 12, 10, 12);
            g.pixel_transfer_f(gl::MAP_COLOR, 0.0);
            for (p, v) in [(gl::RED_SCALE, 1.0), (gl::RED_BIAS, 0.0), (gl::GREEN_BIAS, 0.0)] {
                g.pixel_transfer_f(p, v);
            }
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            for (t, x, y) in [(tex[0], 30.0, 2.0), (tex[1], 62.0, 2.0), (tex[2], 30.0, 36.0)] {
                g.bind_texture(gl::TEXTURE_2D, t);
                g.begin(gl::QUADS);
                for (s, tc) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord2f(s, tc);
                    g.vertex2f(x + 32.0 * s, y + 32.0 * tc);
                }
                g.end();
            }
            g.disable(gl::TEXTURE_2D);
            g.delete_textures(&tex);
        }
    };
    judge("copy_tex_image_transfer", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glReadPixels with scale/bias and maps applied: the bytes equal llvmpipe's.
#[test]
fn read_pixels_through_the_transfer() {
    let scene = |g: &mut dyn Gl| -> Vec<u8> {
        background(g);
        let img = image(16, 8, 7);
        g.window_pos2i(0, 0);
        g.draw_pixels(16, 8, gl::RGBA, gl::UNSIGNED_BYTE, &img);
        g.pixel_transfer_f(gl::RED_SCALE, 2.0);
        g.pixel_transfer_f(gl::ALPHA_BIAS, -0.5);
        g.pixel_transfer_f(gl::MAP_COLOR, 1.0);
        g.pixel_map_usv(gl::PIXEL_MAP_G_TO_G, 3, &[65535, 0, 30000]);
        let mut out = g.read_pixels(0, 0, 16, 8, gl::RGBA, gl::UNSIGNED_BYTE);
        out.extend(g.read_pixels(0, 0, 16, 8, gl::LUMINANCE, gl::FLOAT));
        out.push(g.get_error() as u8);
        out
    };
    let (mut ctx, log) = validated_context(W, H);
    let ours = scene(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(W, H);
    let theirs = scene(&mut r);
    assert_eq!(ours.len(), theirs.len());
    let rgba = 16 * 8 * 4;
    let bad = ours[..rgba].iter().zip(&theirs[..rgba]).filter(|(a, b)| a.abs_diff(**b) > 1).count();
    assert_eq!(bad, 0, "RGBA bytes differ beyond 1:\n ffvk {:?}\n llvmpipe {:?}", &ours[..32], &theirs[..32]);
    let f =
        |v: &[u8]| -> Vec<f32> { v.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect() };
    let (a, b) = (f(&ours[rgba..ours.len() - 1]), f(&theirs[rgba..theirs.len() - 1]));
    assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 2.0 / 255.0), "LUMINANCE floats: {a:?}\n vs {b:?}");
    assert_eq!(ours.last(), theirs.last());
}

/// One step of a state sequence.
type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, the pixel-path values as floats and integers, every map.
type Seen = (u32, Vec<f32>, Vec<i32>, Vec<Vec<f32>>, Vec<Vec<u32>>, Vec<Vec<u16>>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let mut pnames = vec![
        gl::ZOOM_X,
        gl::ZOOM_Y,
        gl::MAP_COLOR,
        gl::MAP_STENCIL,
        gl::INDEX_SHIFT,
        gl::INDEX_OFFSET,
        gl::RED_SCALE,
        gl::GREEN_SCALE,
        gl::BLUE_SCALE,
        gl::ALPHA_SCALE,
        gl::DEPTH_SCALE,
        gl::RED_BIAS,
        gl::GREEN_BIAS,
        gl::BLUE_BIAS,
        gl::ALPHA_BIAS,
        gl::DEPTH_BIAS,
        gl::MAX_PIXEL_MAP_TABLE,
        gl::UNPACK_LSB_FIRST,
        gl::CURRENT_RASTER_POSITION,
        gl::CURRENT_RASTER_POSITION_VALID,
        gl::CURRENT_RASTER_COLOR,
        gl::CURRENT_RASTER_TEXTURE_COORDS,
        gl::CURRENT_RASTER_DISTANCE,
    ];
    pnames.extend(gl::PIXEL_MAP_I_TO_I_SIZE..=gl::PIXEL_MAP_A_TO_A_SIZE);
    let maps: Vec<u32> = (gl::PIXEL_MAP_I_TO_I..=gl::PIXEL_MAP_A_TO_A).collect();
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        let mf = maps.iter().map(|&m| g.get_pixel_map_fv(m)).collect();
        let mu = maps.iter().map(|&m| g.get_pixel_map_uiv(m)).collect();
        let ms = maps.iter().map(|&m| g.get_pixel_map_usv(m)).collect();
        out.push((e, f, i, mf, mu, ms));
    }
    out
}

#[test]
fn pixel_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.pixel_zoom(2.5, -1.25),
        &|g| g.pixel_transfer_f(gl::RED_SCALE, 0.5),
        &|g| g.pixel_transfer_f(gl::DEPTH_BIAS, -0.25),
        &|g| g.pixel_transfer_f(gl::INDEX_SHIFT, 3.7),
        &|g| g.pixel_transfer_f(gl::INDEX_OFFSET, -2.0),
        &|g| g.pixel_transfer_f(gl::MAP_COLOR, 1.0),
        &|g| g.pixel_transfer_f(gl::MAP_STENCIL, 0.5),
        &|g| g.pixel_transfer_f(gl::ZOOM_X, 2.0),
        &|g| g.pixel_transfer_f(0x1234, 1.0),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_R_TO_R, 3, &[0.5, 1.5, -0.25]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_I_TO_I, 3, &[1.5, 7.0, 300.0]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_S_TO_S, 4, &[1.4, 2.6, 7.0, 9.5]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_S_TO_S, 3, &[1.0, 2.0, 3.0]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_I_TO_R, 3, &[1.0, 2.0, 3.0]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_I_TO_G, 2, &[0.25, 2.0]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_A_TO_A, 0, &[]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_A_TO_A, 257, &[0.5; 257]),
        &|g| g.pixel_map_fv(0x1234, 2, &[0.5; 2]),
        &|g| g.pixel_map_fv(0x1234, 0, &[]),
        &|g| g.pixel_map_uiv(gl::PIXEL_MAP_B_TO_B, 2, &[u32::MAX, 1 << 31]),
        &|g| g.pixel_map_uiv(gl::PIXEL_MAP_I_TO_A, 2, &[u32::MAX, 7]),
        &|g| g.pixel_map_usv(gl::PIXEL_MAP_G_TO_G, 2, &[65535, 1000]),
        &|g| g.pixel_map_usv(gl::PIXEL_MAP_I_TO_I, 2, &[65535, 1000]),
        &|g| g.pixel_map_fv(gl::PIXEL_MAP_I_TO_B, 256, &[0.75; 256]),
        &|g| g.pixel_store_i(gl::UNPACK_LSB_FIRST, 1),
        &|g| {
            g.color4f(0.25, 0.5, 0.75, 1.0);
            g.multi_tex_coord4f(gl::TEXTURE0, 0.5, 0.25, 0.0, 1.0);
            g.window_pos2i(5, 7);
        },
        &|g| g.bitmap(0, 0, 0.0, 0.0, 3.5, -2.25, None),
        &|g| g.bitmap(-1, 2, 0.0, 0.0, 3.5, -2.25, None),
        &|g| g.bitmap(8, 1, 2.0, 0.0, 1.0, 1.0, Some(&[0xFF])),
        &|g| {
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.ortho(0.0, 96.0, 0.0, 72.0, -1.0, 1.0);
            g.matrix_mode(gl::MODELVIEW);
            g.color3f(1.0, 0.0, 0.5);
            g.raster_pos3f(10.0, 20.0, 0.5);
        },
        &|g| g.raster_pos4f(40.0, 20.0, 0.25, 2.0),
        &|g| g.window_pos3f(7.5, 9.25, 0.75),
        &|g| {
            g.depth_range(0.25, 0.5);
            g.window_pos3f(3.0, 4.0, 2.0);
            g.depth_range(0.0, 1.0);
        },
        &|g| g.raster_pos3f(10.0, 20.0, 0.5),
        // Outside the view volume: invalid; the other raster values stay.
        &|g| g.raster_pos3f(-10.0, 20.0, 0.5),
        &|g| g.bitmap(0, 0, 0.0, 0.0, 3.0, 3.0, None),
        &|g| g.copy_pixels(0, 0, 4, 4, gl::COLOR),
        &|g| g.raster_pos3f(10.0, 20.0, 0.5),
        &|g| g.copy_pixels(0, 0, -1, 4, gl::COLOR),
        &|g| g.copy_pixels(0, 0, 4, 4, 0x1234),
        &|g| g.copy_pixels(0, 0, 4, 4, gl::DEPTH),
        &|g| g.copy_pixels(0, 0, 4, 4, gl::RGBA),
        &|g| g.draw_pixels(0, 0, gl::RED, gl::UNSIGNED_BYTE_3_3_2, &[]),
        &|g| g.draw_pixels(1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE_3_3_2, &[0; 4]),
        &|g| g.draw_pixels(1, 1, gl::DEPTH_COMPONENT, gl::BITMAP, &[0; 4]),
        // (A valid depth image is left out here: with this zoom and transfer state llvmpipe
        // records OUT_OF_MEMORY for it; draw_pixels_depth_component draws one.)
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.pixel_zoom(3.0, 3.0);
            g.pixel_transfer_f(gl::GREEN_BIAS, 0.125);
            g.pixel_map_fv(gl::PIXEL_MAP_G_TO_G, 2, &[0.5, 0.25]);
            g.pixel_map_fv(gl::PIXEL_MAP_G_TO_G, 3, &[0.5, 0.25, 1.0]);
            g.pixel_transfer_f(0x1234, 1.0);
            g.end_list();
        },
        &|g| g.call_list(1),
        // (A NULL glBitmap compiled into a list is left out: Mesa records OUT_OF_MEMORY for
        // it at compile time; ffvk compiles the move.)
        &|g| {
            g.new_list(2, gl::COMPILE);
            g.bitmap(0, 0, 0.0, 0.0, 1.0, 2.0, Some(&[]));
            g.end_list();
        },
        &|g| {
            g.new_list(3, gl::COMPILE);
            g.bitmap(8, 1, 0.0, 0.0, 1.0, 2.0, Some(&[0x81]));
            g.end_list();
        },
        &|g| g.call_list(2),
        &|g| g.call_list(3),
        &|g| g.push_attrib(gl::PIXEL_MODE_BIT),
        &|g| {
            g.pixel_zoom(1.0, 1.0);
            g.pixel_transfer_f(gl::MAP_COLOR, 0.0);
            g.pixel_transfer_f(gl::BLUE_BIAS, 0.5);
            g.pixel_map_fv(gl::PIXEL_MAP_B_TO_B, 1, &[0.5]);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::CURRENT_BIT),
        &|g| g.window_pos2i(40, 41),
        &|g| g.pop_attrib(),
        &|g| {
            g.begin(gl::TRIANGLES);
            g.pixel_zoom(2.0, 2.0);
            g.end();
        },
    ];
    let (mut ctx, log) = validated_context(W, H);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let mut r = ref_gl(W, H);
    let theirs = observe(&mut r, steps);
    let errors = |v: &[Seen]| v.iter().map(|s| s.0).collect::<Vec<_>>();
    println!("errors per step: ffvk {:?}\n llvmpipe {:?}", errors(&ours), errors(&theirs));
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let close = a.1.len() == b.1.len() && a.1.iter().zip(&b.1).all(|(x, y)| (x - y).abs() <= 1e-5);
        assert!(
            a.0 == b.0 && close && a.2 == b.2 && a.3 == b.3 && a.4 == b.4 && a.5 == b.5,
            "step {i}: ffvk (error, floats, ints, maps f/ui/us)\n {a:?}\n  llvmpipe\n {b:?}"
        );
    }
}

/// glCopyPixels inside a framebuffer object (piglit's `-fbo` framebuffer: a colour texture),
/// of pixels just drawn by glClear and a quad: the copy sees that rendering. The FBO's texture
/// is then drawn onto the window. Control: no copy.
#[test]
fn copy_pixels_in_a_framebuffer_object() {
    let s = |copy: bool| {
        move |g: &mut dyn Gl| {
            let tex = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, tex);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGBA as i32,
                W as i32,
                H as i32,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                None,
            );
            let fb = g.gen_framebuffers(1)[0];
            g.bind_framebuffer(gl::FRAMEBUFFER, fb);
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
            g.viewport(0, 0, W as i32, H as i32);
            g.clear_color(1.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.color3f(0.0, 1.0, 0.0);
            g.begin(gl::QUADS);
            for (x, y) in [(-1.0, -1.0), (-0.5, -1.0), (-0.5, 0.0), (-1.0, 0.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            if copy {
                g.window_pos2i(40, 30);
                g.copy_pixels(0, 0, 30, 30, gl::COLOR);
            }
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.begin(gl::QUADS);
            for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                g.tex_coord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0);
                g.vertex2f(x, y);
            }
            g.end();
        }
    };
    judge("copy_pixels_fbo", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}
