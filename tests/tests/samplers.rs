//! Sampler objects (GL 3.3 / ARB_sampler_objects), rendered by ffvk and real GL (llvmpipe)
//! with a negative control each: a sampler bound to a unit replaces the texture's filters,
//! wraps, LOD range and bias and border colour (base/max level stay the texture's, and
//! completeness follows the merged state); unbinding or deleting it restores the texture's
//! own. The state and error sequence (glGet, PushAttrib, display lists) is compared with
//! real GL's.

use ffvk::{gl, Gl};
use ffvk_gl::samplers::{COMPARE_REF_TO_TEXTURE, TEXTURE_COMPARE_FUNC, TEXTURE_COMPARE_MODE};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

/// A 4×4 RGBA checker of four colours, LINEAR/LINEAR, REPEAT (complete without mipmaps).
fn checker(g: &mut dyn Gl) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let cols = [[230u8, 40, 40, 255], [40, 200, 60, 255], [50, 60, 220, 255], [240, 230, 60, 255]];
    let mut px = Vec::new();
    for y in 0..4 {
        for x in 0..4 {
            px.extend_from_slice(&cols[(x + 2 * y) % 4]);
        }
    }
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    t
}

/// A 32×32 texture whose levels are solid colours (all 6 levels; LINEAR, no mipmapping).
fn mip_colours(g: &mut dyn Gl) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let cols = [
        [255u8, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
        [0, 255, 255, 255],
        [255, 0, 255, 255],
    ];
    for (level, c) in cols.iter().enumerate() {
        let s = 32 >> level;
        let px: Vec<u8> = (0..s * s).flat_map(|_| *c).collect();
        g.tex_image_2d(gl::TEXTURE_2D, level as i32, gl::RGBA as i32, s, s, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    t
}

/// A window-space quad with texture coordinates (s0,t0)-(s1,t1) on units 0 and 1.
fn quad(g: &mut dyn Gl, r: [f32; 4], tc: [f32; 4]) {
    let [x0, y0, x1, y1] = r;
    let [s0, t0, s1, t1] = tc;
    g.begin(gl::QUADS);
    for (x, y, s, t) in [(x0, y0, s0, t0), (x1, y0, s1, t0), (x1, y1, s1, t1), (x0, y1, s0, t1)] {
        g.multi_tex_coord4f(gl::TEXTURE0, s, t, 0.0, 1.0);
        g.multi_tex_coord4f(gl::TEXTURE1, s, t, 0.0, 1.0);
        g.vertex2f(x, y);
    }
    g.end();
}

fn setup(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// One texture on two units, each with its own sampler: unit 0 NEAREST + REPEAT over three
/// repeats, unit 1 LINEAR + CLAMP_TO_EDGE, modulated. Control: no samplers (the texture's
/// LINEAR/REPEAT on both units).
#[test]
fn one_texture_two_units_two_samplers() {
    let scene = |samplers: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            let t = checker(g);
            g.active_texture(gl::TEXTURE1);
            g.bind_texture(gl::TEXTURE_2D, t);
            g.enable(gl::TEXTURE_2D);
            g.active_texture(gl::TEXTURE0);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            if samplers {
                let s = g.gen_samplers(2);
                g.sampler_parameter_i(s[0], gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.sampler_parameter_i(s[0], gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                g.sampler_parameter_i(s[1], gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
                g.sampler_parameter_i(s[1], gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
                g.sampler_parameter_i(s[1], gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
                g.bind_sampler(0, s[0]);
                g.bind_sampler(1, s[1]);
            }
            quad(g, [4.0, 4.0, 124.0, 92.0], [-0.6, -0.4, 1.6, 1.4]);
        }
    };
    judge("samplers_two_units", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// A sampler's mipmapped filter, MIN_LOD and LOD_BIAS on a texture whose own filter is
/// LINEAR: the merged state selects level 2 (+ bias); the same sampler on a texture with
/// only level 0 makes that texture incomplete (the quad untextured). Control: no sampler.
#[test]
fn sampler_lod_and_completeness() {
    let scene = |sampler: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::TEXTURE_2D);
            let full = mip_colours(g);
            let single = checker(g);
            if sampler {
                let s = g.gen_samplers(1)[0];
                g.sampler_parameter_i(s, gl::TEXTURE_MIN_FILTER, gl::NEAREST_MIPMAP_NEAREST as i32);
                g.sampler_parameter_f(s, gl::TEXTURE_MIN_LOD, 2.0);
                g.sampler_parameter_f(s, gl::TEXTURE_LOD_BIAS, 1.0);
                g.bind_sampler(0, s);
            }
            g.color3f(0.9, 0.9, 0.9);
            // 32 texels onto 24 pixels: minified (lambda ≈ 0.4, +1 bias, clamped at 2 → level 3 on ffvk and GL).
            g.bind_texture(gl::TEXTURE_2D, full);
            quad(g, [4.0, 4.0, 28.0, 28.0], [0.0, 0.0, 1.0, 1.0]);
            // Magnified: the bias alone moves lambda, MIN_LOD clamps it.
            quad(g, [32.0, 4.0, 92.0, 64.0], [0.0, 0.0, 1.0, 1.0]);
            g.bind_texture(gl::TEXTURE_2D, single);
            quad(g, [96.0, 4.0, 124.0, 92.0], [0.0, 0.0, 1.0, 1.0]);
        }
    };
    judge("samplers_lod", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// A sampler with CLAMP_TO_BORDER and a green border bound for the first quad, unbound
/// (glBindSampler 0) for the second and bound again then deleted for the third: the last
/// two use the texture's own REPEAT. Control: the sampler stays bound for all three.
#[test]
fn unbinding_and_deleting_restore_the_texture_state() {
    let scene = |unbind: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::TEXTURE_2D);
            checker(g);
            let s = g.gen_samplers(1)[0];
            g.sampler_parameter_i(s, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
            g.sampler_parameter_i(s, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
            g.sampler_parameter_i(s, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.sampler_parameter_fv(s, gl::TEXTURE_BORDER_COLOR, &[0.1, 0.9, 0.2, 1.0]);
            g.bind_sampler(0, s);
            let tc = [-1.0, -1.0, 2.0, 2.0];
            quad(g, [4.0, 4.0, 40.0, 92.0], tc);
            if unbind {
                g.bind_sampler(0, 0);
            }
            quad(g, [46.0, 4.0, 82.0, 92.0], tc);
            if unbind {
                g.bind_sampler(0, s);
                g.delete_samplers(&[s]);
            }
            quad(g, [88.0, 4.0, 124.0, 92.0], tc);
        }
    };
    judge("samplers_unbind", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Records the state at a named step of a script.
type Snap<'a> = dyn FnMut(&mut dyn Gl, &str, u32) + 'a;

const PNAMES: [GLenum; 11] = [
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_MAG_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::TEXTURE_WRAP_T,
    gl::TEXTURE_WRAP_R,
    gl::TEXTURE_MIN_LOD,
    gl::TEXTURE_MAX_LOD,
    gl::TEXTURE_LOD_BIAS,
    gl::TEXTURE_BORDER_COLOR,
    TEXTURE_COMPARE_MODE,
    TEXTURE_COMPARE_FUNC,
];

fn state_log(g: &mut dyn Gl, f: &dyn Fn(&mut dyn Gl, &mut Snap<'_>)) -> Vec<String> {
    let mut log = Vec::new();
    let mut snap = |g: &mut dyn Gl, what: &str, s: u32| {
        let e = g.get_error();
        let mut l = format!("{what}: err {e:#x} binding {:?}", g.get_integer_v(gl::SAMPLER_BINDING));
        if s != 0 {
            l += &format!(" is {}", g.is_sampler(s));
            for p in PNAMES {
                l += &format!(" {:?}", g.get_sampler_parameter_fv(s, p));
                if p != gl::TEXTURE_BORDER_COLOR {
                    l += &format!("/{:?}", g.get_sampler_parameter_iv(s, p));
                }
            }
        }
        l += &format!(" err {:#x}", g.get_error());
        log.push(l);
    };
    f(g, &mut snap);
    log
}

/// One call on sampler `s` (or on another name).
type Call = fn(&mut dyn Gl, u32);

fn state_script(g: &mut dyn Gl, snap: &mut Snap<'_>) {
    snap(g, "initial", 0);
    let s = g.gen_samplers(2);
    let what = format!("gen {s:?}, 0 {} 99 {}", g.is_sampler(0), g.is_sampler(99));
    snap(g, &what, s[0]);
    let (a, b) = (s[0], s[1]);
    g.bind_sampler(0, a);
    snap(g, "bound on 0", 0);
    g.active_texture(gl::TEXTURE1);
    snap(g, "unit 1 active", 0);
    g.bind_sampler(1, b);
    snap(g, "bound on 1", 0);
    g.active_texture(gl::TEXTURE0);
    g.bind_sampler(0, 99);
    snap(g, "bind a non-sampler", 0);
    g.bind_sampler(1000, a);
    snap(g, "bind on unit 1000", 0);
    let set_i: [(GLenum, GLenum); 7] = [
        (gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR),
        (gl::TEXTURE_MAG_FILTER, gl::NEAREST),
        (gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER),
        (gl::TEXTURE_WRAP_T, gl::MIRRORED_REPEAT),
        (gl::TEXTURE_WRAP_R, gl::CLAMP),
        (TEXTURE_COMPARE_MODE, COMPARE_REF_TO_TEXTURE),
        (TEXTURE_COMPARE_FUNC, gl::GEQUAL),
    ];
    for (p, v) in set_i {
        g.sampler_parameter_i(a, p, v as i32);
    }
    g.sampler_parameter_f(a, gl::TEXTURE_MIN_LOD, -2.5);
    g.sampler_parameter_f(a, gl::TEXTURE_MAX_LOD, 3.6);
    g.sampler_parameter_f(a, gl::TEXTURE_LOD_BIAS, 1.5);
    g.sampler_parameter_fv(a, gl::TEXTURE_BORDER_COLOR, &[1.5, -0.25, 0.5, 1.0]);
    snap(g, "parameters set", a);
    g.sampler_parameter_iv(b, gl::TEXTURE_BORDER_COLOR, &[i32::MAX, 0, i32::MAX / 2, i32::MAX]);
    g.sampler_parameter_iv(b, gl::TEXTURE_MIN_LOD, &[3]);
    g.sampler_parameter_fv(b, gl::TEXTURE_MAG_FILTER, &[gl::NEAREST as f32]);
    g.sampler_parameter_f(b, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as f32);
    snap(g, "vector and float forms", b);
    let bad: [(&str, Call); 10] = [
        ("min filter REPEAT", |g, s| g.sampler_parameter_i(s, gl::TEXTURE_MIN_FILTER, gl::REPEAT as i32)),
        ("mag filter mipmapped", |g, s| {
            g.sampler_parameter_i(s, gl::TEXTURE_MAG_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32)
        }),
        ("wrap LINEAR", |g, s| g.sampler_parameter_i(s, gl::TEXTURE_WRAP_S, gl::LINEAR as i32)),
        ("base level", |g, s| g.sampler_parameter_i(s, gl::TEXTURE_BASE_LEVEL, 1)),
        ("scalar border", |g, s| g.sampler_parameter_f(s, gl::TEXTURE_BORDER_COLOR, 1.0)),
        ("compare mode", |g, s| g.sampler_parameter_i(s, TEXTURE_COMPARE_MODE, gl::LEQUAL as i32)),
        ("compare func", |g, s| g.sampler_parameter_i(s, TEXTURE_COMPARE_FUNC, gl::ZERO as i32)),
        ("not a sampler", |g, _| g.sampler_parameter_i(77, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32)),
        ("get of a non-sampler", |g, _| {
            let _ = g.get_sampler_parameter_iv(77, gl::TEXTURE_MIN_FILTER);
        }),
        ("get of a bad pname", |g, s| {
            let _ = g.get_sampler_parameter_fv(s, gl::TEXTURE_BASE_LEVEL);
        }),
    ];
    for (what, f) in bad {
        f(g, a);
        snap(g, what, a);
    }
    let _ = g.gen_samplers(-1);
    snap(g, "gen -1", 0);
    g.push_attrib(gl::TEXTURE_BIT);
    g.bind_sampler(0, b);
    g.bind_sampler(1, 0);
    snap(g, "pushed and changed", 0);
    g.pop_attrib();
    snap(g, "popped", 0);
    g.active_texture(gl::TEXTURE1);
    snap(g, "popped, unit 1", 0);
    g.active_texture(gl::TEXTURE0);
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.bind_sampler(0, b);
    g.sampler_parameter_i(a, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.sampler_parameter_fv(a, gl::TEXTURE_BORDER_COLOR, &[0.0, 0.0, 1.0, 0.0]);
    g.end_list();
    snap(g, "compiled", a);
    g.call_list(list);
    snap(g, "called", a);
    g.bind_sampler(0, a);
    g.delete_samplers(&[a, 0, 55]);
    snap(g, "bound sampler deleted", a);
    g.active_texture(gl::TEXTURE1);
    snap(g, "unit 1 keeps its own", b);
    g.bind_sampler(1, a);
    snap(g, "bind a deleted sampler", 0);
}

#[test]
fn state_queries_and_errors_match_real_gl() {
    let theirs = state_log(&mut ref_gl(W, H), &state_script);
    let (mut ctx, log) = validated_context(W, H);
    let ours = state_log(&mut ctx, &state_script);
    teardown(ctx, &log);
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o, t, "ffvk vs real GL");
    }
    assert_eq!(ours.len(), theirs.len());
}
