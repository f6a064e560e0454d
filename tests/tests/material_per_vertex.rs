//! glMaterial between glBegin and glEnd changes the material of the vertices that follow
//! it (GL 2.1 §2.14.2), in immediate mode and in display lists, with two-sided lighting,
//! separate specular colour and COLOR_MATERIAL: each scene rendered by ffvk and real GL
//! (llvmpipe). The controls set the primitive's last material once before glBegin (what
//! ffvk drew before: the material of the whole primitive).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

fn clear(g: &mut dyn Gl) {
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// Two lights (one positional, with specular) and a perspective camera.
fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.enable(gl::LIGHT1);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.4, 0.6, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    g.light_fv(gl::LIGHT1, gl::POSITION, &[-1.0, -0.5, -1.0, 1.0]);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[0.3, 0.5, 0.9, 1.0]);
    g.translate_f(0.0, 0.0, -2.6);
    g.rotate_f(25.0, 1.0, 0.0, 0.0);
}

/// The material of vertex (i, j) of the grid: a colour ramp per property.
fn mat(i: usize, j: usize, pname: GLenum) -> [f32; 4] {
    let (s, t) = (i as f32 / 8.0, j as f32 / 6.0);
    match pname {
        gl::DIFFUSE | gl::AMBIENT_AND_DIFFUSE => [s, 1.0 - t, 0.5 * (s + t), 1.0],
        gl::AMBIENT => [0.4 * t, 0.2, 0.4 * s, 1.0],
        gl::SPECULAR => [1.0 - s, s, t, 1.0],
        _ => [0.3 * s * t, 0.0, 0.2 * (1.0 - s), 1.0],
    }
}

/// A curved 8×6 grid as quad strips of triangle strips (rows), normals of a cylinder;
/// `per_vertex` calls glMaterial with `pnames` (and a shininess ramp) before every vertex
/// on `face`, or once before glBegin with the row's last values.
fn grid(g: &mut dyn Gl, face: GLenum, pnames: &[GLenum], per_vertex: bool, mode: GLenum) {
    for j in 0..6 {
        let last = (8, j + 1);
        if !per_vertex {
            for &p in pnames {
                g.material_fv(face, p, &mat(last.0, last.1, p));
            }
            g.material_f(face, gl::SHININESS, 4.0 + 10.0 * last.0 as f32);
        }
        g.begin(mode);
        for i in 0..=8 {
            for jj in [j, j + 1] {
                if per_vertex {
                    for &p in pnames {
                        g.material_fv(face, p, &mat(i, jj, p));
                    }
                    g.material_f(face, gl::SHININESS, 4.0 + 10.0 * i as f32);
                }
                let a = (i as f32 / 8.0 - 0.5) * 2.2;
                let (x, z) = (a.sin(), a.cos() - 1.0);
                g.normal3f(a.sin(), 0.0, a.cos());
                g.vertex3f(x, jj as f32 / 6.0 * 1.4 - 0.7, z);
            }
        }
        g.end();
    }
}

/// Diffuse, ambient, specular, emission and shininess changed before every vertex.
#[test]
fn material_changes_per_vertex() {
    let scene = |per_vertex: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            setup(g);
            grid(
                g,
                gl::FRONT_AND_BACK,
                &[gl::DIFFUSE, gl::AMBIENT, gl::SPECULAR, gl::EMISSION],
                per_vertex,
                gl::QUAD_STRIP,
            );
        }
    };
    judge("material_changes_per_vertex", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Two-sided lighting: a front-facing and a back-facing strip side by side and a third
/// turned to show its back, each vertex with its own FRONT_AND_BACK diffuse and specular
/// (the back faces lit with the negated normal: wrong facing draws them dark); separate
/// specular colour on the third. Per-vertex changes of the BACK material alone are left
/// out: llvmpipe (Mesa 25) lights back faces with their red channel and the front
/// material's green and blue then (measured), which GL does not allow.
#[test]
fn material_per_vertex_two_sided() {
    let scene = |per_vertex: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            g.viewport(0, 0, W as i32, H as i32);
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
            g.light_fv(gl::LIGHT0, gl::POSITION, &[0.2, 0.3, 1.0, 0.0]);
            g.light_fv(gl::LIGHT0, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
            g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
            let strip = |g: &mut dyn Gl, x0: f32, ccw: bool| {
                let last = |f: GLenum| if f == gl::FRONT { [1.0, 0.0, 0.2, 1.0] } else { [0.1, 0.2, 1.0, 1.0] };
                g.material_fv(gl::FRONT, gl::DIFFUSE, &last(gl::FRONT));
                if !per_vertex {
                    g.material_fv(gl::BACK, gl::DIFFUSE, &last(gl::BACK));
                    g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.5, 0.5, 0.0, 1.0]);
                }
                g.begin(gl::TRIANGLE_STRIP);
                g.normal3f(0.0, 0.0, if ccw { 1.0 } else { -1.0 });
                for k in 0..=6 {
                    let s = k as f32 / 6.0;
                    if per_vertex {
                        g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.1, 0.2 + 0.8 * (1.0 - s), s, 1.0]);
                        g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.5 * s, 0.5 * s, 0.0, 1.0]);
                    }
                    let y = -0.9 + 1.8 * s;
                    let (a, b) = if ccw { (x0, x0 + 0.8) } else { (x0 + 0.8, x0) };
                    g.vertex2f(a, y);
                    g.vertex2f(b, y);
                }
                g.end();
            };
            strip(g, -0.95, true);
            strip(g, -0.05, false);
            g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
            g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 2.0);
            g.push_matrix();
            g.translate_f(0.6, 0.0, 0.0);
            g.rotate_f(120.0, 0.0, 1.0, 0.0);
            g.scale_f(0.5, 0.5, 0.5);
            strip(g, -0.4, true);
            g.pop_matrix();
        }
    };
    judge("material_per_vertex_two_sided", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// COLOR_MATERIAL tracking the diffuse colour (glColor per vertex) while glMaterial
/// changes the ambient and specular per vertex, in flat shading (the provoking vertex's
/// material) and smooth.
#[test]
fn material_per_vertex_with_color_material() {
    let scene = |per_vertex: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            setup(g);
            g.color_material(gl::FRONT_AND_BACK, gl::DIFFUSE);
            g.enable(gl::COLOR_MATERIAL);
            g.color4f(0.9, 0.6, 0.2, 1.0);
            g.shade_model(gl::FLAT);
            g.push_matrix();
            g.translate_f(-0.5, 0.0, 0.0);
            g.scale_f(0.5, 1.0, 1.0);
            grid(g, gl::FRONT_AND_BACK, &[gl::AMBIENT, gl::SPECULAR], per_vertex, gl::QUADS);
            g.pop_matrix();
            g.shade_model(gl::SMOOTH);
            g.translate_f(0.5, 0.0, 0.0);
            g.scale_f(0.5, 1.0, 1.0);
            g.color4f(0.2, 0.7, 0.9, 1.0);
            grid(g, gl::FRONT_AND_BACK, &[gl::AMBIENT, gl::SPECULAR, gl::DIFFUSE], per_vertex, gl::TRIANGLE_STRIP);
        }
    };
    judge("material_per_vertex_with_color_material", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Display lists: a list compiled (COMPILE) with glMaterial inside glBegin/glEnd, flat
/// shaded (piglit's gl-1.0-dlist-materials: each triangle of the strip takes its
/// provoking vertex's material), called twice with different current materials; a list
/// holding only glMaterial called between the caller's glBegin and glEnd; and
/// COMPILE_AND_EXECUTE. The materials after the lists are compared too.
#[test]
fn material_per_vertex_in_lists() {
    let scene = |per_vertex: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            g.viewport(0, 0, W as i32, H as i32);
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
            g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[1.0, 1.0, 1.0, 1.0]);
            g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.0, 0.0, 0.0, 1.0]);
            g.shade_model(gl::FLAT);
            let strip = |g: &mut dyn Gl, y0: f32, y1: f32| {
                g.begin(gl::TRIANGLE_STRIP);
                g.normal3f(0.0, 0.0, 1.0);
                for (k, x) in [-1.0f32, -0.5, 0.0, 0.5, 1.0].iter().enumerate() {
                    let c = [k as f32 / 4.0, 1.0 - k as f32 / 4.0, 0.3, 1.0];
                    if per_vertex {
                        g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &c);
                    }
                    g.vertex2f(*x, y0);
                    if per_vertex {
                        g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &[c[1], c[0], 0.8, 1.0]);
                    }
                    g.vertex2f(*x, y1);
                }
                g.end();
            };
            let list = g.gen_lists(3);
            g.new_list(list, gl::COMPILE);
            strip(g, -1.0, -0.5);
            g.end_list();
            g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &[0.5, 0.5, 0.5, 1.0]);
            g.call_list(list);
            g.material_fv(gl::FRONT_AND_BACK, gl::EMISSION, &[0.0, 0.0, 0.4, 1.0]);
            g.push_matrix();
            g.translate_f(0.0, 0.5, 0.0);
            g.call_list(list);
            g.pop_matrix();
            g.material_fv(gl::FRONT_AND_BACK, gl::EMISSION, &[0.0, 0.0, 0.0, 1.0]);
            // A list of materials only, called between glBegin and glEnd.
            g.new_list(list + 1, gl::COMPILE);
            g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &[1.0, 0.2, 0.1, 1.0]);
            g.end_list();
            g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &[0.1, 0.3, 1.0, 1.0]);
            g.begin(gl::TRIANGLES);
            g.vertex2f(-1.0, 0.1);
            g.vertex2f(0.0, 0.1);
            g.vertex2f(-1.0, 0.4);
            if per_vertex {
                g.call_list(list + 1);
            }
            g.vertex2f(0.0, 0.1);
            g.vertex2f(1.0, 0.1);
            g.vertex2f(1.0, 0.4);
            g.end();
            g.new_list(list + 2, gl::COMPILE_AND_EXECUTE);
            strip(g, 0.5, 1.0);
            g.end_list();
            // The current material after the lists is their last glMaterial: drawn with it.
            g.begin(gl::TRIANGLES);
            g.vertex2f(-0.2, -0.4);
            g.vertex2f(0.2, -0.4);
            g.vertex2f(0.0, 0.0);
            g.end();
            g.delete_lists(list, 3);
        }
    };
    judge("material_per_vertex_in_lists", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// glGetMaterial after glEnd (and after a list) answers the last material, as on real GL.
/// (A glMaterial after a list's last vertex is left out: Mesa drops it from the list.)
#[test]
fn material_per_vertex_leaves_the_last_one() {
    let run = |g: &mut dyn Gl| -> Vec<Vec<f32>> {
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.begin(gl::TRIANGLES);
        g.material_fv(gl::FRONT, gl::DIFFUSE, &[0.1, 0.2, 0.3, 0.4]);
        g.vertex2f(0.0, 0.0);
        g.material_fv(gl::BACK, gl::SPECULAR, &[0.5, 0.6, 0.7, 0.8]);
        g.vertex2f(1.0, 0.0);
        g.end();
        g.end_list();
        let mut out = vec![g.get_material_fv(gl::FRONT, gl::DIFFUSE), g.get_material_fv(gl::BACK, gl::SPECULAR)];
        g.call_list(list);
        out.push(g.get_material_fv(gl::FRONT, gl::DIFFUSE));
        out.push(g.get_material_fv(gl::BACK, gl::SPECULAR));
        g.begin(gl::POINTS);
        g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 17.0);
        g.material_fv(gl::FRONT_AND_BACK, gl::SHININESS, &[200.0]);
        g.end();
        out.push(g.get_material_fv(gl::BACK, gl::SHININESS));
        out.push(vec![g.get_error() as f32]);
        out
    };
    let (mut ctx, log) = validated_context(8, 8);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(8, 8);
    let theirs = run(&mut r);
    assert_eq!(ours, theirs);
}

/// One frame of the bench: 23 lit glBegin/glEnd blocks (quad strips of 46 vertices),
/// each with 92 glMaterialfv between its vertices (diffuse and specular per vertex), as
/// issue #20's program draws a level.
/// `inside` false: the reference frame with the materials set once per block, before
/// glBegin (the GPU-lit path).
fn bench_frame(g: &mut dyn Gl, inside: bool) {
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    for b in 0..23 {
        if !inside {
            g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.5, 0.5, 0.5, 1.0]);
            g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.2, 0.5, 0.2 * b as f32 / 23.0, 1.0]);
        }
        g.begin(gl::QUAD_STRIP);
        for i in 0..23 {
            let s = i as f32 / 22.0;
            for k in 0..2 {
                if !inside {
                    g.normal3f(0.0, 0.3 * k as f32, 1.0);
                    g.vertex3f(-1.0 + 2.0 * s, -1.0 + (b as f32 + k as f32) / 11.5, 0.0);
                    continue;
                }
                g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[s, 0.5, 1.0 - s, 1.0]);
                g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.2, s, 0.2 * b as f32 / 23.0, 1.0]);
                g.normal3f(0.0, 0.3 * k as f32, 1.0);
                g.vertex3f(-1.0 + 2.0 * s, -1.0 + (b as f32 + k as f32) / 11.5, 0.0);
            }
        }
        g.end();
    }
    g.finish();
}

/// Milliseconds per frame of [`bench_frame`] on `g` (warmed up first; best run).
fn bench_ms(g: &mut dyn Gl, inside: bool) -> f64 {
    g.viewport(0, 0, 256, 256);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.enable(gl::DEPTH_TEST);
    for _ in 0..20 {
        bench_frame(g, inside);
    }
    // The best of 10 runs of 30 frames: the machine is shared.
    (0..10)
        .map(|_| {
            let t = std::time::Instant::now();
            for _ in 0..30 {
                bench_frame(g, inside);
            }
            t.elapsed().as_secs_f64() * 1000.0 / 30.0
        })
        .fold(f64::INFINITY, f64::min)
}

/// `cargo test -p ffvk-tests --release --test material_per_vertex -- --ignored --nocapture
/// bench`: ffvk (no validation) and llvmpipe in-process, ms per frame.
#[test]
#[ignore = "benchmark"]
fn material_per_vertex_bench() {
    init_env();
    let mut ctx = ffvk::create(&ffvk::Options::new(256, 256)).expect("ffvk context");
    let ours = bench_ms(&mut ctx, true);
    let ours_outside = bench_ms(&mut ctx, false);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    drop(ctx);
    let mut r = ref_gl(256, 256);
    let theirs = bench_ms(&mut r, true);
    let theirs_outside = bench_ms(&mut r, false);
    println!(
        "material bench (23 blocks x 92 glMaterialfv): ffvk {ours:.3} ms/frame, llvmpipe {theirs:.3}; \
         materials once per block: ffvk {ours_outside:.3}, llvmpipe {theirs_outside:.3}"
    );
}
