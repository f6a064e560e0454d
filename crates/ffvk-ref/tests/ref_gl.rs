//! RefGl against real Mesa: setup, clears, GLU, errors, mipmaps, arrays.

mod common;

use ffvk_gl::{consts as c, Gl};
use ffvk_ref::RefGl;

fn new(w: u32, h: u32) -> RefGl {
    common::setup();
    RefGl::new(w, h).unwrap_or_else(|e| panic!("RefGl::new failed: {e}"))
}

#[test]
fn default_renderer_is_llvmpipe() {
    let gl = new(8, 8);
    let r = gl.renderer();
    assert!(r.contains("llvmpipe"), "GL_RENDERER = {r}");
    assert!(gl.version().contains("Compatibility"), "GL_VERSION = {}", gl.version());
}

#[test]
fn clear_reads_back_exactly() {
    let mut gl = new(16, 8);
    // 0.2 * 255 = 51 exactly; 0.6 * 255 = 153.
    gl.clear_color(0.2, 0.6, 1.0, 1.0);
    gl.clear(c::COLOR_BUFFER_BIT);
    let px = gl.read_pixels(0, 0, 16, 8, c::RGBA, c::UNSIGNED_BYTE);
    assert_eq!(px.len(), 16 * 8 * 4);
    assert!(px.chunks(4).all(|p| p == [51, 153, 255, 255]));
    let img = gl.snapshot_rgba();
    assert_eq!(img.dimensions(), (16, 8));
    assert_eq!(img.get_pixel(15, 7).0, [51, 153, 255, 255]);
    assert_eq!(gl.get_error(), c::NO_ERROR);
}

#[test]
fn read_pixels_honours_pack_alignment() {
    let mut gl = new(8, 8);
    gl.clear_color(1.0, 0.0, 0.0, 1.0);
    gl.clear(c::COLOR_BUFFER_BIT);
    // 3 RGB pixels = 9 bytes per row, padded to 12 under the default alignment of 4.
    let px = gl.read_pixels(0, 0, 3, 2, c::RGB, c::UNSIGNED_BYTE);
    assert_eq!(px.len(), 24);
    assert_eq!(&px[..12], &[255, 0, 0, 255, 0, 0, 255, 0, 0, 0, 0, 0]);
    gl.pixel_store_i(c::PACK_ALIGNMENT, 1);
    assert_eq!(gl.read_pixels(0, 0, 3, 2, c::RGB, c::UNSIGNED_BYTE).len(), 18);
}

#[test]
fn glu_perspective_triangle_centre() {
    let mut gl = new(64, 64);
    assert_eq!(gl.get_integer_v(c::VIEWPORT), vec![0, 0, 64, 64]);
    gl.clear_color(0.0, 0.0, 0.0, 1.0);
    gl.clear(c::COLOR_BUFFER_BIT | c::DEPTH_BUFFER_BIT);
    gl.matrix_mode(c::PROJECTION);
    gl.load_identity();
    gl.glu_perspective(60.0, 1.0, 0.1, 100.0);
    assert_eq!(gl.get_float_v(c::PROJECTION_MATRIX).len(), 16);
    gl.matrix_mode(c::MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let mv = gl.get_float_v(c::MODELVIEW_MATRIX);
    assert_eq!(mv.len(), 16);
    assert!((mv[14] + 3.0).abs() < 1e-6, "gluLookAt translation: {mv:?}");
    gl.shade_model(c::SMOOTH);
    gl.begin(c::TRIANGLES);
    gl.color3f(1.0, 0.0, 0.0);
    gl.vertex3f(-1.0, -1.0, 0.0);
    gl.color3f(0.0, 1.0, 0.0);
    gl.vertex3f(1.0, -1.0, 0.0);
    gl.color3f(0.0, 0.0, 1.0);
    gl.vertex3f(0.0, 1.0, 0.0);
    gl.end();
    let img = gl.snapshot_rgba();
    let p = img.get_pixel(32, 32).0;
    // Centre of the viewport: inside the triangle, a mix of all three colours.
    assert!(p[0] > 40 && p[1] > 40 && p[2] > 40 && p[3] == 255, "centre = {p:?}");
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0, 255], "corner stays clear");
    assert_eq!(gl.get_error(), c::NO_ERROR);
}

#[test]
fn invalid_enum_is_reported() {
    let mut gl = new(4, 4);
    assert_eq!(gl.get_error(), c::NO_ERROR);
    gl.enable(0xDEAD);
    assert_eq!(gl.get_error(), c::INVALID_ENUM);
    assert_eq!(gl.get_error(), c::NO_ERROR);
}

#[test]
fn glu_build_2d_mipmaps_rescales_to_power_of_two() {
    let mut gl = new(4, 4);
    let (w, h) = (100, 60);
    let data: Vec<u8> = (0..w * h * 3).map(|i| (i % 251) as u8).collect();
    let tex = gl.gen_textures(1);
    gl.bind_texture(c::TEXTURE_2D, tex[0]);
    // 100*3 = 300 bytes per row is not 4-aligned: GLU must honour UNPACK_ALIGNMENT.
    gl.pixel_store_i(c::UNPACK_ALIGNMENT, 1);
    let r = gl.glu_build_2d_mipmaps(c::TEXTURE_2D, c::RGB as i32, w, h, c::RGB, c::UNSIGNED_BYTE, &data);
    assert_eq!(r, 0);
    let (w0, h0, level0) = gl.get_tex_image(c::TEXTURE_2D, 0);
    assert_eq!((w0, h0), (128, 64));
    assert_eq!(level0.len(), 128 * 64 * 4);
    let (w7, h7, _) = gl.get_tex_image(c::TEXTURE_2D, 7);
    assert_eq!((w7, h7), (1, 1), "full chain down to 1x1");
    assert_eq!(gl.get_error(), c::NO_ERROR);
    gl.delete_textures(&tex);
}

#[test]
fn two_contexts_in_one_thread() {
    let mut a = new(8, 8);
    a.clear_color(1.0, 0.0, 0.0, 1.0);
    a.clear(c::COLOR_BUFFER_BIT);
    {
        let mut b = new(4, 4);
        b.clear_color(0.0, 1.0, 0.0, 1.0);
        b.clear(c::COLOR_BUFFER_BIT);
        // `a` must make itself current again before reading.
        assert_eq!(a.snapshot_rgba().get_pixel(0, 0).0, [255, 0, 0, 255]);
        assert_eq!(b.snapshot_rgba().get_pixel(0, 0).0, [0, 255, 0, 255]);
    }
    drop(a);
    // And sequentially, after every context (and the display) has gone.
    let mut c2 = new(4, 4);
    c2.clear_color(0.0, 0.0, 1.0, 1.0);
    c2.clear(c::COLOR_BUFFER_BIT);
    assert_eq!(c2.snapshot_rgba().get_pixel(3, 3).0, [0, 0, 255, 255]);
}

#[test]
fn client_arrays_outlive_the_pointer_call() {
    let mut gl = new(16, 16);
    gl.clear(c::COLOR_BUFFER_BIT);
    {
        // The slice dies here; the draw below must still see its contents.
        let quad = vec![-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
        gl.vertex_pointer(2, 0, &quad);
    }
    gl.enable_client_state(c::VERTEX_ARRAY);
    gl.color3f(1.0, 1.0, 0.0);
    gl.draw_arrays(c::QUADS, 0, 4);
    assert_eq!(gl.snapshot_rgba().get_pixel(8, 8).0, [255, 255, 0, 255]);
    // Reading past the copy is refused instead of reading past it.
    gl.clear(c::COLOR_BUFFER_BIT);
    gl.draw_elements_u16(c::TRIANGLES, &[0, 1, 9]);
    gl.draw_arrays(c::TRIANGLES, -1, 3);
    assert_eq!(gl.snapshot_rgba().get_pixel(8, 8).0, [0, 0, 0, 0]);
    gl.draw_elements_u32(c::TRIANGLES, &[0, 1, 2, 0, 2, 3]);
    assert_eq!(gl.snapshot_rgba().get_pixel(8, 8).0, [255, 255, 0, 255]);
    // An invalid size is GL's INVALID_VALUE, and GL keeps the previous (live) array.
    gl.vertex_pointer(7, 0, &[0.0; 3]);
    assert_eq!(gl.get_error(), c::INVALID_VALUE);
    gl.draw_arrays(c::QUADS, 0, 4);
    assert_eq!(gl.get_error(), c::NO_ERROR);
}
