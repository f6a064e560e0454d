//! Convolution (GL 2.1 §3.6.3 with GL_ARB_imaging): the three filters (CONVOLUTION_1D,
//! CONVOLUTION_2D, SEPARABLE_2D), their parameters, the POST_CONVOLUTION scale and bias,
//! and [`Convolution::convolve`], the step every colour pixel path runs on its RGBA float
//! image after the colour-table lookup and before the colour matrix. The GL calls that
//! define and query the filters are in `convolution_calls.rs`.
//!
//! The formulas are the ARB_imaging specification's: REDUCE shrinks the image by the
//! filter's size − 1 (`C'[i,j] = Σ C[i+n, j+m]·F[n,m]`), CONSTANT_BORDER and
//! REPLICATE_BORDER keep its size (`C'[i,j] = Σ C[i+n−⌊Wf/2⌋, j+m−⌊Hf/2⌋]·F[n,m]`, the
//! pixels outside the image being the border colour or the nearest edge pixel). Which
//! image components a filter changes follows its internal format (GL 2.1 table 3.17:
//! ALPHA filters A, LUMINANCE R, G and B by L, INTENSITY all four by I, …); a component
//! the filter does not touch is the source component under the filter's centre (the
//! identity filter's result). Filters are kept in floats, unclamped.

use crate::consts as gl;
use crate::GLenum;

/// GL_MAX_CONVOLUTION_WIDTH: Mesa's historic limit (9) while it implemented ARB_imaging.
pub const MAX_CONVOLUTION_WIDTH: usize = 9;
/// GL_MAX_CONVOLUTION_HEIGHT: as [`MAX_CONVOLUTION_WIDTH`].
pub const MAX_CONVOLUTION_HEIGHT: usize = 9;

/// The images a pixel path hands to [`Convolution::convolve`]: CONVOLUTION_1D applies to
/// one-dimensional texture images only, CONVOLUTION_2D and SEPARABLE_2D to the rest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dims {
    /// glTexImage1D, glTexSubImage1D, glCopyTexImage1D, glCopyTexSubImage1D.
    One,
    /// glDrawPixels, glCopyPixels, glReadPixels and the 2D texture images.
    Two,
}

/// A filter's base internal format: which image components it changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilterBase {
    /// A by A.
    Alpha,
    /// R, G, B by L.
    Luminance,
    /// R, G, B by L, A by A.
    LuminanceAlpha,
    /// R, G, B, A by I.
    Intensity,
    /// R, G, B by R, G, B.
    Rgb,
    /// All four.
    Rgba,
}

impl FilterBase {
    /// The base format of a filter's internal format (the unsized and sized forms of the
    /// six base formats that glConvolutionFilter takes); None = INVALID_ENUM.
    pub fn from_internal(internal: GLenum) -> Option<Self> {
        Some(match internal {
            gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 | gl::ALPHA12 | gl::ALPHA16 => Self::Alpha,
            gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 | gl::LUMINANCE12 | gl::LUMINANCE16 => Self::Luminance,
            gl::LUMINANCE_ALPHA
            | gl::LUMINANCE4_ALPHA4
            | gl::LUMINANCE6_ALPHA2
            | gl::LUMINANCE8_ALPHA8
            | gl::LUMINANCE12_ALPHA4
            | gl::LUMINANCE12_ALPHA12
            | gl::LUMINANCE16_ALPHA16 => Self::LuminanceAlpha,
            gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 | gl::INTENSITY12 | gl::INTENSITY16 => Self::Intensity,
            gl::R3_G3_B2 | gl::RGB | gl::RGB4 | gl::RGB5 | gl::RGB8 | gl::RGB10 | gl::RGB12 | gl::RGB16 => Self::Rgb,
            gl::RGBA | gl::RGBA2 | gl::RGBA4 | gl::RGB5_A1 | gl::RGBA8 | gl::RGB10_A2 | gl::RGBA12 | gl::RGBA16 => {
                Self::Rgba
            }
            _ => return None,
        })
    }

    /// The image components (R, G, B, A) this filter changes.
    pub fn filters(self) -> [bool; 4] {
        match self {
            Self::Alpha => [false, false, false, true],
            Self::Luminance => [true, true, true, false],
            Self::LuminanceAlpha | Self::Intensity | Self::Rgba => [true; 4],
            Self::Rgb => [true, true, true, false],
        }
    }

    /// A scaled and biased RGBA filter pixel as the coefficients applied to the image's R,
    /// G, B and A (luminance and intensity are taken from R, GL 2.1 §3.6.3); components the
    /// filter does not keep are 0.
    pub fn coefficients(self, c: [f32; 4]) -> [f32; 4] {
        match self {
            Self::Alpha => [0.0, 0.0, 0.0, c[3]],
            Self::Luminance => [c[0], c[0], c[0], 0.0],
            Self::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
            Self::Intensity => [c[0]; 4],
            Self::Rgb => [c[0], c[1], c[2], 0.0],
            Self::Rgba => c,
        }
    }

    /// The RGBA a glGetConvolutionFilter returns for stored coefficients `k` (GL 2.1
    /// table 6.1: L and I come back as R, missing colour as 0, missing alpha as 1).
    pub fn returned(self, k: [f32; 4]) -> [f32; 4] {
        match self {
            Self::Alpha => [0.0, 0.0, 0.0, k[3]],
            Self::Luminance | Self::Intensity => [k[0], 0.0, 0.0, 1.0],
            Self::LuminanceAlpha => [k[0], 0.0, 0.0, k[3]],
            Self::Rgb => [k[0], k[1], k[2], 1.0],
            Self::Rgba => k,
        }
    }
}

/// One filter image.
#[derive(Clone, Debug, PartialEq)]
pub struct Filter {
    /// The internal format as given (GL_CONVOLUTION_FORMAT; GL_RGBA initially).
    pub internal: GLenum,
    /// Its base format.
    pub base: FilterBase,
    /// GL_CONVOLUTION_WIDTH (0 until defined).
    pub width: usize,
    /// GL_CONVOLUTION_HEIGHT (1 for a defined 1D filter, 0 until defined).
    pub height: usize,
    /// The coefficients, `width`×`height` rows bottom-first; the row filter of a
    /// separable one (`width` entries).
    pub k: Vec<[f32; 4]>,
    /// The column filter of a separable one (`height` entries; empty otherwise).
    pub column: Vec<[f32; 4]>,
}

impl Default for Filter {
    fn default() -> Self {
        Self { internal: gl::RGBA, base: FilterBase::Rgba, width: 0, height: 0, k: Vec::new(), column: Vec::new() }
    }
}

/// A filter's parameters (glConvolutionParameter; PIXEL_MODE_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilterParams {
    /// GL_CONVOLUTION_BORDER_MODE (REDUCE, CONSTANT_BORDER or REPLICATE_BORDER).
    pub border_mode: GLenum,
    /// GL_CONVOLUTION_BORDER_COLOR.
    pub border_color: [f32; 4],
    /// GL_CONVOLUTION_FILTER_SCALE (applied when the filter is defined).
    pub scale: [f32; 4],
    /// GL_CONVOLUTION_FILTER_BIAS.
    pub bias: [f32; 4],
}

impl Default for FilterParams {
    fn default() -> Self {
        Self { border_mode: gl::REDUCE, border_color: [0.0; 4], scale: [1.0; 4], bias: [0.0; 4] }
    }
}

/// The convolution state of a context (in `pixelmap::PixelPath`).
#[derive(Clone, Debug, PartialEq)]
pub struct Convolution {
    /// glEnable of CONVOLUTION_1D, CONVOLUTION_2D, SEPARABLE_2D.
    pub enabled: [bool; 3],
    /// Each filter's parameters, in that order.
    pub params: [FilterParams; 3],
    /// Each filter, in that order (not in any attribute group).
    pub filters: [Filter; 3],
    /// GL_POST_CONVOLUTION_RED..ALPHA_SCALE.
    pub post_scale: [f32; 4],
    /// GL_POST_CONVOLUTION_RED..ALPHA_BIAS.
    pub post_bias: [f32; 4],
}

impl Default for Convolution {
    fn default() -> Self {
        Self {
            enabled: [false; 3],
            params: [FilterParams::default(); 3],
            filters: Default::default(),
            post_scale: [1.0; 4],
            post_bias: [0.0; 4],
        }
    }
}

/// The slot (0, 1, 2) of a filter target; None = not one.
pub fn slot(target: GLenum) -> Option<usize> {
    match target {
        gl::CONVOLUTION_1D => Some(0),
        gl::CONVOLUTION_2D => Some(1),
        gl::SEPARABLE_2D => Some(2),
        _ => None,
    }
}

impl Convolution {
    /// The PIXEL_MODE_BIT part of a glPopAttrib: the parameters and the post-convolution
    /// scale and bias (the enables come back through `caps.rs`, the filters are in no group).
    pub(crate) fn pop(&mut self, s: &Self) {
        self.params = s.params;
        self.post_scale = s.post_scale;
        self.post_bias = s.post_bias;
    }

    /// The filter that applies to a `dims` image: CONVOLUTION_1D to 1D images;
    /// CONVOLUTION_2D to 2D ones, else SEPARABLE_2D.
    fn active(&self, dims: Dims) -> Option<usize> {
        match dims {
            Dims::One => self.enabled[0].then_some(0),
            Dims::Two if self.enabled[1] => Some(1),
            Dims::Two => self.enabled[2].then_some(2),
        }
    }

    /// Whether [`Self::convolve`] changes a `dims` image.
    pub fn applies(&self, dims: Dims) -> bool {
        self.active(dims).is_some() || self.post_scale != [1.0; 4] || self.post_bias != [0.0; 4]
    }

    /// The size a `w`×`h` image has after convolution (REDUCE shrinks it).
    pub fn size(&self, dims: Dims, w: usize, h: usize) -> (usize, usize) {
        match self.active(dims) {
            Some(i) if self.params[i].border_mode == gl::REDUCE => {
                let (fw, fh) = self.filter_size(i);
                let (nw, nh) = ((w + 1).saturating_sub(fw), (h + 1).saturating_sub(fh));
                if nw == 0 || nh == 0 {
                    (0, 0)
                } else {
                    (nw, nh)
                }
            }
            _ => (w, h),
        }
    }

    /// Filter `i`'s footprint (an undefined filter counts as 1×1, as in Mesa).
    fn filter_size(&self, i: usize) -> (usize, usize) {
        let f = &self.filters[i];
        (f.width.max(1), if i == 0 { 1 } else { f.height.max(1) })
    }

    /// Convolution and the post-convolution scale and bias of a `w`×`h` RGBA image (rows
    /// bottom-first): the new size and pixels, or None when this step changes nothing.
    pub fn convolve(&self, dims: Dims, w: usize, h: usize, img: &[[f32; 4]]) -> Option<(usize, usize, Vec<[f32; 4]>)> {
        if !self.applies(dims) || img.len() < w * h {
            return None;
        }
        let (nw, nh, mut out) = match self.active(dims) {
            Some(i) => self.filter_image(i, w, h, img),
            None => (w, h, img[..w * h].to_vec()),
        };
        for c in &mut out {
            for (i, v) in c.iter_mut().enumerate() {
                *v = *v * self.post_scale[i] + self.post_bias[i];
            }
        }
        Some((nw, nh, out))
    }

    fn filter_image(&self, i: usize, w: usize, h: usize, img: &[[f32; 4]]) -> (usize, usize, Vec<[f32; 4]>) {
        let f = &self.filters[i];
        let p = &self.params[i];
        let (fw, fh) = self.filter_size(i);
        let (nw, nh) = self.size(if i == 0 { Dims::One } else { Dims::Two }, w, h);
        let reduce = p.border_mode == gl::REDUCE;
        // REDUCE sums C[i+n]; the border modes C[i+n−⌊Wf/2⌋].
        let (ox, oy) = if reduce { (0, 0) } else { ((fw / 2) as isize, (fh / 2) as isize) };
        let (wi, hi) = (w as isize, h as isize);
        let src = |x: isize, y: isize| -> [f32; 4] {
            if (0..wi).contains(&x) && (0..hi).contains(&y) {
                img[y as usize * w + x as usize]
            } else if p.border_mode == gl::REPLICATE_BORDER {
                img[y.clamp(0, hi - 1) as usize * w + x.clamp(0, wi - 1) as usize]
            } else {
                p.border_color
            }
        };
        // The coefficients at (n, m): a defined filter's, or nothing (an undefined one sums to 0).
        let coef = |n: usize, m: usize| -> Option<[f32; 4]> {
            if i == 2 {
                let (r, c) = (f.k.get(n)?, f.column.get(m)?);
                Some([0, 1, 2, 3].map(|j| r[j] * c[j]))
            } else {
                f.k.get(m * f.width + n).copied().filter(|_| n < f.width)
            }
        };
        let mask = f.base.filters();
        let mut out = Vec::with_capacity(nw * nh);
        for y in 0..nh as isize {
            for x in 0..nw as isize {
                let mut sum = [0.0f32; 4];
                for m in 0..fh {
                    for n in 0..fw {
                        let Some(k) = coef(n, m) else { continue };
                        let s = src(x + n as isize - ox, y + m as isize - oy);
                        for j in 0..4 {
                            sum[j] += s[j] * k[j];
                        }
                    }
                }
                let centre = src(x + (fw / 2) as isize - ox, y + (fh / 2) as isize - oy);
                out.push([0, 1, 2, 3].map(|j| if mask[j] { sum[j] } else { centre[j] }));
            }
        }
        (nw, nh, out)
    }

    /// glPixelTransfer of a POST_CONVOLUTION scale or bias; false = not one of them.
    pub(crate) fn set_transfer(&mut self, pname: GLenum, v: f32) -> bool {
        match pname {
            p if (gl::POST_CONVOLUTION_RED_SCALE..=gl::POST_CONVOLUTION_ALPHA_SCALE).contains(&p) => {
                self.post_scale[(p - gl::POST_CONVOLUTION_RED_SCALE) as usize] = v;
            }
            p if (gl::POST_CONVOLUTION_RED_BIAS..=gl::POST_CONVOLUTION_ALPHA_BIAS).contains(&p) => {
                self.post_bias[(p - gl::POST_CONVOLUTION_RED_BIAS) as usize] = v;
            }
            _ => return false,
        }
        true
    }

    /// The glGet values of this state (the enables are glIsEnabled's, `caps.rs`).
    pub(crate) fn get(&self, pname: GLenum) -> Option<Vec<f32>> {
        match pname {
            p if (gl::POST_CONVOLUTION_RED_SCALE..=gl::POST_CONVOLUTION_ALPHA_SCALE).contains(&p) => {
                Some(vec![self.post_scale[(p - gl::POST_CONVOLUTION_RED_SCALE) as usize]])
            }
            p if (gl::POST_CONVOLUTION_RED_BIAS..=gl::POST_CONVOLUTION_ALPHA_BIAS).contains(&p) => {
                Some(vec![self.post_bias[(p - gl::POST_CONVOLUTION_RED_BIAS) as usize]])
            }
            _ => None,
        }
    }
}

/// glConvolutionParameteriv's values as glConvolutionParameterfv takes them: the border
/// colour normalised as Mesa's INT_TO_FLOAT ((2i + 1) / (2^32 − 1)), the mode, scale and bias as numbers.
pub fn params_from_int(pname: GLenum, v: &[i32]) -> Vec<f32> {
    v.iter()
        .map(|&x| {
            if pname == gl::CONVOLUTION_BORDER_COLOR {
                ((2.0 * f64::from(x) + 1.0) / 4294967295.0) as f32
            } else {
                x as f32
            }
        })
        .collect()
}

/// glGetConvolutionParameteriv's values from glGetConvolutionParameterfv's (the border
/// colour as GL converts colours to integers, the rest truncated).
pub fn params_to_int(pname: GLenum, v: &[f32]) -> Vec<i32> {
    v.iter()
        .map(|&x| {
            if pname == gl::CONVOLUTION_BORDER_COLOR {
                ((f64::from(x) * f64::from(i32::MAX)).round()).clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32
            } else {
                x as i32
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_filter(i: usize, base: FilterBase, w: usize, h: usize, k: Vec<[f32; 4]>) -> Convolution {
        let mut c = Convolution::default();
        c.enabled[i] = true;
        c.filters[i] = Filter { internal: 0, base, width: w, height: h, k, column: Vec::new() };
        c
    }

    #[test]
    fn reduce_shrinks_and_sums() {
        let c = with_filter(0, FilterBase::Rgba, 3, 1, vec![[1.0; 4], [2.0; 4], [3.0; 4]]);
        let img: Vec<[f32; 4]> = (0..5).map(|i| [i as f32; 4]).collect();
        let (w, h, out) = c.convolve(Dims::One, 5, 1, &img).unwrap();
        assert_eq!((w, h), (3, 1));
        // 0·1 + 1·2 + 2·3 = 8, then 14, 20.
        assert_eq!(out.iter().map(|p| p[0]).collect::<Vec<_>>(), vec![8.0, 14.0, 20.0]);
        assert!(c.convolve(Dims::Two, 5, 1, &img).is_none(), "1D filters leave 2D images");
    }

    #[test]
    fn borders_keep_the_size() {
        let mut c = with_filter(0, FilterBase::Alpha, 3, 1, vec![[1.0; 4]; 3]);
        let img: Vec<[f32; 4]> = (0..3).map(|i| [i as f32 + 1.0; 4]).collect();
        c.params[0].border_mode = gl::REPLICATE_BORDER;
        let (_, _, out) = c.convolve(Dims::One, 3, 1, &img).unwrap();
        // A: 1+1+2, 1+2+3, 2+3+3; R, G, B are the source's.
        assert_eq!(out.iter().map(|p| p[3]).collect::<Vec<_>>(), vec![4.0, 6.0, 8.0]);
        assert_eq!(out[0][0], 1.0);
        c.params[0].border_mode = gl::CONSTANT_BORDER;
        c.params[0].border_color = [0.0, 0.0, 0.0, 10.0];
        let (_, _, out) = c.convolve(Dims::One, 3, 1, &img).unwrap();
        assert_eq!(out.iter().map(|p| p[3]).collect::<Vec<_>>(), vec![13.0, 6.0, 15.0]);
    }

    #[test]
    fn reduce_past_the_image_is_empty() {
        let c = with_filter(1, FilterBase::Rgba, 3, 3, vec![[1.0; 4]; 9]);
        assert_eq!(c.size(Dims::Two, 2, 5), (0, 0));
        assert_eq!(c.size(Dims::Two, 4, 5), (2, 3));
    }
}
