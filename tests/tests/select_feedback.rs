//! Selection and feedback (GL 2.1 §5.2–5.3) against real GL (llvmpipe): hit records of
//! picking, overflow, feedback tokens of every primitive and buffer type (lit colours,
//! texture coordinates, clipping, culling, polygon mode, glPassThrough, pixel tokens),
//! the queries, the errors and display lists.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 48;

/// Runs `scene` on ffvk (under validation) and on llvmpipe; both results and the error
/// each left.
fn on_both<T>(scene: &dyn Fn(&mut dyn Gl) -> T) -> ((T, GLenum), (T, GLenum)) {
    let (mut ctx, log) = validated_context(W, H);
    let a = scene(&mut ctx);
    let ea = ctx.get_error();
    teardown(ctx, &log);
    let mut r = ref_gl(W, H);
    let b = scene(&mut r);
    let eb = r.get_error();
    ((a, ea), (b, eb))
}

/// One parsed feedback token: its kind and values (vertex values, or the pass-through).
type Token = (u32, Vec<Vec<f32>>);

/// Splits a feedback buffer of `ty` into tokens.
fn parse(buf: &[f32], ty: GLenum) -> Vec<Token> {
    let k = match ty {
        gl::_2D => 2,
        gl::_3D => 3,
        gl::_3D_COLOR => 7,
        gl::_3D_COLOR_TEXTURE => 11,
        _ => 12,
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < buf.len() {
        let t = buf[i] as u32;
        i += 1;
        let n = match t {
            gl::POINT_TOKEN | gl::BITMAP_TOKEN | gl::DRAW_PIXEL_TOKEN | gl::COPY_PIXEL_TOKEN => 1,
            gl::LINE_TOKEN | gl::LINE_RESET_TOKEN => 2,
            gl::POLYGON_TOKEN => {
                i += 1;
                buf.get(i - 1).map_or(0, |&n| n as usize)
            }
            gl::PASS_THROUGH_TOKEN => {
                out.push((t, vec![vec![buf.get(i).copied().unwrap_or(f32::NAN)]]));
                i += 1;
                continue;
            }
            _ => {
                out.push((t, vec![buf[i..].to_vec()]));
                break;
            }
        };
        let mut vs = Vec::new();
        for _ in 0..n {
            vs.push(buf[i.min(buf.len())..(i + k).min(buf.len())].to_vec());
            i += k;
        }
        out.push((t, vs));
    }
    out
}

/// `scene` drawn in FEEDBACK mode with a buffer of `ty`: glRenderMode's count and the values.
fn feedback(g: &mut dyn Gl, ty: GLenum, size: i32, scene: &dyn Fn(&mut dyn Gl)) -> (i32, Vec<f32>) {
    g.feedback_buffer(size, ty);
    g.render_mode(gl::FEEDBACK);
    scene(g);
    let n = g.render_mode(gl::RENDER);
    (n, g.feedback_buffer_data())
}

fn fmt_tokens(t: &[Token]) -> String {
    t.iter().map(|(k, v)| format!("{k:#x} {v:?}\n")).collect()
}

/// Feedback values equal within `tol` (tokens and counts are exact integers, so any
/// difference in structure shows); on failure both are printed as tokens.
fn assert_feedback(what: &str, ty: GLenum, ours: &(i32, Vec<f32>), theirs: &(i32, Vec<f32>), tol: f32) {
    let close = |a: &f32, b: &f32| (a - b).abs() <= tol || (a.is_nan() && b.is_nan());
    if ours.0 == theirs.0 && ours.1.len() == theirs.1.len() && ours.1.iter().zip(&theirs.1).all(|(a, b)| close(a, b)) {
        return;
    }
    // Show the first differing token and its neighbours.
    let (a, b) = (parse(&ours.1, ty), parse(&theirs.1, ty));
    let same = |x: &Token, y: &Token| {
        x.0 == y.0
            && x.1.len() == y.1.len()
            && x.1.iter().zip(&y.1).all(|(p, q)| p.len() == q.len() && p.iter().zip(q).all(|(u, v)| close(u, v)))
    };
    let i = a.iter().zip(&b).position(|(x, y)| !same(x, y)).unwrap_or(a.len().min(b.len()));
    let lo = i.saturating_sub(1);
    panic!(
        "{what}: ffvk returned {} values ({} tokens), llvmpipe {} ({} tokens); token {i} differs\nffvk:\n{}llvmpipe:\n{}",
        ours.0,
        a.len(),
        theirs.0,
        b.len(),
        fmt_tokens(&a[lo.min(a.len())..(i + 3).min(a.len())]),
        fmt_tokens(&b[lo.min(b.len())..(i + 3).min(b.len())])
    );
}

/// A perspective camera onto the unit cube, turned.
fn camera(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -3.0);
    g.rotate_f(25.0, 1.0, 0.0, 0.0);
    g.rotate_f(35.0, 0.0, 1.0, 0.0);
}

/// Every primitive mode once, with per-vertex colours and texture coordinates, some of
/// it outside the view volume.
fn all_primitives(g: &mut dyn Gl) {
    let mut k = 0.0f32;
    let mut v = |g: &mut dyn Gl, x: f32, y: f32, z: f32| {
        k += 1.0;
        g.color4f((k * 0.13) % 1.0, (k * 0.29) % 1.0, (k * 0.41) % 1.0, 1.0 - (k * 0.07) % 1.0);
        g.tex_coord4f(x * 0.5 + 0.5, y * 0.25, z, 1.0 + 0.1 * k);
        g.vertex3f(x, y, z);
    };
    let modes = [
        gl::POINTS,
        gl::LINES,
        gl::LINE_STRIP,
        gl::LINE_LOOP,
        gl::TRIANGLES,
        gl::TRIANGLE_STRIP,
        gl::TRIANGLE_FAN,
        gl::QUADS,
        gl::QUAD_STRIP,
        gl::POLYGON,
    ];
    for (m, mode) in modes.into_iter().enumerate() {
        let o = m as f32 * 0.15 - 0.7;
        g.begin(mode);
        // A convex fan-shaped outline (valid for every mode, polygons included); the last
        // modes reach past the right side of the view volume.
        let reach = if m >= 7 { 2.5 } else { 0.6 };
        for i in 0..8 {
            let a = i as f32 * 0.4 - 0.2;
            let r = if i % 2 == 0 { 0.5 } else { 0.55 };
            v(g, o + r * a.cos() * reach * 0.5, r * a.sin(), o * 0.5 + 0.1 * i as f32);
        }
        g.end();
    }
}

/// A 2×2 texture on unit 0 with a texture matrix and an object-linear R coordinate.
fn textured(g: &mut dyn Gl) {
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 16]));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.matrix_mode(gl::TEXTURE);
    g.translate_f(0.25, -0.5, 0.0);
    g.scale_f(2.0, 1.5, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.tex_gen_i(gl::R, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
    g.tex_gen_fv(gl::R, gl::OBJECT_PLANE, &[0.5, 0.25, 1.0, 0.125]);
    g.enable(gl::TEXTURE_GEN_R);
}

const TYPES: [GLenum; 5] = [gl::_2D, gl::_3D, gl::_3D_COLOR, gl::_3D_COLOR_TEXTURE, gl::_4D_COLOR_TEXTURE];

#[test]
fn feedback_of_every_primitive_and_type_matches_real_gl() {
    for ty in TYPES {
        let (ours, theirs) = on_both(&|g| {
            camera(g);
            textured(g);
            feedback(g, ty, 4096, &all_primitives)
        });
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert!(ours.0 .0 > 100, "the scene feeds back values");
        assert_feedback(&format!("type 0x{ty:X}"), ty, &ours.0, &theirs.0, 2e-3);
    }
}

#[test]
fn feedback_colours_are_lit_as_real_gl_lights_them() {
    let lit = |g: &mut dyn Gl, two_side: bool| {
        camera(g);
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.enable(gl::LIGHT1);
        g.light_fv(gl::LIGHT0, gl::POSITION, &[1.0, 2.0, 3.0, 0.0]);
        g.light_fv(gl::LIGHT0, gl::SPECULAR, &[1.0, 0.8, 0.6, 1.0]);
        g.light_fv(gl::LIGHT1, gl::POSITION, &[-1.0, 0.5, 1.5, 1.0]);
        g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[0.2, 0.5, 1.0, 1.0]);
        g.light_fv(gl::LIGHT1, gl::SPOT_DIRECTION, &[1.0, -0.3, -1.0]);
        g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 60.0);
        g.light_f(gl::LIGHT1, gl::SPOT_EXPONENT, 4.0);
        g.light_f(gl::LIGHT1, gl::LINEAR_ATTENUATION, 0.3);
        g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.9, 0.9, 0.9, 1.0]);
        g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 20.0);
        g.material_fv(gl::BACK, gl::DIFFUSE, &[0.1, 0.9, 0.2, 0.5]);
        g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, two_side as i32);
        g.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
        g.enable(gl::COLOR_MATERIAL);
        g.enable(gl::NORMALIZE);
        feedback(g, gl::_3D_COLOR, 4096, &|g| {
            for (i, n) in [[0.0, 0.0, 1.0], [0.3, 0.8, 0.2], [-0.5, 0.2, 0.9], [0.0, -1.0, 0.3]].iter().enumerate() {
                g.normal3f(n[0] * 2.0, n[1] * 2.0, n[2] * 2.0);
                g.color3f(0.9, 0.3 + 0.1 * i as f32, 0.2);
                g.begin(gl::QUADS);
                let o = i as f32 * 0.3 - 0.5;
                for (x, y) in [(0.0, 0.0), (0.3, 0.0), (0.3, 0.3), (0.0, 0.3)] {
                    g.vertex3f(o + x, y - 0.2, o);
                }
                // The same quad wound the other way (back-facing).
                for (x, y) in [(0.0, 0.0), (0.0, 0.3), (0.3, 0.3), (0.3, 0.0)] {
                    g.vertex3f(o + x, y - 0.6, o);
                }
                g.end();
            }
        })
    };
    for two_side in [false, true] {
        let (ours, theirs) = on_both(&|g| lit(g, two_side));
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert_feedback(&format!("two-sided {two_side}"), gl::_3D_COLOR, &ours.0, &theirs.0, 4e-3);
    }
}

#[test]
fn clipping_culling_and_polygon_modes_match_real_gl() {
    let scene = |g: &mut dyn Gl, pm: GLenum, cull: Option<GLenum>, plane: bool| {
        camera(g);
        if plane {
            g.clip_plane(gl::CLIP_PLANE0 + 1, [1.0, 0.5, 0.0, 0.1]);
            g.enable(gl::CLIP_PLANE0 + 1);
        }
        if let Some(face) = cull {
            g.enable(gl::CULL_FACE);
            g.cull_face(face);
        }
        g.polygon_mode(gl::FRONT_AND_BACK, pm);
        feedback(g, gl::_3D_COLOR_TEXTURE, 8192, &|g| {
            all_primitives(g);
            // A box: faces of both windings.
            for (o, u, v) in [
                ([-1.0, -1.0, 1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]),
                ([1.0, -1.0, -1.0], [-2.0, 0.0, 0.0], [0.0, 2.0, 0.0]),
                ([-1.0, -1.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0]),
                ([1.0, -1.0, 1.0], [0.0, 0.0, -2.0], [0.0, 2.0, 0.0]),
            ] {
                g.begin(gl::QUADS);
                for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.color3f(s, t, 0.5);
                    g.vertex3f(o[0] + s * u[0] + t * v[0], o[1] + s * u[1] + t * v[1], o[2] + s * u[2] + t * v[2]);
                }
                g.end();
            }
        })
    };
    for (pm, cull, plane) in [
        (gl::FILL, None, true),
        (gl::FILL, Some(gl::BACK), false),
        (gl::FILL, Some(gl::FRONT), true),
        (gl::LINE, None, false),
        (gl::LINE, Some(gl::BACK), true),
        (gl::POINT, None, true),
    ] {
        let (ours, theirs) = on_both(&|g| scene(g, pm, cull, plane));
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert_feedback(
            &format!("mode 0x{pm:X} cull {cull:?} plane {plane}"),
            gl::_3D_COLOR_TEXTURE,
            &ours.0,
            &theirs.0,
            2e-3,
        );
    }
}

#[test]
fn pass_through_pixel_tokens_and_overflow_match_real_gl() {
    let scene = |g: &mut dyn Gl, size: i32| {
        camera(g);
        if size == 1000 {
            // The raster position's texture coordinates are generated and transformed.
            // (Its lit colour is not compared: llvmpipe's raster-position lighting gives
            // the ambient term only where its vertex lighting and ffvk's agree.)
            textured(g);
        }
        feedback(g, gl::_4D_COLOR_TEXTURE, size, &|g| {
            g.pass_through(1.5);
            g.color3f(0.25, 0.5, 0.75);
            g.tex_coord2f(0.125, 0.875);
            g.raster_pos3f(0.1, 0.2, 0.3);
            g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
            g.pass_through(-2.0);
            // Outside the view volume: no token.
            g.raster_pos3f(30.0, 0.0, 0.0);
            g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
            g.window_pos2i(3, 4);
            g.draw_pixels(0, 0, gl::RGBA, gl::UNSIGNED_BYTE, &[]);
            g.begin(gl::TRIANGLES);
            g.vertex3f(0.0, 0.0, 0.0);
            g.vertex3f(0.5, 0.0, 0.0);
            g.vertex3f(0.0, 0.5, 0.0);
            g.end();
        })
    };
    for size in [4096, 1000, 20, 0] {
        let (ours, theirs) = on_both(&|g| scene(g, size));
        assert_eq!(ours.1, theirs.1, "size {size}: error");
        assert_feedback(&format!("size {size}"), gl::_4D_COLOR_TEXTURE, &ours.0, &theirs.0, 2e-3);
    }
}

/// A grid of named quads at different depths, picked with a narrow pick matrix and with
/// the whole view.
fn pick(g: &mut dyn Gl, pick: Option<(f64, f64)>, size: i32) -> (i32, Vec<u32>) {
    g.select_buffer(size);
    g.render_mode(gl::SELECT);
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    if let Some((x, y)) = pick {
        // gluPickMatrix(x, y, 6, 6, viewport).
        let (w, h) = (6.0, 6.0);
        g.translate_f(((W as f64 - 2.0 * x) / w) as f32, ((H as f64 - 2.0 * y) / h) as f32, 0.0);
        g.scale_f((W as f64 / w) as f32, (H as f64 / h) as f32, 1.0);
    }
    g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -3.0);
    g.rotate_f(30.0, 1.0, 0.0, 0.0);
    g.rotate_f(20.0, 0.0, 1.0, 0.0);
    g.init_names();
    g.push_name(100);
    for row in 0..4u32 {
        g.push_name(row);
        for col in 0..4u32 {
            g.load_name(col);
            let (x, z) = (col as f32 * 0.6 - 1.2, row as f32 * 0.6 - 1.2);
            g.begin(gl::QUADS);
            for (dx, dz) in [(0.0, 0.0), (0.5, 0.0), (0.5, 0.5), (0.0, 0.5)] {
                g.vertex3f(x + dx, (col + row) as f32 * 0.1, z + dz);
            }
            g.end();
        }
        g.pop_name();
    }
    // A point exactly on a quad's corner and a line: hits of other primitives.
    g.load_name(7);
    g.begin(gl::POINTS);
    g.vertex3f(0.0, 0.0, 0.0);
    g.end();
    g.begin(gl::LINES);
    g.vertex3f(-2.0, 0.5, 0.0);
    g.vertex3f(2.0, 0.5, 0.0);
    g.end();
    let n = g.render_mode(gl::RENDER);
    (n, g.selection_buffer_data())
}

/// Hit records equal, depths within 2^-20 of the [0, 1] range (GL: "scaled to 2^32 − 1"
/// from float window depths).
fn assert_hits(what: &str, ours: &(i32, Vec<u32>), theirs: &(i32, Vec<u32>)) {
    let ok = ours.0 == theirs.0 && ours.1.len() == theirs.1.len() && {
        let mut at = 0;
        let mut same = true;
        while at + 3 <= ours.1.len() {
            let n = ours.1[at] as usize;
            same &= ours.1[at] == theirs.1[at];
            for k in 1..3 {
                let (a, b) = (ours.1.get(at + k).copied(), theirs.1.get(at + k).copied());
                same &= match (a, b) {
                    (Some(a), Some(b)) => a.abs_diff(b) <= 1 << 12,
                    (a, b) => a == b,
                };
            }
            let end = (at + 3 + n).min(ours.1.len());
            same &= ours.1.get(at + 3..end) == theirs.1.get(at + 3..end);
            at += 3 + n;
        }
        same
    };
    assert!(ok, "{what}: ffvk {} hits {:?}\nllvmpipe {} hits {:?}", ours.0, ours.1, theirs.0, theirs.1);
}

#[test]
fn picking_named_quads_gives_real_gl_hit_records() {
    for p in [None, Some((32.0, 24.0)), Some((20.0, 30.0)), Some((50.0, 10.0))] {
        let (ours, theirs) = on_both(&|g| pick(g, p, 512));
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert!(p.is_some() || ours.0 .0 >= 10, "the whole view hits most quads: {:?}", ours.0);
        assert_hits(&format!("pick {p:?}"), &ours.0, &theirs.0);
    }
}

#[test]
fn selection_overflow_returns_minus_one_with_the_buffer_filled() {
    for size in [1, 7, 30] {
        let (ours, theirs) = on_both(&|g| pick(g, None, size));
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert_eq!(ours.0 .0, -1, "size {size} overflows");
        assert_eq!(ours.0 .1.len(), size as usize);
        assert_hits(&format!("size {size}"), &ours.0, &theirs.0);
    }
}

/// Nothing reaches the framebuffer in SELECT or FEEDBACK mode (glClear neither).
#[test]
fn nothing_is_drawn_outside_render_mode() {
    let scene = |g: &mut dyn Gl| {
        g.clear_color(0.2, 0.3, 0.4, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.select_buffer(64);
        g.feedback_buffer(64, gl::_2D);
        for mode in [gl::SELECT, gl::FEEDBACK] {
            g.render_mode(mode);
            g.clear_color(1.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.color3f(0.0, 1.0, 0.0);
            g.rect_f(4.0, 4.0, 40.0, 30.0);
            g.window_pos2i(2, 2);
            g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[255; 16]);
            g.render_mode(gl::RENDER);
        }
        g.color3f(1.0, 1.0, 0.0);
        g.rect_f(44.0, 30.0, 60.0, 44.0);
    };
    let ours = render_ffvk(W, H, &scene);
    let theirs = render_ref(W, H, &scene);
    let (c, _) = compare(&ours, &theirs, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
    assert_color("background", probe(&ours, 10, 10), [51, 77, 102, 255], 2);
    assert_color("drawn after", probe(&ours, 50, 36), [255, 255, 0, 255], 2);
}

#[test]
fn queries_and_errors_match_real_gl() {
    type Step = fn(&mut dyn Gl) -> String;
    let steps: &[(&str, Step)] = &[
        ("initial", |g| {
            format!(
                "{:?}",
                [
                    gl::RENDER_MODE,
                    gl::SELECTION_BUFFER_SIZE,
                    gl::FEEDBACK_BUFFER_SIZE,
                    gl::FEEDBACK_BUFFER_TYPE,
                    gl::NAME_STACK_DEPTH,
                    gl::MAX_NAME_STACK_DEPTH
                ]
                .map(|p| g.get_integer_v(p))
            )
        }),
        ("select without a buffer", |g| {
            format!("{} {:?}", g.render_mode(gl::SELECT), g.get_integer_v(gl::RENDER_MODE))
        }),
        ("feedback without a buffer", |g| {
            format!("{} {:?}", g.render_mode(gl::FEEDBACK), g.get_integer_v(gl::RENDER_MODE))
        }),
        ("bad mode", |g| format!("{} {:?}", g.render_mode(gl::POINTS), g.get_integer_v(gl::RENDER_MODE))),
        ("back to render", |g| format!("{}", g.render_mode(gl::RENDER))),
        ("negative select size", |g| {
            g.select_buffer(-1);
            format!("{:?}", g.get_integer_v(gl::SELECTION_BUFFER_SIZE))
        }),
        ("negative feedback size", |g| {
            g.feedback_buffer(-1, gl::_3D);
            format!("{:?}", g.get_integer_v(gl::FEEDBACK_BUFFER_SIZE))
        }),
        ("bad feedback type", |g| {
            g.feedback_buffer(8, gl::RGBA);
            format!("{:?}", g.get_integer_v(gl::FEEDBACK_BUFFER_TYPE))
        }),
        ("names in render mode", |g| {
            g.push_name(1);
            g.load_name(2);
            g.pop_name();
            g.pop_name();
            g.init_names();
            format!("{:?}", g.get_integer_v(gl::NAME_STACK_DEPTH))
        }),
        ("enter select", |g| {
            g.select_buffer(16);
            format!("{}", g.render_mode(gl::SELECT))
        }),
        ("select buffer in select", |g| {
            g.select_buffer(8);
            format!("{:?}", g.get_integer_v(gl::SELECTION_BUFFER_SIZE))
        }),
        ("load name on empty stack", |g| {
            g.load_name(3);
            format!("{:?}", g.get_integer_v(gl::NAME_STACK_DEPTH))
        }),
        ("pop empty", |g| {
            g.pop_name();
            format!("{:?}", g.get_integer_v(gl::NAME_STACK_DEPTH))
        }),
        ("push past the maximum", |g| {
            for i in 0..70 {
                g.push_name(i)
            }
            format!("{:?}", g.get_integer_v(gl::NAME_STACK_DEPTH))
        }),
        ("names inside begin", |g| {
            g.begin(gl::POINTS);
            g.push_name(1);
            g.pass_through(1.0);
            g.end();
            format!("{:?}", g.get_integer_v(gl::NAME_STACK_DEPTH))
        }),
        ("render mode inside begin", |g| {
            g.begin(gl::POINTS);
            let r = g.render_mode(gl::RENDER);
            g.end();
            format!("{r} {:?}", g.get_integer_v(gl::RENDER_MODE))
        }),
        ("leave select", |g| format!("{} {:?}", g.render_mode(gl::RENDER), g.get_integer_v(gl::NAME_STACK_DEPTH))),
        ("enter feedback", |g| {
            g.feedback_buffer(16, gl::_3D_COLOR);
            format!("{}", g.render_mode(gl::FEEDBACK))
        }),
        ("feedback buffer in feedback", |g| {
            g.feedback_buffer(8, gl::_2D);
            format!("{:?}", g.get_integer_v(gl::FEEDBACK_BUFFER_TYPE))
        }),
        ("select from feedback", |g| {
            g.select_buffer(4);
            format!("{} {:?}", g.render_mode(gl::SELECT), g.get_integer_v(gl::RENDER_MODE))
        }),
        ("leave", |g| format!("{}", g.render_mode(gl::RENDER))),
    ];
    let run = |g: &mut dyn Gl| -> Vec<String> {
        steps.iter().map(|(name, f)| format!("{name}: {} -> 0x{:X}", f(g), g.get_error())).collect()
    };
    let ((ours, _), (theirs, _)) = on_both(&run);
    for (a, b) in ours.iter().zip(&theirs) {
        assert_eq!(a, b, "ffvk vs llvmpipe");
    }
}

/// glInitNames, glLoadName, glPushName, glPopName and glPassThrough are compiled into
/// display lists; glRenderMode, glSelectBuffer and glFeedbackBuffer execute at once.
#[test]
fn display_lists_compile_the_name_calls_only() {
    let scene = |g: &mut dyn Gl| {
        camera(g);
        g.new_list(1, gl::COMPILE);
        g.select_buffer(64);
        g.render_mode(gl::SELECT);
        g.init_names();
        g.push_name(5);
        g.push_name(6);
        g.load_name(9);
        g.begin(gl::TRIANGLES);
        g.vertex3f(0.0, 0.0, 0.0);
        g.vertex3f(0.5, 0.0, 0.0);
        g.vertex3f(0.0, 0.5, 0.0);
        g.end();
        g.pop_name();
        g.end_list();
        let compiled_depth = g.get_integer_v(gl::NAME_STACK_DEPTH);
        let mode = g.get_integer_v(gl::RENDER_MODE);
        g.call_list(1);
        let called_depth = g.get_integer_v(gl::NAME_STACK_DEPTH);
        let hits = g.render_mode(gl::RENDER);
        let sel = g.selection_buffer_data();
        g.new_list(2, gl::COMPILE);
        g.pass_through(4.0);
        g.end_list();
        g.feedback_buffer(32, gl::_2D);
        g.render_mode(gl::FEEDBACK);
        g.call_list(2);
        g.call_list(2);
        let n = g.render_mode(gl::RENDER);
        let fb = g.feedback_buffer_data();
        format!("{compiled_depth:?} {mode:?} {called_depth:?} {hits} {} {:?} {n} {fb:?}", sel.len(), sel.get(3..))
    };
    let ((ours, ea), (theirs, eb)) = on_both(&scene);
    assert_eq!((ea, eb), (gl::NO_ERROR, gl::NO_ERROR));
    assert_eq!(ours, theirs);
}

/// glRasterPos and glDrawPixels in SELECT mode, as real GL records their hits.
#[test]
fn raster_positions_and_pixel_calls_hit_as_in_real_gl() {
    let (ours, theirs) = on_both(&|g| {
        camera(g);
        g.select_buffer(64);
        g.render_mode(gl::SELECT);
        g.init_names();
        g.push_name(1);
        g.raster_pos3f(0.1, 0.2, 0.3);
        g.load_name(2);
        g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
        g.load_name(3);
        g.raster_pos3f(30.0, 0.0, 0.0);
        g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
        g.load_name(4);
        g.window_pos2i(3, 4);
        g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
        let n = g.render_mode(gl::RENDER);
        (n, g.selection_buffer_data())
    });
    assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
    assert_hits("raster positions", &ours.0, &theirs.0);
}

/// Line tokens with GL_LINE_STIPPLE on (the stipple counter restarts per GL line
/// primitive, outlines per polygon), against real GL.
#[test]
fn line_tokens_with_stipple_match_real_gl() {
    let (ours, theirs) = on_both(&|g| {
        ortho_window(g, W, H);
        g.enable(gl::LINE_STIPPLE);
        g.line_stipple(2, 0x0F0F);
        feedback(g, gl::_2D, 1024, &|g| {
            for mode in [gl::LINES, gl::LINE_STRIP, gl::LINE_LOOP, gl::QUADS] {
                g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
                g.begin(mode);
                for (x, y) in
                    [(1.0, 1.0), (20.0, 2.0), (21.0, 20.0), (2.0, 21.0), (5.0, 5.0), (9.0, 5.0), (9.0, 9.0), (5.0, 9.0)]
                {
                    g.vertex2f(x, y);
                }
                g.end();
            }
        })
    });
    assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
    assert_feedback("stippled lines", gl::_2D, &ours.0, &theirs.0, 1e-3);
}

/// Polygon offset (fill, and line in polygon mode LINE) and flat shading in feedback,
/// against real GL.
#[test]
fn offset_and_flat_shading_in_feedback_match_real_gl() {
    for case in 0..3 {
        let (ours, theirs) = on_both(&|g| {
            camera(g);
            match case {
                0 => {
                    g.enable(gl::POLYGON_OFFSET_FILL);
                    g.polygon_offset(2.0, 4.0);
                }
                1 => g.shade_model(gl::FLAT),
                _ => {
                    g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
                    g.enable(gl::POLYGON_OFFSET_LINE);
                    g.polygon_offset(-1.5, 8.0);
                }
            }
            feedback(g, gl::_3D_COLOR, 1024, &|g| {
                g.begin(gl::POLYGON);
                for (i, (x, y)) in [(0.0, 0.0), (0.5, 0.1), (0.6, 0.5), (0.1, 0.6)].into_iter().enumerate() {
                    g.color3f(i as f32 * 0.25, 1.0 - i as f32 * 0.25, 0.5);
                    g.vertex3f(x, y, 0.2 * i as f32);
                }
                g.end();
            })
        });
        assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
        assert_feedback(&format!("case {case}"), gl::_3D_COLOR, &ours.0, &theirs.0, 2e-3);
    }
}

/// Client-array draws (glDrawArrays, glDrawElements) and display-list draws feed back as
/// on real GL. (Each list holds one draw: llvmpipe feeds back nothing for a fan compiled
/// after a quads draw in the same list, which GL does not allow; ffvk feeds both back.)
#[test]
fn array_and_list_draws_feed_back_as_real_gl() {
    let (ours, theirs) = on_both(&|g| {
        camera(g);
        let pos = [0.0, 0.0, 0.0, 0.6, 0.1, 0.1, 0.7, 0.6, 0.2, 0.1, 0.7, 0.3, -0.5, 0.2, 0.0, -0.4, -0.6, 0.4];
        let col = [
            1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0,
            0.0, 1.0, 1.0,
        ];
        g.vertex_pointer(3, 0, &pos);
        g.color_pointer(4, 0, &col);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        g.new_list(1, gl::COMPILE);
        g.draw_arrays(gl::QUADS, 0, 4);
        g.end_list();
        g.new_list(2, gl::COMPILE);
        g.draw_arrays(gl::TRIANGLE_FAN, 0, 6);
        g.end_list();
        let r = feedback(g, gl::_3D_COLOR, 2048, &|g| {
            g.draw_arrays(gl::QUADS, 0, 4);
            g.draw_elements_u16(gl::QUADS, &[3, 2, 1, 0]);
            g.draw_elements_u32(gl::TRIANGLE_STRIP, &[0, 1, 3, 2, 4, 5]);
            g.draw_arrays(gl::TRIANGLE_FAN, 0, 6);
            g.call_list(1);
            g.call_list(2);
        });
        g.disable_client_state(gl::COLOR_ARRAY);
        g.disable_client_state(gl::VERTEX_ARRAY);
        r
    });
    assert_eq!((ours.1, theirs.1), (gl::NO_ERROR, gl::NO_ERROR));
    assert_feedback("arrays and lists", gl::_3D_COLOR, &ours.0, &theirs.0, 2e-3);
}
