//! Small GL 2.0 queries ffvk answers without the programmable stages, against real GL
//! (llvmpipe): GL_CURRENT_PROGRAM is 0 (no program object can be current).

use ffvk::{gl, Gl};
use ffvk_tests::*;

#[test]
fn current_program_is_zero_as_on_llvmpipe() {
    let look = |g: &mut dyn Gl| {
        let v = (g.get_integer_v(gl::CURRENT_PROGRAM), g.get_float_v(gl::CURRENT_PROGRAM));
        (v, g.get_error())
    };
    let (mut ctx, log) = validated_context(8, 8);
    let ours = look(&mut ctx);
    teardown(ctx, &log);
    let theirs = look(&mut ref_gl(8, 8));
    assert_eq!(ours, theirs);
    assert_eq!(ours, ((vec![0], vec![0.0]), gl::NO_ERROR));
}
