//! glCopyTexSubImage3D into each slice of 3D textures of 8- and 16-bit internal formats
//! against real GL (llvmpipe): every slice gets its own framebuffer contents (drawn with
//! glDrawPixels), then the texture is drawn slice by slice.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const CELL: u32 = 16;
const DEPTH: u32 = 4;
const FORMATS: [GLenum; 4] = [gl::RGBA8, gl::RGB16, gl::RGBA16, gl::LUMINANCE16_ALPHA16];
const W: u32 = CELL * DEPTH;
const H: u32 = CELL * (FORMATS.len() as u32 + 1);

/// Slice `z`'s image: a gradient in x and y, its brightness falling with z.
fn slice(z: u32) -> Vec<f32> {
    let k = 1.0 - 0.2 * z as f32;
    (0..CELL * CELL)
        .flat_map(|i| {
            let (x, y) = ((i % CELL) as f32 / CELL as f32, (i / CELL) as f32 / CELL as f32);
            [k * (0.3 + 0.7 * x), k * 0.4 * y, k * 0.8, 0.5 + 0.1 * z as f32]
        })
        .collect()
}

fn scene(copy_slices: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.2, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        let ids = g.gen_textures(FORMATS.len() as i32);
        for (row, (&format, &id)) in FORMATS.iter().zip(&ids).enumerate() {
            g.bind_texture(gl::TEXTURE_3D, id);
            let (c, d) = (CELL as i32, DEPTH as i32);
            g.tex_image_3d(gl::TEXTURE_3D, 0, format as i32, c, c, d, 0, gl::RGBA, gl::FLOAT, None);
            g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            for z in 0..DEPTH {
                let px: Vec<u8> = slice(z).iter().flat_map(|v| v.to_ne_bytes()).collect();
                g.window_pos2i(0, 0);
                g.draw_pixels(c, c, gl::RGBA, gl::FLOAT, &px);
                // The control copies every image into slice 0.
                let zoff = if copy_slices { z as i32 } else { 0 };
                g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, zoff, 0, 0, c, c);
            }
            g.enable(gl::TEXTURE_3D);
            for z in 0..DEPTH {
                let r = (z as f32 + 0.5) / DEPTH as f32;
                let (x0, y0) = ((z * CELL) as f32, ((row as u32 + 1) * CELL) as f32);
                g.begin(gl::QUADS);
                for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord3f(s, t, r);
                    g.vertex2f(x0 + s * CELL as f32, y0 + t * CELL as f32);
                }
                g.end();
            }
            g.disable(gl::TEXTURE_3D);
        }
    }
}

#[test]
fn copy_tex_sub_image_3d_fills_each_slice_of_every_format() {
    judge("copy_tex_3d_formats", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}
