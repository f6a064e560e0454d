//! Scene (a)'s variants draw the same picture on ffvk: the literal slide code (copies,
//! elided), the layered capture (`a-native`) and the FBO path (`a-fbo`). And the literal
//! path elides all six copies every frame.

use ffvk::Gl;
use ffvk_bench::scenes::{Scene, SceneId, H, W};

fn render(id: SceneId) -> (Vec<u8>, ffvk::Stats) {
    let mut ctx = ffvk_bench::ffvk_context().expect("ffvk");
    let mut s = Scene::new(&mut ctx, id);
    // Two frames: the second is the steady state (the literal path's copies then
    // redefine existing faces).
    for _ in 0..2 {
        s.frame_ffvk(&mut ctx).expect("frame");
        ctx.finish();
    }
    assert_eq!(ctx.get_error(), ffvk::gl::NO_ERROR, "{id:?}");
    let px = ffvk::read_rgba(&mut ctx, W, H);
    (px, ctx.backend().stats())
}

/// (fraction of pixels with a channel off by more than 8, mean absolute difference).
fn diff(a: &[u8], b: &[u8]) -> (f64, f64) {
    assert_eq!(a.len(), b.len());
    let (mut bad, mut sum) = (0usize, 0u64);
    for (p, q) in a.chunks(4).zip(b.chunks(4)) {
        let d = p.iter().zip(q).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        bad += usize::from(d > 8);
        sum += p.iter().zip(q).map(|(x, y)| u64::from(x.abs_diff(*y))).sum::<u64>();
    }
    (bad as f64 / (a.len() / 4) as f64, sum as f64 / a.len() as f64)
}

#[test]
fn scene_a_variants_draw_the_same_picture() {
    let (literal, stats) = render(SceneId::A);
    assert_eq!(stats.elided_copies, 12, "6 elided copies per frame expected: {stats:?}");
    for id in [SceneId::ANative, SceneId::AFbo] {
        let (px, _) = render(id);
        let (bad, mean) = diff(&literal, &px);
        eprintln!("{}: {:.4}% pixels off by > 8, mean |diff| {mean:.3}", id.letter(), bad * 100.0);
        assert!(bad <= 0.005 && mean <= 1.0, "{} differs from the literal path: {bad} {mean}", id.letter());
    }
}
