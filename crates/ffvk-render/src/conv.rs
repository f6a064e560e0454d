//! GL → Vulkan mappings: pure functions, one place per decision, no catch-all arms for
//! values the GL layer validated (unknown values fall back to GL's defaults).

use ffvk_gl::cmd::{BoundUnit, Prim, RasterState};
use ffvk_gl::consts as gl;
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::GLenum;
use ffvk_vk::{vk, Blend, SamplerDesc};

/// glDepthFunc / glAlphaFunc compare.
pub fn compare(func: GLenum) -> vk::CompareOp {
    match func {
        gl::NEVER => vk::CompareOp::NEVER,
        gl::LESS => vk::CompareOp::LESS,
        gl::EQUAL => vk::CompareOp::EQUAL,
        gl::LEQUAL => vk::CompareOp::LESS_OR_EQUAL,
        gl::GREATER => vk::CompareOp::GREATER,
        gl::NOTEQUAL => vk::CompareOp::NOT_EQUAL,
        gl::GEQUAL => vk::CompareOp::GREATER_OR_EQUAL,
        _ => vk::CompareOp::ALWAYS,
    }
}

/// glBlendFunc factor.
pub fn blend_factor(f: GLenum) -> vk::BlendFactor {
    match f {
        gl::ZERO => vk::BlendFactor::ZERO,
        gl::SRC_COLOR => vk::BlendFactor::SRC_COLOR,
        gl::ONE_MINUS_SRC_COLOR => vk::BlendFactor::ONE_MINUS_SRC_COLOR,
        gl::DST_COLOR => vk::BlendFactor::DST_COLOR,
        gl::ONE_MINUS_DST_COLOR => vk::BlendFactor::ONE_MINUS_DST_COLOR,
        gl::SRC_ALPHA => vk::BlendFactor::SRC_ALPHA,
        gl::ONE_MINUS_SRC_ALPHA => vk::BlendFactor::ONE_MINUS_SRC_ALPHA,
        gl::DST_ALPHA => vk::BlendFactor::DST_ALPHA,
        gl::ONE_MINUS_DST_ALPHA => vk::BlendFactor::ONE_MINUS_DST_ALPHA,
        gl::SRC_ALPHA_SATURATE => vk::BlendFactor::SRC_ALPHA_SATURATE,
        _ => vk::BlendFactor::ONE,
    }
}

/// Blend state.
pub fn blend(b: Option<(GLenum, GLenum)>) -> Option<Blend> {
    b.map(|(s, d)| Blend { src: blend_factor(s), dst: blend_factor(d) })
}

/// Cull mode.
pub fn cull(c: Option<GLenum>) -> vk::CullModeFlags {
    match c {
        None => vk::CullModeFlags::NONE,
        Some(gl::FRONT) => vk::CullModeFlags::FRONT,
        Some(gl::FRONT_AND_BACK) => vk::CullModeFlags::FRONT_AND_BACK,
        Some(_) => vk::CullModeFlags::BACK,
    }
}

/// GL's front face in Vulkan terms. ffvk renders without a Y flip (GL window row y is
/// framebuffer row y), which mirrors the winding Vulkan sees: GL CCW is Vulkan CLOCKWISE.
pub fn front_face(f: GLenum) -> vk::FrontFace {
    if f == gl::CW {
        vk::FrontFace::COUNTER_CLOCKWISE
    } else {
        vk::FrontFace::CLOCKWISE
    }
}

/// glPolygonMode (front face's mode; Vulkan has one mode per pipeline).
pub fn polygon_mode(r: &RasterState) -> vk::PolygonMode {
    match r.polygon_mode[0] {
        gl::LINE => vk::PolygonMode::LINE,
        gl::POINT => vk::PolygonMode::POINT,
        _ => vk::PolygonMode::FILL,
    }
}

/// Topology of a primitive class.
pub fn topology(p: Prim) -> vk::PrimitiveTopology {
    match p {
        Prim::Triangles => vk::PrimitiveTopology::TRIANGLE_LIST,
        Prim::Lines => vk::PrimitiveTopology::LINE_LIST,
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

fn filter(f: GLenum) -> vk::Filter {
    match f {
        gl::NEAREST | gl::NEAREST_MIPMAP_NEAREST | gl::NEAREST_MIPMAP_LINEAR => vk::Filter::NEAREST,
        _ => vk::Filter::LINEAR,
    }
}

fn is_nearest(f: GLenum) -> bool {
    filter(f) == vk::Filter::NEAREST
}

/// Wrap mode; legacy GL_CLAMP becomes CLAMP_TO_BORDER when both filters are linear, else
/// CLAMP_TO_EDGE, with the shader saturating the coordinate (Mesa's lowering).
fn address(wrap: GLenum, gl_clamp_border: bool) -> vk::SamplerAddressMode {
    match wrap {
        gl::CLAMP if gl_clamp_border => vk::SamplerAddressMode::CLAMP_TO_BORDER,
        gl::CLAMP | gl::CLAMP_TO_EDGE => vk::SamplerAddressMode::CLAMP_TO_EDGE,
        gl::CLAMP_TO_BORDER => vk::SamplerAddressMode::CLAMP_TO_BORDER,
        gl::MIRRORED_REPEAT => vk::SamplerAddressMode::MIRRORED_REPEAT,
        _ => vk::SamplerAddressMode::REPEAT,
    }
}

/// Which coordinates use legacy GL_CLAMP (bits s, t, r).
pub fn gl_clamp_bits(u: &BoundUnit) -> u8 {
    u.params.wrap.iter().enumerate().fold(0, |b, (i, &w)| if w == gl::CLAMP { b | 1 << i } else { b })
}

/// Shader expansion code of a base format (see `glsl/texenv_unit.glsl`).
pub fn expand(b: BaseFormat) -> u8 {
    match b {
        BaseFormat::Rgba => 0,
        BaseFormat::Rgb => 1,
        BaseFormat::Luminance => 2,
        BaseFormat::LuminanceAlpha => 3,
        BaseFormat::Intensity => 4,
        BaseFormat::Alpha => 5,
    }
}

/// Sampler state of a bound unit (GL-SEMANTICS §1.5, §2.2).
pub fn sampler(u: &BoundUnit, max_bias: f32) -> SamplerDesc {
    let p = &u.params;
    let border_clamp = !is_nearest(p.min_filter) && !is_nearest(p.mag_filter);
    let mipmapped = p.mipmapped();
    let mipmap = match p.min_filter {
        gl::NEAREST_MIPMAP_LINEAR | gl::LINEAR_MIPMAP_LINEAR => vk::SamplerMipmapMode::LINEAR,
        _ => vk::SamplerMipmapMode::NEAREST,
    };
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
    let wraps = [address(p.wrap[0], border_clamp), address(p.wrap[1], border_clamp), address(p.wrap[2], border_clamp)];
    let needs_border = wraps.contains(&vk::SamplerAddressMode::CLAMP_TO_BORDER) && border != [0.0; 4];
    SamplerDesc {
        mag: filter(p.mag_filter),
        min: filter(p.min_filter),
        mipmap,
        address: wraps,
        lod_bias: bias.to_bits(),
        min_lod: min_lod.to_bits(),
        max_lod: max_lod.to_bits(),
        border: needs_border.then(|| border.map(f32::to_bits)),
        non_seamless: u.target == ffvk_gl::texture::TexTarget::Cube && !u.seamless,
    }
}
