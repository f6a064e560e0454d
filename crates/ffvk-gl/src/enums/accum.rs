//! glAccum's operations and the occlusion-query tokens.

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

gl_enum! {
    /// glBeginQuery/glEndQuery/glGetQueryiv's targets (occlusion queries only).
    QueryTarget {
        /// GL_SAMPLES_PASSED.
        SamplesPassed = crate::queries::SAMPLES_PASSED,
    }
}

gl_enum! {
    /// glGetQueryiv's parameters.
    QueryParam {
        /// GL_QUERY_COUNTER_BITS.
        CounterBits = crate::queries::QUERY_COUNTER_BITS,
        /// GL_CURRENT_QUERY.
        Current = crate::queries::CURRENT_QUERY,
    }
}

gl_enum! {
    /// glGetQueryObject{i,ui}v's parameters.
    QueryObjectParam {
        /// GL_QUERY_RESULT (waits for the result).
        Result = crate::queries::QUERY_RESULT,
        /// GL_QUERY_RESULT_AVAILABLE.
        ResultAvailable = crate::queries::QUERY_RESULT_AVAILABLE,
    }
}
