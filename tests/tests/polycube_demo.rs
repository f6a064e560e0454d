//! polycube_demo's own scene (`crates/ffvk-atlas/examples/polycube_demo/scene.rs`, included
//! here, not copied) rendered headless under validation: no validation message, no GL
//! error, and each of its four panels (atlas, cube map, polycube, wireframe) drawn, covering
//! part of its panel. The atlas and polycube panels show the same signal on the same mesh,
//! so they must agree (within 8/255 on all but 2 % of the pixels: texel footprints differ);
//! the cube map (which folds on the banana) and the wireframe must differ from them and
//! from each other. (The polycube look-up itself is checked against its CPU implementation
//! in tests/polycube.rs.)

// The example's timing path reads the fields and items this test does not use.
#[allow(dead_code)]
#[path = "../../crates/ffvk-atlas/examples/polycube_demo/scene.rs"]
mod scene;

use ffvk_tests::*;
use scene::{Demo, H, P, W};

/// The clear colour as RGBA8 (`Demo::draw` clears to 0.1, 0.1, 0.12).
const BACKGROUND: [u8; 3] = [26, 26, 31];

#[test]
fn polycube_demo_panels() {
    let demo = Demo::build(&scene::banana()).expect("the banana's polycube, atlas and cube map");
    let img = render_ffvk(W, H, &|g| {
        demo.draw(g);
    });
    let panel = |k: u32| -> Vec<[u8; 3]> {
        (0..H)
            .flat_map(|y| (0..P).map(move |x| (x + k * P, y)))
            .map(|(x, y)| {
                let p = img.get_pixel(x, y).0;
                [p[0], p[1], p[2]]
            })
            .collect()
    };
    let panels: Vec<Vec<[u8; 3]>> = (0..4).map(panel).collect();
    for (k, p) in panels.iter().enumerate() {
        let covered = p.iter().filter(|c| c.iter().zip(BACKGROUND).any(|(a, b)| a.abs_diff(b) > 2)).count();
        let fraction = covered as f64 / p.len() as f64;
        assert!(fraction > 0.05, "panel {k}: only {:.1} % of its pixels are drawn", 100.0 * fraction);
    }
    for a in 0..4 {
        for b in a + 1..4 {
            let differ = panels[a]
                .iter()
                .zip(&panels[b])
                .filter(|(x, y)| x.iter().zip(y.iter()).any(|(u, v)| u.abs_diff(*v) > 8))
                .count();
            let fraction = differ as f64 / panels[a].len() as f64;
            eprintln!("panels {a} and {b}: {:.2} % of the pixels differ", 100.0 * fraction);
            if (a, b) == (0, 2) {
                assert!(fraction < 0.02, "atlas and polycube panels differ in {:.2} % of pixels", 100.0 * fraction);
            } else {
                assert!(fraction > 0.01, "panels {a} and {b} differ in only {:.2} % of pixels", 100.0 * fraction);
            }
        }
    }
}
