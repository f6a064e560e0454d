//! Token families of the pixel path (glPixelTransfer, glPixelMap, glCopyPixels), for
//! [`crate::typed`].

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// glPixelTransfer's real-valued parameters (GL 2.1 table 3.2).
    PixelTransferParam {
        /// GL_RED_SCALE.
        RedScale = gl::RED_SCALE,
        /// GL_GREEN_SCALE.
        GreenScale = gl::GREEN_SCALE,
        /// GL_BLUE_SCALE.
        BlueScale = gl::BLUE_SCALE,
        /// GL_ALPHA_SCALE.
        AlphaScale = gl::ALPHA_SCALE,
        /// GL_DEPTH_SCALE.
        DepthScale = gl::DEPTH_SCALE,
        /// GL_RED_BIAS.
        RedBias = gl::RED_BIAS,
        /// GL_GREEN_BIAS.
        GreenBias = gl::GREEN_BIAS,
        /// GL_BLUE_BIAS.
        BlueBias = gl::BLUE_BIAS,
        /// GL_ALPHA_BIAS.
        AlphaBias = gl::ALPHA_BIAS,
        /// GL_DEPTH_BIAS.
        DepthBias = gl::DEPTH_BIAS,
    }
}

gl_enum! {
    /// glPixelTransfer's integer parameters.
    PixelTransferIndex {
        /// GL_INDEX_SHIFT.
        IndexShift = gl::INDEX_SHIFT,
        /// GL_INDEX_OFFSET.
        IndexOffset = gl::INDEX_OFFSET,
    }
}

gl_enum! {
    /// glPixelTransfer's boolean parameters.
    PixelTransferFlag {
        /// GL_MAP_COLOR.
        MapColor = gl::MAP_COLOR,
        /// GL_MAP_STENCIL.
        MapStencil = gl::MAP_STENCIL,
    }
}

gl_enum! {
    /// The pixel maps of glPixelMap / glGetPixelMap.
    PixelMapName {
        /// GL_PIXEL_MAP_I_TO_I.
        IToI = gl::PIXEL_MAP_I_TO_I,
        /// GL_PIXEL_MAP_S_TO_S.
        SToS = gl::PIXEL_MAP_S_TO_S,
        /// GL_PIXEL_MAP_I_TO_R.
        IToR = gl::PIXEL_MAP_I_TO_R,
        /// GL_PIXEL_MAP_I_TO_G.
        IToG = gl::PIXEL_MAP_I_TO_G,
        /// GL_PIXEL_MAP_I_TO_B.
        IToB = gl::PIXEL_MAP_I_TO_B,
        /// GL_PIXEL_MAP_I_TO_A.
        IToA = gl::PIXEL_MAP_I_TO_A,
        /// GL_PIXEL_MAP_R_TO_R.
        RToR = gl::PIXEL_MAP_R_TO_R,
        /// GL_PIXEL_MAP_G_TO_G.
        GToG = gl::PIXEL_MAP_G_TO_G,
        /// GL_PIXEL_MAP_B_TO_B.
        BToB = gl::PIXEL_MAP_B_TO_B,
        /// GL_PIXEL_MAP_A_TO_A.
        AToA = gl::PIXEL_MAP_A_TO_A,
    }
}

gl_enum! {
    /// glCopyPixels' buffer.
    CopyPixelsType {
        /// GL_COLOR.
        Color = gl::COLOR,
        /// GL_DEPTH (reported: not implemented).
        Depth = gl::DEPTH,
        /// GL_STENCIL (reported: not implemented).
        Stencil = gl::STENCIL,
    }
}
