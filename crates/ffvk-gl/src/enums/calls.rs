//! Token families of the calls beyond texturing and raster state, for [`crate::typed`]:
//! client arrays, display-list modes, hints, light and material parameters, pixel store,
//! index types, framebuffer objects, and the glClear/glPushAttrib bit masks.

use super::{ColorMaterialMode, UnknownEnum};
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// glEnableClientState/glDisableClientState's client arrays (INDEX is accepted for
    /// ported code and ignored: ffvk has no colour-index mode).
    ClientArray {
        /// GL_VERTEX_ARRAY.
        VertexArray = gl::VERTEX_ARRAY,
        /// GL_NORMAL_ARRAY.
        NormalArray = gl::NORMAL_ARRAY,
        /// GL_COLOR_ARRAY.
        ColorArray = gl::COLOR_ARRAY,
        /// GL_TEXTURE_COORD_ARRAY (of the client-active unit).
        TextureCoordArray = gl::TEXTURE_COORD_ARRAY,
        /// GL_INDEX_ARRAY (accepted, ignored).
        IndexArray = gl::INDEX_ARRAY,
        /// GL_EDGE_FLAG_ARRAY.
        EdgeFlagArray = gl::EDGE_FLAG_ARRAY,
        /// GL_SECONDARY_COLOR_ARRAY (GL 1.4).
        SecondaryColorArray = gl::SECONDARY_COLOR_ARRAY,
        /// GL_FOG_COORDINATE_ARRAY (GL 1.4).
        FogCoordArray = gl::FOG_COORDINATE_ARRAY,
    }
}

gl_enum! {
    /// glNewList's modes.
    ListMode {
        /// GL_COMPILE.
        Compile = gl::COMPILE,
        /// GL_COMPILE_AND_EXECUTE.
        CompileAndExecute = gl::COMPILE_AND_EXECUTE,
    }
}

gl_enum! {
    /// glHint's targets (accepted; no effect on ffvk's output).
    HintTarget {
        /// GL_PERSPECTIVE_CORRECTION_HINT.
        PerspectiveCorrectionHint = gl::PERSPECTIVE_CORRECTION_HINT,
        /// GL_POINT_SMOOTH_HINT.
        PointSmoothHint = gl::POINT_SMOOTH_HINT,
        /// GL_LINE_SMOOTH_HINT.
        LineSmoothHint = gl::LINE_SMOOTH_HINT,
        /// GL_POLYGON_SMOOTH_HINT.
        PolygonSmoothHint = gl::POLYGON_SMOOTH_HINT,
        /// GL_FOG_HINT.
        FogHint = gl::FOG_HINT,
        /// GL_GENERATE_MIPMAP_HINT.
        GenerateMipmapHint = gl::GENERATE_MIPMAP_HINT,
    }
}

gl_enum! {
    /// glHint's modes.
    HintMode {
        /// GL_FASTEST.
        Fastest = gl::FASTEST,
        /// GL_NICEST.
        Nicest = gl::NICEST,
        /// GL_DONT_CARE (GL's default).
        DontCare = gl::DONT_CARE,
    }
}

gl_enum! {
    /// glLightfv's four-component parameters.
    LightVecParam {
        /// GL_AMBIENT.
        Ambient = gl::AMBIENT,
        /// GL_DIFFUSE.
        Diffuse = gl::DIFFUSE,
        /// GL_SPECULAR.
        Specular = gl::SPECULAR,
        /// GL_POSITION (transformed by the modelview current at the call).
        Position = gl::POSITION,
    }
}

gl_enum! {
    /// glLightf's scalar parameters.
    LightScalarParam {
        /// GL_SPOT_EXPONENT (0–128).
        SpotExponent = gl::SPOT_EXPONENT,
        /// GL_SPOT_CUTOFF (0–90, or 180).
        SpotCutoff = gl::SPOT_CUTOFF,
        /// GL_CONSTANT_ATTENUATION.
        ConstantAttenuation = gl::CONSTANT_ATTENUATION,
        /// GL_LINEAR_ATTENUATION.
        LinearAttenuation = gl::LINEAR_ATTENUATION,
        /// GL_QUADRATIC_ATTENUATION.
        QuadraticAttenuation = gl::QUADRATIC_ATTENUATION,
    }
}

/// glMaterialfv's colour parameters: the same tokens as glColorMaterial's modes.
pub type MaterialColor = ColorMaterialMode;

gl_enum! {
    /// GL_LIGHT_MODEL_COLOR_CONTROL values.
    ColorControl {
        /// GL_SINGLE_COLOR (GL's default).
        SingleColor = gl::SINGLE_COLOR,
        /// GL_SEPARATE_SPECULAR_COLOR.
        SeparateSpecularColor = gl::SEPARATE_SPECULAR_COLOR,
    }
}

gl_enum! {
    /// glPixelStorei's parameters. SWAP_BYTES and LSB_FIRST set to true are reported as
    /// not implemented; IMAGE_HEIGHT and SKIP_IMAGES only matter for 3D images, which
    /// ffvk does not have, and are accepted without effect.
    PixelStoreParam {
        /// GL_UNPACK_ALIGNMENT.
        UnpackAlignment = gl::UNPACK_ALIGNMENT,
        /// GL_UNPACK_ROW_LENGTH.
        UnpackRowLength = gl::UNPACK_ROW_LENGTH,
        /// GL_UNPACK_SKIP_ROWS.
        UnpackSkipRows = gl::UNPACK_SKIP_ROWS,
        /// GL_UNPACK_SKIP_PIXELS.
        UnpackSkipPixels = gl::UNPACK_SKIP_PIXELS,
        /// GL_UNPACK_SWAP_BYTES.
        UnpackSwapBytes = gl::UNPACK_SWAP_BYTES,
        /// GL_UNPACK_LSB_FIRST.
        UnpackLsbFirst = gl::UNPACK_LSB_FIRST,
        /// GL_PACK_ALIGNMENT.
        PackAlignment = gl::PACK_ALIGNMENT,
        /// GL_PACK_ROW_LENGTH.
        PackRowLength = gl::PACK_ROW_LENGTH,
        /// GL_PACK_SKIP_ROWS.
        PackSkipRows = gl::PACK_SKIP_ROWS,
        /// GL_PACK_SKIP_PIXELS.
        PackSkipPixels = gl::PACK_SKIP_PIXELS,
        /// GL_PACK_SWAP_BYTES.
        PackSwapBytes = gl::PACK_SWAP_BYTES,
        /// GL_PACK_LSB_FIRST.
        PackLsbFirst = gl::PACK_LSB_FIRST,
        /// GL_UNPACK_IMAGE_HEIGHT (accepted, no effect).
        UnpackImageHeight = gl::UNPACK_IMAGE_HEIGHT,
        /// GL_UNPACK_SKIP_IMAGES (accepted, no effect).
        UnpackSkipImages = gl::UNPACK_SKIP_IMAGES,
        /// GL_PACK_IMAGE_HEIGHT (accepted, no effect).
        PackImageHeight = gl::PACK_IMAGE_HEIGHT,
        /// GL_PACK_SKIP_IMAGES (accepted, no effect).
        PackSkipImages = gl::PACK_SKIP_IMAGES,
    }
}

gl_enum! {
    /// glDrawElements's index types.
    IndexType {
        /// GL_UNSIGNED_BYTE.
        UnsignedByte = gl::UNSIGNED_BYTE,
        /// GL_UNSIGNED_SHORT.
        UnsignedShort = gl::UNSIGNED_SHORT,
        /// GL_UNSIGNED_INT.
        UnsignedInt = gl::UNSIGNED_INT,
    }
}

gl_enum! {
    /// glGetTexLevelParameteriv's parameters.
    TexLevelParam {
        /// GL_TEXTURE_WIDTH.
        TextureWidth = gl::TEXTURE_WIDTH,
        /// GL_TEXTURE_HEIGHT.
        TextureHeight = gl::TEXTURE_HEIGHT,
        /// GL_TEXTURE_DEPTH.
        TextureDepth = gl::TEXTURE_DEPTH,
        /// GL_TEXTURE_INTERNAL_FORMAT (GL_TEXTURE_COMPONENTS).
        TextureInternalFormat = gl::TEXTURE_INTERNAL_FORMAT,
        /// GL_TEXTURE_BORDER.
        TextureBorder = gl::TEXTURE_BORDER,
    }
}

gl_enum! {
    /// glGetFramebufferAttachmentParameteriv's parameters.
    FramebufferAttachmentParam {
        /// GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE.
        ObjectType = crate::fbquery::OBJECT_TYPE,
        /// GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME.
        ObjectName = crate::fbquery::OBJECT_NAME,
        /// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL.
        TextureLevel = crate::fbquery::TEXTURE_LEVEL,
        /// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE.
        TextureCubeMapFace = crate::fbquery::TEXTURE_CUBE_MAP_FACE,
        /// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET.
        Texture3dZoffset = crate::fbquery::TEXTURE_3D_ZOFFSET,
    }
}

gl_enum! {
    /// Framebuffer binding points (glBindFramebuffer and the attachment calls).
    FramebufferTarget {
        /// GL_FRAMEBUFFER (draw and read).
        Framebuffer = gl::FRAMEBUFFER,
        /// GL_DRAW_FRAMEBUFFER.
        DrawFramebuffer = gl::DRAW_FRAMEBUFFER,
        /// GL_READ_FRAMEBUFFER.
        ReadFramebuffer = gl::READ_FRAMEBUFFER,
    }
}

gl_enum! {
    /// Framebuffer attachment points. GL_DEPTH_STENCIL_ATTACHMENT is a renderbuffer
    /// attachment only (glFramebufferTexture2D records INVALID_ENUM for it).
    Attachment {
        /// GL_COLOR_ATTACHMENT0 (ffvk's one colour attachment).
        ColorAttachment0 = gl::COLOR_ATTACHMENT0,
        /// GL_DEPTH_ATTACHMENT.
        DepthAttachment = gl::DEPTH_ATTACHMENT,
        /// GL_STENCIL_ATTACHMENT.
        StencilAttachment = gl::STENCIL_ATTACHMENT,
        /// GL_DEPTH_STENCIL_ATTACHMENT.
        DepthStencilAttachment = gl::DEPTH_STENCIL_ATTACHMENT,
    }
}

gl_enum! {
    /// glBindRenderbuffer's target.
    RenderbufferTarget {
        /// GL_RENDERBUFFER.
        Renderbuffer = gl::RENDERBUFFER,
    }
}

gl_enum! {
    /// glRenderbufferStorage's internal formats (colour and depth).
    RenderbufferFormat {
        /// GL_RGB.
        Rgb = gl::RGB,
        /// GL_RGBA.
        Rgba = gl::RGBA,
        /// GL_RGB8.
        Rgb8 = gl::RGB8,
        /// GL_RGBA8.
        Rgba8 = gl::RGBA8,
        /// GL_DEPTH_COMPONENT.
        DepthComponent = gl::DEPTH_COMPONENT,
        /// GL_DEPTH_COMPONENT16.
        DepthComponent16 = gl::DEPTH_COMPONENT16,
        /// GL_DEPTH_COMPONENT24.
        DepthComponent24 = gl::DEPTH_COMPONENT24,
        /// GL_DEPTH_COMPONENT32.
        DepthComponent32 = gl::DEPTH_COMPONENT32,
    }
}

gl_enum! {
    /// glCheckFramebufferStatus's results.
    FramebufferStatus {
        /// GL_FRAMEBUFFER_COMPLETE.
        FramebufferComplete = gl::FRAMEBUFFER_COMPLETE,
        /// GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT.
        FramebufferIncompleteAttachment = gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT,
        /// GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT.
        FramebufferIncompleteMissingAttachment = gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
        /// GL_FRAMEBUFFER_UNSUPPORTED.
        FramebufferUnsupported = gl::FRAMEBUFFER_UNSUPPORTED,
    }
}

/// Declares a GLbitfield newtype with named bits, `|`, `gl()` and `contains`.
macro_rules! gl_bits {
    ($(#[$doc:meta])* $name:ident { $($(#[$bdoc:meta])* $bit:ident = $value:expr),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
        pub struct $name(GLenum);

        impl $name {
            $($(#[$bdoc])* pub const $bit: Self = Self($value);)+

            /// No bits.
            pub const fn empty() -> Self {
                Self(0)
            }

            /// The GL bit mask.
            pub const fn gl(self) -> GLenum {
                self.0
            }

            /// Whether every bit of `other` is set in `self`.
            pub const fn contains(self, other: Self) -> bool {
                self.0 & other.0 == other.0
            }
        }

        impl std::ops::BitOr for $name {
            type Output = Self;

            fn bitor(self, rhs: Self) -> Self {
                Self(self.0 | rhs.0)
            }
        }

        impl std::ops::BitOrAssign for $name {
            fn bitor_assign(&mut self, rhs: Self) {
                self.0 |= rhs.0;
            }
        }

        impl From<$name> for GLenum {
            fn from(value: $name) -> GLenum {
                value.gl()
            }
        }
    };
}

gl_bits! {
    /// glClear's buffer bits (`ClearMask::COLOR_BUFFER_BIT | ClearMask::DEPTH_BUFFER_BIT`).
    ClearMask {
        /// GL_COLOR_BUFFER_BIT.
        COLOR_BUFFER_BIT = gl::COLOR_BUFFER_BIT,
        /// GL_DEPTH_BUFFER_BIT.
        DEPTH_BUFFER_BIT = gl::DEPTH_BUFFER_BIT,
        /// GL_STENCIL_BUFFER_BIT.
        STENCIL_BUFFER_BIT = gl::STENCIL_BUFFER_BIT,
        /// GL_ACCUM_BUFFER_BIT.
        ACCUM_BUFFER_BIT = gl::ACCUM_BUFFER_BIT,
    }
}

gl_bits! {
    /// glPushAttrib's attribute-group bits.
    AttribMask {
        /// GL_CURRENT_BIT.
        CURRENT_BIT = gl::CURRENT_BIT,
        /// GL_POINT_BIT.
        POINT_BIT = gl::POINT_BIT,
        /// GL_LINE_BIT.
        LINE_BIT = gl::LINE_BIT,
        /// GL_POLYGON_BIT.
        POLYGON_BIT = gl::POLYGON_BIT,
        /// GL_POLYGON_STIPPLE_BIT.
        POLYGON_STIPPLE_BIT = gl::POLYGON_STIPPLE_BIT,
        /// GL_PIXEL_MODE_BIT.
        PIXEL_MODE_BIT = gl::PIXEL_MODE_BIT,
        /// GL_LIGHTING_BIT.
        LIGHTING_BIT = gl::LIGHTING_BIT,
        /// GL_FOG_BIT.
        FOG_BIT = gl::FOG_BIT,
        /// GL_DEPTH_BUFFER_BIT.
        DEPTH_BUFFER_BIT = gl::DEPTH_BUFFER_BIT,
        /// GL_ACCUM_BUFFER_BIT.
        ACCUM_BUFFER_BIT = gl::ACCUM_BUFFER_BIT,
        /// GL_STENCIL_BUFFER_BIT.
        STENCIL_BUFFER_BIT = gl::STENCIL_BUFFER_BIT,
        /// GL_VIEWPORT_BIT.
        VIEWPORT_BIT = gl::VIEWPORT_BIT,
        /// GL_TRANSFORM_BIT.
        TRANSFORM_BIT = gl::TRANSFORM_BIT,
        /// GL_ENABLE_BIT.
        ENABLE_BIT = gl::ENABLE_BIT,
        /// GL_COLOR_BUFFER_BIT.
        COLOR_BUFFER_BIT = gl::COLOR_BUFFER_BIT,
        /// GL_HINT_BIT.
        HINT_BIT = gl::HINT_BIT,
        /// GL_EVAL_BIT.
        EVAL_BIT = gl::EVAL_BIT,
        /// GL_LIST_BIT.
        LIST_BIT = gl::LIST_BIT,
        /// GL_TEXTURE_BIT.
        TEXTURE_BIT = gl::TEXTURE_BIT,
        /// GL_SCISSOR_BIT.
        SCISSOR_BIT = gl::SCISSOR_BIT,
        /// GL_ALL_ATTRIB_BITS.
        ALL_ATTRIB_BITS = gl::ALL_ATTRIB_BITS,
    }
}

gl_enum! {
    /// GL_FOG_MODE's values.
    FogMode {
        /// GL_LINEAR: f = (end − c) / (end − start).
        Linear = gl::LINEAR,
        /// GL_EXP: f = exp(−density·c) (GL's initial mode).
        Exp = gl::EXP,
        /// GL_EXP2: f = exp(−(density·c)²).
        Exp2 = gl::EXP2,
    }
}

gl_enum! {
    /// GL_FOG_COORDINATE_SOURCE's values (GL 1.4).
    FogCoordSource {
        /// GL_FOG_COORDINATE: the per-vertex fog coordinate.
        FogCoordinate = gl::FOG_COORDINATE,
        /// GL_FRAGMENT_DEPTH: the eye-space distance (GL's initial source).
        FragmentDepth = gl::FRAGMENT_DEPTH,
    }
}

gl_enum! {
    /// GL_FOG_DISTANCE_MODE_NV's values (NV_fog_distance): how the fog distance of
    /// GL_FRAGMENT_DEPTH is measured from the eye-space position.
    #[derive(Default)]
    FogDistanceMode {
        /// GL_EYE_RADIAL_NV: the distance to the eye, |(x, y, z)|.
        EyeRadial = gl::EYE_RADIAL_NV,
        /// GL_EYE_PLANE: the signed distance to the eye plane, taken as z itself (Mesa's
        /// reading: negative in front of the eye, so LINEAR fog from a positive start
        /// leaves such geometry unfogged).
        EyePlane = gl::EYE_PLANE,
        /// GL_EYE_PLANE_ABSOLUTE_NV: |z| (the extension's, and Mesa's, initial mode).
        #[default]
        EyePlaneAbsolute = gl::EYE_PLANE_ABSOLUTE_NV,
    }
}

// ---- small state completeness (index arrays, client attribute stack) --------------------

gl_enum! {
    /// glIndexPointer's component types (GL 2.1 table 2.4).
    IndexArrayType {
        /// GL_UNSIGNED_BYTE.
        UnsignedByte = gl::UNSIGNED_BYTE,
        /// GL_SHORT.
        Short = gl::SHORT,
        /// GL_INT.
        Int = gl::INT,
        /// GL_FLOAT.
        Float = gl::FLOAT,
        /// GL_DOUBLE.
        Double = gl::DOUBLE,
    }
}

gl_bits! {
    /// glPushClientAttrib's attribute-group bits.
    ClientAttribMask {
        /// GL_CLIENT_PIXEL_STORE_BIT.
        CLIENT_PIXEL_STORE_BIT = gl::CLIENT_PIXEL_STORE_BIT,
        /// GL_CLIENT_VERTEX_ARRAY_BIT.
        CLIENT_VERTEX_ARRAY_BIT = gl::CLIENT_VERTEX_ARRAY_BIT,
    }
}

gl_bits! {
    /// glMapBufferRange's access bits (ARB_map_buffer_range).
    MapAccess {
        /// GL_MAP_READ_BIT.
        MAP_READ_BIT = gl::MAP_READ_BIT,
        /// GL_MAP_WRITE_BIT.
        MAP_WRITE_BIT = gl::MAP_WRITE_BIT,
        /// GL_MAP_INVALIDATE_RANGE_BIT.
        MAP_INVALIDATE_RANGE_BIT = gl::MAP_INVALIDATE_RANGE_BIT,
        /// GL_MAP_INVALIDATE_BUFFER_BIT.
        MAP_INVALIDATE_BUFFER_BIT = gl::MAP_INVALIDATE_BUFFER_BIT,
        /// GL_MAP_FLUSH_EXPLICIT_BIT.
        MAP_FLUSH_EXPLICIT_BIT = gl::MAP_FLUSH_EXPLICIT_BIT,
        /// GL_MAP_UNSYNCHRONIZED_BIT.
        MAP_UNSYNCHRONIZED_BIT = gl::MAP_UNSYNCHRONIZED_BIT,
    }
}
