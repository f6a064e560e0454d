//! GL 2.0's limits of the programmable stages (GL 2.1 state table 6.37, "Implementation
//! dependent values"). ffvk claims GL 2.1, so glGet answers them; ffvk has no GLSL (shader
//! and program objects are reported, not executed: docs/PORTING.md), so no program can
//! ever reach these limits, and the values are llvmpipe's (the reference, measured through
//! ffvk-ref by `tests/tests/limits.rs`), which programs that print or check them expect.
//! The texture-unit limits are in `imageunits.rs`; GL_MAX_DRAW_BUFFERS is ffvk's own
//! (`drawbufs.rs`: one colour image).

use crate::consts as gl;
use crate::GLenum;

/// GL_MAX_VERTEX_ATTRIBS (llvmpipe's).
pub const MAX_VERTEX_ATTRIBS: u32 = 16;
/// GL_MAX_VERTEX_UNIFORM_COMPONENTS and GL_MAX_FRAGMENT_UNIFORM_COMPONENTS (llvmpipe's).
pub const MAX_UNIFORM_COMPONENTS: u32 = 16384;
/// GL_MAX_VARYING_FLOATS (llvmpipe's, GL 3.0's MAX_VARYING_COMPONENTS).
pub const MAX_VARYING_FLOATS: u32 = 128;

/// glGet of the programmable stages' limits; None for other pnames.
pub(crate) fn get(pname: GLenum) -> Option<Vec<f32>> {
    let v = match pname {
        gl::MAX_VERTEX_ATTRIBS => MAX_VERTEX_ATTRIBS,
        gl::MAX_VERTEX_UNIFORM_COMPONENTS | gl::MAX_FRAGMENT_UNIFORM_COMPONENTS => MAX_UNIFORM_COMPONENTS,
        gl::MAX_VARYING_FLOATS => MAX_VARYING_FLOATS,
        _ => return None,
    };
    Some(vec![v as f32])
}
