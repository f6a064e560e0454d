//! The general (uber) shader variant draws what the specialised variant draws (issue 20:
//! "no stall when a new state combination first appears"): the same scene through ffvk
//! forced onto the general variant (`UberMode::Force`) and with specialised pipelines only
//! (`UberMode::Off`), over lighting, texgen, texture environments and base formats, the
//! alpha test, fog, colour material and normal rescaling, a user clip plane, mirror clamping
//! and the stencil test; and the default hybrid mode, whose
//! worker thread compiles specialised pipelines while the general one draws, validation
//! clean (synchronization validation included) and leak-free at teardown.

use ffvk::{gl, Gl, UberMode};
use ffvk_tests::*;

const W: u32 = 96;
const H: u32 = 72;

fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -2.5);
    g.rotate_f(-30.0, 1.0, 0.0, 0.0);
    let mut px = Vec::new();
    for y in 0..8 {
        for x in 0..8 {
            let on = (x + y) % 2 == 0;
            px.extend_from_slice(&if on { [250, 220, 40, 200] } else { [30, 90, 220, 90] });
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.9, 0.8, 0.7, 1.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[0.2, 0.3, 0.9, 1.0]);
    g.light_fv(gl::LIGHT1, gl::POSITION, &[0.0, 0.0, 2.0, 1.0]);
    g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 40.0);
    g.light_f(gl::LIGHT1, gl::LINEAR_ATTENUATION, 0.3);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.8, 0.8, 0.8, 0.7]);
    g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 20.0);
    g.fog_f(gl::FOG_START, 1.0);
    g.fog_f(gl::FOG_END, 4.0);
    g.fog_f(gl::FOG_DENSITY, 0.4);
    g.fog_fv(gl::FOG_COLOR, &[0.3, 0.3, 0.4, 1.0]);
    g.tex_gen_fv(gl::S, gl::OBJECT_PLANE, &[0.5, 0.0, 0.0, 0.5]);
    g.tex_gen_fv(gl::T, gl::OBJECT_PLANE, &[0.0, 0.5, 0.0, 0.5]);
    g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.0, 0.7, 0.0, 0.1]);
    g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[0.7, 0.0, 0.0, 0.3]);
    g.alpha_func(gl::GREATER, 0.4);
}

/// A tessellated wavy sheet with per-vertex normals, colours and texcoords.
fn sheet(g: &mut dyn Gl) {
    let n = 12u32;
    g.begin(gl::QUADS);
    for j in 0..n {
        for i in 0..n {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let (u, v) = ((i + di) as f32 / n as f32, (j + dj) as f32 / n as f32);
                let (x, y) = (u * 2.0 - 1.0, v * 2.0 - 1.0);
                let z = 0.15 * (3.0 * x).sin() * (2.0 * y).cos();
                g.normal3f(-0.45 * (3.0 * x).cos() * (2.0 * y).cos(), 0.3 * (3.0 * x).sin(), 1.0);
                g.color4f(u, v, 0.6, 0.8);
                g.tex_coord2f(u * 2.0, v * 2.0);
                g.vertex3f(x, y, z);
            }
        }
    }
    g.end();
}

fn gen(g: &mut dyn Gl, mode: u32) {
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, mode as i32);
    g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, mode as i32);
}

fn env(g: &mut dyn Gl, mode: u32) {
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, mode as i32);
}

fn lit(g: &mut dyn Gl, lights: u32) {
    g.enable(gl::LIGHTING);
    for i in 0..lights {
        g.enable(gl::LIGHT0 + i);
    }
}

type Case = (&'static str, fn(&mut dyn Gl));

/// State combinations the general variant covers, each set after `setup`.
const CASES: &[Case] = &[
    ("untextured", |_| {}),
    ("modulate", |g| env(g, gl::MODULATE)),
    ("replace_lit", |g| {
        env(g, gl::REPLACE);
        lit(g, 1);
    }),
    ("decal_two_lights_spot_local", |g| {
        env(g, gl::DECAL);
        lit(g, 2);
        g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
    }),
    ("add_object_linear", |g| {
        env(g, gl::ADD);
        gen(g, gl::OBJECT_LINEAR);
    }),
    ("blend_eye_linear_fog_linear", |g| {
        env(g, gl::BLEND);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.2, 0.9, 0.3, 0.5]);
        gen(g, gl::EYE_LINEAR);
        g.enable(gl::FOG);
        g.fog_i(gl::FOG_MODE, gl::LINEAR as i32);
    }),
    ("sphere_map_lit_fog_exp", |g| {
        env(g, gl::MODULATE);
        gen(g, gl::SPHERE_MAP);
        lit(g, 1);
        g.enable(gl::FOG);
        g.fog_i(gl::FOG_MODE, gl::EXP as i32);
    }),
    ("alpha_test_fog_exp2", |g| {
        env(g, gl::MODULATE);
        g.enable(gl::ALPHA_TEST);
        g.enable(gl::FOG);
        g.fog_i(gl::FOG_MODE, gl::EXP2 as i32);
    }),
    ("color_material_normalize", |g| {
        lit(g, 2);
        g.enable(gl::COLOR_MATERIAL);
        g.color_material(gl::FRONT, gl::DIFFUSE);
        g.enable(gl::NORMALIZE);
    }),
    ("rescale_texture_matrix_luminance", |g| {
        lit(g, 1);
        g.enable(gl::RESCALE_NORMAL);
        g.scale_f(1.2, 1.2, 1.2);
        g.matrix_mode(gl::TEXTURE);
        g.rotate_f(30.0, 0.0, 0.0, 1.0);
        g.matrix_mode(gl::MODELVIEW);
        let px: Vec<u8> = (0..64).map(|i| (i * 4) as u8).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::LUMINANCE as i32, 8, 8, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, Some(&px));
        env(g, gl::MODULATE);
    }),
    ("two_side_separate_specular", |g| {
        lit(g, 1);
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
        g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
        env(g, gl::MODULATE);
        g.enable(gl::ALPHA_TEST);
        g.alpha_func(gl::LEQUAL, 0.5);
    }),
    ("swizzle_rg_modulate", |g| {
        // ARB_texture_rg's expansion and GL_TEXTURE_SWIZZLE: covered (uniform words).
        let px: Vec<u8> = (0..128).map(|i| (i * 7) as u8).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, 0x8227, 8, 8, 0, 0x8227, gl::UNSIGNED_BYTE, Some(&px));
        let swz = [gl::GREEN, gl::ONE, gl::RED, gl::ALPHA].map(|c| c as f32);
        g.tex_parameter_fv(gl::TEXTURE_2D, ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA, &swz);
        env(g, gl::MODULATE);
    }),
    // Structural facts (their own general variant): a user clip plane (gl_ClipDistance);
    // then mirror-clamped coordinates with the stencil test writing (pipeline state and the
    // stencil attachment carried into the general pipeline).
    ("clip_plane_modulate", |g| {
        env(g, gl::MODULATE);
        g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.3, 0.0, 0.1]);
        g.enable(gl::CLIP_PLANE0);
    }),
    ("mirror_clamp_stencil_replace", |g| {
        env(g, gl::REPLACE);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_TO_EDGE_EXT as i32);
        g.matrix_mode(gl::TEXTURE);
        g.translate_f(-0.5, 0.0, 0.0);
        g.scale_f(3.0, 1.0, 1.0);
        g.matrix_mode(gl::MODELVIEW);
        g.clear_stencil(0);
        g.clear(gl::STENCIL_BUFFER_BIT);
        g.enable(gl::STENCIL_TEST);
        g.stencil_func(gl::ALWAYS, 1, 0xff);
        g.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
    }),
];

/// Renders every case in `mode` on one validated context (one frame per case); the
/// images and the counters.
fn render_all(mode: UberMode) -> (Vec<image::RgbaImage>, ffvk::Stats) {
    let (mut ctx, log) = validated_context(W, H);
    ctx.backend_mut().set_uber_mode(mode);
    let mut out = Vec::new();
    for (name, case) in CASES {
        let g: &mut dyn Gl = &mut ctx;
        g.push_attrib(gl::ALL_ATTRIB_BITS);
        setup(g);
        case(g);
        sheet(g);
        g.pop_attrib();
        assert_eq!(g.get_error(), gl::NO_ERROR, "{name}");
        out.push(ffvk::snapshot(g, W, H).unwrap_or_else(|e| panic!("{name}: readback: {e}")));
        g.matrix_mode(gl::TEXTURE);
        g.load_identity();
        g.matrix_mode(gl::MODELVIEW);
    }
    if let Some(e) = ctx.last_backend_error() {
        panic!("ffvk backend error: {e}");
    }
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    (out, stats)
}

#[test]
fn general_variant_draws_what_the_specialised_one_draws() {
    let (general, gs) = render_all(UberMode::Force);
    let (special, ss) = render_all(UberMode::Off);
    assert!(gs.uber_binds >= CASES.len() as u64, "forced: every case drew with the general variant ({gs:?})");
    assert_eq!(ss.uber_binds, 0, "off: none did");
    let mut report = String::new();
    for (i, (name, _)) in CASES.iter().enumerate() {
        let (c, diff) = compare(&general[i], &special[i], &Tolerance::DEFAULT);
        report += &format!("{name}: max {} bad {:.4}% mean {:.4}\n", c.max_diff, c.bad_fraction * 100.0, c.mean);
        if !within(&c, &Tolerance::DEFAULT) || c.max_diff > 2 {
            let dir = out_dir("uber");
            general[i].save(dir.join(format!("{name}_general.png"))).ok();
            special[i].save(dir.join(format!("{name}_specialised.png"))).ok();
            diff.save(dir.join(format!("{name}_diff.png"))).ok();
            panic!("{name}: the general variant differs from the specialised one: {c:?}\n{report}");
        }
        // A negative control: the cases differ from each other (the state reached the shader).
        if i > 0 {
            let (c, _) = compare(&special[i], &special[i - 1], &Tolerance::DEFAULT);
            assert!(!within(&c, &Tolerance::DEFAULT), "{name} draws like the case before it");
        }
    }
    eprintln!("{report}");
}

/// The default mode: the first draw of a structure compiles its pipeline here and queues
/// the general one; later new combinations draw with the general variant while the worker
/// compiles theirs, which are swapped in; the last frame equals the specialised frame.
#[test]
fn hybrid_mode_swaps_in_pipelines_compiled_on_the_worker() {
    let (mut ctx, log) = validated_context(W, H);
    ctx.backend_mut().set_uber_mode(UberMode::Hybrid);
    let frame = |g: &mut dyn Gl, case: fn(&mut dyn Gl)| {
        g.push_attrib(gl::ALL_ATTRIB_BITS);
        setup(g);
        case(g);
        sheet(g);
        g.pop_attrib();
        g.finish();
    };
    // Two frames of one combination: the general pipeline of its structure gets built.
    frame(&mut ctx, CASES[1].1);
    ctx.backend_mut().wait_for_pipelines();
    for (_, case) in &CASES[2..8] {
        frame(&mut ctx, *case);
    }
    let s = ctx.backend().stats();
    assert!(s.uber_binds > 0, "new combinations drew with the general variant: {s:?}");
    ctx.backend_mut().wait_for_pipelines();
    frame(&mut ctx, CASES[7].1);
    let s2 = ctx.backend().stats();
    assert!(s2.async_pipelines > 0, "specialised pipelines came from the worker: {s2:?}");
    assert_eq!(s2.uber_binds, s.uber_binds, "after the swap the specialised pipeline draws");
    let img = ffvk::snapshot(&mut ctx, W, H).expect("readback");
    teardown(ctx, &log);
    let (special, _) = render_all(UberMode::Off);
    let (c, _) = compare(&img, &special[7], &Tolerance::DEFAULT);
    assert_eq!(c.max_diff, 0, "the swapped-in pipeline is the specialised one: {c:?}");
    // Shutting down with jobs still queued joins the worker and leaks nothing.
    let (mut ctx, log) = validated_context(W, H);
    frame(&mut ctx, CASES[1].1);
    ctx.backend_mut().wait_for_pipelines();
    for (_, case) in &CASES[2..] {
        frame(&mut ctx, *case);
    }
    teardown(ctx, &log);
}
