//! GL → Vulkan mappings: pure functions over [`ffvk_gl::enums`], one place per decision.
//! Every match is exhaustive with no catch-all arm, so a new GL variant does not compile
//! until its Vulkan meaning is written here.

use ffvk_gl::cmd::{BoundUnit, Prim, RasterState, StencilFace};
use ffvk_gl::enums::{
    BlendEquation, BlendFactor, CompareFunc, Face, FrontFace, LogicOp, MagFilter, MinFilter, PolygonMode, StencilOp,
    Wrap,
};
use ffvk_gl::texture::TexTarget;
use ffvk_vk::{vk, Blend, SamplerDesc};

/// glDepthFunc / glAlphaFunc compare.
pub fn compare(func: CompareFunc) -> vk::CompareOp {
    match func {
        CompareFunc::Never => vk::CompareOp::NEVER,
        CompareFunc::Less => vk::CompareOp::LESS,
        CompareFunc::Equal => vk::CompareOp::EQUAL,
        CompareFunc::LessEqual => vk::CompareOp::LESS_OR_EQUAL,
        CompareFunc::Greater => vk::CompareOp::GREATER,
        CompareFunc::NotEqual => vk::CompareOp::NOT_EQUAL,
        CompareFunc::GreaterEqual => vk::CompareOp::GREATER_OR_EQUAL,
        CompareFunc::Always => vk::CompareOp::ALWAYS,
    }
}

/// glStencilOp operation.
pub fn stencil_op(op: StencilOp) -> vk::StencilOp {
    match op {
        StencilOp::Keep => vk::StencilOp::KEEP,
        StencilOp::Zero => vk::StencilOp::ZERO,
        StencilOp::Replace => vk::StencilOp::REPLACE,
        StencilOp::Incr => vk::StencilOp::INCREMENT_AND_CLAMP,
        StencilOp::Decr => vk::StencilOp::DECREMENT_AND_CLAMP,
        StencilOp::Invert => vk::StencilOp::INVERT,
        StencilOp::IncrWrap => vk::StencilOp::INCREMENT_AND_WRAP,
        StencilOp::DecrWrap => vk::StencilOp::DECREMENT_AND_WRAP,
    }
}

/// Front and back stencil state (masks and reference are dynamic, set per draw state).
pub fn stencil(s: Option<[StencilFace; 2]>) -> Option<[ffvk_vk::StencilFace; 2]> {
    s.map(|faces| {
        faces.map(|f| ffvk_vk::StencilFace {
            fail: stencil_op(f.fail),
            pass: stencil_op(f.pass),
            depth_fail: stencil_op(f.depth_fail),
            compare: compare(f.func),
        })
    })
}

/// glLogicOp operation (GL's names and Vulkan's describe the same bit functions of
/// source s and destination d).
pub fn logic_op(op: LogicOp) -> vk::LogicOp {
    match op {
        LogicOp::Clear => vk::LogicOp::CLEAR,
        LogicOp::And => vk::LogicOp::AND,
        LogicOp::AndReverse => vk::LogicOp::AND_REVERSE,
        LogicOp::Copy => vk::LogicOp::COPY,
        LogicOp::AndInverted => vk::LogicOp::AND_INVERTED,
        LogicOp::Noop => vk::LogicOp::NO_OP,
        LogicOp::Xor => vk::LogicOp::XOR,
        LogicOp::Or => vk::LogicOp::OR,
        LogicOp::Nor => vk::LogicOp::NOR,
        LogicOp::Equiv => vk::LogicOp::EQUIVALENT,
        LogicOp::Invert => vk::LogicOp::INVERT,
        LogicOp::OrReverse => vk::LogicOp::OR_REVERSE,
        LogicOp::CopyInverted => vk::LogicOp::COPY_INVERTED,
        LogicOp::OrInverted => vk::LogicOp::OR_INVERTED,
        LogicOp::Nand => vk::LogicOp::NAND,
        LogicOp::Set => vk::LogicOp::SET,
    }
}

/// glBlendFunc factor.
pub fn blend_factor(f: BlendFactor) -> vk::BlendFactor {
    match f {
        BlendFactor::Zero => vk::BlendFactor::ZERO,
        BlendFactor::One => vk::BlendFactor::ONE,
        BlendFactor::SrcColor => vk::BlendFactor::SRC_COLOR,
        BlendFactor::OneMinusSrcColor => vk::BlendFactor::ONE_MINUS_SRC_COLOR,
        BlendFactor::DstColor => vk::BlendFactor::DST_COLOR,
        BlendFactor::OneMinusDstColor => vk::BlendFactor::ONE_MINUS_DST_COLOR,
        BlendFactor::SrcAlpha => vk::BlendFactor::SRC_ALPHA,
        BlendFactor::OneMinusSrcAlpha => vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
        BlendFactor::DstAlpha => vk::BlendFactor::DST_ALPHA,
        BlendFactor::OneMinusDstAlpha => vk::BlendFactor::ONE_MINUS_DST_ALPHA,
        BlendFactor::SrcAlphaSaturate => vk::BlendFactor::SRC_ALPHA_SATURATE,
        BlendFactor::ConstantColor => vk::BlendFactor::CONSTANT_COLOR,
        BlendFactor::OneMinusConstantColor => vk::BlendFactor::ONE_MINUS_CONSTANT_COLOR,
        BlendFactor::ConstantAlpha => vk::BlendFactor::CONSTANT_ALPHA,
        BlendFactor::OneMinusConstantAlpha => vk::BlendFactor::ONE_MINUS_CONSTANT_ALPHA,
    }
}

/// Blend state.
pub fn blend(b: Option<ffvk_gl::blend::Blend>) -> Option<Blend> {
    b.map(|b| Blend {
        src: blend_factor(b.rgb.0),
        dst: blend_factor(b.rgb.1),
        op: blend_op(b.eq[0]),
        src_alpha: blend_factor(b.alpha.0),
        dst_alpha: blend_factor(b.alpha.1),
        alpha_op: blend_op(b.eq[1]),
        constants: b.constant,
    })
}

/// glPolygonOffset's (units, factor) as `f32` bits → Vulkan's (constant, slope) factors
/// for a depth buffer of `format`. Measured on pixels (tests/tests/blend_offset.rs
/// `offset_units_scale`): llvmpipe's GL (24-bit depth) and lavapipe with a 24-bit unorm
/// buffer offset the same for the same units, while lavapipe's D32_SFLOAT step is half
/// as large (2^(e-24) for depths of exponent e), so there the constant is doubled, which
/// is exact for depths in [0.5, 1) and half GL's offset below. The slope maps 1:1.
pub fn depth_bias([units, factor]: [u32; 2], format: vk::Format) -> [u32; 2] {
    let scale = if matches!(format, vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT) { 2.0 } else { 1.0 };
    [(scale * f32::from_bits(units)).to_bits(), factor]
}

/// glBlendEquation mode.
pub fn blend_op(e: BlendEquation) -> vk::BlendOp {
    match e {
        BlendEquation::Add => vk::BlendOp::ADD,
        BlendEquation::Subtract => vk::BlendOp::SUBTRACT,
        BlendEquation::ReverseSubtract => vk::BlendOp::REVERSE_SUBTRACT,
        BlendEquation::Min => vk::BlendOp::MIN,
        BlendEquation::Max => vk::BlendOp::MAX,
    }
}

/// Cull mode.
pub fn cull(c: Option<Face>) -> vk::CullModeFlags {
    match c {
        None => vk::CullModeFlags::NONE,
        Some(Face::Front) => vk::CullModeFlags::FRONT,
        Some(Face::Back) => vk::CullModeFlags::BACK,
        Some(Face::FrontAndBack) => vk::CullModeFlags::FRONT_AND_BACK,
    }
}

/// GL's front face in Vulkan terms. ffvk renders without a Y flip (GL window row y is
/// framebuffer row y), which mirrors the winding Vulkan sees: GL CCW is Vulkan CLOCKWISE.
pub fn front_face(f: FrontFace) -> vk::FrontFace {
    match f {
        FrontFace::Cw => vk::FrontFace::COUNTER_CLOCKWISE,
        FrontFace::Ccw => vk::FrontFace::CLOCKWISE,
    }
}

/// glPolygonMode (front face's mode; Vulkan has one mode per pipeline).
pub fn polygon_mode(r: &RasterState) -> vk::PolygonMode {
    match r.polygon_mode[0] {
        PolygonMode::Point => vk::PolygonMode::POINT,
        PolygonMode::Line => vk::PolygonMode::LINE,
        PolygonMode::Fill => vk::PolygonMode::FILL,
    }
}

/// Topology of a primitive class.
pub fn topology(p: Prim) -> vk::PrimitiveTopology {
    match p {
        Prim::Triangles => vk::PrimitiveTopology::TRIANGLE_LIST,
        Prim::Lines => vk::PrimitiveTopology::LINE_LIST,
        Prim::LineStrip => vk::PrimitiveTopology::LINE_STRIP,
        Prim::Points => vk::PrimitiveTopology::POINT_LIST,
    }
}

/// Colour write mask.
pub fn color_mask(m: [bool; 4]) -> vk::ColorComponentFlags {
    let mut f = vk::ColorComponentFlags::empty();
    for (on, bit) in m.iter().zip([
        vk::ColorComponentFlags::R,
        vk::ColorComponentFlags::G,
        vk::ColorComponentFlags::B,
        vk::ColorComponentFlags::A,
    ]) {
        if *on {
            f |= bit;
        }
    }
    f
}

/// The filter within a level of a MIN filter.
pub fn min_filter(f: MinFilter) -> vk::Filter {
    match f {
        MinFilter::Nearest | MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear => vk::Filter::NEAREST,
        MinFilter::Linear | MinFilter::LinearMipmapNearest | MinFilter::LinearMipmapLinear => vk::Filter::LINEAR,
    }
}

/// The filter between levels of a MIN filter (NEAREST also for the non-mipmapped
/// filters, whose LOD range is clamped to levelbase).
pub fn mipmap_mode(f: MinFilter) -> vk::SamplerMipmapMode {
    match f {
        MinFilter::NearestMipmapLinear | MinFilter::LinearMipmapLinear => vk::SamplerMipmapMode::LINEAR,
        MinFilter::Nearest | MinFilter::Linear | MinFilter::NearestMipmapNearest | MinFilter::LinearMipmapNearest => {
            vk::SamplerMipmapMode::NEAREST
        }
    }
}

/// The MAG filter.
pub fn mag_filter(f: MagFilter) -> vk::Filter {
    match f {
        MagFilter::Nearest => vk::Filter::NEAREST,
        MagFilter::Linear => vk::Filter::LINEAR,
    }
}

/// Wrap mode; legacy GL_CLAMP becomes CLAMP_TO_BORDER when both filters are linear, else
/// CLAMP_TO_EDGE, with the shader saturating the coordinate (Mesa's lowering). The
/// MIRROR_CLAMP*_EXT modes are mirrored once by the shader (|s|) and then clamp as
/// GL_CLAMP, CLAMP_TO_EDGE and CLAMP_TO_BORDER do (llvmpipe's sampler does the same, so
/// the linear filter reads the border next to s = 0 under MIRROR_CLAMP(_TO_BORDER)).
pub fn address(wrap: Wrap, gl_clamp_border: bool) -> vk::SamplerAddressMode {
    match wrap {
        Wrap::Clamp | Wrap::MirrorClamp if gl_clamp_border => vk::SamplerAddressMode::CLAMP_TO_BORDER,
        Wrap::Clamp | Wrap::MirrorClamp | Wrap::ClampToEdge | Wrap::MirrorClampToEdge => {
            vk::SamplerAddressMode::CLAMP_TO_EDGE
        }
        Wrap::ClampToBorder | Wrap::MirrorClampToBorder => vk::SamplerAddressMode::CLAMP_TO_BORDER,
        Wrap::MirroredRepeat => vk::SamplerAddressMode::MIRRORED_REPEAT,
        Wrap::Repeat => vk::SamplerAddressMode::REPEAT,
    }
}

/// Sampler state of a bound unit. GL's LOD range, bias and border are arbitrary floats;
/// Vulkan's must be finite and in range, so they are clamped where clamping cannot change
/// what is sampled, and the border is kept only when a CLAMP_TO_BORDER address reads it.
pub fn sampler(u: &BoundUnit, max_bias: f32) -> SamplerDesc {
    let p = &u.params;
    let border_clamp = min_filter(p.min_filter) == vk::Filter::LINEAR && mag_filter(p.mag_filter) == vk::Filter::LINEAR;
    let mipmapped = p.mipmapped();
    let mipmap = mipmap_mode(p.min_filter);
    // Without mip-mapping GL samples levelbase only; maxLod 0.25 keeps Vulkan's
    // magnification/minification switch (λ ≤ 0) where GL has it.
    // GL keeps any float here (NaN and infinities included); Vulkan needs finite values
    // in range. Past the level count every LOD samples the last level, so [0, 1000]
    // (VK_LOD_CLAMP_NONE) loses nothing; NaN becomes 0.
    let lod = |v: f32| if v.is_nan() { 0.0 } else { v.clamp(0.0, vk::LOD_CLAMP_NONE) };
    let (min_lod, max_lod) = if mipmapped {
        // The view starts at BASE_LEVEL, so GL's LOD range maps directly.
        (lod(p.min_lod), lod(p.max_lod).max(lod(p.min_lod)))
    } else {
        (0.0, 0.25)
    };
    let bias = p.lod_bias + u.unit_lod_bias;
    let bias = if bias.is_nan() { 0.0 } else { bias.clamp(-max_bias, max_bias) };
    let border = u.levels.format.expand(p.border).map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
    let mut wraps =
        [address(p.wrap[0], border_clamp), address(p.wrap[1], border_clamp), address(p.wrap[2], border_clamp)];
    if u.target == TexTarget::Tex1D {
        // A 1D texture is a 2D image of height 1 read at t = 0.5: T must not reach a border.
        wraps[1] = vk::SamplerAddressMode::CLAMP_TO_EDGE;
        wraps[2] = vk::SamplerAddressMode::CLAMP_TO_EDGE;
    }
    let needs_border = wraps.contains(&vk::SamplerAddressMode::CLAMP_TO_BORDER) && border != [0.0; 4];
    SamplerDesc {
        mag: mag_filter(p.mag_filter),
        min: min_filter(p.min_filter),
        mipmap,
        address: wraps,
        lod_bias: bias.to_bits(),
        min_lod: min_lod.to_bits(),
        max_lod: max_lod.to_bits(),
        border: needs_border.then(|| border.map(f32::to_bits)),
        non_seamless: u.target == TexTarget::CubeMap && !u.seamless,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ffvk_gl::enums::{EnvMode, MinFilter};
    use ffvk_gl::pixels::BaseFormat;
    use ffvk_gl::texture::{Completeness, TexParams};

    fn unit(params: TexParams) -> BoundUnit {
        BoundUnit {
            id: 1,
            target: TexTarget::Tex2D,
            levels: Completeness { base: 0, last: 3, format: BaseFormat::Rgba, size: (8, 8), depth: 1 },
            params,
            env_mode: EnvMode::Modulate,
            combine: None,
            texgen: [None; 4],
            texmat: false,
            unit_lod_bias: 0.0,
            seamless: false,
            polycube: None,
        }
    }

    #[test]
    fn enum_maps_are_one_to_one() {
        let ops: Vec<_> = CompareFunc::ALL.iter().map(|&f| compare(f)).collect();
        assert!(ops.iter().enumerate().all(|(i, a)| ops[i + 1..].iter().all(|b| a != b)));
        assert_eq!(compare(CompareFunc::LessEqual), vk::CompareOp::LESS_OR_EQUAL);
        let fs: Vec<_> = BlendFactor::ALL.iter().map(|&f| blend_factor(f)).collect();
        assert!(fs.iter().enumerate().all(|(i, a)| fs[i + 1..].iter().all(|b| a != b)));
        let ops: Vec<_> = ffvk_gl::enums::BlendEquation::ALL.iter().map(|&e| blend_op(e)).collect();
        assert!(ops.iter().enumerate().all(|(i, a)| ops[i + 1..].iter().all(|b| a != b)));
        assert_eq!(cull(None), vk::CullModeFlags::NONE);
        assert_eq!(cull(Some(Face::Back)), vk::CullModeFlags::BACK);
        // No Y flip: GL's CCW is what Vulkan sees as clockwise.
        assert_eq!(front_face(FrontFace::Ccw), vk::FrontFace::CLOCKWISE);
    }

    #[test]
    fn min_filters_split_into_filter_and_mipmap_mode() {
        use MinFilter::*;
        let want = [
            (Nearest, vk::Filter::NEAREST, vk::SamplerMipmapMode::NEAREST),
            (Linear, vk::Filter::LINEAR, vk::SamplerMipmapMode::NEAREST),
            (NearestMipmapNearest, vk::Filter::NEAREST, vk::SamplerMipmapMode::NEAREST),
            (LinearMipmapNearest, vk::Filter::LINEAR, vk::SamplerMipmapMode::NEAREST),
            (NearestMipmapLinear, vk::Filter::NEAREST, vk::SamplerMipmapMode::LINEAR),
            (LinearMipmapLinear, vk::Filter::LINEAR, vk::SamplerMipmapMode::LINEAR),
        ];
        assert_eq!(want.len(), MinFilter::ALL.len());
        for (f, filter, mode) in want {
            assert_eq!((min_filter(f), mipmap_mode(f)), (filter, mode), "{f:?}");
        }
    }

    #[test]
    fn legacy_clamp_is_border_only_when_both_filters_are_linear() {
        let linear = TexParams::new().filters(MinFilter::Linear, MagFilter::Linear).wrap(Wrap::Clamp);
        assert_eq!(sampler(&unit(linear), 16.0).address, [vk::SamplerAddressMode::CLAMP_TO_BORDER; 3]);
        let nearest = linear.mag(MagFilter::Nearest);
        assert_eq!(sampler(&unit(nearest), 16.0).address, [vk::SamplerAddressMode::CLAMP_TO_EDGE; 3]);
        let mixed = TexParams::new().wrap_coord(ffvk_gl::enums::StrCoord::T, Wrap::MirroredRepeat);
        let a = sampler(&unit(mixed), 16.0).address;
        assert_eq!(a[1], vk::SamplerAddressMode::MIRRORED_REPEAT);
        assert_eq!(a[0], vk::SamplerAddressMode::REPEAT);
    }

    #[test]
    fn lod_range_and_bias_are_finite_and_in_range() {
        let p = TexParams::new().min(MinFilter::Linear);
        let s = sampler(&unit(p), 16.0);
        // Not mip-mapped: levelbase only, keeping Vulkan's magnification switch at λ ≤ 0.
        assert_eq!((f32::from_bits(s.min_lod), f32::from_bits(s.max_lod)), (0.0, 0.25));
        let p = TexParams::new().lod_range(f32::NAN, f32::INFINITY).lod_bias(100.0);
        let s = sampler(&unit(p), 16.0);
        assert_eq!(f32::from_bits(s.min_lod), 0.0);
        assert_eq!(f32::from_bits(s.max_lod), vk::LOD_CLAMP_NONE);
        assert_eq!(f32::from_bits(s.lod_bias), 16.0);
        // A border colour is kept only when a border address reads it.
        let p = TexParams::new().border([1.0, 0.0, 0.0, 1.0]);
        assert_eq!(sampler(&unit(p), 16.0).border, None);
        let p = p.filters(MinFilter::Linear, MagFilter::Linear).wrap(Wrap::ClampToBorder);
        assert_eq!(sampler(&unit(p), 16.0).border, Some([1.0f32, 0.0, 0.0, 1.0].map(f32::to_bits)));
    }
}
