//! The imaging subset (GL 2.1 §3.6.2–3.6.3, §4.3: colour tables, convolution, histogram,
//! minmax). GL 2.1 makes it optional: it exists only with GL_ARB_imaging, which llvmpipe
//! does not expose. ffvk implements convolution (`convolution.rs`, its calls in
//! `convolution_calls.rs`). For the other calls, [`ImagingCall`]: Mesa answers every one with
//! GL_INVALID_OPERATION ("unsupported function called"), whatever the arguments, also
//! between glBegin and glEnd and while a list is compiled (nothing is compiled) — measured
//! on llvmpipe, call by call. ffvk does exactly that, and says so through the
//! debug-message path with the call's name.

pub mod convolution;
pub(crate) mod convolution_calls;

use crate::consts as gl;
use crate::context::{Backend, GlContext};

/// One entry point of the imaging subset (GL_ARB_imaging), by its GL name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ImagingCall {
    /// glColorTable.
    ColorTable,
    /// glColorTableParameterfv.
    ColorTableParameterfv,
    /// glColorTableParameteriv.
    ColorTableParameteriv,
    /// glCopyColorTable.
    CopyColorTable,
    /// glGetColorTable.
    GetColorTable,
    /// glGetColorTableParameterfv.
    GetColorTableParameterfv,
    /// glGetColorTableParameteriv.
    GetColorTableParameteriv,
    /// glColorSubTable.
    ColorSubTable,
    /// glCopyColorSubTable.
    CopyColorSubTable,
    /// glHistogram.
    Histogram,
    /// glResetHistogram.
    ResetHistogram,
    /// glGetHistogram.
    GetHistogram,
    /// glGetHistogramParameterfv.
    GetHistogramParameterfv,
    /// glGetHistogramParameteriv.
    GetHistogramParameteriv,
    /// glMinmax.
    Minmax,
    /// glResetMinmax.
    ResetMinmax,
    /// glGetMinmax.
    GetMinmax,
    /// glGetMinmaxParameterfv.
    GetMinmaxParameterfv,
    /// glGetMinmaxParameteriv.
    GetMinmaxParameteriv,
}

impl ImagingCall {
    /// Every imaging entry point.
    pub const ALL: [Self; 19] = [
        Self::ColorTable,
        Self::ColorTableParameterfv,
        Self::ColorTableParameteriv,
        Self::CopyColorTable,
        Self::GetColorTable,
        Self::GetColorTableParameterfv,
        Self::GetColorTableParameteriv,
        Self::ColorSubTable,
        Self::CopyColorSubTable,
        Self::Histogram,
        Self::ResetHistogram,
        Self::GetHistogram,
        Self::GetHistogramParameterfv,
        Self::GetHistogramParameteriv,
        Self::Minmax,
        Self::ResetMinmax,
        Self::GetMinmax,
        Self::GetMinmaxParameterfv,
        Self::GetMinmaxParameteriv,
    ];

    /// The GL name (`glColorTable`).
    pub fn name(self) -> &'static str {
        match self {
            Self::ColorTable => "glColorTable",
            Self::ColorTableParameterfv => "glColorTableParameterfv",
            Self::ColorTableParameteriv => "glColorTableParameteriv",
            Self::CopyColorTable => "glCopyColorTable",
            Self::GetColorTable => "glGetColorTable",
            Self::GetColorTableParameterfv => "glGetColorTableParameterfv",
            Self::GetColorTableParameteriv => "glGetColorTableParameteriv",
            Self::ColorSubTable => "glColorSubTable",
            Self::CopyColorSubTable => "glCopyColorSubTable",
            Self::Histogram => "glHistogram",
            Self::ResetHistogram => "glResetHistogram",
            Self::GetHistogram => "glGetHistogram",
            Self::GetHistogramParameterfv => "glGetHistogramParameterfv",
            Self::GetHistogramParameteriv => "glGetHistogramParameteriv",
            Self::Minmax => "glMinmax",
            Self::ResetMinmax => "glResetMinmax",
            Self::GetMinmax => "glGetMinmax",
            Self::GetMinmaxParameterfv => "glGetMinmaxParameterfv",
            Self::GetMinmaxParameteriv => "glGetMinmaxParameteriv",
        }
    }

    /// The call named `name` (vendor suffixes dropped by the caller), if it is one.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// An imaging call: GL_INVALID_OPERATION, as Mesa without ARB_imaging records it.
pub(crate) fn imaging<B: Backend>(ctx: &mut GlContext<B>, call: ImagingCall) {
    ctx.set_error_why(
        gl::INVALID_OPERATION,
        format_args!(
            "{}: the imaging subset is not in GL 2.1 without GL_ARB_imaging (not exposed, as on Mesa)",
            call.name()
        ),
    );
}
