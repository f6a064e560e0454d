//! The shader-stall measurement (issue 20, "no stall when a new state combination first
//! appears"): a steady frame, then one *new* fixed-function state combination per frame —
//! lighting (off, one light, two lights, a local-viewer spot light) × texgen (off, object
//! linear, sphere map, eye linear) × texture environment (modulate, replace, decal, add),
//! with fog, the alpha test and blending mixed in — then the same 64 again, all seen before.
//!
//! The first pass's frame times show the stalls, the second pass those of pipelines swapped
//! in late (ffvk's compile thread), the third pass is the steady reference.
//! Written against [`Gl`] so that ffvk, llvmpipe and zink run exactly the same calls.

use ffvk::{gl, Gl};

use crate::scenes::{checker, H, W};

/// New combinations per pass.
pub const COMBOS: usize = 64;
/// Quads per frame (a `GRID`×`GRID` tessellated sheet filling the window).
pub const GRID: u32 = 24;

/// Textures and fixed state shared by every combination.
pub fn setup(g: &mut dyn Gl) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let size = 64;
    let v = checker(size, 8);
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        size as i32,
        size as i32,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&v),
    );
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.9, 0.8, 0.7, 1.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[0.5, 0.5, 0.5, 1.0]);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[0.2, 0.3, 0.9, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.8, 0.8, 0.8, 0.7]);
    g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.4, 0.4, 0.4, 1.0]);
    g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 20.0);
    g.fog_i(gl::FOG_MODE, gl::LINEAR as i32);
    g.fog_f(gl::FOG_START, 0.5);
    g.fog_f(gl::FOG_END, 4.0);
    g.fog_fv(gl::FOG_COLOR, &[0.3, 0.3, 0.4, 1.0]);
    g.tex_gen_fv(gl::S, gl::OBJECT_PLANE, &[0.5, 0.0, 0.0, 0.5]);
    g.tex_gen_fv(gl::T, gl::OBJECT_PLANE, &[0.0, 0.5, 0.0, 0.5]);
    g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.0, 0.7, 0.0, 0.1]);
    g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[0.7, 0.0, 0.0, 0.3]);
    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    g.alpha_func(gl::GREATER, 0.1);
    g.enable(gl::DEPTH_TEST);
}

fn set(g: &mut dyn Gl, cap: u32, on: bool) {
    if on {
        g.enable(cap)
    } else {
        g.disable(cap)
    }
}

/// Sets combination `i` (0..`COMBOS`); `None` is the warm-up state (untextured, unlit).
/// Every combination is a distinct shader key; blending adds a second raster state.
pub fn combination(g: &mut dyn Gl, i: Option<usize>) {
    let Some(i) = i else {
        for cap in
            [gl::LIGHTING, gl::TEXTURE_2D, gl::FOG, gl::ALPHA_TEST, gl::BLEND, gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T]
        {
            g.disable(cap);
        }
        return;
    };
    let (light, gen, env) = (i & 3, (i >> 2) & 3, (i >> 4) & 3);
    set(g, gl::LIGHTING, light != 0);
    set(g, gl::LIGHT0, light != 0);
    set(g, gl::LIGHT1, light >= 2);
    // Light 1: directional for two lights, a positional spot light seen by a local viewer last.
    let spot = light == 3;
    g.light_fv(gl::LIGHT1, gl::POSITION, if spot { &[0.0, 0.0, 2.0, 1.0] } else { &[-0.5, 0.2, 1.0, 0.0] });
    g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, if spot { 40.0 } else { 180.0 });
    g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, spot as i32);
    g.enable(gl::TEXTURE_2D);
    let mode = [None, Some(gl::OBJECT_LINEAR), Some(gl::SPHERE_MAP), Some(gl::EYE_LINEAR)][gen];
    set(g, gl::TEXTURE_GEN_S, mode.is_some());
    set(g, gl::TEXTURE_GEN_T, mode.is_some());
    if let Some(m) = mode {
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, m as i32);
        g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, m as i32);
    }
    let env = [gl::MODULATE, gl::REPLACE, gl::DECAL, gl::ADD][env];
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
    set(g, gl::FOG, i % 3 == 1);
    set(g, gl::ALPHA_TEST, i % 5 == 2);
    set(g, gl::BLEND, i % 7 == 3);
}

/// One frame: a tessellated sheet in perspective with normals, texcoords and colours.
pub fn frame(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -2.5);
    g.rotate_f(-30.0, 1.0, 0.0, 0.0);
    let n = GRID as f32;
    g.begin(gl::QUADS);
    for j in 0..GRID {
        for i in 0..GRID {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let (u, v) = ((i + di) as f32 / n, (j + dj) as f32 / n);
                let (x, y) = (u * 2.0 - 1.0, v * 2.0 - 1.0);
                let z = 0.15 * (3.0 * x).sin() * (2.0 * y).cos();
                g.normal3f(-0.45 * (3.0 * x).cos() * (2.0 * y).cos(), 0.3 * (3.0 * x).sin() * (2.0 * y).sin(), 1.0);
                g.color4f(u, v, 0.6, 0.8);
                g.tex_coord2f(u * 2.0, v * 2.0);
                g.vertex3f(x, y, z);
            }
        }
    }
    g.end();
}

/// Per-frame milliseconds of one run — wall, processor time of all threads, and processor
/// time of all threads but ffvk's compile thread (the drawing path: what a frame waits for
/// when spare cores run the compile thread) — for `warmup` frames of the warm-up state, then
/// three passes over the `COMBOS` combinations. Each frame ends with `finish(g)`.
pub fn run(g: &mut dyn Gl, warmup: u32, mut finish: impl FnMut(&mut dyn Gl)) -> [StallTimes; 3] {
    setup(g);
    let mut timed = |g: &mut dyn Gl, c: Option<usize>| {
        let (t, all, path) = (std::time::Instant::now(), cpu_ns(None), cpu_ns(Some(COMPILE_THREAD)));
        combination(g, c);
        frame(g);
        finish(g);
        let ms = |a: u64, b: u64| a.saturating_sub(b) as f64 / 1e6;
        [t.elapsed().as_secs_f64() * 1e3, ms(cpu_ns(None), all), ms(cpu_ns(Some(COMPILE_THREAD)), path)]
    };
    let mut out: [StallTimes; 3] = Default::default();
    for pass in 0..4 {
        let n = if pass == 0 { warmup as usize } else { COMBOS };
        for i in 0..n {
            let v = timed(g, (pass > 0).then_some(i));
            for (t, x) in out.iter_mut().zip(v) {
                [&mut t.warm, &mut t.first, &mut t.second, &mut t.third][pass].push(x);
            }
        }
    }
    out
}

/// The name of ffvk's pipeline compile thread (crates/ffvk-render/src/worker.rs).
pub const COMPILE_THREAD: &str = "ffvk-pipelines";

/// Processor time so far of every thread of this process (the drivers' queue, JIT and
/// rasterizer threads included) but the one named `except`, in nanoseconds: the machine
/// is shared, so wall time alone is noisy. Threads that ended are not counted.
pub fn cpu_ns(except: Option<&str>) -> u64 {
    let Ok(dir) = std::fs::read_dir("/proc/self/task") else { return 0 };
    dir.flatten()
        .filter(|e| match except {
            Some(x) => std::fs::read_to_string(e.path().join("comm")).is_ok_and(|c| c.trim() != x),
            None => true,
        })
        .filter_map(|e| std::fs::read_to_string(e.path().join("schedstat")).ok())
        .filter_map(|s| s.split_whitespace().next().and_then(|v| v.parse::<u64>().ok()))
        .sum()
}

/// Frame times (ms) of a stall run.
#[derive(Clone, Debug, Default)]
pub struct StallTimes {
    /// Warm-up frames (the first includes context warm-up and the first compile).
    pub warm: Vec<f64>,
    /// One new combination per frame.
    pub first: Vec<f64>,
    /// The same combinations again (pipelines compiled in the background swapped in).
    pub second: Vec<f64>,
    /// And a third time (steady).
    pub third: Vec<f64>,
}

impl StallTimes {
    /// (median of the third pass, max of the first two passes, median of the first pass).
    pub fn summary(&self) -> (f64, f64, f64) {
        let steady = crate::median(&self.third);
        let max = self.first.iter().chain(&self.second).copied().fold(f64::NAN, f64::max);
        (steady, max, crate::median(&self.first))
    }
}
