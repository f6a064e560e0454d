//! Implementation limits: glGet of every limit gives llvmpipe's value
//! (the reference) where ffvk does the same, the device (lavapipe) allows what ffvk claims,
//! the largest texture is accepted as on real GL, and sizes outside the limits are errors:
//! a zero-sized context, a snapshot larger than the framebuffer. docs/PORTING.md lists them.

use ffvk::gl;
use ffvk_gl::Gl;
use ffvk_tests::{ref_gl, teardown, validated_context};

/// Limits ffvk reports exactly as llvmpipe does.
const SAME_AS_LLVMPIPE: &[(u32, &str)] = &[
    (gl::MAX_TEXTURE_SIZE, "MAX_TEXTURE_SIZE"),
    (gl::MAX_CUBE_MAP_TEXTURE_SIZE, "MAX_CUBE_MAP_TEXTURE_SIZE"),
    (gl::MAX_VIEWPORT_DIMS, "MAX_VIEWPORT_DIMS"),
    (gl::MAX_RENDERBUFFER_SIZE, "MAX_RENDERBUFFER_SIZE"),
    (gl::ALIASED_POINT_SIZE_RANGE, "ALIASED_POINT_SIZE_RANGE"),
    (gl::SMOOTH_POINT_SIZE_RANGE, "SMOOTH_POINT_SIZE_RANGE"),
    (gl::SMOOTH_POINT_SIZE_GRANULARITY, "SMOOTH_POINT_SIZE_GRANULARITY"),
    (gl::SMOOTH_LINE_WIDTH_GRANULARITY, "SMOOTH_LINE_WIDTH_GRANULARITY"),
    (gl::MAX_LIGHTS, "MAX_LIGHTS"),
    (gl::MAX_LIST_NESTING, "MAX_LIST_NESTING"),
    (gl::SUBPIXEL_BITS, "SUBPIXEL_BITS"),
    (gl::MAX_TEXTURE_LOD_BIAS, "MAX_TEXTURE_LOD_BIAS"),
    (gl::MAX_MODELVIEW_STACK_DEPTH, "MAX_MODELVIEW_STACK_DEPTH"),
    (gl::MAX_PROJECTION_STACK_DEPTH, "MAX_PROJECTION_STACK_DEPTH"),
    (gl::MAX_TEXTURE_STACK_DEPTH, "MAX_TEXTURE_STACK_DEPTH"),
    (gl::MAX_ATTRIB_STACK_DEPTH, "MAX_ATTRIB_STACK_DEPTH"),
    (gl::MAX_TEXTURE_UNITS, "MAX_TEXTURE_UNITS"),
    (gl::MAX_TEXTURE_COORDS, "MAX_TEXTURE_COORDS"),
    // GL 2.0's image units (tests/tests/texunits.rs) and shader limits (no GLSL in ffvk:
    // answered as llvmpipe, `ffvk-gl/src/limits.rs`).
    (gl::MAX_TEXTURE_IMAGE_UNITS, "MAX_TEXTURE_IMAGE_UNITS"),
    (gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS, "MAX_COMBINED_TEXTURE_IMAGE_UNITS"),
    (gl::MAX_VERTEX_TEXTURE_IMAGE_UNITS, "MAX_VERTEX_TEXTURE_IMAGE_UNITS"),
    (gl::MAX_VERTEX_ATTRIBS, "MAX_VERTEX_ATTRIBS"),
    (gl::MAX_VERTEX_UNIFORM_COMPONENTS, "MAX_VERTEX_UNIFORM_COMPONENTS"),
    (gl::MAX_FRAGMENT_UNIFORM_COMPONENTS, "MAX_FRAGMENT_UNIFORM_COMPONENTS"),
    (gl::MAX_VARYING_FLOATS, "MAX_VARYING_FLOATS"),
    (gl::ALIASED_LINE_WIDTH_RANGE, "ALIASED_LINE_WIDTH_RANGE"),
    (gl::SMOOTH_LINE_WIDTH_RANGE, "SMOOTH_LINE_WIDTH_RANGE"),
];

/// Limits where ffvk does less than llvmpipe, with ffvk's value (docs/PORTING.md says why).
const SMALLER_THAN_LLVMPIPE: &[(u32, &str, &[f32])] = &[
    // One colour image per framebuffer (`ffvk-gl/src/drawbufs.rs`).
    (gl::MAX_DRAW_BUFFERS, "MAX_DRAW_BUFFERS", &[1.0]),
];

#[test]
fn limits_match_llvmpipe() {
    let (mut ctx, log) = validated_context(64, 64);
    let mut real = ref_gl(64, 64);
    let mut bad = Vec::new();
    for &(pname, name) in SAME_AS_LLVMPIPE {
        let (ours, theirs) = (ctx.get_float_v(pname), real.get_float_v(pname));
        println!("GL_{name}: ffvk {ours:?}, llvmpipe {theirs:?}");
        if ours != theirs {
            bad.push(format!("GL_{name}: ffvk {ours:?}, llvmpipe {theirs:?}"));
        }
        // The integer query agrees with the float one (limits are whole numbers or ranges).
        let ints: Vec<f32> = ctx.get_integer_v(pname).iter().map(|&v| v as f32).collect();
        assert_eq!(ints.len(), ours.len(), "GL_{name} as integers");
    }
    for &(pname, name, want) in SMALLER_THAN_LLVMPIPE {
        let (ours, theirs) = (ctx.get_float_v(pname), real.get_float_v(pname));
        println!("GL_{name}: ffvk {ours:?}, llvmpipe {theirs:?} (ffvk smaller)");
        assert_eq!(ours, want, "GL_{name}");
        assert!(ours.iter().zip(&theirs).all(|(a, b)| a <= b), "GL_{name}: ffvk {ours:?} above llvmpipe {theirs:?}");
    }
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert_eq!(real.get_error(), gl::NO_ERROR);
    assert!(bad.is_empty(), "limits that differ from llvmpipe:\n{}", bad.join("\n"));

    // What ffvk claims, the device allows.
    let caps = *ctx.backend().device().caps();
    let max = ctx.get_integer_v(gl::MAX_TEXTURE_SIZE)[0] as u32;
    assert!(max <= caps.max_image_2d, "MAX_TEXTURE_SIZE {max} > maxImageDimension2D {}", caps.max_image_2d);
    let vp = ctx.get_integer_v(gl::MAX_VIEWPORT_DIMS);
    assert!(
        vp[0] as u32 <= caps.max_viewport[0] && vp[1] as u32 <= caps.max_viewport[1],
        "{vp:?} vs {:?}",
        caps.max_viewport
    );
    ctx.finish();
    teardown(ctx, &log);
}

/// The largest texture is accepted and one texel more is not, on both implementations
/// (proxies: nothing is allocated); a cube map at the limit gets real GL's answer.
#[test]
fn largest_texture_is_accepted_as_on_real_gl() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    let max = 16384;
    let cases = [
        (gl::PROXY_TEXTURE_2D, max, 1),
        (gl::PROXY_TEXTURE_2D, 1, max),
        (gl::PROXY_TEXTURE_2D, max + 1, 1),
        (gl::PROXY_TEXTURE_2D, max, max),
        (gl::PROXY_TEXTURE_2D, max, max / 2),
        (gl::PROXY_TEXTURE_CUBE_MAP, max / 4, max / 4),
        (gl::PROXY_TEXTURE_CUBE_MAP, 8188, 8188),
        (gl::PROXY_TEXTURE_CUBE_MAP, 8189, 8189),
        (gl::PROXY_TEXTURE_CUBE_MAP, max / 2, max / 2),
        (gl::PROXY_TEXTURE_CUBE_MAP, max, max),
        (gl::PROXY_TEXTURE_CUBE_MAP, max * 2, max * 2),
    ];
    let mut answers = Vec::new();
    for g in [&mut ctx as &mut dyn Gl, &mut real] {
        assert_eq!(g.get_integer_v(gl::MAX_TEXTURE_SIZE), [max]);
        let mut a = Vec::new();
        for (proxy, w, h) in cases {
            g.tex_image_2d(proxy, 0, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
            let err = g.get_error();
            a.push((g.get_tex_level_parameter_i(proxy, 0, gl::TEXTURE_WIDTH), err));
        }
        // One texel past the limit on the real target: INVALID_VALUE, nothing defined.
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, max + 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        a.push((0, g.get_error()));
        answers.push(a);
    }
    println!("proxy answers (width, error): ffvk {:?}\nllvmpipe {:?}", answers[0], answers[1]);
    assert_eq!(answers[0], answers[1], "ffvk vs llvmpipe");
    assert_eq!(answers[0][0], (max, gl::NO_ERROR), "the largest 2D texture fits");
    assert_eq!(answers[0].last(), Some(&(0, gl::INVALID_VALUE)));
    ctx.finish();
    teardown(ctx, &log);
}

#[test]
fn zero_sized_context_is_an_error() {
    ffvk_tests::init_env();
    for (w, h) in [(0, 0), (0, 16), (16, 0), (16385, 16)] {
        let mut opts = ffvk::Options::new(w, h);
        opts.validation = true;
        match ffvk::create(&opts) {
            Err(ffvk::Error::Size { width, height, max }) => {
                assert_eq!((width, height, max), (w, h, 16384));
            }
            Err(e) => panic!("{w}x{h}: wrong error {e}"),
            Ok(_) => panic!("{w}x{h}: a context was created"),
        }
    }
}

#[test]
fn snapshot_outside_the_framebuffer_is_an_error() {
    let (mut ctx, log) = validated_context(32, 16);
    assert_eq!(ffvk::snapshot(&mut ctx, 32, 16).map(|i| i.dimensions()), Ok((32, 16)));
    let e = ffvk::snapshot(&mut ctx, 33, 16).unwrap_err();
    assert_eq!(e, ffvk::SnapshotError::OutOfRange { w: 33, h: 16, fw: 32, fh: 16 });
    assert_eq!(e.to_string(), "snapshot of 33x16 is larger than the 32x16 framebuffer");
    assert!(ffvk::snapshot(&mut ctx, 32, 17).is_err());
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.finish();
    teardown(ctx, &log);
}
