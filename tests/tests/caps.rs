//! Every glEnable capability against real GL (llvmpipe): the initial glIsEnabled value,
//! glEnable / glIsEnabled / glDisable and their errors on every texture unit, values next to
//! the capability ranges (GL_LIGHT8, GL_CLIP_PLANE0 + GL_MAX_CLIP_PLANES), client arrays
//! taken by glEnable, and glPushAttrib(GL_ENABLE_BIT) restoring every one of them (where
//! llvmpipe does not, GL 2.1's tables are followed; the test says which).

use ffvk::{gl, Gl};
use ffvk_gl::enums::Capability;
use ffvk_gl::GLenum;
use ffvk_tests::*;

/// What a context answers for `cap`: (initial, error, after enable, error, after disable, error).
fn probe(g: &mut dyn Gl, cap: GLenum) -> [u32; 6] {
    let initial = g.is_enabled(cap) as u32;
    let e0 = g.get_error();
    g.enable(cap);
    let e1 = g.get_error();
    let on = g.is_enabled(cap) as u32;
    g.disable(cap);
    let e2 = g.get_error();
    let off = g.is_enabled(cap) as u32;
    let e3 = g.get_error();
    // Put the initial value back so that the next unit starts from GL's defaults.
    if initial == 1 {
        g.enable(cap);
    }
    [initial, e0, on, e1 | e2, off, e3]
}

/// GL_ARB_imaging's caps: llvmpipe has no ARB_imaging (INVALID_ENUM there); ffvk's are
/// checked analytically in tests/tests/imaging_tables.rs and imaging_convolution.rs
/// (glIsEnabled, ENABLE_BIT and PIXEL_MODE_BIT included).
fn imaging(c: Capability) -> bool {
    matches!(
        c,
        Capability::ColorTable
            | Capability::PostConvolutionColorTable
            | Capability::PostColorMatrixColorTable
            | Capability::Histogram
            | Capability::Minmax
            | Capability::Convolution1D
            | Capability::Convolution2D
            | Capability::Separable2D
    )
}

#[test]
fn every_capability_behaves_as_on_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    let max_clip = real.get_integer_v(gl::MAX_CLIP_PLANES);
    assert_eq!(ctx.get_integer_v(gl::MAX_CLIP_PLANES), max_clip, "GL_MAX_CLIP_PLANES");
    let mut caps: Vec<(String, GLenum)> =
        Capability::ALL.iter().filter(|c| !imaging(**c)).map(|c| (format!("{c:?}"), c.gl())).collect();
    // Next to the families, and client arrays (glEnable takes them in Mesa's
    // compatibility profile).
    for (name, cap) in [
        ("LIGHT8", gl::LIGHT0 + 8),
        ("CLIP_PLANE0 + MAX", gl::CLIP_PLANE0 + max_clip[0] as u32),
        ("TEXTURE_GEN_Q + 1", gl::TEXTURE_GEN_Q + 1),
        ("MAP2_VERTEX_4 + 1", gl::MAP2_VERTEX_4 + 1),
        ("VERTEX_ARRAY", gl::VERTEX_ARRAY),
        ("NORMAL_ARRAY", gl::NORMAL_ARRAY),
        ("COLOR_ARRAY", gl::COLOR_ARRAY),
        ("TEXTURE_COORD_ARRAY", gl::TEXTURE_COORD_ARRAY),
        ("TEXTURE_ENV", gl::TEXTURE_ENV),
        ("0x1234", 0x1234),
    ] {
        caps.push((name.to_string(), cap));
    }
    let mut bad = Vec::new();
    for unit in [0, 3, 7] {
        for g in [&mut ctx as &mut dyn Gl, &mut real] {
            g.active_texture(gl::TEXTURE0 + unit);
            g.client_active_texture(gl::TEXTURE0 + unit);
        }
        for (name, cap) in &caps {
            let (ours, theirs) = (probe(&mut ctx, *cap), probe(&mut real, *cap));
            if ours != theirs {
                bad.push(format!("unit {unit} {name} (0x{cap:04X}): ffvk {ours:?}, llvmpipe {theirs:?}"));
            }
        }
    }
    assert!(bad.is_empty(), "{} differences:\n{}", bad.len(), bad.join("\n"));
    teardown(ctx, &log);
}

#[test]
fn push_attrib_enable_bit_restores_every_capability() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    for g in [&mut ctx as &mut dyn Gl, &mut real] {
        g.active_texture(gl::TEXTURE2);
        g.push_attrib(gl::ENABLE_BIT);
        for c in Capability::ALL.into_iter().filter(|c| !imaging(*c)) {
            // Flip each one, so that on-by-default capabilities are tested too.
            if g.is_enabled(c.gl()) {
                g.disable(c.gl());
            } else {
                g.enable(c.gl());
            }
        }
        g.active_texture(gl::TEXTURE0);
        g.pop_attrib();
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
    let mut bad = Vec::new();
    for unit in [0, 2] {
        for g in [&mut ctx as &mut dyn Gl, &mut real] {
            g.active_texture(gl::TEXTURE0 + unit);
        }
        for c in Capability::ALL.into_iter().filter(|c| !imaging(*c)) {
            let (ours, theirs) = (ctx.is_enabled(c.gl()), real.is_enabled(c.gl()));
            // Mesa 22.3 leaves GL_LIGHTi and GL_COLOR_SUM as they were when it pops
            // GL_ENABLE_BIT (measured); GL 2.1 tables 6.11 and 6.12 put them in the enable
            // group, and ffvk restores them, as GL specifies.
            if matches!(c, Capability::Light(_) | Capability::ColorSum) {
                assert!(!ours, "{c:?} restored by glPopAttrib(GL_ENABLE_BIT)");
                continue;
            }
            if ours != theirs {
                bad.push(format!("unit {unit} {c:?}: ffvk {ours}, llvmpipe {theirs}"));
            }
        }
    }
    assert!(bad.is_empty(), "after glPopAttrib:\n{}", bad.join("\n"));
    teardown(ctx, &log);
}
