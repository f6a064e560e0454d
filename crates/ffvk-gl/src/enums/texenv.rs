//! Token families of GL_COMBINE (ARB/EXT_texture_env_combine, ARB_texture_env_dot3,
//! ARB_texture_env_crossbar, ATI_texture_env_combine3 and NV_texture_env_combine4, as Mesa
//! exposes them to GL 2.1),
//! and the pnames of the texture queries (glGetTexEnv, glGetTexParameter, glGetTexGen).

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// GL_COMBINE_RGB / GL_COMBINE_ALPHA functions (the DOT3 ones are RGB only).
    CombineFunc {
        /// GL_REPLACE: Arg0.
        Replace = gl::REPLACE,
        /// GL_MODULATE: Arg0·Arg1 (GL's default).
        Modulate = gl::MODULATE,
        /// GL_ADD: Arg0+Arg1.
        Add = gl::ADD,
        /// GL_ADD_SIGNED: Arg0+Arg1−½.
        AddSigned = gl::ADD_SIGNED,
        /// GL_INTERPOLATE: Arg0·Arg2+Arg1·(1−Arg2).
        Interpolate = gl::INTERPOLATE,
        /// GL_SUBTRACT: Arg0−Arg1.
        Subtract = gl::SUBTRACT,
        /// GL_DOT3_RGB: 4·Σ(Arg0−½)(Arg1−½) in R, G and B.
        Dot3Rgb = gl::DOT3_RGB,
        /// GL_DOT3_RGBA: the same in all four channels.
        Dot3Rgba = gl::DOT3_RGBA,
        /// GL_DOT3_RGB_EXT (EXT_texture_env_dot3: RGB_SCALE is not applied).
        Dot3RgbExt = gl::DOT3_RGB_EXT,
        /// GL_DOT3_RGBA_EXT (EXT_texture_env_dot3: neither scale is applied).
        Dot3RgbaExt = gl::DOT3_RGBA_EXT,
        /// GL_MODULATE_ADD_ATI: Arg0·Arg2+Arg1.
        ModulateAddAti = gl::MODULATE_ADD_ATI,
        /// GL_MODULATE_SIGNED_ADD_ATI: Arg0·Arg2+Arg1−½.
        ModulateSignedAddAti = gl::MODULATE_SIGNED_ADD_ATI,
        /// GL_MODULATE_SUBTRACT_ATI: Arg0·Arg2−Arg1.
        ModulateSubtractAti = gl::MODULATE_SUBTRACT_ATI,
    }
}

impl CombineFunc {
    /// A DOT3 function (valid for COMBINE_RGB only).
    pub const fn is_dot3(self) -> bool {
        matches!(self, Self::Dot3Rgb | Self::Dot3Rgba | Self::Dot3RgbExt | Self::Dot3RgbaExt)
    }

    /// A DOT3 function whose result goes to alpha too (COMBINE_ALPHA is ignored).
    pub const fn is_dot3_rgba(self) -> bool {
        matches!(self, Self::Dot3Rgba | Self::Dot3RgbaExt)
    }

    /// How many arguments the function reads.
    pub const fn args(self) -> usize {
        match self {
            Self::Replace => 1,
            Self::Modulate | Self::Add | Self::AddSigned | Self::Subtract => 2,
            Self::Dot3Rgb | Self::Dot3Rgba | Self::Dot3RgbExt | Self::Dot3RgbaExt => 2,
            Self::Interpolate | Self::ModulateAddAti | Self::ModulateSignedAddAti | Self::ModulateSubtractAti => 3,
        }
    }
}

gl_enum! {
    /// GL_SOURCEn_RGB / GL_SOURCEn_ALPHA values.
    CombineSource {
        /// GL_TEXTURE: this unit's texel.
        Texture = gl::TEXTURE,
        /// GL_CONSTANT: this unit's TEXTURE_ENV_COLOR.
        Constant = gl::CONSTANT,
        /// GL_PRIMARY_COLOR: the fragment's colour before texturing.
        PrimaryColor = gl::PRIMARY_COLOR,
        /// GL_PREVIOUS: the previous unit's result.
        Previous = gl::PREVIOUS,
        /// GL_ZERO (ATI_texture_env_combine3).
        Zero = gl::ZERO,
        /// GL_ONE (ATI_texture_env_combine3).
        One = gl::ONE,
        /// GL_TEXTURE0 (ARB_texture_env_crossbar: unit 0's texel).
        Texture0 = gl::TEXTURE0,
        /// GL_TEXTURE1.
        Texture1 = gl::TEXTURE1,
        /// GL_TEXTURE2.
        Texture2 = gl::TEXTURE2,
        /// GL_TEXTURE3.
        Texture3 = gl::TEXTURE3,
        /// GL_TEXTURE4.
        Texture4 = gl::TEXTURE4,
        /// GL_TEXTURE5.
        Texture5 = gl::TEXTURE5,
        /// GL_TEXTURE6.
        Texture6 = gl::TEXTURE6,
        /// GL_TEXTURE7.
        Texture7 = gl::TEXTURE7,
    }
}

impl CombineSource {
    /// The unit a crossbar source (GL_TEXTUREn) reads.
    pub const fn crossbar_unit(self) -> Option<usize> {
        match self {
            Self::Texture0 => Some(0),
            Self::Texture1 => Some(1),
            Self::Texture2 => Some(2),
            Self::Texture3 => Some(3),
            Self::Texture4 => Some(4),
            Self::Texture5 => Some(5),
            Self::Texture6 => Some(6),
            Self::Texture7 => Some(7),
            Self::Texture | Self::Constant | Self::PrimaryColor | Self::Previous | Self::Zero | Self::One => None,
        }
    }
}

gl_enum! {
    /// GL_OPERANDn_RGB / GL_OPERANDn_ALPHA values (the COLOR ones are RGB only).
    CombineOperand {
        /// GL_SRC_COLOR.
        SrcColor = gl::SRC_COLOR,
        /// GL_ONE_MINUS_SRC_COLOR.
        OneMinusSrcColor = gl::ONE_MINUS_SRC_COLOR,
        /// GL_SRC_ALPHA.
        SrcAlpha = gl::SRC_ALPHA,
        /// GL_ONE_MINUS_SRC_ALPHA.
        OneMinusSrcAlpha = gl::ONE_MINUS_SRC_ALPHA,
    }
}

impl CombineOperand {
    /// Valid for an OPERANDn_ALPHA.
    pub const fn is_alpha(self) -> bool {
        matches!(self, Self::SrcAlpha | Self::OneMinusSrcAlpha)
    }
}

gl_enum! {
    /// glGetTexEnv's pnames of GL_TEXTURE_ENV.
    TexEnvParam {
        /// GL_TEXTURE_ENV_MODE.
        EnvMode = gl::TEXTURE_ENV_MODE,
        /// GL_TEXTURE_ENV_COLOR (four values).
        EnvColor = gl::TEXTURE_ENV_COLOR,
        /// GL_COMBINE_RGB.
        CombineRgb = gl::COMBINE_RGB,
        /// GL_COMBINE_ALPHA.
        CombineAlpha = gl::COMBINE_ALPHA,
        /// GL_SOURCE0_RGB.
        Source0Rgb = gl::SOURCE0_RGB,
        /// GL_SOURCE1_RGB.
        Source1Rgb = gl::SOURCE1_RGB,
        /// GL_SOURCE2_RGB.
        Source2Rgb = gl::SOURCE2_RGB,
        /// GL_SOURCE3_RGB_NV (NV_texture_env_combine4).
        Source3RgbNv = gl::SOURCE3_RGB_NV,
        /// GL_SOURCE0_ALPHA.
        Source0Alpha = gl::SOURCE0_ALPHA,
        /// GL_SOURCE1_ALPHA.
        Source1Alpha = gl::SOURCE1_ALPHA,
        /// GL_SOURCE2_ALPHA.
        Source2Alpha = gl::SOURCE2_ALPHA,
        /// GL_SOURCE3_ALPHA_NV.
        Source3AlphaNv = gl::SOURCE3_ALPHA_NV,
        /// GL_OPERAND0_RGB.
        Operand0Rgb = gl::OPERAND0_RGB,
        /// GL_OPERAND1_RGB.
        Operand1Rgb = gl::OPERAND1_RGB,
        /// GL_OPERAND2_RGB.
        Operand2Rgb = gl::OPERAND2_RGB,
        /// GL_OPERAND3_RGB_NV.
        Operand3RgbNv = gl::OPERAND3_RGB_NV,
        /// GL_OPERAND0_ALPHA.
        Operand0Alpha = gl::OPERAND0_ALPHA,
        /// GL_OPERAND1_ALPHA.
        Operand1Alpha = gl::OPERAND1_ALPHA,
        /// GL_OPERAND2_ALPHA.
        Operand2Alpha = gl::OPERAND2_ALPHA,
        /// GL_OPERAND3_ALPHA_NV.
        Operand3AlphaNv = gl::OPERAND3_ALPHA_NV,
        /// GL_RGB_SCALE.
        RgbScale = gl::RGB_SCALE,
        /// GL_ALPHA_SCALE.
        AlphaScale = gl::ALPHA_SCALE,
    }
}

/// One of GL_COMBINE's three arguments, or COMBINE4_NV's fourth (the n of SOURCEn/OPERANDn).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CombineArg {
    /// Arg0.
    Arg0,
    /// Arg1.
    Arg1,
    /// Arg2.
    Arg2,
    /// Arg3 (NV_texture_env_combine4: SOURCE3_RGB_NV, OPERAND3_RGB_NV, ...).
    Arg3,
}

impl CombineArg {
    /// 0, 1, 2 or 3.
    pub const fn index(self) -> u32 {
        self as u32
    }
}

/// GL_RGB_SCALE / GL_ALPHA_SCALE: the only values GL accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CombineScale {
    /// 1.0.
    One,
    /// 2.0.
    Two,
    /// 4.0.
    Four,
}

impl CombineScale {
    /// The value glTexEnvf takes.
    pub const fn value(self) -> f32 {
        match self {
            Self::One => 1.0,
            Self::Two => 2.0,
            Self::Four => 4.0,
        }
    }
}

gl_enum! {
    /// glGetTexParameter's pnames.
    TexParam {
        /// GL_TEXTURE_MIN_FILTER.
        MinFilter = gl::TEXTURE_MIN_FILTER,
        /// GL_TEXTURE_MAG_FILTER.
        MagFilter = gl::TEXTURE_MAG_FILTER,
        /// GL_TEXTURE_WRAP_S.
        WrapS = gl::TEXTURE_WRAP_S,
        /// GL_TEXTURE_WRAP_T.
        WrapT = gl::TEXTURE_WRAP_T,
        /// GL_TEXTURE_WRAP_R.
        WrapR = gl::TEXTURE_WRAP_R,
        /// GL_TEXTURE_BORDER_COLOR (four values).
        BorderColor = gl::TEXTURE_BORDER_COLOR,
        /// GL_TEXTURE_MIN_LOD.
        MinLod = gl::TEXTURE_MIN_LOD,
        /// GL_TEXTURE_MAX_LOD.
        MaxLod = gl::TEXTURE_MAX_LOD,
        /// GL_TEXTURE_BASE_LEVEL.
        BaseLevel = gl::TEXTURE_BASE_LEVEL,
        /// GL_TEXTURE_MAX_LEVEL.
        MaxLevel = gl::TEXTURE_MAX_LEVEL,
        /// GL_TEXTURE_LOD_BIAS.
        LodBias = gl::TEXTURE_LOD_BIAS,
        /// GL_GENERATE_MIPMAP.
        GenerateMipmap = gl::GENERATE_MIPMAP,
        /// GL_TEXTURE_PRIORITY.
        Priority = gl::TEXTURE_PRIORITY,
        /// GL_TEXTURE_RESIDENT.
        Resident = gl::TEXTURE_RESIDENT,
    }
}

gl_enum! {
    /// glGetTexGen's pnames.
    TexGenParam {
        /// GL_TEXTURE_GEN_MODE.
        Mode = gl::TEXTURE_GEN_MODE,
        /// GL_OBJECT_PLANE (four values).
        ObjectPlane = gl::OBJECT_PLANE,
        /// GL_EYE_PLANE (four values, in eye coordinates).
        EyePlane = gl::EYE_PLANE,
    }
}
