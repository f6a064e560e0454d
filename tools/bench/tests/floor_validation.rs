//! The floor is valid Vulkan: two frames under VK_LAYER_KHRONOS_validation (with
//! synchronization validation) report no warning or error.

use ffvk_bench::floor::{Floor, VALIDATION_MESSAGES};
use std::sync::atomic::Ordering;

#[test]
fn floor_runs_clean_under_the_validation_layer() {
    let mut f = Floor::new(true).expect("floor with validation (needs vulkan-validationlayers)");
    for _ in 0..2 {
        f.frame().expect("frame");
    }
    assert_eq!(f.triangles(), (72 * 6, 72 + 48 * 24 * 2));
    drop(f);
    assert_eq!(VALIDATION_MESSAGES.load(Ordering::SeqCst), 0, "validation messages (see stderr)");
}
