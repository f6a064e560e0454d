//! Token families of buffer objects (GL 1.5), vertex-array layouts, glCallLists and
//! glGetString, for the trait's validation and [`crate::typed`].

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// glBindBuffer's targets (GL 1.5 and GL 2.1's pixel buffers).
    BufferTarget {
        /// GL_ARRAY_BUFFER: vertex-array pointers are offsets into it.
        ArrayBuffer = gl::ARRAY_BUFFER,
        /// GL_ELEMENT_ARRAY_BUFFER: glDrawElements' indices are offsets into it.
        ElementArrayBuffer = gl::ELEMENT_ARRAY_BUFFER,
        /// GL_PIXEL_PACK_BUFFER (GL 2.1).
        PixelPackBuffer = gl::PIXEL_PACK_BUFFER,
        /// GL_PIXEL_UNPACK_BUFFER (GL 2.1).
        PixelUnpackBuffer = gl::PIXEL_UNPACK_BUFFER,
    }
}

gl_enum! {
    /// glBufferData's usage hints.
    BufferUsage {
        /// GL_STREAM_DRAW.
        StreamDraw = gl::STREAM_DRAW,
        /// GL_STREAM_READ.
        StreamRead = gl::STREAM_READ,
        /// GL_STREAM_COPY.
        StreamCopy = gl::STREAM_COPY,
        /// GL_STATIC_DRAW.
        StaticDraw = gl::STATIC_DRAW,
        /// GL_STATIC_READ.
        StaticRead = gl::STATIC_READ,
        /// GL_STATIC_COPY.
        StaticCopy = gl::STATIC_COPY,
        /// GL_DYNAMIC_DRAW.
        DynamicDraw = gl::DYNAMIC_DRAW,
        /// GL_DYNAMIC_READ.
        DynamicRead = gl::DYNAMIC_READ,
        /// GL_DYNAMIC_COPY.
        DynamicCopy = gl::DYNAMIC_COPY,
    }
}

gl_enum! {
    /// glMapBuffer's access.
    BufferAccess {
        /// GL_READ_ONLY.
        ReadOnly = gl::READ_ONLY,
        /// GL_WRITE_ONLY.
        WriteOnly = gl::WRITE_ONLY,
        /// GL_READ_WRITE.
        ReadWrite = gl::READ_WRITE,
    }
}

gl_enum! {
    /// glGetBufferParameteriv's pnames.
    BufferParam {
        /// GL_BUFFER_SIZE.
        Size = gl::BUFFER_SIZE,
        /// GL_BUFFER_USAGE.
        Usage = gl::BUFFER_USAGE,
        /// GL_BUFFER_ACCESS.
        Access = gl::BUFFER_ACCESS,
        /// GL_BUFFER_MAPPED.
        Mapped = gl::BUFFER_MAPPED,
        /// GL_BUFFER_ACCESS_FLAGS (ARB_map_buffer_range).
        AccessFlags = gl::BUFFER_ACCESS_FLAGS,
        /// GL_BUFFER_MAP_OFFSET (ARB_map_buffer_range).
        MapOffset = gl::BUFFER_MAP_OFFSET,
        /// GL_BUFFER_MAP_LENGTH (ARB_map_buffer_range).
        MapLength = gl::BUFFER_MAP_LENGTH,
    }
}

gl_enum! {
    /// Component types of vertex arrays (GL 2.1 table 2.4; each array takes a subset).
    ArrayType {
        /// GL_BYTE.
        Byte = gl::BYTE,
        /// GL_UNSIGNED_BYTE.
        UnsignedByte = gl::UNSIGNED_BYTE,
        /// GL_SHORT.
        Short = gl::SHORT,
        /// GL_UNSIGNED_SHORT.
        UnsignedShort = gl::UNSIGNED_SHORT,
        /// GL_INT.
        Int = gl::INT,
        /// GL_UNSIGNED_INT.
        UnsignedInt = gl::UNSIGNED_INT,
        /// GL_FLOAT.
        Float = gl::FLOAT,
        /// GL_DOUBLE.
        Double = gl::DOUBLE,
    }
}

impl ArrayType {
    /// Bytes of one component.
    pub const fn bytes(self) -> usize {
        match self {
            Self::Byte | Self::UnsignedByte => 1,
            Self::Short | Self::UnsignedShort => 2,
            Self::Int | Self::UnsignedInt | Self::Float => 4,
            Self::Double => 8,
        }
    }

    /// Component `b` (exactly [`Self::bytes`] native-endian bytes) as a float; integers
    /// normalised to [0, 1] / [-1, 1] as GL 2.1 table 2.9 does when `normalise`.
    pub fn decode(self, b: &[u8], normalise: bool) -> f32 {
        let (x, max): (f64, f64) = match self {
            Self::Float => return f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            Self::Double => return f64::from_ne_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32,
            Self::Byte => (f64::from(b[0] as i8), 127.0),
            Self::UnsignedByte => (f64::from(b[0]), 255.0),
            Self::Short => (f64::from(i16::from_ne_bytes([b[0], b[1]])), 32767.0),
            Self::UnsignedShort => (f64::from(u16::from_ne_bytes([b[0], b[1]])), 65535.0),
            Self::Int => (f64::from(i32::from_ne_bytes([b[0], b[1], b[2], b[3]])), 2147483647.0),
            Self::UnsignedInt => (f64::from(u32::from_ne_bytes([b[0], b[1], b[2], b[3]])), 4294967295.0),
        };
        if !normalise {
            return x as f32;
        }
        // Table 2.9: unsigned c/(2^b−1); signed (2c+1)/(2^b−1).
        let signed = matches!(self, Self::Byte | Self::Short | Self::Int);
        if signed {
            ((2.0 * x + 1.0) / (2.0 * max + 1.0)) as f32
        } else {
            (x / max) as f32
        }
    }
}

gl_enum! {
    /// glInterleavedArrays' formats (GL 2.1 table 2.5).
    InterleavedFormat {
        /// GL_V2F.
        V2f = gl::V2F,
        /// GL_V3F.
        V3f = gl::V3F,
        /// GL_C4UB_V2F.
        C4ubV2f = gl::C4UB_V2F,
        /// GL_C4UB_V3F.
        C4ubV3f = gl::C4UB_V3F,
        /// GL_C3F_V3F.
        C3fV3f = gl::C3F_V3F,
        /// GL_N3F_V3F.
        N3fV3f = gl::N3F_V3F,
        /// GL_C4F_N3F_V3F.
        C4fN3fV3f = gl::C4F_N3F_V3F,
        /// GL_T2F_V3F.
        T2fV3f = gl::T2F_V3F,
        /// GL_T4F_V4F.
        T4fV4f = gl::T4F_V4F,
        /// GL_T2F_C4UB_V3F.
        T2fC4ubV3f = gl::T2F_C4UB_V3F,
        /// GL_T2F_C3F_V3F.
        T2fC3fV3f = gl::T2F_C3F_V3F,
        /// GL_T2F_N3F_V3F.
        T2fN3fV3f = gl::T2F_N3F_V3F,
        /// GL_T2F_C4F_N3F_V3F.
        T2fC4fN3fV3f = gl::T2F_C4F_N3F_V3F,
        /// GL_T4F_C4F_N3F_V4F.
        T4fC4fN3fV4f = gl::T4F_C4F_N3F_V4F,
    }
}

/// One interleaved layout: (texcoord size, colour size and whether UNSIGNED_BYTE, normal,
/// vertex size), sizes 0 = absent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interleaved {
    /// Texture-coordinate components.
    pub tex: usize,
    /// Colour components.
    pub color: usize,
    /// Colour is GL_UNSIGNED_BYTE (else FLOAT).
    pub color_ubyte: bool,
    /// Whether a normal is present.
    pub normal: bool,
    /// Vertex components.
    pub vertex: usize,
}

impl Interleaved {
    /// Byte offsets of (colour, normal, vertex) and the packed stride (GL 2.1 table 2.5).
    pub fn offsets(self) -> (usize, usize, usize, usize) {
        let f = 4;
        let pc = self.tex * f;
        let color_bytes = if self.color_ubyte { 4 } else { self.color * f };
        let pn = pc + color_bytes;
        let pv = pn + if self.normal { 3 * f } else { 0 };
        (pc, pn, pv, pv + self.vertex * f)
    }
}

impl InterleavedFormat {
    /// The layout of the format.
    pub fn layout(self) -> Interleaved {
        let l = |tex, color, color_ubyte, normal, vertex| Interleaved { tex, color, color_ubyte, normal, vertex };
        match self {
            Self::V2f => l(0, 0, false, false, 2),
            Self::V3f => l(0, 0, false, false, 3),
            Self::C4ubV2f => l(0, 4, true, false, 2),
            Self::C4ubV3f => l(0, 4, true, false, 3),
            Self::C3fV3f => l(0, 3, false, false, 3),
            Self::N3fV3f => l(0, 0, false, true, 3),
            Self::C4fN3fV3f => l(0, 4, false, true, 3),
            Self::T2fV3f => l(2, 0, false, false, 3),
            Self::T4fV4f => l(4, 0, false, false, 4),
            Self::T2fC4ubV3f => l(2, 4, true, false, 3),
            Self::T2fC3fV3f => l(2, 3, false, false, 3),
            Self::T2fN3fV3f => l(2, 0, false, true, 3),
            Self::T2fC4fN3fV3f => l(2, 4, false, true, 3),
            Self::T4fC4fN3fV4f => l(4, 4, false, true, 4),
        }
    }
}

gl_enum! {
    /// glCallLists' name types.
    ListNameType {
        /// GL_BYTE.
        Byte = gl::BYTE,
        /// GL_UNSIGNED_BYTE.
        UnsignedByte = gl::UNSIGNED_BYTE,
        /// GL_SHORT.
        Short = gl::SHORT,
        /// GL_UNSIGNED_SHORT.
        UnsignedShort = gl::UNSIGNED_SHORT,
        /// GL_INT.
        Int = gl::INT,
        /// GL_UNSIGNED_INT.
        UnsignedInt = gl::UNSIGNED_INT,
        /// GL_FLOAT.
        Float = gl::FLOAT,
        /// GL_2_BYTES (big-endian pairs).
        TwoBytes = gl::_2_BYTES,
        /// GL_3_BYTES.
        ThreeBytes = gl::_3_BYTES,
        /// GL_4_BYTES.
        FourBytes = gl::_4_BYTES,
    }
}

impl ListNameType {
    /// Bytes per name.
    pub const fn bytes(self) -> usize {
        match self {
            Self::Byte | Self::UnsignedByte => 1,
            Self::Short | Self::UnsignedShort | Self::TwoBytes => 2,
            Self::ThreeBytes => 3,
            Self::Int | Self::UnsignedInt | Self::Float | Self::FourBytes => 4,
        }
    }

    /// The first `n` names of `bytes` (fewer when `bytes` is short), as GL 2.1 §5.4 reads
    /// them (the multi-byte forms are big-endian: `(b0 << 8) + b1` …).
    pub fn decode(self, n: usize, bytes: &[u8]) -> Vec<u32> {
        bytes
            .chunks_exact(self.bytes())
            .take(n)
            .map(|b| match self {
                Self::Byte => b[0] as i8 as i32 as u32,
                Self::UnsignedByte => u32::from(b[0]),
                Self::Short => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                Self::UnsignedShort => u32::from(u16::from_ne_bytes([b[0], b[1]])),
                Self::Int | Self::UnsignedInt => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                Self::Float => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
                Self::TwoBytes | Self::ThreeBytes | Self::FourBytes => {
                    b.iter().fold(0u32, |acc, &x| (acc << 8) | u32::from(x))
                }
            })
            .collect()
    }
}

gl_enum! {
    /// glGetString's names.
    StringName {
        /// GL_VENDOR.
        Vendor = gl::VENDOR,
        /// GL_RENDERER.
        Renderer = gl::RENDERER,
        /// GL_VERSION.
        Version = gl::VERSION,
        /// GL_EXTENSIONS.
        Extensions = gl::EXTENSIONS,
        /// GL_SHADING_LANGUAGE_VERSION (GL 2.0).
        ShadingLanguageVersion = gl::SHADING_LANGUAGE_VERSION,
    }
}

gl_enum! {
    /// Types glVertexPointer and glTexCoordPointer take.
    VertexType {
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

gl_enum! {
    /// Types glFogCoordPointer takes (GL 1.4).
    FogCoordType {
        /// GL_FLOAT.
        Float = gl::FLOAT,
        /// GL_DOUBLE.
        Double = gl::DOUBLE,
    }
}

gl_enum! {
    /// Types glNormalPointer takes (integers normalised).
    NormalType {
        /// GL_BYTE.
        Byte = gl::BYTE,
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
