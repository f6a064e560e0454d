//! Display-list execution semantics (GL 2.1 §5.4): a list replays only the
//! commands compiled into it, so the current colour, normal and texture coordinates at
//! call time apply to every vertex whose attribute the list did not set, and after the
//! list the current values are the last ones it set. Each scene is judged against real GL
//! (llvmpipe) with a negative control that draws what the old behaviour (attributes of
//! compile time) or a wrong attribute would give.

use ffvk::{gl, Gl};
use ffvk_ref::{Driver, RefGl};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 64;

fn start(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
}

/// A window-space quad with no attribute calls of its own.
fn bare_quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex2f(x, y);
    }
    g.end();
}

/// A colourless list compiled while the colour is green, called after glColor(`call`):
/// the 20-line program.
fn colour_at_call(g: &mut dyn Gl, call: [f32; 3]) {
    start(g);
    g.color3f(0.0, 1.0, 0.0);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    bare_quad(g, 8.0, 8.0, 56.0, 56.0);
    g.end_list();
    g.color3f(call[0], call[1], call[2]);
    g.call_list(l);
}

#[test]
fn colourless_list_draws_in_the_call_time_colour() {
    judge("dl_colour_at_call", W, H, Tolerance::DEFAULT, &|g| colour_at_call(g, [1.0, 0.0, 0.0]), &|g| {
        colour_at_call(g, [0.0, 1.0, 0.0])
    });
}

/// Lit quad from a list without a normal, compiled with normal (1, 0, 0), called with
/// `call` as the current normal (light along +z).
fn normal_at_call(g: &mut dyn Gl, call: [f32; 3]) {
    start(g);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 1.0, 0.0]);
    g.normal3f(1.0, 0.0, 0.0);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    bare_quad(g, 8.0, 8.0, 56.0, 56.0);
    g.end_list();
    g.normal3f(call[0], call[1], call[2]);
    g.call_list(l);
    g.disable(gl::LIGHTING);
}

#[test]
fn list_without_normal_uses_the_call_time_normal() {
    judge("dl_normal_at_call", W, H, Tolerance::DEFAULT, &|g| normal_at_call(g, [0.0, 0.0, 1.0]), &|g| {
        normal_at_call(g, [1.0, 0.0, 0.0])
    });
}

/// Textured quad from a list without texture coordinates: a 2×2 texture (nearest) whose
/// texel is picked by the current texcoord at call time (compiled with (0.25, 0.25)).
fn texcoord_at_call(g: &mut dyn Gl, call: [f32; 2]) {
    start(g);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let px = [[230u8, 30, 30, 255], [30, 230, 30, 255], [30, 30, 230, 255], [230, 230, 30, 255]].concat();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.tex_coord2f(0.25, 0.25);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    bare_quad(g, 8.0, 8.0, 56.0, 56.0);
    g.end_list();
    g.tex_coord2f(call[0], call[1]);
    g.call_list(l);
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn list_without_texcoords_uses_the_call_time_texcoords() {
    judge("dl_texcoord_at_call", W, H, Tolerance::DEFAULT, &|g| texcoord_at_call(g, [0.75, 0.75]), &|g| {
        texcoord_at_call(g, [0.25, 0.25])
    });
}

/// Inside one glBegin/glEnd of a list, the first vertex has no colour of the list's (it
/// takes the call-time colour), the later ones do; smooth shading shows the difference.
fn per_vertex_colour(g: &mut dyn Gl, call: [f32; 3]) {
    start(g);
    g.color3f(0.0, 1.0, 0.0);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.begin(gl::TRIANGLES);
    g.vertex2f(4.0, 4.0);
    g.color3f(0.0, 0.0, 1.0);
    g.vertex2f(60.0, 4.0);
    g.vertex2f(32.0, 60.0);
    g.end();
    g.end_list();
    g.color3f(call[0], call[1], call[2]);
    g.call_list(l);
}

#[test]
fn vertices_before_the_lists_first_colour_take_the_call_time_colour() {
    judge("dl_per_vertex_colour", W, H, Tolerance::DEFAULT, &|g| per_vertex_colour(g, [1.0, 0.0, 0.0]), &|g| {
        per_vertex_colour(g, [0.0, 1.0, 0.0])
    });
}

/// After the list, the current colour is the last one the list set (inside its glBegin);
/// a quad drawn after the call shows it. `set_after` (the control) sets another colour.
fn state_after_list(g: &mut dyn Gl, set_after: bool) {
    start(g);
    g.color3f(0.0, 1.0, 0.0);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.color3f(1.0, 1.0, 0.0);
    g.begin(gl::QUADS);
    for (i, (x, y)) in [(4.0, 4.0), (28.0, 4.0), (28.0, 60.0), (4.0, 60.0)].into_iter().enumerate() {
        if i == 3 {
            g.color3f(1.0, 0.0, 1.0);
        }
        g.vertex2f(x, y);
    }
    g.end();
    g.end_list();
    // COMPILE did not execute: the colour is still green here.
    g.color3f(0.2, 0.2, 1.0);
    g.call_list(l);
    if set_after {
        g.color3f(0.2, 0.2, 1.0);
    }
    bare_quad(g, 36.0, 4.0, 60.0, 60.0);
}

#[test]
fn current_values_after_a_list_are_the_last_it_set() {
    judge("dl_state_after", W, H, Tolerance::DEFAULT, &|g| state_after_list(g, false), &|g| state_after_list(g, true));
}

/// The current colour, normal and texcoord queried after lists, compared with llvmpipe:
/// COMPILE leaves them as before glNewList, executing a list leaves the last values it set
/// (outside and inside glBegin/glEnd), a list that sets none leaves them alone.
#[test]
fn current_values_after_lists_match_real_gl() {
    fn prog(g: &mut dyn Gl) -> Vec<f32> {
        let mut seen = Vec::new();
        let probe = |g: &mut dyn Gl, seen: &mut Vec<f32>| {
            for p in [gl::CURRENT_COLOR, gl::CURRENT_NORMAL, gl::CURRENT_TEXTURE_COORDS] {
                seen.extend(g.get_float_v(p));
            }
            seen.push(g.get_error() as f32);
        };
        g.color4f(0.1, 0.2, 0.3, 0.4);
        g.normal3f(0.0, 1.0, 0.0);
        g.tex_coord2f(0.5, 0.5);
        let l = g.gen_lists(3);
        g.new_list(l, gl::COMPILE);
        g.color4f(0.9, 0.8, 0.7, 0.6);
        g.begin(gl::TRIANGLES);
        g.normal3f(1.0, 0.0, 0.0);
        g.vertex2f(0.0, 0.0);
        g.tex_coord2f(0.25, 0.75);
        g.vertex2f(1.0, 0.0);
        g.color4f(0.3, 0.3, 0.3, 1.0);
        g.vertex2f(0.0, 1.0);
        g.end();
        g.end_list();
        probe(g, &mut seen);
        g.new_list(l + 1, gl::COMPILE);
        g.begin(gl::POINTS);
        g.vertex2f(0.0, 0.0);
        g.end();
        g.end_list();
        g.new_list(l + 2, gl::COMPILE);
        g.normal3f(0.0, 0.0, -1.0);
        g.call_list(l + 1);
        g.end_list();
        g.call_list(l);
        probe(g, &mut seen);
        g.color4f(0.5, 0.5, 0.5, 0.5);
        g.call_list(l + 1);
        probe(g, &mut seen);
        g.call_list(l + 2);
        probe(g, &mut seen);
        // A colour outside glBegin, then one inside for a single point (the fuzzer's case).
        g.new_list(l, gl::COMPILE);
        g.color4f(0.0, 0.0, 0.0, 0.0);
        g.begin(gl::POINTS);
        g.color4f(0.0, 0.0, 0.0, 0.2);
        g.tex_coord2f(0.1, 0.2);
        g.normal3f(0.3, 0.4, 1.0);
        g.vertex2f(0.0, 0.0);
        g.end();
        g.end_list();
        g.call_list(l);
        probe(g, &mut seen);
        seen
    }
    init_env();
    let theirs = {
        let mut r = RefGl::new_with_driver(W, H, Driver::Llvmpipe).expect("real GL");
        prog(&mut r)
    };
    let (mut ctx, log) = validated_context(W, H);
    let ours = prog(&mut ctx);
    teardown(ctx, &log);
    let close = ours.len() == theirs.len() && ours.iter().zip(&theirs).all(|(a, b)| (a - b).abs() < 1e-6);
    assert!(close, "ffvk {ours:?}\nllvmpipe {theirs:?}");
}

/// Nested lists: the outer list sets a colour and calls a colourless one; another outer
/// list calls a list that only sets a colour, then draws without one. `inner` (the
/// control: a colour the lists never set) replaces the colour calls.
fn nested(g: &mut dyn Gl, inner: Option<[f32; 3]>) {
    start(g);
    let l = g.gen_lists(4);
    let c = |g: &mut dyn Gl, rgb: [f32; 3]| {
        let [r, gr, b] = inner.unwrap_or(rgb);
        g.color3f(r, gr, b)
    };
    g.new_list(l, gl::COMPILE);
    bare_quad(g, 4.0, 4.0, 28.0, 60.0);
    g.end_list();
    g.new_list(l + 1, gl::COMPILE);
    c(g, [1.0, 0.6, 0.0]);
    g.call_list(l);
    g.end_list();
    g.new_list(l + 2, gl::COMPILE);
    c(g, [0.0, 0.8, 1.0]);
    g.end_list();
    g.new_list(l + 3, gl::COMPILE);
    g.call_list(l + 2);
    bare_quad(g, 36.0, 4.0, 60.0, 60.0);
    g.end_list();
    g.color3f(0.3, 0.3, 0.3);
    g.call_list(l + 1);
    g.color3f(0.3, 0.3, 0.3);
    g.call_list(l + 3);
}

#[test]
fn nested_lists_use_the_colour_current_when_each_vertex_runs() {
    judge("dl_nested", W, H, Tolerance::DEFAULT, &|g| nested(g, None), &|g| nested(g, Some([0.3, 0.3, 0.3])));
}

/// COMPILE_AND_EXECUTE draws once while compiling (in the colour of then) and again at
/// the call in the call-time colour; array draws in a list take disabled arrays' values
/// from the call time and enabled arrays' from the list.
fn execute_and_arrays(g: &mut dyn Gl, call: [f32; 3]) {
    start(g);
    g.color3f(0.0, 1.0, 0.0);
    let l = g.gen_lists(2);
    g.new_list(l, gl::COMPILE_AND_EXECUTE);
    bare_quad(g, 4.0, 4.0, 28.0, 28.0);
    g.end_list();
    g.new_list(l + 1, gl::COMPILE);
    let quad = |x: f32, y: f32| [x, y, x + 24.0, y, x + 24.0, y + 24.0, x, y + 24.0];
    g.vertex_pointer(2, 0, &quad(36.0, 4.0));
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.draw_arrays(gl::QUADS, 0, 4);
    g.vertex_pointer(2, 0, &quad(36.0, 36.0));
    g.color_pointer(3, 0, &[1.0, 0.5, 0.0, 0.0, 0.5, 1.0, 1.0, 0.5, 0.0, 0.0, 0.5, 1.0]);
    g.enable_client_state(gl::COLOR_ARRAY);
    g.draw_arrays(gl::QUADS, 0, 4);
    g.disable_client_state(gl::COLOR_ARRAY);
    g.disable_client_state(gl::VERTEX_ARRAY);
    g.end_list();
    g.color3f(call[0], call[1], call[2]);
    g.translate_f(0.0, 32.0, 0.0);
    g.call_list(l);
    g.load_identity();
    g.call_list(l + 1);
}

#[test]
fn compile_and_execute_and_listed_arrays_use_the_call_time_colour() {
    judge("dl_execute_and_arrays", W, H, Tolerance::DEFAULT, &|g| execute_and_arrays(g, [1.0, 0.0, 0.0]), &|g| {
        execute_and_arrays(g, [0.0, 1.0, 0.0])
    });
}

/// glClear, glMaterial (outside and inside glBegin/glEnd) and glBegin/glEnd in one list,
/// as piglit's display-list tests use them; `diffuse` is the listed material.
fn clear_and_material(g: &mut dyn Gl, diffuse: [f32; 4]) {
    ortho_window(g, W, H);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.clear_color(0.2, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &diffuse);
    g.normal3f(0.0, 0.0, 1.0);
    bare_quad(g, 4.0, 4.0, 28.0, 60.0);
    g.begin(gl::QUADS);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[diffuse[2], diffuse[1], diffuse[0], 1.0]);
    for (x, y) in [(36.0, 4.0), (60.0, 4.0), (60.0, 60.0), (36.0, 60.0)] {
        g.vertex2f(x, y);
    }
    g.end();
    g.disable(gl::LIGHTING);
    g.end_list();
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.call_list(l);
}

#[test]
fn lists_with_clear_material_and_primitives() {
    judge("dl_clear_material", W, H, Tolerance::DEFAULT, &|g| clear_and_material(g, [0.9, 0.5, 0.1, 1.0]), &|g| {
        clear_and_material(g, [0.1, 0.5, 0.9, 1.0])
    });
}

/// Commands GL 2.1 §5.4 (and ARB_framebuffer_object) executes immediately instead of
/// compiling: pixel store, client state and array pointers, object creation and deletion,
/// list management, queries, glReadPixels, glFinish/glFlush, framebuffer bindings. Inside
/// a GL_COMPILE list they take effect at once; calling the list later repeats none of them.
/// Compared value by value with llvmpipe.
#[test]
fn commands_that_are_not_compiled_execute_at_once() {
    fn prog(g: &mut dyn Gl) -> Vec<i64> {
        let mut seen = Vec::new();
        let ints = |g: &mut dyn Gl, seen: &mut Vec<i64>| {
            // Not FRAMEBUFFER_BINDING: RefGl's stand-in for framebuffer 0 is an object of its own.
            for p in [gl::UNPACK_ALIGNMENT, gl::PACK_ALIGNMENT] {
                seen.extend(g.get_integer_v(p).iter().map(|&v| i64::from(v)));
            }
            for cap in [gl::VERTEX_ARRAY, gl::COLOR_ARRAY, gl::DEPTH_TEST] {
                seen.push(i64::from(g.is_enabled(cap)));
            }
            seen.push(i64::from(g.get_error()));
        };
        let fb = g.gen_framebuffers(1)[0];
        let l = g.gen_lists(2);
        g.new_list(l, gl::COMPILE);
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 2);
        g.vertex_pointer(2, 0, &[0.0; 8]);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        g.disable_client_state(gl::COLOR_ARRAY);
        let tex = g.gen_textures(2);
        seen.push(tex.len() as i64);
        g.delete_textures(&tex[1..]);
        seen.push(i64::from(g.is_texture(tex[1])));
        let more = g.gen_lists(1);
        seen.push(i64::from(more != 0));
        seen.push(i64::from(g.is_list(more)));
        g.delete_lists(more, 1);
        seen.push(i64::from(g.is_list(more)));
        seen.push(i64::from(g.is_list(l)));
        seen.push(g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE).len() as i64);
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.finish();
        g.flush();
        // A compiled one, for contrast: not executed in COMPILE mode.
        g.enable(gl::DEPTH_TEST);
        ints(g, &mut seen);
        g.end_list();
        ints(g, &mut seen);
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 8);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 8);
        g.disable_client_state(gl::VERTEX_ARRAY);
        g.call_list(l);
        ints(g, &mut seen);
        seen
    }
    init_env();
    let theirs = {
        let mut r = RefGl::new_with_driver(W, H, Driver::Llvmpipe).expect("real GL");
        prog(&mut r)
    };
    let (mut ctx, log) = validated_context(W, H);
    let ours = prog(&mut ctx);
    teardown(ctx, &log);
    assert_eq!(ours, theirs, "ffvk (left) and llvmpipe (right)");
}
