//! glAccum's operations.

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// glAccum's five operations (GL 2.1 §4.2.4).
    AccumOp {
        /// GL_ACCUM: adds the colour buffer × value.
        Accum = gl::ACCUM,
        /// GL_LOAD: replaces with the colour buffer × value.
        Load = gl::LOAD,
        /// GL_RETURN: writes value × accumulation into the colour buffers.
        Return = gl::RETURN,
        /// GL_MULT: multiplies by value.
        Mult = gl::MULT,
        /// GL_ADD: adds value.
        Add = gl::ADD,
    }
}
