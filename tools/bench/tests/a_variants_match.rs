//! Scene (a)'s variants draw the right picture: the literal slide code (copies, elided) and
//! the FBO path (`a-fbo`), both plain GL, match real GL (Mesa llvmpipe, asserted) at the
//! project bar; the layered capture (`a-native`, ffvk's own API, no GL equivalent) matches
//! the literal path at the same bar. Every ffvk frame here runs under the validation layer
//! (mandatory: `validated_context`; a missing layer fails) and ends with a clean,
//! liveness-checked teardown. And the literal path elides all six copies every frame.

use ffvk::Gl;
use ffvk_bench::scenes::{Scene, SceneId, H, W};
use ffvk_tests::{compare, out_dir, render_ref, teardown, validated_context, Tolerance};
use image::RgbaImage;

/// Two frames: the second is the steady state (the literal path's copies then redefine
/// existing faces).
const FRAMES: u32 = 2;

fn render(id: SceneId) -> (RgbaImage, ffvk::Stats) {
    let (mut ctx, log) = validated_context(W, H);
    assert!(ctx.backend().device().instance().validation(), "validated");
    let mut s = Scene::new(&mut ctx, id);
    for _ in 0..FRAMES {
        s.frame_ffvk(&mut ctx).expect("frame");
        ctx.finish();
    }
    assert_eq!(ctx.get_error(), ffvk::gl::NO_ERROR, "{id:?}");
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert!(ctx.last_backend_error().is_none(), "{id:?}: {:?}", ctx.last_backend_error());
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    (img, stats)
}

fn reference(id: SceneId) -> RgbaImage {
    render_ref(W, H, &|g: &mut dyn Gl| {
        let mut s = Scene::new(g, id);
        for _ in 0..FRAMES {
            s.frame(g);
            g.finish();
        }
    })
}

/// Asserts `ours` matches `theirs` at the project bar; writes the images.
fn judge(what: &str, ours: &RgbaImage, theirs: &RgbaImage) {
    let tol = Tolerance::DEFAULT;
    let (c, diff) = compare(ours, theirs, &tol);
    let dir = out_dir(&format!("bench_{}", what.split_whitespace().next().unwrap_or(what)));
    let ok = c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean;
    let _ = ours.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("reference.png"));
    if !ok {
        let _ = diff.save(dir.join("diff.png"));
    }
    println!("{what}: {c:?}");
    assert!(ok, "{what} beyond {tol:?}: {c:?}; see {}", dir.display());
}

#[test]
fn scene_a_literal_and_fbo_paths_match_real_gl() {
    let (literal, stats) = render(SceneId::A);
    assert_eq!(stats.elided_copies, 12, "6 elided copies per frame expected: {stats:?}");
    let gl_a = reference(SceneId::A);
    judge("a vs llvmpipe", &literal, &gl_a);
    let (fbo, _) = render(SceneId::AFbo);
    judge("a-fbo vs llvmpipe", &fbo, &reference(SceneId::AFbo));
    // The layered capture has no GL form: it must draw the literal path's (GL-checked) picture.
    let (native, _) = render(SceneId::ANative);
    judge("a-native vs a (literal, checked against llvmpipe)", &native, &literal);
}
