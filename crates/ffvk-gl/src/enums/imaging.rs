//! GL_ARB_imaging's targets and parameter names (`imaging/`), for the typed forms.

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// glColorTable's targets: the three tables and their proxies.
    ColorTableTarget {
        /// GL_COLOR_TABLE.
        ColorTable = gl::COLOR_TABLE,
        /// GL_POST_CONVOLUTION_COLOR_TABLE.
        PostConvolution = gl::POST_CONVOLUTION_COLOR_TABLE,
        /// GL_POST_COLOR_MATRIX_COLOR_TABLE.
        PostColorMatrix = gl::POST_COLOR_MATRIX_COLOR_TABLE,
        /// GL_PROXY_COLOR_TABLE.
        ProxyColorTable = gl::PROXY_COLOR_TABLE,
        /// GL_PROXY_POST_CONVOLUTION_COLOR_TABLE.
        ProxyPostConvolution = gl::PROXY_POST_CONVOLUTION_COLOR_TABLE,
        /// GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE.
        ProxyPostColorMatrix = gl::PROXY_POST_COLOR_MATRIX_COLOR_TABLE,
    }
}

gl_enum! {
    /// glColorTableParameter's names.
    ColorTableParam {
        /// GL_COLOR_TABLE_SCALE.
        Scale = gl::COLOR_TABLE_SCALE,
        /// GL_COLOR_TABLE_BIAS.
        Bias = gl::COLOR_TABLE_BIAS,
    }
}

gl_enum! {
    /// glGetColorTableParameter's names.
    ColorTableQuery {
        /// GL_COLOR_TABLE_SCALE.
        Scale = gl::COLOR_TABLE_SCALE,
        /// GL_COLOR_TABLE_BIAS.
        Bias = gl::COLOR_TABLE_BIAS,
        /// GL_COLOR_TABLE_FORMAT.
        Format = gl::COLOR_TABLE_FORMAT,
        /// GL_COLOR_TABLE_WIDTH.
        Width = gl::COLOR_TABLE_WIDTH,
        /// GL_COLOR_TABLE_RED_SIZE.
        RedSize = gl::COLOR_TABLE_RED_SIZE,
        /// GL_COLOR_TABLE_GREEN_SIZE.
        GreenSize = gl::COLOR_TABLE_GREEN_SIZE,
        /// GL_COLOR_TABLE_BLUE_SIZE.
        BlueSize = gl::COLOR_TABLE_BLUE_SIZE,
        /// GL_COLOR_TABLE_ALPHA_SIZE.
        AlphaSize = gl::COLOR_TABLE_ALPHA_SIZE,
        /// GL_COLOR_TABLE_LUMINANCE_SIZE.
        LuminanceSize = gl::COLOR_TABLE_LUMINANCE_SIZE,
        /// GL_COLOR_TABLE_INTENSITY_SIZE.
        IntensitySize = gl::COLOR_TABLE_INTENSITY_SIZE,
    }
}

gl_enum! {
    /// glHistogram's targets.
    HistogramTarget {
        /// GL_HISTOGRAM.
        Histogram = gl::HISTOGRAM,
        /// GL_PROXY_HISTOGRAM.
        Proxy = gl::PROXY_HISTOGRAM,
    }
}

gl_enum! {
    /// glGetHistogramParameter's names.
    HistogramQuery {
        /// GL_HISTOGRAM_WIDTH.
        Width = gl::HISTOGRAM_WIDTH,
        /// GL_HISTOGRAM_FORMAT.
        Format = gl::HISTOGRAM_FORMAT,
        /// GL_HISTOGRAM_RED_SIZE.
        RedSize = gl::HISTOGRAM_RED_SIZE,
        /// GL_HISTOGRAM_GREEN_SIZE.
        GreenSize = gl::HISTOGRAM_GREEN_SIZE,
        /// GL_HISTOGRAM_BLUE_SIZE.
        BlueSize = gl::HISTOGRAM_BLUE_SIZE,
        /// GL_HISTOGRAM_ALPHA_SIZE.
        AlphaSize = gl::HISTOGRAM_ALPHA_SIZE,
        /// GL_HISTOGRAM_LUMINANCE_SIZE.
        LuminanceSize = gl::HISTOGRAM_LUMINANCE_SIZE,
        /// GL_HISTOGRAM_SINK.
        Sink = gl::HISTOGRAM_SINK,
    }
}

gl_enum! {
    /// glGetMinmaxParameter's names.
    MinmaxQuery {
        /// GL_MINMAX_FORMAT.
        Format = gl::MINMAX_FORMAT,
        /// GL_MINMAX_SINK.
        Sink = gl::MINMAX_SINK,
    }
}
