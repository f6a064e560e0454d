//! Display lists that carry texture set-up, viewport and pixel calls replay like real GL.

use ffvk::{gl, Gl};
use ffvk_tests::*;

/// The list's DrawPixels image: a 24×24 gradient (576 px, 14 % of the frame; the 2×2
/// image it replaces was 0.1 %, inside the bar even when missing).
fn pixel_block() -> Vec<u8> {
    (0..24 * 24u32).flat_map(|i| [((i % 24) * 10) as u8, ((i / 24) * 10) as u8, 200, 255]).collect()
}

/// The scene; `with_pixels: false` (the control) leaves the listed DrawPixels out.
fn scene(g: &mut dyn Gl, with_pixels: bool) {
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
    g.window_pos2i(36, 4);
    if with_pixels {
        g.draw_pixels(24, 24, gl::RGBA, gl::UNSIGNED_BYTE, &pixel_block());
    }
    g.end_list();
    // Nothing drew while compiling; the viewport is still the full window.
    assert_eq!(g.get_integer_v(gl::VIEWPORT), vec![0, 0, 64, 64]);
    g.call_list(list);
    g.viewport(0, 0, 64, 64);
    g.delete_lists(list, 1);
}

#[test]
fn lists_record_texture_viewport_and_pixel_calls() {
    let (ours, _) = judge("lists_texture_state", 64, 64, Tolerance::DEFAULT, &|g| scene(g, true), &|g| scene(g, false));
    // The listed DrawPixels landed at the listed window position, unscaled by the viewport.
    assert_color("DrawPixels texel (0, 0)", probe(&ours, 36, 4), [0, 0, 200, 255], 0);
    assert_color("DrawPixels texel (23, 23)", probe(&ours, 59, 27), [230, 230, 200, 255], 0);
}
