//! GL_ARB_imaging (GL 2.1 §3.6.2–3.6.5, §4.3: colour tables, convolution, the colour
//! matrix, histogram and minmax), which ffvk implements on the CPU pixel path and lists in
//! GL_EXTENSIONS, as the NVIDIA/AMD legacy drivers do (llvmpipe has no ARB_imaging: the tests
//! are analytic, `tests/tests/imaging_tables.rs`).
//!
//! - `tables.rs`: glColorTable, glColorSubTable, glCopyColorTable(Sub), the parameters and
//!   their queries; the table look-up of GL 2.1 table 3.16.
//! - `histogram.rs`: glHistogram, glMinmax, their resets and queries.
//! - `pipeline.rs`: the stage chain the pixel paths call (one function), with the
//!   convolution slot.
//! - `pack.rs`: returning tables, histograms and minmax values to client memory.
//! - this file: the state, its glGet values and attribute groups, the compiled list ops.
//!
//! - `convolution.rs`: the convolution filters, border modes and the POST_CONVOLUTION
//!   scale and bias (state and formula); `convolution_calls.rs`: their GL calls and the
//!   texture-image paths that convolve.

pub mod convolution;
pub(crate) mod convolution_calls;
pub(crate) mod histogram;
mod pack;
pub(crate) mod pipeline;
pub(crate) mod tables;

use glam::Mat4;

use crate::matrix::Stack;
use crate::pixels::PixelStore;
use crate::GLenum;

use crate::consts as gl;
use crate::context::{Backend, GlContext};

/// GL_MAX_COLOR_MATRIX_STACK_DEPTH (Mesa's MAX_COLOR_STACK_DEPTH).
pub const MAX_COLOR_MATRIX_STACK_DEPTH: usize = 4;

/// A colour table (one of the three targets, or the state of its proxy).
#[derive(Clone, Debug, PartialEq)]
pub struct ColorTable {
    /// GL_COLOR_TABLE_FORMAT: the internal format as given (initially RGBA).
    pub internal: i32,
    /// Its base format (which components the table holds).
    pub base: crate::pixels::BaseFormat,
    /// GL_COLOR_TABLE_WIDTH entries, each RGBA after scale, bias and clamp (only the
    /// base format's components are read).
    pub entries: Vec<[f32; 4]>,
    /// For a proxy: the width the last request would have got (no entries are kept).
    pub proxy_width: usize,
}

impl Default for ColorTable {
    fn default() -> Self {
        Self {
            internal: crate::consts::RGBA as i32,
            base: crate::pixels::BaseFormat::Rgba,
            entries: Vec::new(),
            proxy_width: 0,
        }
    }
}

/// The histogram (GL 2.1 §3.6.5 "Histogram").
#[derive(Clone, Debug, PartialEq)]
pub struct Histogram {
    /// GL_HISTOGRAM_FORMAT as given (initially RGBA).
    pub internal: i32,
    /// Its base format.
    pub base: crate::pixels::BaseFormat,
    /// GL_HISTOGRAM_WIDTH.
    pub width: usize,
    /// GL_HISTOGRAM_SINK.
    pub sink: bool,
    /// The counters, `width` RGBA groups (luminance counts in the red slot).
    pub counts: Vec<[u32; 4]>,
}

impl Default for Histogram {
    fn default() -> Self {
        Self {
            internal: crate::consts::RGBA as i32,
            base: crate::pixels::BaseFormat::Rgba,
            width: 0,
            sink: false,
            counts: Vec::new(),
        }
    }
}

/// Minmax (GL 2.1 §3.6.5 "Minmax").
#[derive(Clone, Debug, PartialEq)]
pub struct Minmax {
    /// GL_MINMAX_FORMAT as given (initially RGBA).
    pub internal: i32,
    /// Its base format.
    pub base: crate::pixels::BaseFormat,
    /// GL_MINMAX_SINK.
    pub sink: bool,
    /// The minimum of each component (initially the largest representable value).
    pub min: [f32; 4],
    /// The maximum (initially the smallest representable value).
    pub max: [f32; 4],
}

impl Default for Minmax {
    fn default() -> Self {
        Self {
            internal: crate::consts::RGBA as i32,
            base: crate::pixels::BaseFormat::Rgba,
            sink: false,
            min: [f32::MAX; 4],
            max: [-f32::MAX; 4],
        }
    }
}

/// The imaging state of this module (convolution excepted).
#[derive(Clone, Debug, PartialEq)]
pub struct Imaging {
    /// COLOR_TABLE, POST_CONVOLUTION_COLOR_TABLE, POST_COLOR_MATRIX_COLOR_TABLE enables
    /// (pixel-mode and enable groups).
    pub table_on: [bool; 3],
    /// The three tables, in that order (no attribute group).
    pub tables: [ColorTable; 3],
    /// The three proxies' state.
    pub proxies: [ColorTable; 3],
    /// COLOR_TABLE_SCALE and COLOR_TABLE_BIAS of each table (pixel-mode group, as Mesa).
    pub table_scale: [[f32; 4]; 3],
    /// See `table_scale`.
    pub table_bias: [[f32; 4]; 3],
    /// The colour matrix stack (GL_COLOR matrix mode; no attribute group).
    pub color_matrix: Stack,
    /// POST_COLOR_MATRIX_{RED..ALPHA}_SCALE (pixel-mode group).
    pub post_matrix_scale: [f32; 4],
    /// POST_COLOR_MATRIX_{RED..ALPHA}_BIAS (pixel-mode group).
    pub post_matrix_bias: [f32; 4],
    /// HISTOGRAM and MINMAX enables (pixel-mode and enable groups).
    pub histogram_on: bool,
    /// See `histogram_on`.
    pub minmax_on: bool,
    /// The histogram.
    pub histogram: Histogram,
    /// PROXY_HISTOGRAM's state.
    pub proxy_histogram: Histogram,
    /// Minmax.
    pub minmax: Minmax,
}

impl Default for Imaging {
    fn default() -> Self {
        Self {
            table_on: [false; 3],
            tables: Default::default(),
            proxies: Default::default(),
            table_scale: [[1.0; 4]; 3],
            table_bias: [[0.0; 4]; 3],
            color_matrix: Stack::new(MAX_COLOR_MATRIX_STACK_DEPTH),
            post_matrix_scale: [1.0; 4],
            post_matrix_bias: [0.0; 4],
            histogram_on: false,
            minmax_on: false,
            histogram: Histogram::default(),
            proxy_histogram: Histogram::default(),
            minmax: Minmax::default(),
        }
    }
}

impl Imaging {
    /// Whether any stage of this module would change or consume a pixel (else the pixel
    /// paths keep their fast paths).
    pub fn active(&self) -> bool {
        self.table_on.iter().zip(&self.tables).any(|(&on, t)| on && !t.entries.is_empty())
            || self.histogram_on
            || self.minmax_on
            || self.color_matrix.top() != Mat4::IDENTITY
            || self.post_matrix_scale != [1.0; 4]
            || self.post_matrix_bias != [0.0; 4]
    }

    /// The PIXEL_MODE_BIT part of a glPopAttrib (the enables come back through `caps.rs`).
    pub(crate) fn pop(&mut self, s: &Self) {
        self.table_scale = s.table_scale;
        self.table_bias = s.table_bias;
        self.post_matrix_scale = s.post_matrix_scale;
        self.post_matrix_bias = s.post_matrix_bias;
    }
}

/// glPixelTransfer of the POST_COLOR_MATRIX scales and biases; INVALID_ENUM for any other
/// name (`pixelmap.rs` handled GL 1.0's). Compiled and checked by the caller.
pub(crate) fn pixel_transfer<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, v: f32) {
    let m = &mut ctx.raster.imaging;
    match pname {
        p if (gl::POST_COLOR_MATRIX_RED_SCALE..=gl::POST_COLOR_MATRIX_ALPHA_SCALE).contains(&p) => {
            m.post_matrix_scale[(p - gl::POST_COLOR_MATRIX_RED_SCALE) as usize] = v
        }
        p if (gl::POST_COLOR_MATRIX_RED_BIAS..=gl::POST_COLOR_MATRIX_ALPHA_BIAS).contains(&p) => {
            m.post_matrix_bias[(p - gl::POST_COLOR_MATRIX_RED_BIAS) as usize] = v
        }
        _ => ctx.set_error(gl::INVALID_ENUM),
    }
}

/// The glGet values of this module's state; None = not one of them.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let m = &ctx.raster.imaging;
    let one = |v: f32| Some(vec![v]);
    let b = |v: bool| if v { 1.0 } else { 0.0 };
    match pname {
        gl::COLOR_MATRIX => Some(m.color_matrix.top().to_cols_array().to_vec()),
        gl::TRANSPOSE_COLOR_MATRIX => Some(m.color_matrix.top().transpose().to_cols_array().to_vec()),
        gl::COLOR_MATRIX_STACK_DEPTH => one(m.color_matrix.depth() as f32),
        gl::MAX_COLOR_MATRIX_STACK_DEPTH => one(MAX_COLOR_MATRIX_STACK_DEPTH as f32),
        p if (gl::POST_COLOR_MATRIX_RED_SCALE..=gl::POST_COLOR_MATRIX_ALPHA_SCALE).contains(&p) => {
            one(m.post_matrix_scale[(p - gl::POST_COLOR_MATRIX_RED_SCALE) as usize])
        }
        p if (gl::POST_COLOR_MATRIX_RED_BIAS..=gl::POST_COLOR_MATRIX_ALPHA_BIAS).contains(&p) => {
            one(m.post_matrix_bias[(p - gl::POST_COLOR_MATRIX_RED_BIAS) as usize])
        }
        gl::COLOR_TABLE => one(b(m.table_on[0])),
        gl::POST_CONVOLUTION_COLOR_TABLE => one(b(m.table_on[1])),
        gl::POST_COLOR_MATRIX_COLOR_TABLE => one(b(m.table_on[2])),
        gl::HISTOGRAM => one(b(m.histogram_on)),
        gl::MINMAX => one(b(m.minmax_on)),
        _ => None,
    }
}

/// The compiled calls of this module (GL 2.1 §5.4: every call but the queries and the
/// proxy requests; client data is unpacked under the pixel store of compile time).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum ImagingOp {
    /// glColorTable: target, internal format, width, format, type, the bytes, the unpack
    /// state.
    ColorTable(GLenum, i32, i32, GLenum, GLenum, Vec<u8>, PixelStore),
    /// glColorSubTable: target, start, count, format, type, bytes, unpack state.
    ColorSubTable(GLenum, i32, i32, GLenum, GLenum, Vec<u8>, PixelStore),
    /// glCopyColorTable: target, internal format, x, y, width.
    CopyColorTable(GLenum, i32, i32, i32, i32),
    /// glCopyColorSubTable: target, start, x, y, width.
    CopyColorSubTable(GLenum, i32, i32, i32, i32),
    /// glColorTableParameterfv.
    TableParameter(GLenum, GLenum, Vec<f32>),
    /// glHistogram: target, width, internal format, sink.
    Histogram(GLenum, i32, i32, bool),
    /// glResetHistogram.
    ResetHistogram(GLenum),
    /// glMinmax: target, internal format, sink.
    Minmax(GLenum, i32, bool),
    /// glResetMinmax.
    ResetMinmax(GLenum),
}

impl From<ImagingOp> for crate::lists::ListOp {
    fn from(op: ImagingOp) -> Self {
        crate::statemore::MoreOp::Imaging(op).into()
    }
}

/// Replays a compiled op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &ImagingOp) {
    use ImagingOp as O;
    match op {
        O::ColorTable(t, i, w, f, ty, d, s) => tables::color_table_with(ctx, *t, *i, *w, (*f, *ty), d, *s),
        O::ColorSubTable(t, st, n, f, ty, d, s) => tables::color_sub_table_with(ctx, *t, *st, *n, (*f, *ty), d, *s),
        O::CopyColorTable(t, i, x, y, w) => tables::copy_color_table(ctx, *t, *i, *x, *y, *w),
        O::CopyColorSubTable(t, st, x, y, w) => tables::copy_color_sub_table(ctx, *t, *st, *x, *y, *w),
        O::TableParameter(t, p, v) => tables::color_table_parameter(ctx, *t, *p, v),
        O::Histogram(t, w, i, s) => histogram::histogram(ctx, *t, *w, *i, *s),
        O::ResetHistogram(t) => histogram::reset_histogram(ctx, *t),
        O::Minmax(t, i, s) => histogram::minmax(ctx, *t, *i, *s),
        O::ResetMinmax(t) => histogram::reset_minmax(ctx, *t),
    }
}
