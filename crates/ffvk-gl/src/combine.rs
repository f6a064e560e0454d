//! GL_COMBINE state of a texture unit (GL 2.1 §3.8.13, tables 3.23–3.24, with
//! ARB_texture_env_crossbar, EXT/ARB_texture_env_dot3, ATI_texture_env_combine3 and
//! NV_texture_env_combine4 as Mesa exposes them): its glTexEnv validation, its glGetTexEnv
//! values and its shader key.

use crate::consts as gl;
use crate::enums::{CombineFunc, CombineOperand, CombineSource, EnvMode};
use crate::state::TexUnit;
use crate::GLenum;

/// The combiner state of one texture unit (TEXTURE_BIT, part of the unit's environment).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    /// GL_COMBINE_RGB.
    pub rgb: CombineFunc,
    /// GL_COMBINE_ALPHA.
    pub alpha: CombineFunc,
    /// GL_SOURCE0..2_RGB and GL_SOURCE3_RGB_NV.
    pub src_rgb: [CombineSource; 4],
    /// GL_SOURCE0..2_ALPHA and GL_SOURCE3_ALPHA_NV.
    pub src_alpha: [CombineSource; 4],
    /// GL_OPERAND0..2_RGB and GL_OPERAND3_RGB_NV.
    pub op_rgb: [CombineOperand; 4],
    /// GL_OPERAND0..2_ALPHA and GL_OPERAND3_ALPHA_NV (alpha operands only).
    pub op_alpha: [CombineOperand; 4],
    /// GL_RGB_SCALE: 1, 2 or 4.
    pub rgb_scale: f32,
    /// GL_ALPHA_SCALE: 1, 2 or 4.
    pub alpha_scale: f32,
}

impl Default for Combine {
    /// GL's initial values (GL 2.1 table 6.21; the fourth argument's, which the extension
    /// leaves to the implementation, as llvmpipe reports them: the third's).
    fn default() -> Self {
        use CombineOperand::{SrcAlpha, SrcColor};
        use CombineSource::{Constant, Previous, Texture};
        Self {
            rgb: CombineFunc::Modulate,
            alpha: CombineFunc::Modulate,
            src_rgb: [Texture, Previous, Constant, Constant],
            src_alpha: [Texture, Previous, Constant, Constant],
            op_rgb: [SrcColor, SrcColor, SrcAlpha, SrcAlpha],
            op_alpha: [SrcAlpha; 4],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}

/// What the generated code needs of a unit's combiner: functions, the arguments they read
/// (unread ones are normalised away so equal programs share a shader), whether ADD and
/// ADD_SIGNED take four arguments (COMBINE4_NV) and the scales as shifts (0, 1, 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CombineKey {
    /// RGB function.
    pub rgb: CombineFunc,
    /// Alpha function (REPLACE of ZERO under DOT3_RGBA, which writes alpha itself).
    pub alpha: CombineFunc,
    /// RGB sources.
    pub src_rgb: [CombineSource; 4],
    /// RGB operands.
    pub op_rgb: [CombineOperand; 4],
    /// Alpha sources.
    pub src_alpha: [CombineSource; 4],
    /// Alpha operands.
    pub op_alpha: [CombineOperand; 4],
    /// TEXTURE_ENV_MODE is COMBINE4_NV and one of the functions is ADD or ADD_SIGNED
    /// (the other functions read their arguments as under COMBINE, as Mesa's).
    pub four: bool,
    /// log2 of RGB_SCALE (0 for the EXT DOT3 functions, which do not scale).
    pub rgb_shift: u8,
    /// log2 of ALPHA_SCALE (0 under DOT3_RGBA_EXT, whose alpha is the unscaled dot product,
    /// as llvmpipe draws it).
    pub alpha_shift: u8,
}

impl Default for CombineKey {
    fn default() -> Self {
        Combine::default().key(false)
    }
}

fn shift(scale: f32) -> u8 {
    if scale == 4.0 {
        2
    } else if scale == 2.0 {
        1
    } else {
        0
    }
}

impl Combine {
    /// The shader key of this state, under COMBINE4_NV when `four`.
    pub fn key(&self, four: bool) -> CombineKey {
        let products = |f: CombineFunc| four && matches!(f, CombineFunc::Add | CombineFunc::AddSigned);
        let norm = |f: CombineFunc, src: [CombineSource; 4], op: [CombineOperand; 4], unread: CombineOperand| {
            let n = if products(f) { 4 } else { f.args() };
            (
                std::array::from_fn(|i| if i < n { src[i] } else { CombineSource::Zero }),
                std::array::from_fn(|i| if i < n { op[i] } else { unread }),
            )
        };
        let (src_rgb, op_rgb) = norm(self.rgb, self.src_rgb, self.op_rgb, CombineOperand::SrcColor);
        let alpha = if self.rgb.is_dot3_rgba() { CombineFunc::Replace } else { self.alpha };
        let (mut src_alpha, op_alpha) = norm(alpha, self.src_alpha, self.op_alpha, CombineOperand::SrcAlpha);
        if self.rgb.is_dot3_rgba() {
            src_alpha[0] = CombineSource::Zero;
        }
        let ext_dot3 = matches!(self.rgb, CombineFunc::Dot3RgbExt | CombineFunc::Dot3RgbaExt);
        CombineKey {
            rgb: self.rgb,
            alpha,
            src_rgb,
            op_rgb,
            src_alpha,
            op_alpha,
            four: products(self.rgb) || products(alpha),
            rgb_shift: if ext_dot3 { 0 } else { shift(self.rgb_scale) },
            alpha_shift: if self.rgb == CombineFunc::Dot3RgbaExt { 0 } else { shift(self.alpha_scale) },
        }
    }
}

/// Index of SOURCEn_x / OPERANDn_x (n = 3: NV_texture_env_combine4's, whose tokens follow
/// the others) and whether it is the alpha one.
fn slot(pname: GLenum, rgb0: GLenum, alpha0: GLenum) -> Option<(usize, bool)> {
    match pname {
        p if (rgb0..rgb0 + 4).contains(&p) => Some(((p - rgb0) as usize, false)),
        p if (alpha0..alpha0 + 4).contains(&p) => Some(((p - alpha0) as usize, true)),
        _ => None,
    }
}

/// glTexEnv(TEXTURE_ENV, pname) for a combiner pname: `None` when `pname` is not one,
/// else the call's error (Mesa's checks: INVALID_ENUM for a bad token, INVALID_VALUE for
/// a scale other than 1, 2, 4). `e` is the value as an enum, `f` as a float.
pub(crate) fn set(c: &mut Combine, pname: GLenum, e: GLenum, f: f32) -> Option<Option<GLenum>> {
    let bad = Some(Some(gl::INVALID_ENUM));
    match pname {
        gl::COMBINE_RGB | gl::COMBINE_ALPHA => {
            let Ok(func) = CombineFunc::try_from(e) else { return bad };
            if pname == gl::COMBINE_RGB {
                c.rgb = func;
            } else if func.is_dot3() {
                return bad;
            } else {
                c.alpha = func;
            }
        }
        gl::RGB_SCALE | gl::ALPHA_SCALE => {
            if ![1.0, 2.0, 4.0].contains(&f) {
                return Some(Some(gl::INVALID_VALUE));
            }
            *(if pname == gl::RGB_SCALE { &mut c.rgb_scale } else { &mut c.alpha_scale }) = f;
        }
        p => {
            if let Some((i, alpha)) = slot(p, gl::SOURCE0_RGB, gl::SOURCE0_ALPHA) {
                let Ok(s) = CombineSource::try_from(e) else { return bad };
                *(if alpha { &mut c.src_alpha[i] } else { &mut c.src_rgb[i] }) = s;
            } else if let Some((i, alpha)) = slot(p, gl::OPERAND0_RGB, gl::OPERAND0_ALPHA) {
                let Ok(o) = CombineOperand::try_from(e) else { return bad };
                if alpha && !o.is_alpha() {
                    return bad;
                }
                *(if alpha { &mut c.op_alpha[i] } else { &mut c.op_rgb[i] }) = o;
            } else {
                return None;
            }
        }
    }
    Some(None)
}

/// A glGetTexEnv value: enums (returned as their value), floats, or a colour (which the
/// integer query converts as GL converts colours).
pub(crate) enum EnvValue {
    /// An enum.
    Enum(GLenum),
    /// A float (scales, LOD bias).
    Float(f32),
    /// TEXTURE_ENV_COLOR.
    Color([f32; 4]),
}

/// glGetTexEnv(target, pname) of `unit`, or `None` for INVALID_ENUM.
pub(crate) fn get(unit: &TexUnit, target: GLenum, pname: GLenum) -> Option<EnvValue> {
    let c = &unit.combine;
    let v = match (target, pname) {
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) => EnvValue::Enum(EnvMode::gl(unit.env_mode)),
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR) => EnvValue::Color(unit.env_color),
        (gl::TEXTURE_ENV, gl::COMBINE_RGB) => EnvValue::Enum(c.rgb.gl()),
        (gl::TEXTURE_ENV, gl::COMBINE_ALPHA) => EnvValue::Enum(c.alpha.gl()),
        (gl::TEXTURE_ENV, gl::RGB_SCALE) => EnvValue::Float(c.rgb_scale),
        (gl::TEXTURE_ENV, gl::ALPHA_SCALE) => EnvValue::Float(c.alpha_scale),
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => EnvValue::Float(unit.lod_bias),
        (gl::TEXTURE_ENV, p) => {
            if let Some((i, alpha)) = slot(p, gl::SOURCE0_RGB, gl::SOURCE0_ALPHA) {
                EnvValue::Enum(if alpha { c.src_alpha[i] } else { c.src_rgb[i] }.gl())
            } else if let Some((i, alpha)) = slot(p, gl::OPERAND0_RGB, gl::OPERAND0_ALPHA) {
                EnvValue::Enum(if alpha { c.op_alpha[i] } else { c.op_rgb[i] }.gl())
            } else {
                return None;
            }
        }
        _ => return None,
    };
    Some(v)
}

/// A colour component as glGetTexEnviv returns it (Mesa's FLOAT_TO_INT: truncation).
fn color_to_int(c: f32) -> i32 {
    (2147483647.0 * f64::from(c)) as i32
}

impl EnvValue {
    /// glGetTexEnvfv's values.
    pub(crate) fn floats(&self) -> Vec<f32> {
        match self {
            Self::Enum(e) => vec![*e as f32],
            Self::Float(f) => vec![*f],
            Self::Color(c) => c.to_vec(),
        }
    }

    /// glGetTexEnviv's values.
    pub(crate) fn ints(&self) -> Vec<i32> {
        match self {
            Self::Enum(e) => vec![*e as i32],
            // Mesa truncates (the scales are whole).
            Self::Float(f) => vec![*f as i32],
            Self::Color(c) => c.iter().map(|&v| color_to_int(v)).collect(),
        }
    }
}
