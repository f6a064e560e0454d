//! Display lists that carry texture set-up, viewport and pixel calls replay like real GL.

use ffvk::{gl, Gl};
use ffvk_tests::*;

fn scene(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.1, 0.2, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    let tex = g.gen_textures(1)[0];
    let list = g.gen_lists(1);
    let px: Vec<u8> = (0..16u32).flat_map(|i| [(i * 16) as u8, 255 - (i * 16) as u8, 128, 255]).collect();
    g.new_list(list, gl::COMPILE);
    g.viewport(8, 8, 48, 48);
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
    g.begin(gl::QUADS);
    g.color3f(1.0, 1.0, 0.5);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s, t);
        g.vertex2f(s * 2.0 - 1.0, t * 2.0 - 1.0);
    }
    g.end();
    g.disable(gl::TEXTURE_2D);
    g.window_pos2i(2, 2);
    g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[255; 16]);
    g.end_list();
    // Nothing drew while compiling; the viewport is still the full window.
    assert_eq!(g.get_integer_v(gl::VIEWPORT), vec![0, 0, 64, 64]);
    g.call_list(list);
    g.viewport(0, 0, 64, 64);
    g.delete_lists(list, 1);
}

#[test]
fn lists_record_texture_viewport_and_pixel_calls() {
    judge("lists_texture_state", 64, 64, Tolerance::DEFAULT, &scene);
}
