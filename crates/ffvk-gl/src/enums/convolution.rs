//! Token families of convolution (GL_ARB_imaging, GL 2.1 §3.6.3), for [`crate::typed`].

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// A convolution filter target (glConvolutionParameter, glGetConvolutionParameter).
    ConvolutionTarget {
        /// GL_CONVOLUTION_1D.
        Convolution1D = gl::CONVOLUTION_1D,
        /// GL_CONVOLUTION_2D.
        Convolution2D = gl::CONVOLUTION_2D,
        /// GL_SEPARABLE_2D.
        Separable2D = gl::SEPARABLE_2D,
    }
}

gl_enum! {
    /// GL_CONVOLUTION_BORDER_MODE's values.
    ConvolutionBorderMode {
        /// GL_REDUCE: the image shrinks by the filter's size − 1.
        Reduce = gl::REDUCE,
        /// GL_CONSTANT_BORDER: pixels outside the image are CONVOLUTION_BORDER_COLOR.
        ConstantBorder = gl::CONSTANT_BORDER,
        /// GL_REPLICATE_BORDER: pixels outside the image repeat its nearest edge pixel.
        ReplicateBorder = gl::REPLICATE_BORDER,
    }
}

gl_enum! {
    /// glConvolutionParameterfv's four-value parameters.
    ConvolutionVectorParam {
        /// GL_CONVOLUTION_BORDER_COLOR.
        BorderColor = gl::CONVOLUTION_BORDER_COLOR,
        /// GL_CONVOLUTION_FILTER_SCALE.
        FilterScale = gl::CONVOLUTION_FILTER_SCALE,
        /// GL_CONVOLUTION_FILTER_BIAS.
        FilterBias = gl::CONVOLUTION_FILTER_BIAS,
    }
}
