//! GL_COLOR_INDEX client images in RGBA mode against real GL (llvmpipe): glDrawPixels and
//! glTexImage2D of indices (bytes, shorts, floats, GL_BITMAP under UNPACK_LSB_FIRST)
//! through the I_TO_RGBA maps, with the RGBA scale, bias and maps and PIXEL_MAP_I_TO_I
//! (MAP_COLOR) not applied in RGBA mode; the texture defined inside a
//! GL_COMPILE_AND_EXECUTE list as piglit's read-pixels-after-display-list does.
//! (llvmpipe's glDrawPixels ignores INDEX_SHIFT/OFFSET, which GL applies: not compared.)

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 48;

/// Eight-entry index maps: a distinct RGBA per index.
fn maps(g: &mut dyn Gl) {
    let r = [0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.5, 0.2];
    let gg = [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.5, 0.8];
    let b = [0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 0.4];
    let a = [1.0; 8];
    g.pixel_map_fv(gl::PIXEL_MAP_I_TO_R, 8, &r);
    g.pixel_map_fv(gl::PIXEL_MAP_I_TO_G, 8, &gg);
    g.pixel_map_fv(gl::PIXEL_MAP_I_TO_B, 8, &b);
    g.pixel_map_fv(gl::PIXEL_MAP_I_TO_A, 8, &a);
}

/// The transfer back at GL's initial values: the harness reads real GL's image with
/// glReadPixels, which applies it.
fn reset(g: &mut dyn Gl) {
    for (p, v) in [
        (gl::RED_SCALE, 1.0),
        (gl::GREEN_BIAS, 0.0),
        (gl::INDEX_SHIFT, 0.0),
        (gl::INDEX_OFFSET, 0.0),
        (gl::MAP_COLOR, 0.0),
    ] {
        g.pixel_transfer_f(p, v);
    }
}

fn setup(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.1, 0.1, 0.3, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    maps(g);
    // Not applied to index images.
    g.pixel_transfer_f(gl::RED_SCALE, 0.25);
    g.pixel_transfer_f(gl::GREEN_BIAS, 0.5);
}

/// An 8×6 index image of `ty` (indices 0..=9, wrapping through the 8-entry maps).
fn index_bytes(ty: u32) -> Vec<u8> {
    let idx: Vec<u32> = (0..48).map(|i| (i * 7 + i / 8) % 10).collect();
    match ty {
        gl::UNSIGNED_BYTE => idx.iter().map(|&i| i as u8).collect(),
        gl::UNSIGNED_SHORT => idx.iter().flat_map(|&i| (i as u16).to_ne_bytes()).collect(),
        _ => idx.iter().flat_map(|&i| (i as f32 + 0.75).to_ne_bytes()).collect(),
    }
}

#[test]
fn draw_pixels_color_index_types() {
    let s = |red: f32| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_R, 8, &[red, 1.0, 0.0, 0.3, 1.0, 1.0, 0.5, 0.2]);
            for (i, ty) in [gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::FLOAT].into_iter().enumerate() {
                g.pixel_zoom(2.0, 2.0);
                g.window_pos2i(2 + 20 * i as i32, 2);
                g.draw_pixels(8, 6, gl::COLOR_INDEX, ty, &index_bytes(ty));
            }
            reset(g);
        }
    };
    judge("pixel_index_types", W, H, Tolerance::DEFAULT, &s(0.9), &s(0.0));
}

#[test]
fn draw_pixels_color_index_map_color() {
    let s = |green: f32| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_I, 4, &[3.0, 2.0, 1.0, 5.0]);
            g.pixel_map_fv(gl::PIXEL_MAP_R_TO_R, 2, &[1.0, 0.0]);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_G, 8, &[green, 0.0, 1.0, 0.0, 1.0, 0.0, 0.5, 0.8]);
            g.pixel_transfer_f(gl::MAP_COLOR, 1.0);
            g.pixel_zoom(4.0, 4.0);
            g.window_pos2i(4, 4);
            g.draw_pixels(8, 6, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &index_bytes(gl::UNSIGNED_BYTE));
            reset(g);
        }
    };
    judge("pixel_index_map_color", W, H, Tolerance::DEFAULT, &s(0.7), &s(0.0));
}

/// GL_BITMAP indices (0 or 1), LSB first or not.
#[test]
fn draw_pixels_color_index_bitmap() {
    let s = |lsb: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.pixel_store_i(gl::UNPACK_LSB_FIRST, i32::from(lsb));
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            let bits: Vec<u8> = (0..4 * 20).map(|i| (i * 37 + 11) as u8).collect();
            g.window_pos2i(4, 4);
            g.draw_pixels(32, 20, gl::COLOR_INDEX, gl::BITMAP, &bits);
            reset(g);
        }
    };
    judge("pixel_index_bitmap", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Index textures (a 1×1 GL_BITMAP one defined in a GL_COMPILE_AND_EXECUTE list, then a
/// 8×6 UNSIGNED_BYTE one), drawn with REPLACE. Control: other I_TO_R values.
#[test]
fn tex_image_color_index() {
    let s = |red: f32| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_R, 2, &[0.0, red]);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_G, 2, &[0.0, 0.0]);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_B, 2, &[1.0, 0.0]);
            g.pixel_map_fv(gl::PIXEL_MAP_I_TO_A, 2, &[1.0, 1.0]);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            let t = [1u32, 2];
            g.bind_texture(gl::TEXTURE_2D, t[0]);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE_AND_EXECUTE);
            g.enable(gl::TEXTURE_2D);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 1, 1, 0, gl::COLOR_INDEX, gl::BITMAP, Some(&[0x80]));
            g.begin(gl::QUADS);
            for (s, t, x, y) in
                [(0.0, 0.0, 2.0, 2.0), (1.0, 0.0, 30.0, 2.0), (1.0, 1.0, 30.0, 30.0), (0.0, 1.0, 2.0, 30.0)]
            {
                g.tex_coord2f(s, t);
                g.vertex2f(x, y);
            }
            g.end();
            g.end_list();
            maps(g);
            g.bind_texture(gl::TEXTURE_2D, t[1]);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.pixel_transfer_f(gl::INDEX_OFFSET, red * 4.0);
            g.tex_image_2d(
                gl::TEXTURE_2D,
                0,
                gl::RGB as i32,
                8,
                6,
                0,
                gl::COLOR_INDEX,
                gl::UNSIGNED_BYTE,
                Some(&index_bytes(gl::UNSIGNED_BYTE)),
            );
            g.begin(gl::QUADS);
            for (s, t, x, y) in
                [(0.0, 0.0, 34.0, 2.0), (1.0, 0.0, 62.0, 2.0), (1.0, 1.0, 62.0, 44.0), (0.0, 1.0, 34.0, 44.0)]
            {
                g.tex_coord2f(s, t);
                g.vertex2f(x, y);
            }
            g.end();
            reset(g);
        }
    };
    judge("pixel_index_teximage", W, H, Tolerance::DEFAULT, &s(1.0), &s(0.5));
}
