//! glEnable / glDisable of every [`Capability`]: where each one's flag lives, which of them
//! ffvk implements, and the glPushAttrib groups that save them. [`set`], [`get`] and
//! [`groups`] match every variant (no catch-all arm), so a new capability makes the
//! compiler point here, and glIsEnabled (`query.rs`) and glPushAttrib (`attrib.rs`) follow
//! from these three functions.
//!
//! Every capability is implemented: its flag lives with the state it governs, or in
//! [`InertCaps`] when its effect is nothing in ffvk's configuration. A capability added
//! later without an implementation must be reported through the debug path when enabled
//! (issue #15's rule: no accepted call is silently ignored).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{Capability, ClientArray, Coord};
use crate::state::UNITS;
use crate::{GLbitfield, GLenum};

/// Flags of capabilities whose effect is nothing in ffvk's configuration (single-sampled
/// RGBA framebuffers, no vertex programs, no dithering, which GL leaves optional): stored
/// for glIsEnabled and the attribute stack, and otherwise correct as no-ops.
#[derive(Clone, Debug, PartialEq)]
pub struct InertCaps {
    /// GL_DITHER (GL's initial value is on).
    pub dither: bool,
    /// GL_MULTISAMPLE (on initially; no effect while SAMPLE_BUFFERS is 0).
    pub multisample: bool,
    /// GL_SAMPLE_ALPHA_TO_COVERAGE, _ALPHA_TO_ONE, _COVERAGE (multisample buffers only).
    pub sample: [bool; 3],
    /// GL_VERTEX_PROGRAM_POINT_SIZE, _TWO_SIDE (vertex programs only).
    pub vertex_program: [bool; 2],
}

impl Default for InertCaps {
    fn default() -> Self {
        Self { dither: true, multisample: true, sample: [false; 3], vertex_program: [false; 2] }
    }
}

/// The capability flags that have no home in the state they would govern (in `Raster`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StoredCaps {
    /// Correct as no-ops.
    pub inert: InertCaps,
}

fn done(flag: &mut bool, on: bool) {
    *flag = on;
}

fn coord(c: Coord) -> usize {
    (c.gl() - gl::S) as usize
}

/// glEnable / glDisable (and their display-list replay): records, validates, writes.
pub(crate) fn set_cap<B: Backend>(ctx: &mut GlContext<B>, cap: GLenum, on: bool) {
    // Compiled between a list's glBegin/glEnd, the error is the list's (at execution).
    if ctx.record(|| crate::lists::ListOp::Enable(cap, on)) || ctx.in_begin() {
        return;
    }
    // Mesa (compatibility profile) takes the client arrays as glEnable caps too.
    if ClientArray::try_from(cap).is_ok() {
        return crate::vertex::client_state(ctx, cap, on);
    }
    let Ok(c) = Capability::try_from(cap) else {
        return ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("cap {} is not a capability", crate::debug::enum_label(cap)),
        );
    };
    // Per-unit capabilities are fixed-function state, which the image units beyond
    // MAX_TEXTURE_UNITS lack (`imageunits.rs`): as Mesa, texgen is INVALID_OPERATION there
    // and the texture targets are ignored.
    if groups(c).0 == Scope::Unit && ctx.textures.active >= UNITS {
        if matches!(c, Capability::TextureGen(_)) {
            crate::imageunits::fixed_unit(ctx, "glEnable/glDisable(GL_TEXTURE_GEN_x)");
        }
        return;
    }
    // Redundant enables keep the current draw state (and the batch) intact.
    if get(ctx, c) == on {
        return;
    }
    set(ctx, c, on);
    ctx.dirty();
}

/// Writes `cap`'s flag (per-unit capabilities on the active unit). The caller marks the
/// draw state dirty.
fn set<B: Backend>(ctx: &mut GlContext<B>, cap: Capability, on: bool) {
    use Capability as C;
    let unit = ctx.textures.active;
    let color = ctx.current.color;
    let r = &mut ctx.raster;
    let l = &mut ctx.lighting;
    // Units from MAX_TEXTURE_UNITS on have no flags (`set_cap` refused the call).
    let u = ctx.textures.units.get_mut(unit);
    let i = &mut r.caps.inert;
    match cap {
        // Per-fragment operations and rasterization.
        C::AlphaTest => done(&mut r.alpha_test, on),
        C::Blend => done(&mut r.blend_enabled, on),
        C::CullFace => done(&mut r.cull_enabled, on),
        C::DepthTest => done(&mut r.fixed.depth_test, on),
        C::ScissorTest => done(&mut r.scissor_test, on),
        C::PolygonOffsetPoint => done(&mut r.blend_ext.offset_enabled[0], on),
        C::PolygonOffsetLine => done(&mut r.blend_ext.offset_enabled[1], on),
        C::PolygonOffsetFill => done(&mut r.blend_ext.offset_enabled[2], on),
        C::TextureCubeMapSeamless => done(&mut r.cube_seamless, on),
        C::Fog => done(&mut r.fog.enabled, on),
        C::StencilTest => done(&mut r.stencil.enabled, on),
        C::StencilTestTwoSide => done(&mut r.stencil.two_side, on),
        C::ColorLogicOp => done(&mut r.buffers.logic_enabled, on),
        C::LineStipple => done(&mut r.lines.stipple, on),
        C::PolygonStipple => done(&mut r.stipple.enabled, on),
        C::PointSprite => done(&mut r.points.sprite, on),
        C::ColorSum => done(&mut r.color_sum, on),
        C::PointSmooth => done(&mut r.points.smooth, on),
        C::LineSmooth => done(&mut r.lines.smooth, on),
        C::PolygonSmooth => done(&mut r.polygon_smooth, on),
        C::Dither => done(&mut i.dither, on),
        C::Multisample => done(&mut i.multisample, on),
        C::SampleAlphaToCoverage => done(&mut i.sample[0], on),
        C::SampleAlphaToOne => done(&mut i.sample[1], on),
        C::SampleCoverage => done(&mut i.sample[2], on),
        C::IndexLogicOp => done(&mut r.buffers.index_logic, on),
        // Vertex processing.
        C::Lighting => done(&mut l.enabled, on),
        C::Light(n) => done(&mut l.light_enabled[n.index() as usize], on),
        C::ColorMaterial => {
            // Disabling leaves the tracked properties at the colour they tracked.
            if !on {
                crate::lighting::latch_color_material(l, color);
            }
            done(&mut l.color_material, on)
        }
        C::Normalize => done(&mut l.normalize, on),
        C::RescaleNormal => done(&mut l.rescale_normal, on),
        C::ClipPlane(n) => done(&mut r.clip.enabled[n.index() as usize], on),
        C::VertexProgramPointSize => done(&mut i.vertex_program[0], on),
        C::VertexProgramTwoSide => done(&mut i.vertex_program[1], on),
        C::AutoNormal => done(&mut r.eval.auto_normal, on),
        C::Map1(m) => done(&mut r.eval.map1_on[m.index()], on),
        C::Map2(m) => done(&mut r.eval.map2_on[m.index()], on),
        // Texturing, per unit.
        C::Texture2D | C::TextureCubeMap | C::TextureGen(_) | C::Texture1D | C::Texture3D | C::TextureRectangle => {
            if let Some(Some(flag)) = u.map(|u| unit_flag(u, cap)) {
                done(flag, on);
            }
        }
        // The imaging subset's pixel-path stages (`imaging/`).
        C::Convolution1D => done(&mut r.pixel.conv.enabled[0], on),
        C::Convolution2D => done(&mut r.pixel.conv.enabled[1], on),
        C::Separable2D => done(&mut r.pixel.conv.enabled[2], on),
        // GL_ARB_imaging (`imaging/`).
        C::ColorTable => done(&mut r.imaging.table_on[0], on),
        C::PostConvolutionColorTable => done(&mut r.imaging.table_on[1], on),
        C::PostColorMatrixColorTable => done(&mut r.imaging.table_on[2], on),
        C::Histogram => done(&mut r.imaging.histogram_on, on),
        C::Minmax => done(&mut r.imaging.minmax_on, on),
    }
}

/// The flag of per-unit capability `cap` in unit `u` (None for the other capabilities).
fn unit_flag(u: &mut crate::state::TexUnit, cap: Capability) -> Option<&mut bool> {
    use Capability as C;
    Some(match cap {
        C::Texture2D => &mut u.enabled_2d,
        C::TextureCubeMap => &mut u.enabled_cube,
        C::TextureGen(c) => &mut u.texgen[coord(c)].enabled,
        C::Texture1D => &mut u.enabled_1d,
        C::Texture3D => &mut u.enabled_3d,
        C::TextureRectangle => &mut u.enabled_rect,
        _ => return None,
    })
}

/// `cap`'s flag (per-unit capabilities on the active unit): glIsEnabled.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, cap: Capability) -> bool {
    use Capability as C;
    let unit = ctx.textures.active;
    let r = &ctx.raster;
    let l = &ctx.lighting;
    // Units from MAX_TEXTURE_UNITS on have no flags: all off.
    let u = ctx.textures.units.get(unit);
    let unit_flag = |f: fn(&crate::state::TexUnit) -> bool| u.is_some_and(f);
    let i = &r.caps.inert;
    match cap {
        C::AlphaTest => r.alpha_test,
        C::Blend => r.blend_enabled,
        C::CullFace => r.cull_enabled,
        C::DepthTest => r.fixed.depth_test,
        C::ScissorTest => r.scissor_test,
        C::PolygonOffsetPoint => r.blend_ext.offset_enabled[0],
        C::PolygonOffsetLine => r.blend_ext.offset_enabled[1],
        C::PolygonOffsetFill => r.blend_ext.offset_enabled[2],
        C::TextureCubeMapSeamless => r.cube_seamless,
        C::Fog => r.fog.enabled,
        C::StencilTest => r.stencil.enabled,
        C::StencilTestTwoSide => r.stencil.two_side,
        C::ColorLogicOp => r.buffers.logic_enabled,
        C::LineStipple => r.lines.stipple,
        C::PolygonStipple => r.stipple.enabled,
        C::PointSprite => r.points.sprite,
        C::ColorSum => r.color_sum,
        C::PointSmooth => r.points.smooth,
        C::LineSmooth => r.lines.smooth,
        C::PolygonSmooth => r.polygon_smooth,
        C::Dither => i.dither,
        C::Multisample => i.multisample,
        C::SampleAlphaToCoverage => i.sample[0],
        C::SampleAlphaToOne => i.sample[1],
        C::SampleCoverage => i.sample[2],
        C::IndexLogicOp => r.buffers.index_logic,
        C::Lighting => l.enabled,
        C::Light(n) => l.light_enabled[n.index() as usize],
        C::ColorMaterial => l.color_material,
        C::Normalize => l.normalize,
        C::RescaleNormal => l.rescale_normal,
        C::ClipPlane(n) => r.clip.enabled[n.index() as usize],
        C::VertexProgramPointSize => i.vertex_program[0],
        C::VertexProgramTwoSide => i.vertex_program[1],
        C::AutoNormal => r.eval.auto_normal,
        C::Map1(m) => r.eval.map1_on[m.index()],
        C::Map2(m) => r.eval.map2_on[m.index()],
        C::Texture2D => unit_flag(|u| u.enabled_2d),
        C::TextureCubeMap => unit_flag(|u| u.enabled_cube),
        C::TextureGen(c) => u.is_some_and(|u| u.texgen[coord(c)].enabled),
        C::Texture1D => unit_flag(|u| u.enabled_1d),
        C::Texture3D => unit_flag(|u| u.enabled_3d),
        C::TextureRectangle => unit_flag(|u| u.enabled_rect),
        C::Convolution1D => r.pixel.conv.enabled[0],
        C::Convolution2D => r.pixel.conv.enabled[1],
        C::Separable2D => r.pixel.conv.enabled[2],
        C::ColorTable => r.imaging.table_on[0],
        C::PostConvolutionColorTable => r.imaging.table_on[1],
        C::PostColorMatrixColorTable => r.imaging.table_on[2],
        C::Histogram => r.imaging.histogram_on,
        C::Minmax => r.imaging.minmax_on,
    }
}

/// Whether a capability is kept per texture unit (else once per context).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Scope {
    /// One flag per context.
    Context,
    /// One flag per texture unit (glEnable acts on the active unit).
    Unit,
}

/// Where `cap` lives and the glPushAttrib groups that save it (GL 2.1 tables 6.x:
/// ENABLE_BIT and the cap's own group; none for TEXTURE_CUBE_MAP_SEAMLESS, a GL 3.2 state
/// outside every group).
pub(crate) fn groups(cap: Capability) -> (Scope, GLbitfield) {
    use Capability as C;
    use Scope::{Context, Unit};
    let e = gl::ENABLE_BIT;
    match cap {
        C::AlphaTest | C::Blend | C::Dither | C::ColorLogicOp | C::IndexLogicOp => (Context, e | gl::COLOR_BUFFER_BIT),
        C::DepthTest => (Context, e | gl::DEPTH_BUFFER_BIT),
        C::StencilTest | C::StencilTestTwoSide => (Context, e | gl::STENCIL_BUFFER_BIT),
        C::ScissorTest => (Context, e | gl::SCISSOR_BIT),
        C::CullFace | C::PolygonSmooth | C::PolygonStipple => (Context, e | gl::POLYGON_BIT),
        C::PolygonOffsetPoint | C::PolygonOffsetLine | C::PolygonOffsetFill => (Context, e | gl::POLYGON_BIT),
        C::PointSmooth | C::PointSprite => (Context, e | gl::POINT_BIT),
        C::LineSmooth | C::LineStipple => (Context, e | gl::LINE_BIT),
        C::Multisample | C::SampleAlphaToCoverage | C::SampleAlphaToOne | C::SampleCoverage => {
            (Context, e | gl::MULTISAMPLE_BIT)
        }
        // GL 2.1's tables put COLOR_SUM in fog/enable; Mesa's pops of either leave it
        // (measured on llvmpipe; tests/tests/secondary_fog.rs).
        C::Fog | C::ColorSum => (Context, e | gl::FOG_BIT),
        C::Lighting | C::Light(_) | C::ColorMaterial => (Context, e | gl::LIGHTING_BIT),
        C::Normalize | C::RescaleNormal | C::ClipPlane(_) => (Context, e | gl::TRANSFORM_BIT),
        C::AutoNormal | C::Map1(_) | C::Map2(_) => (Context, e | gl::EVAL_BIT),
        C::VertexProgramPointSize | C::VertexProgramTwoSide => (Context, e),
        C::TextureCubeMapSeamless => (Context, 0),
        C::Convolution1D | C::Convolution2D | C::Separable2D => (Context, e | gl::PIXEL_MODE_BIT),
        C::ColorTable | C::PostConvolutionColorTable | C::PostColorMatrixColorTable | C::Histogram | C::Minmax => {
            (Context, e | gl::PIXEL_MODE_BIT)
        }
        C::Texture1D | C::Texture2D | C::Texture3D | C::TextureCubeMap | C::TextureRectangle | C::TextureGen(_) => {
            (Unit, e | gl::TEXTURE_BIT)
        }
    }
}

/// The capability flags saved by a glPushAttrib of `mask`: (cap, unit, flag).
pub(crate) type SavedCaps = Vec<(Capability, usize, bool)>;

/// Saves every capability a glPushAttrib of `mask` covers.
pub(crate) fn save<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield) -> SavedCaps {
    let active = ctx.textures.active;
    let mut out = Vec::new();
    for cap in Capability::ALL {
        let (scope, group) = groups(cap);
        if mask & group == 0 {
            continue;
        }
        let units = if scope == Scope::Unit { 0..UNITS } else { active..active + 1 };
        for unit in units {
            ctx.textures.active = unit;
            out.push((cap, unit, get(ctx, cap)));
        }
    }
    ctx.textures.active = active;
    out
}

/// Restores what [`save`] saved (glPopAttrib; the caller marks the state dirty).
pub(crate) fn restore<B: Backend>(ctx: &mut GlContext<B>, saved: &SavedCaps) {
    let active = ctx.textures.active;
    for &(cap, unit, on) in saved {
        ctx.textures.active = unit;
        set(ctx, cap, on);
    }
    ctx.textures.active = active;
}
