//! Display lists drawn from geometry compiled once into buffers the list owns
//! (`ffvk-gl/src/lists_compiled.rs`, `ffvk-render/src/listgeom.rs`): every scene calls its
//! lists several times so the later calls draw from the resident geometry, and is judged
//! against real GL (llvmpipe) with a negative control. What GL requires of list execution
//! is kept: attributes the list does not set come from the current state of each call,
//! nesting, state changes between a list's primitives, lighting, texgen and the texture
//! matrix of the call; the cases the compiled path leaves to the re-assembling one
//! (inside glBegin/glEnd, polygon mode LINE, values that change on every call) still draw
//! right. The counter test checks that a second call uploads no vertex data and that
//! deleting the list frees its buffers.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 64;

fn start(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
}

/// A list of one 12×12 quad strip at the origin with no attribute of its own.
fn bare_strip(g: &mut dyn Gl) -> u32 {
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.begin(gl::QUAD_STRIP);
    for (x, y) in [(0.0, 0.0), (0.0, 12.0), (6.0, 0.0), (6.0, 12.0), (12.0, 0.0), (12.0, 12.0)] {
        g.vertex2f(x, y);
    }
    g.end();
    g.end_list();
    l
}

/// One list called at 16 places, with the current colour, normal and texcoord changed
/// between the calls (four combinations, so later calls reuse the compiled variants),
/// twice over.
fn attributes_per_call(g: &mut dyn Gl, vary: bool) {
    start(g);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let px = [[250u8, 250, 250, 255], [90, 250, 90, 255], [250, 90, 250, 255], [120, 120, 250, 255]].concat();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.enable(gl::COLOR_MATERIAL);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 1.0, 0.0]);
    let l = bare_strip(g);
    let colours = [[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.3, 0.3, 1.0], [1.0, 1.0, 0.2]];
    let normals = [[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.8, 0.6], [0.8, 0.6, 0.0]];
    let texcoords = [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]];
    for _pass in 0..2 {
        for i in 0..16usize {
            let k = if vary { i % 4 } else { 0 };
            let [r, gr, b] = colours[k];
            g.color3f(r, gr, b);
            let [nx, ny, nz] = normals[k];
            g.normal3f(nx, ny, nz);
            let [s, tt] = texcoords[k];
            g.tex_coord2f(s, tt);
            g.push_matrix();
            g.translate_f(2.0 + 15.0 * (i % 4) as f32, 2.0 + 15.0 * (i / 4) as f32, 0.0);
            g.call_list(l);
            g.pop_matrix();
        }
    }
    g.disable(gl::LIGHTING);
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn calls_with_other_current_attributes_draw_with_them() {
    judge("dlb_attributes_per_call", W, H, Tolerance::DEFAULT, &|g| attributes_per_call(g, true), &|g| {
        attributes_per_call(g, false)
    });
}

/// An outer list that sets a colour, calls a colourless inner list, changes the colour and
/// the matrix inside the list and calls it again; a second primitive of the outer list
/// follows a state change (blend on) between its primitives. Called three times.
fn nested(g: &mut dyn Gl, second_colour: [f32; 3]) {
    start(g);
    let inner = bare_strip(g);
    let outer = g.gen_lists(1);
    g.new_list(outer, gl::COMPILE);
    g.color3f(1.0, 0.3, 0.1);
    g.call_list(inner);
    g.translate_f(14.0, 0.0, 0.0);
    g.color3f(second_colour[0], second_colour[1], second_colour[2]);
    g.call_list(inner);
    g.enable(gl::BLEND);
    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    g.begin(gl::TRIANGLES);
    g.color4f(1.0, 1.0, 1.0, 0.5);
    g.vertex2f(-14.0, 14.0);
    g.vertex2f(14.0, 14.0);
    g.vertex2f(0.0, 19.0);
    g.end();
    g.disable(gl::BLEND);
    g.end_list();
    for i in 0..3 {
        g.push_matrix();
        g.translate_f(4.0 + 20.0 * (i % 2) as f32, 4.0 + 20.0 * i as f32, 0.0);
        g.call_list(outer);
        g.pop_matrix();
    }
}

#[test]
fn nested_lists_and_state_between_primitives_match_real_gl() {
    judge("dlb_nested", W, H, Tolerance::DEFAULT, &|g| nested(g, [0.1, 0.4, 1.0]), &|g| nested(g, [1.0, 0.3, 0.1]));
}

/// A lit, sphere-mapped and object-linear texgen'd strip with normals of its own, called
/// under different modelview and texture matrices: lighting, texgen and the texture matrix
/// apply at call time to object-space vertices.
fn texgen_lighting(g: &mut dyn Gl, rotate: bool) {
    start(g);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let mut px = Vec::new();
    for y in 0..8u8 {
        for x in 0..8u8 {
            px.extend_from_slice(&[x * 32, y * 32, 255 - x * 16, 255]);
        }
    }
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
    g.tex_gen_fv(gl::S, gl::OBJECT_PLANE, &[1.0 / 24.0, 0.0, 0.0, 0.0]);
    g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
    g.tex_gen_fv(gl::T, gl::OBJECT_PLANE, &[0.0, 1.0 / 24.0, 0.0, 0.0]);
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.2, 1.0, 0.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.9, 0.9, 0.9, 1.0]);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.begin(gl::TRIANGLE_STRIP);
    for i in 0..5 {
        let x = 6.0 * i as f32;
        g.normal3f(0.2 * (i as f32 - 2.0), 0.0, 1.0);
        g.vertex2f(x, 0.0);
        g.vertex2f(x, 24.0);
    }
    g.end();
    g.end_list();
    for i in 0..4 {
        g.matrix_mode(gl::TEXTURE);
        g.load_identity();
        g.translate_f(0.125 * i as f32, 0.0, 0.0);
        g.matrix_mode(gl::MODELVIEW);
        g.push_matrix();
        g.translate_f(6.0 + 28.0 * (i % 2) as f32, 6.0 + 30.0 * (i / 2) as f32, 0.0);
        if rotate && i % 2 == 1 {
            // The rotated normals light it differently.
            g.translate_f(12.0, 12.0, 0.0);
            g.rotate_f(60.0, 0.0, 1.0, 0.0);
            g.translate_f(-12.0, -12.0, 0.0);
        }
        g.scale_f(0.9, 0.9, 1.0);
        g.call_list(l);
        g.pop_matrix();
    }
    g.matrix_mode(gl::TEXTURE);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.disable(gl::LIGHTING);
    g.disable(gl::TEXTURE_GEN_S);
    g.disable(gl::TEXTURE_GEN_T);
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn lighting_texgen_and_texture_matrix_apply_at_call_time() {
    judge("dlb_texgen_lighting", W, H, Tolerance::DEFAULT, &|g| texgen_lighting(g, true), &|g| {
        texgen_lighting(g, false)
    });
}

/// The cases left to the re-assembling path, between compiled calls of the same lists: a
/// list of bare vertices called inside the caller's glBegin/glEnd, polygon mode LINE, a
/// line strip with the stipple toggled, and a colour changed on every one of 40 calls.
fn fallbacks(g: &mut dyn Gl, line_mode: bool) {
    start(g);
    let strip = bare_strip(g);
    let verts = g.gen_lists(1);
    g.new_list(verts, gl::COMPILE);
    g.vertex2f(0.0, 0.0);
    g.vertex2f(10.0, 0.0);
    g.vertex2f(5.0, 9.0);
    g.end_list();
    let line = g.gen_lists(1);
    g.new_list(line, gl::COMPILE);
    g.begin(gl::LINE_STRIP);
    g.vertex2f(0.0, 0.0);
    g.vertex2f(30.0, 4.0);
    g.vertex2f(60.0, 0.0);
    g.end();
    g.end_list();
    g.color3f(1.0, 1.0, 0.0);
    g.call_list(strip);
    g.translate_f(14.0, 0.0, 0.0);
    g.begin(gl::TRIANGLES);
    g.call_list(verts);
    g.end();
    if line_mode {
        g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
    }
    g.translate_f(14.0, 0.0, 0.0);
    g.call_list(strip);
    g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    g.translate_f(14.0, 0.0, 0.0);
    g.call_list(strip);
    g.load_identity();
    g.translate_f(2.0, 20.0, 0.0);
    g.call_list(line);
    g.enable(gl::LINE_STIPPLE);
    g.line_stipple(2, 0x0f0f);
    g.translate_f(0.0, 6.0, 0.0);
    g.call_list(line);
    g.disable(gl::LINE_STIPPLE);
    g.translate_f(0.0, 6.0, 0.0);
    g.call_list(line);
    for i in 0..40 {
        g.load_identity();
        g.translate_f(2.0 + 1.5 * i as f32, 40.0, 0.0);
        g.color3f(i as f32 / 40.0, 1.0 - i as f32 / 40.0, 0.5);
        g.call_list(strip);
    }
}

#[test]
fn cases_left_to_reassembly_still_match_real_gl() {
    judge("dlb_fallbacks", W, H, Tolerance::DEFAULT, &|g| fallbacks(g, true), &|g| fallbacks(g, false));
}

/// The second frame of the same list calls uploads no vertex data: neither into the frame's
/// vertex ring nor as new list geometry; glDeleteLists frees the list's buffers (and the
/// teardown's leak check sees none left).
#[test]
fn a_second_call_uploads_no_vertices_and_deleting_frees_the_buffers() {
    let (mut ctx, log) = validated_context(W, H);
    let frame = |g: &mut ffvk::Context, l: u32| {
        start(g);
        for i in 0..4 {
            g.push_matrix();
            g.translate_f(4.0 + 14.0 * i as f32, 20.0, 0.0);
            g.color3f(1.0, 0.5, 0.25 * i as f32);
            g.call_list(l);
            g.pop_matrix();
        }
        g.finish();
    };
    let l = bare_strip(&mut ctx);
    frame(&mut ctx, l);
    let first = ctx.backend().stats();
    assert!(first.list_vertex_bytes > 0, "the first frame uploads the list's geometry");
    assert_eq!(ctx.backend().resident_list_geometries(), 4, "one geometry per call-time colour");
    frame(&mut ctx, l);
    let second = ctx.backend().stats();
    assert_eq!(second.list_vertex_bytes, first.list_vertex_bytes, "no list geometry uploaded again");
    assert_eq!(second.frame_vertex_bytes, first.frame_vertex_bytes, "no vertices through the frame ring");
    assert_eq!(second.list_draws, first.list_draws + 4, "all four calls drawn from the resident geometry");
    let img = ffvk::read_rgba(&mut ctx, W, H);
    let px = |x: u32, y: u32| -> [u8; 4] {
        let i = ((y * W + x) * 4) as usize;
        [img[i], img[i + 1], img[i + 2], img[i + 3]]
    };
    assert_color("first call", px(8, 24), [255, 128, 0, 255], 2);
    assert_color("last call", px(8 + 42, 24), [255, 128, 191, 255], 2);
    ctx.delete_lists(l, 1);
    start(&mut ctx);
    ctx.finish();
    assert_eq!(ctx.backend().resident_list_geometries(), 0, "glDeleteLists freed the geometry");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

/// Two contexts with a list of the same name each: deleting it in one frees only that
/// context's geometry; the other keeps drawing its own list from its resident buffer, and
/// both tear down without leaks.
#[test]
fn deleting_a_list_in_one_context_leaves_the_other_drawing() {
    let (mut a, log_a) = validated_context(W, H);
    let (mut b, log_b) = validated_context(W, H);
    let draw = |g: &mut ffvk::Context, l: u32, c: [f32; 3]| {
        start(g);
        g.color3f(c[0], c[1], c[2]);
        g.translate_f(20.0, 20.0, 0.0);
        g.call_list(l);
        g.load_identity();
        g.finish();
    };
    let la = bare_strip(&mut a);
    let lb = bare_strip(&mut b);
    assert_eq!(la, lb, "both contexts hand out the same first name");
    draw(&mut a, la, [1.0, 0.0, 0.0]);
    draw(&mut b, lb, [0.0, 1.0, 0.0]);
    a.delete_lists(la, 1);
    draw(&mut a, la, [1.0, 0.0, 0.0]);
    let before = b.backend().stats();
    draw(&mut b, lb, [0.0, 1.0, 0.0]);
    let after = b.backend().stats();
    assert_eq!(a.backend().resident_list_geometries(), 0, "the deleted list's geometry is freed");
    assert_eq!(b.backend().resident_list_geometries(), 1, "the other context keeps its own");
    assert_eq!(after.list_draws, before.list_draws + 1);
    assert_eq!(after.list_vertex_bytes, before.list_vertex_bytes, "drawn from the resident buffer");
    let at = ((26 * W + 26) * 4) as usize;
    let img = ffvk::read_rgba(&mut b, W, H);
    assert_color("context b's list", [img[at], img[at + 1], img[at + 2], img[at + 3]], [0, 255, 0, 255], 2);
    let img = ffvk::read_rgba(&mut a, W, H);
    let clear = [26, 26, 38, 255];
    assert_color("context a draws nothing", [img[at], img[at + 1], img[at + 2], img[at + 3]], clear, 2);
    for g in [&mut a, &mut b] {
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
    teardown(a, &log_a);
    teardown(b, &log_b);
}
