//! The typed API: every enum's GL values and round trips, and typed calls driving ffvk's
//! state machine (over a backend that executes nothing) to the state the facade reports,
//! without a GL error.

use std::sync::Arc;

use ffvk_gl::cmd::{Cmd, CommandList, DrawState};
use ffvk_gl::consts as gl;
use ffvk_gl::texture::TexParams;
use ffvk_gl::typed::*;
use ffvk_gl::{Backend, BackendError, GLenum, Gl, GlContext};

/// Executes nothing but keeps the state of the last draw, which is where texture-object
/// and unit state (not queryable through `Gl`) becomes observable.
#[derive(Default)]
struct NullBackend {
    last_draw: Option<Arc<DrawState>>,
}

impl Backend for NullBackend {
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        for cmd in &list.cmds {
            if let Cmd::Draw { state, .. } = cmd {
                self.last_draw = Some(state.clone());
            }
        }
        list.reset();
        Ok(())
    }

    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        self.execute(list)?;
        Ok(vec![0; (rect[2].max(0) * rect[3].max(0) * 4) as usize])
    }

    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.execute(list)
    }

    fn framebuffer_size(&self) -> (u32, u32) {
        (16, 16)
    }
}

fn context() -> GlContext<NullBackend> {
    GlContext::new(NullBackend::default())
}

fn int(ctx: &mut GlContext<NullBackend>, pname: GLenum) -> i32 {
    ctx.get_integer_v(pname).first().copied().unwrap_or(-1)
}

/// Draws one triangle and returns the state the backend saw.
fn draw(ctx: &mut GlContext<NullBackend>) -> Arc<DrawState> {
    ctx.begin_mode(PrimitiveMode::Triangles);
    ctx.vertex2f(0.0, 0.0);
    ctx.vertex2f(1.0, 0.0);
    ctx.vertex2f(0.0, 1.0);
    ctx.end();
    ctx.finish();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.backend_mut().last_draw.take().expect("the triangle reached the backend")
}

/// Asserts each variant's GL value, that the table covers `ALL`, and the round trip.
fn check<T>(all: &[T], table: &[(T, GLenum)], gl_of: impl Fn(T) -> GLenum)
where
    T: Copy + PartialEq + std::fmt::Debug + TryFrom<GLenum, Error = UnknownEnum> + Into<GLenum>,
{
    assert_eq!(all.len(), table.len(), "table covers every variant of {all:?}");
    for &(v, value) in table {
        assert!(all.contains(&v));
        assert_eq!(gl_of(v), value, "{v:?}");
        assert_eq!(v.into(), value, "{v:?}");
        assert_eq!(T::try_from(value), Ok(v), "0x{value:04X}");
    }
    // 0xFFFF_FFFF is no GL enum at all.
    assert_eq!(T::try_from(u32::MAX), Err(UnknownEnum(u32::MAX)));
}

#[test]
fn simple_enums_have_gl_values_and_round_trip() {
    use PrimitiveMode as P;
    #[rustfmt::skip]
    check(P::ALL, &[
        (P::Points, gl::POINTS), (P::Lines, gl::LINES), (P::LineLoop, gl::LINE_LOOP),
        (P::LineStrip, gl::LINE_STRIP), (P::Triangles, gl::TRIANGLES), (P::TriangleStrip, gl::TRIANGLE_STRIP),
        (P::TriangleFan, gl::TRIANGLE_FAN), (P::Quads, gl::QUADS), (P::QuadStrip, gl::QUAD_STRIP),
        (P::Polygon, gl::POLYGON),
    ], P::gl);
    use MatrixMode as M;
    check(
        M::ALL,
        &[
            (M::Modelview, gl::MODELVIEW),
            (M::Projection, gl::PROJECTION),
            (M::Texture, gl::TEXTURE),
            (M::Color, gl::COLOR),
        ],
        M::gl,
    );
    check(Coord::ALL, &[(Coord::S, gl::S), (Coord::T, gl::T), (Coord::R, gl::R), (Coord::Q, gl::Q)], Coord::gl);
    check(StCoord::ALL, &[(StCoord::S, gl::S), (StCoord::T, gl::T)], StCoord::gl);
    check(StrCoord::ALL, &[(StrCoord::S, gl::S), (StrCoord::T, gl::T), (StrCoord::R, gl::R)], StrCoord::gl);
    check(
        TextureTarget::ALL,
        &[
            (TextureTarget::Tex1D, gl::TEXTURE_1D),
            (TextureTarget::Tex2D, gl::TEXTURE_2D),
            (TextureTarget::CubeMap, gl::TEXTURE_CUBE_MAP),
            (TextureTarget::Tex3D, gl::TEXTURE_3D),
            (TextureTarget::Rect, 0x84F5),
        ],
        TextureTarget::gl,
    );
    use CubeFace as C;
    #[rustfmt::skip]
    check(C::ALL, &[
        (C::PositiveX, gl::TEXTURE_CUBE_MAP_POSITIVE_X), (C::NegativeX, gl::TEXTURE_CUBE_MAP_NEGATIVE_X),
        (C::PositiveY, gl::TEXTURE_CUBE_MAP_POSITIVE_Y), (C::NegativeY, gl::TEXTURE_CUBE_MAP_NEGATIVE_Y),
        (C::PositiveZ, gl::TEXTURE_CUBE_MAP_POSITIVE_Z), (C::NegativeZ, gl::TEXTURE_CUBE_MAP_NEGATIVE_Z),
    ], C::gl);
    for (i, f) in C::ALL.iter().enumerate() {
        assert_eq!(f.index(), i);
    }
    use MinFilter as Mi;
    #[rustfmt::skip]
    check(Mi::ALL, &[
        (Mi::Nearest, gl::NEAREST), (Mi::Linear, gl::LINEAR),
        (Mi::NearestMipmapNearest, gl::NEAREST_MIPMAP_NEAREST), (Mi::LinearMipmapNearest, gl::LINEAR_MIPMAP_NEAREST),
        (Mi::NearestMipmapLinear, gl::NEAREST_MIPMAP_LINEAR), (Mi::LinearMipmapLinear, gl::LINEAR_MIPMAP_LINEAR),
    ], Mi::gl);
    assert_eq!(MinFilter::LinearMipmapLinear.gl(), gl::LINEAR_MIPMAP_LINEAR);
    check(MagFilter::ALL, &[(MagFilter::Nearest, gl::NEAREST), (MagFilter::Linear, gl::LINEAR)], MagFilter::gl);
    use Wrap as W;
    #[rustfmt::skip]
    check(W::ALL, &[
        (W::Repeat, gl::REPEAT), (W::Clamp, gl::CLAMP), (W::ClampToEdge, gl::CLAMP_TO_EDGE),
        (W::ClampToBorder, gl::CLAMP_TO_BORDER), (W::MirroredRepeat, gl::MIRRORED_REPEAT),
        (W::MirrorClamp, gl::MIRROR_CLAMP_EXT), (W::MirrorClampToEdge, gl::MIRROR_CLAMP_TO_EDGE_EXT),
        (W::MirrorClampToBorder, gl::MIRROR_CLAMP_TO_BORDER_EXT),
    ], W::gl);
    use EnvMode as E;
    #[rustfmt::skip]
    check(E::ALL, &[
        (E::Modulate, gl::MODULATE), (E::Replace, gl::REPLACE), (E::Decal, gl::DECAL), (E::Blend, gl::BLEND),
        (E::Add, gl::ADD), (E::Combine, gl::COMBINE), (E::Combine4Nv, gl::COMBINE4_NV),
    ], E::gl);
    use TexGenMode as G;
    #[rustfmt::skip]
    check(G::ALL, &[
        (G::ObjectLinear, gl::OBJECT_LINEAR), (G::EyeLinear, gl::EYE_LINEAR), (G::SphereMap, gl::SPHERE_MAP),
        (G::ReflectionMap, gl::REFLECTION_MAP), (G::NormalMap, gl::NORMAL_MAP),
    ], G::gl);
}

#[test]
fn raster_and_pixel_enums_have_gl_values_and_round_trip() {
    use CompareFunc as F;
    #[rustfmt::skip]
    check(F::ALL, &[
        (F::Never, gl::NEVER), (F::Less, gl::LESS), (F::Equal, gl::EQUAL), (F::LessEqual, gl::LEQUAL),
        (F::Greater, gl::GREATER), (F::NotEqual, gl::NOTEQUAL), (F::GreaterEqual, gl::GEQUAL),
        (F::Always, gl::ALWAYS),
    ], F::gl);
    use BlendFactor as B;
    #[rustfmt::skip]
    check(B::ALL, &[
        (B::Zero, gl::ZERO), (B::One, gl::ONE), (B::SrcColor, gl::SRC_COLOR),
        (B::OneMinusSrcColor, gl::ONE_MINUS_SRC_COLOR), (B::DstColor, gl::DST_COLOR),
        (B::OneMinusDstColor, gl::ONE_MINUS_DST_COLOR), (B::SrcAlpha, gl::SRC_ALPHA),
        (B::OneMinusSrcAlpha, gl::ONE_MINUS_SRC_ALPHA), (B::DstAlpha, gl::DST_ALPHA),
        (B::OneMinusDstAlpha, gl::ONE_MINUS_DST_ALPHA), (B::SrcAlphaSaturate, gl::SRC_ALPHA_SATURATE),
        (B::ConstantColor, gl::CONSTANT_COLOR), (B::OneMinusConstantColor, gl::ONE_MINUS_CONSTANT_COLOR),
        (B::ConstantAlpha, gl::CONSTANT_ALPHA), (B::OneMinusConstantAlpha, gl::ONE_MINUS_CONSTANT_ALPHA),
    ], B::gl);
    use ffvk_gl::enums::BlendEquation as E;
    #[rustfmt::skip]
    check(E::ALL, &[
        (E::Add, gl::FUNC_ADD), (E::Subtract, gl::FUNC_SUBTRACT),
        (E::ReverseSubtract, gl::FUNC_REVERSE_SUBTRACT), (E::Min, gl::MIN), (E::Max, gl::MAX),
    ], E::gl);
    check(
        Face::ALL,
        &[(Face::Front, gl::FRONT), (Face::Back, gl::BACK), (Face::FrontAndBack, gl::FRONT_AND_BACK)],
        Face::gl,
    );
    check(FrontFace::ALL, &[(FrontFace::Cw, gl::CW), (FrontFace::Ccw, gl::CCW)], FrontFace::gl);
    check(ShadeModel::ALL, &[(ShadeModel::Flat, gl::FLAT), (ShadeModel::Smooth, gl::SMOOTH)], ShadeModel::gl);
    use PixelFormat as Pf;
    #[rustfmt::skip]
    check(Pf::ALL, &[
        (Pf::Rgb, gl::RGB), (Pf::Rgba, gl::RGBA), (Pf::Bgr, gl::BGR), (Pf::Bgra, gl::BGRA),
        (Pf::Luminance, gl::LUMINANCE), (Pf::LuminanceAlpha, gl::LUMINANCE_ALPHA), (Pf::Alpha, gl::ALPHA),
    ], Pf::gl);
    check(
        PixelType::ALL,
        &[(PixelType::UnsignedByte, gl::UNSIGNED_BYTE), (PixelType::Float, gl::FLOAT)],
        PixelType::gl,
    );
    use InternalFormat as I;
    #[rustfmt::skip]
    check(I::ALL, &[
        (I::Rgb, gl::RGB), (I::Rgba, gl::RGBA), (I::Rgb8, gl::RGB8), (I::Rgba8, gl::RGBA8),
        (I::Luminance, gl::LUMINANCE), (I::LuminanceAlpha, gl::LUMINANCE_ALPHA), (I::Alpha, gl::ALPHA),
        (I::Intensity, gl::INTENSITY),
    ], I::gl);
}

#[test]
fn families_have_gl_values_and_round_trip() {
    let lights: Vec<_> = (0..8u32).map(|i| (LightId::new(i as u8).unwrap(), gl::LIGHT0 + i)).collect();
    check(&LightId::ALL, &lights, LightId::gl);
    assert_eq!(LightId::new(8), None);
    assert_eq!(LightId::try_from(gl::LIGHT0 + 8), Err(UnknownEnum(gl::LIGHT0 + 8)));
    assert_eq!(LightId::new(7).map(LightId::index), Some(7));

    let units: Vec<_> = (0..8u32).map(|i| (TextureUnit::new(i as u8).unwrap(), gl::TEXTURE0 + i)).collect();
    check(&TextureUnit::ALL, &units, TextureUnit::gl);
    assert_eq!(TextureUnit::new(8), None);
    assert_eq!(TextureUnit::try_from(gl::TEXTURE0 + 8), Err(UnknownEnum(gl::TEXTURE0 + 8)));
    // Below TEXTURE0 must not wrap around into a unit.
    assert!(TextureUnit::try_from(0).is_err());

    use ImageTarget as T;
    #[rustfmt::skip]
    check(&T::ALL, &[
        (T::Tex2D, gl::TEXTURE_2D),
        (T::Rect, 0x84F5),
        (T::CubeFace(CubeFace::PositiveX), gl::TEXTURE_CUBE_MAP_POSITIVE_X),
        (T::CubeFace(CubeFace::NegativeX), gl::TEXTURE_CUBE_MAP_NEGATIVE_X),
        (T::CubeFace(CubeFace::PositiveY), gl::TEXTURE_CUBE_MAP_POSITIVE_Y),
        (T::CubeFace(CubeFace::NegativeY), gl::TEXTURE_CUBE_MAP_NEGATIVE_Y),
        (T::CubeFace(CubeFace::PositiveZ), gl::TEXTURE_CUBE_MAP_POSITIVE_Z),
        (T::CubeFace(CubeFace::NegativeZ), gl::TEXTURE_CUBE_MAP_NEGATIVE_Z),
    ], T::gl);
    // The cube map itself is a texture target, not an image.
    assert!(T::try_from(gl::TEXTURE_CUBE_MAP).is_err());
    assert_eq!(T::CubeFace(CubeFace::NegativeY).texture_target(), TextureTarget::CubeMap);
    assert_eq!(T::Tex2D.texture_target(), TextureTarget::Tex2D);

    use Capability as C;
    let l = |i: u32| C::light(i as u8).unwrap();
    let mut caps = vec![
        (C::DepthTest, gl::DEPTH_TEST),
        (C::Blend, gl::BLEND),
        (C::CullFace, gl::CULL_FACE),
        (C::AlphaTest, gl::ALPHA_TEST),
        (C::ScissorTest, gl::SCISSOR_TEST),
        (C::Lighting, gl::LIGHTING),
        (C::ColorMaterial, gl::COLOR_MATERIAL),
        (C::Normalize, gl::NORMALIZE),
        (C::RescaleNormal, gl::RESCALE_NORMAL),
        (C::Texture1D, gl::TEXTURE_1D),
        (C::Texture2D, gl::TEXTURE_2D),
        (C::TextureCubeMap, gl::TEXTURE_CUBE_MAP),
        (C::TextureGen(Coord::S), gl::TEXTURE_GEN_S),
        (C::TextureGen(Coord::T), gl::TEXTURE_GEN_T),
        (C::TextureGen(Coord::R), gl::TEXTURE_GEN_R),
        (C::TextureGen(Coord::Q), gl::TEXTURE_GEN_Q),
        (C::TextureCubeMapSeamless, gl::TEXTURE_CUBE_MAP_SEAMLESS),
        (C::Convolution1D, gl::CONVOLUTION_1D),
        (C::Convolution2D, gl::CONVOLUTION_2D),
        (C::Separable2D, gl::SEPARABLE_2D),
        (C::ColorTable, gl::COLOR_TABLE),
        (C::PostConvolutionColorTable, gl::POST_CONVOLUTION_COLOR_TABLE),
        (C::PostColorMatrixColorTable, gl::POST_COLOR_MATRIX_COLOR_TABLE),
        (C::Histogram, gl::HISTOGRAM),
        (C::Minmax, gl::MINMAX),
        (C::Fog, gl::FOG),
        (C::Dither, gl::DITHER),
        (C::PointSmooth, gl::POINT_SMOOTH),
        (C::LineSmooth, gl::LINE_SMOOTH),
        (C::PolygonSmooth, gl::POLYGON_SMOOTH),
        (C::Multisample, gl::MULTISAMPLE),
        (C::ColorLogicOp, gl::COLOR_LOGIC_OP),
        (C::IndexLogicOp, gl::INDEX_LOGIC_OP),
        (C::StencilTest, gl::STENCIL_TEST),
        (C::StencilTestTwoSide, gl::STENCIL_TEST_TWO_SIDE_EXT),
        (C::PolygonOffsetPoint, gl::POLYGON_OFFSET_POINT),
        (C::PolygonOffsetLine, gl::POLYGON_OFFSET_LINE),
        (C::PolygonOffsetFill, gl::POLYGON_OFFSET_FILL),
        (C::LineStipple, gl::LINE_STIPPLE),
        (C::PolygonStipple, gl::POLYGON_STIPPLE),
        (C::PointSprite, 0x8861),
        (C::SampleAlphaToCoverage, gl::SAMPLE_ALPHA_TO_COVERAGE),
        (C::SampleAlphaToOne, gl::SAMPLE_ALPHA_TO_ONE),
        (C::SampleCoverage, gl::SAMPLE_COVERAGE),
        (C::ColorSum, gl::COLOR_SUM),
        (C::AutoNormal, gl::AUTO_NORMAL),
        (C::VertexProgramPointSize, 0x8642),
        (C::VertexProgramTwoSide, 0x8643),
        (C::Texture3D, gl::TEXTURE_3D),
        (C::TextureRectangle, 0x84F5),
    ];
    caps.extend((0..8).map(|i| (l(i), gl::LIGHT0 + i)));
    caps.extend(ffvk_gl::enums::ClipPlaneId::ALL.map(|p| (C::ClipPlane(p), gl::CLIP_PLANE0 + p.index() as u32)));
    for m in ffvk_gl::enums::MapTarget::ALL {
        caps.push((C::Map1(*m), gl::MAP1_COLOR_4 + m.index() as u32));
        caps.push((C::Map2(*m), gl::MAP2_COLOR_4 + m.index() as u32));
    }
    assert_eq!(C::Map2(ffvk_gl::enums::MapTarget::Vertex4).gl(), gl::MAP2_VERTEX_4);
    check(&C::ALL, &caps, C::gl);
    assert_eq!(C::light(8), None);
}

#[test]
fn conversions_between_coordinate_types() {
    assert_eq!(Coord::from(StCoord::T), Coord::T);
    assert_eq!(Coord::from(StrCoord::R), Coord::R);
    assert_eq!(StrCoord::from(StCoord::S), StrCoord::S);
    assert_eq!(StrCoord::try_from(Coord::Q), Err(UnknownEnum(gl::Q)));
    assert_eq!(StCoord::try_from(Coord::R), Err(UnknownEnum(gl::R)));
    assert_eq!(StCoord::try_from(Coord::T), Ok(StCoord::T));
}

#[test]
fn texgen_admits_exactly_the_pairs_gl_accepts() {
    // The facade is the judge: every pair TexGen::new accepts must pass glTexGen, every
    // pair it refuses must be GL's INVALID_ENUM.
    let mut ctx = context();
    for &coord in Coord::ALL {
        for &mode in TexGenMode::ALL {
            ctx.tex_gen_i(coord.gl(), gl::TEXTURE_GEN_MODE, mode.gl() as i32);
            let err = ctx.get_error();
            match TexGen::new(coord, mode) {
                Some(g) => {
                    assert_eq!(err, gl::NO_ERROR, "{coord:?} {mode:?}");
                    assert_eq!((g.coord(), g.mode()), (coord, mode));
                }
                None => assert_eq!(err, gl::INVALID_ENUM, "{coord:?} {mode:?}"),
            }
        }
    }
    assert_eq!(TexGen::sphere_map(StCoord::T), TexGen::new(Coord::T, TexGenMode::SphereMap).unwrap());
    assert_eq!(TexGen::normal_map(StrCoord::R).coord(), Coord::R);
    assert_eq!(TexGen::reflection_map(StrCoord::S).mode(), TexGenMode::ReflectionMap);
    assert_eq!(TexGen::object_linear(Coord::Q).mode(), TexGenMode::ObjectLinear);
    assert_eq!(TexGen::eye_linear(Coord::Q).mode(), TexGenMode::EyeLinear);
}

#[test]
fn every_capability_toggles_without_error() {
    let mut ctx = context();
    // Every capability is stored, implemented or not (caps.rs), so glIsEnabled sees each.
    for unit in TextureUnit::ALL {
        ctx.active_unit(unit);
        for cap in Capability::ALL {
            ctx.enable_cap(cap);
            assert_eq!(ctx.get_error(), gl::NO_ERROR, "enable {cap:?}");
            assert!(ctx.is_cap_enabled(cap), "{cap:?} on unit {}", unit.index());
            ctx.disable_cap(cap);
            assert_eq!(ctx.get_error(), gl::NO_ERROR, "disable {cap:?}");
            assert!(!ctx.is_cap_enabled(cap), "{cap:?} on unit {}", unit.index());
        }
    }
}

#[test]
fn raster_state_through_typed_calls() {
    let mut ctx = context();
    for &mode in MatrixMode::ALL {
        ctx.set_matrix_mode(mode);
        assert_eq!(int(&mut ctx, gl::MATRIX_MODE), mode.gl() as i32);
    }
    for &f in CompareFunc::ALL {
        ctx.depth(f);
        assert_eq!(int(&mut ctx, gl::DEPTH_FUNC), f.gl() as i32);
    }
    for &src in BlendFactor::ALL {
        for &dst in BlendFactor::ALL {
            ctx.blend(src, dst);
            assert_eq!(int(&mut ctx, gl::BLEND_SRC), src.gl() as i32);
            assert_eq!(int(&mut ctx, gl::BLEND_DST), dst.gl() as i32);
        }
    }
    for &face in Face::ALL {
        ctx.cull(face);
        assert_eq!(int(&mut ctx, gl::CULL_FACE_MODE), face.gl() as i32);
    }
    for &w in FrontFace::ALL {
        ctx.front(w);
        assert_eq!(int(&mut ctx, gl::FRONT_FACE), w.gl() as i32);
    }
    for &m in ShadeModel::ALL {
        ctx.shade(m);
        assert_eq!(int(&mut ctx, gl::SHADE_MODEL), m.gl() as i32);
    }
    for unit in TextureUnit::ALL {
        ctx.active_unit(unit);
        assert_eq!(int(&mut ctx, gl::ACTIVE_TEXTURE), unit.gl() as i32);
    }
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
}

#[test]
fn every_primitive_mode_draws() {
    let mut ctx = context();
    for &mode in PrimitiveMode::ALL {
        ctx.begin_mode(mode);
        for v in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
            ctx.vertex2f(v[0], v[1]);
        }
        ctx.end();
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{mode:?}");
    }
    ctx.finish();
    assert!(ctx.backend().last_draw.is_some());
}

#[test]
fn texture_images_for_every_target_format_and_type() {
    let mut ctx = context();
    let names = ctx.gen_textures(2);
    ctx.bind_tex(TextureTarget::Tex2D, names[0]);
    ctx.bind_tex(TextureTarget::CubeMap, names[1]);
    assert_eq!(int(&mut ctx, gl::TEXTURE_BINDING_2D), names[0] as i32);
    assert_eq!(int(&mut ctx, gl::TEXTURE_BINDING_CUBE_MAP), names[1] as i32);
    for target in ImageTarget::ALL {
        for &internal in InternalFormat::ALL {
            for &format in PixelFormat::ALL {
                for &ty in PixelType::ALL {
                    // 4×4 rows are 4-byte aligned for every format and type.
                    let data = vec![0x80u8; 4 * 4 * format.components() * ty.size()];
                    ctx.tex_image(target, 0, internal, 4, 4, format, ty, Some(&data));
                    // A rectangle has level 0 only.
                    let level = if target == ImageTarget::Rect { 0 } else { 2 };
                    ctx.tex_image(target, level, internal, 1, 1, format, ty, None);
                    let err = ctx.get_error();
                    assert_eq!(err, gl::NO_ERROR, "{target:?} {internal:?} {format:?} {ty:?}");
                }
            }
        }
    }
    // What types cannot rule out stays a run-time error: a non-square cube face.
    ctx.tex_image(
        ImageTarget::CubeFace(CubeFace::PositiveX),
        0,
        InternalFormat::Rgba,
        4,
        2,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        None,
    );
    assert_eq!(ctx.get_error(), gl::INVALID_VALUE);
    // A size past i32 saturates to an INVALID_VALUE rather than wrapping to a small size.
    ctx.tex_image(
        ImageTarget::Tex2D,
        0,
        InternalFormat::Rgba,
        u32::MAX,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        None,
    );
    assert_eq!(ctx.get_error(), gl::INVALID_VALUE);
}

/// A 1×1 RGBA 2D texture on `unit`, enabled, so draws sample it.
fn bound_texture(ctx: &mut GlContext<NullBackend>, unit: TextureUnit) -> u32 {
    ctx.active_unit(unit);
    let name = ctx.gen_textures(1)[0];
    ctx.bind_tex(TextureTarget::Tex2D, name);
    ctx.tex_image(
        ImageTarget::Tex2D,
        0,
        InternalFormat::Rgba8,
        1,
        1,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        Some(&[255; 4]),
    );
    ctx.enable_cap(Capability::Texture2D);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    name
}

#[test]
fn sampler_params_apply_in_one_call() {
    let mut ctx = context();
    let unit = TextureUnit::new(1).unwrap();
    bound_texture(&mut ctx, unit);
    let params = SamplerParams::new()
        .filters(MinFilter::Linear, MagFilter::Nearest)
        .wrap(Wrap::ClampToBorder)
        .wrap_coord(StrCoord::T, Wrap::MirroredRepeat)
        .border([0.25, 0.5, 2.0, -1.0])
        .lod_range(-2.0, 3.5)
        .levels(0, 0)
        .lod_bias(0.75);
    ctx.apply_sampler_params(TextureTarget::Tex2D, &params);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let s = draw(&mut ctx);
    let u = s.units[1].expect("unit 1 samples the texture");
    let p = u.params;
    assert_eq!((p.min_filter.gl(), p.mag_filter.gl()), (gl::LINEAR, gl::NEAREST));
    assert_eq!(p.wrap.map(Wrap::gl), [gl::CLAMP_TO_BORDER, gl::MIRRORED_REPEAT, gl::CLAMP_TO_BORDER]);
    // GL 2.1 clamps the stored border colour.
    assert_eq!(p.border, [0.25, 0.5, 1.0, 0.0]);
    assert_eq!((p.min_lod, p.max_lod, p.base_level, p.max_level, p.lod_bias), (-2.0, 3.5, 0, 0, 0.75));

    // Applying the defaults restores GL's initial state entirely: one call sets every field.
    ctx.apply_sampler_params(TextureTarget::Tex2D, &SamplerParams::default());
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    // A 1×1 image is a complete mipmap chain, so the default mipmapped filter still samples it.
    let p = draw(&mut ctx).units[1].expect("1x1 is mipmap-complete").params;
    assert_eq!(p, TexParams::default());
    assert!(SamplerParams::new().min_filter.uses_mipmaps() && !MinFilter::Linear.uses_mipmaps());
}

#[test]
fn individual_sampler_calls() {
    let mut ctx = context();
    let unit = TextureUnit::new(0).unwrap();
    bound_texture(&mut ctx, unit);
    ctx.set_min_filter(TextureTarget::Tex2D, MinFilter::Nearest);
    ctx.set_mag_filter(TextureTarget::Tex2D, MagFilter::Nearest);
    ctx.set_wrap(TextureTarget::Tex2D, StrCoord::S, Wrap::Clamp);
    ctx.set_wrap(TextureTarget::Tex2D, StrCoord::R, Wrap::ClampToEdge);
    ctx.set_border_color(TextureTarget::Tex2D, [0.1, 0.2, 0.3, 0.4]);
    // The cube map's own (default) object takes parameters too, without disturbing 2D.
    ctx.set_wrap(TextureTarget::CubeMap, StrCoord::T, Wrap::ClampToEdge);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let p = draw(&mut ctx).units[0].expect("unit 0 samples the texture").params;
    assert_eq!((p.min_filter.gl(), p.mag_filter.gl()), (gl::NEAREST, gl::NEAREST));
    assert_eq!(p.wrap.map(Wrap::gl), [gl::CLAMP, gl::REPEAT, gl::CLAMP_TO_EDGE]);
    assert_eq!(p.border, [0.1, 0.2, 0.3, 0.4]);
}

#[test]
fn unit_env_and_texgen_state() {
    let mut ctx = context();
    let unit = TextureUnit::new(2).unwrap();
    bound_texture(&mut ctx, unit);
    ctx.set_min_filter(TextureTarget::Tex2D, MinFilter::Linear);
    ctx.set_env_mode(EnvMode::Blend);
    ctx.set_env_color([0.5, 1.5, -0.5, 1.0]);
    ctx.set_unit_lod_bias(-1.25);
    ctx.set_tex_gen(TexGen::sphere_map(StCoord::S));
    ctx.set_tex_gen(TexGen::reflection_map(StrCoord::T));
    ctx.set_tex_gen(TexGen::normal_map(StrCoord::R));
    ctx.set_tex_gen(TexGen::object_linear(Coord::Q));
    for c in Coord::ALL {
        ctx.enable_cap(Capability::TextureGen(*c));
    }
    ctx.set_object_plane(Coord::Q, [1.0, 2.0, 3.0, 4.0]);
    // With an identity modelview the eye plane is stored as given.
    ctx.set_eye_plane(Coord::S, [0.0, 1.0, 0.0, 0.5]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let s = draw(&mut ctx);
    let u = s.units[2].expect("unit 2 samples the texture");
    assert_eq!(u.env_mode.gl(), gl::BLEND);
    assert_eq!(u.unit_lod_bias, -1.25);
    assert_eq!(
        u.texgen.map(|g| g.map(TexGenMode::gl)),
        [Some(gl::SPHERE_MAP), Some(gl::REFLECTION_MAP), Some(gl::NORMAL_MAP), Some(gl::OBJECT_LINEAR)]
    );
    assert_eq!(s.uniforms.env_color[2], [0.5, 1.0, 0.0, 1.0]);
    assert_eq!(s.uniforms.obj_plane[2 * 4 + 3], [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(s.uniforms.eye_plane[2 * 4], [0.0, 1.0, 0.0, 0.5]);
    // Other units keep their own state.
    assert!(s.units[0].is_none());
}

#[test]
fn typed_calls_work_through_dyn_gl_and_display_lists() {
    let mut ctx = context();
    let g: &mut dyn Gl = &mut ctx;
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.depth(CompareFunc::Greater);
    g.shade(ShadeModel::Flat);
    g.end_list();
    // Compiled, not executed.
    assert_eq!(int_dyn(g, gl::DEPTH_FUNC), gl::LESS as i32);
    g.call_list(list);
    assert_eq!(int_dyn(g, gl::DEPTH_FUNC), gl::GREATER as i32);
    assert_eq!(int_dyn(g, gl::SHADE_MODEL), gl::FLAT as i32);
    assert_eq!(g.get_error(), gl::NO_ERROR);
}

fn int_dyn(g: &mut dyn Gl, pname: GLenum) -> i32 {
    g.get_integer_v(pname).first().copied().unwrap_or(-1)
}

/// Every variant of the enums added for full coverage converts back from its GL value.
#[test]
fn array_layouts_and_list_names_decode_as_gl_specifies() {
    // GL 2.1 table 2.5: T4F_C4F_N3F_V4F is 16 + 16 + 12 + 16 bytes; C4UB colours take 4.
    assert_eq!(InterleavedFormat::T4fC4fN3fV4f.layout().offsets(), (16, 32, 44, 60));
    assert_eq!(InterleavedFormat::T2fC4ubV3f.layout().offsets(), (8, 12, 12, 24));
    assert_eq!(InterleavedFormat::V2f.layout().offsets(), (0, 0, 0, 8));
    // GL 2.1 §5.4: multi-byte names are big-endian byte sequences.
    assert_eq!(ListNameType::TwoBytes.decode(2, &[1, 2, 0, 5]), vec![258, 5]);
    assert_eq!(ListNameType::ThreeBytes.decode(1, &[1, 0, 2]), vec![65538]);
    assert_eq!(ListNameType::Byte.decode(1, &[0xFF]), vec![u32::MAX]);
    assert_eq!(ListNameType::Float.decode(1, &7.0f32.to_ne_bytes()), vec![7]);
    // GL 2.1 table 2.9: signed (2c+1)/(2^b-1), unsigned c/(2^b-1).
    assert_eq!(ArrayType::UnsignedByte.decode(&[255], true), 1.0);
    assert_eq!(ArrayType::Byte.decode(&[127], true), 1.0);
    assert_eq!(ArrayType::Byte.decode(&[0x80], true), -1.0);
    assert_eq!(ArrayType::Short.decode(&7i16.to_ne_bytes(), false), 7.0);
}

#[test]
fn coverage_enums_round_trip() {
    fn round_trip<T>(all: &[T])
    where
        T: Copy + PartialEq + std::fmt::Debug + TryFrom<GLenum, Error = UnknownEnum> + Into<GLenum>,
    {
        for &v in all {
            assert_eq!(T::try_from(v.into()), Ok(v), "{v:?}");
        }
        assert_eq!(T::try_from(u32::MAX), Err(UnknownEnum(u32::MAX)));
    }
    round_trip(ClientArray::ALL);
    round_trip(BufferTarget::ALL);
    round_trip(BufferUsage::ALL);
    round_trip(BufferAccess::ALL);
    round_trip(BufferParam::ALL);
    round_trip(ArrayType::ALL);
    round_trip(VertexType::ALL);
    round_trip(NormalType::ALL);
    round_trip(InterleavedFormat::ALL);
    round_trip(ListNameType::ALL);
    round_trip(StringName::ALL);
    round_trip(ListMode::ALL);
    round_trip(HintTarget::ALL);
    round_trip(HintMode::ALL);
    round_trip(LightVecParam::ALL);
    round_trip(LightScalarParam::ALL);
    round_trip(ColorControl::ALL);
    round_trip(PixelStoreParam::ALL);
    round_trip(IndexType::ALL);
    round_trip(TexLevelParam::ALL);
    round_trip(FramebufferTarget::ALL);
    round_trip(Attachment::ALL);
    round_trip(RenderbufferTarget::ALL);
    round_trip(RenderbufferFormat::ALL);
    round_trip(FramebufferStatus::ALL);
    assert_eq!(ListMode::CompileAndExecute.gl(), gl::COMPILE_AND_EXECUTE);
    assert_eq!(Attachment::DepthAttachment.gl(), gl::DEPTH_ATTACHMENT);
    let mask = ClearMask::COLOR_BUFFER_BIT | ClearMask::DEPTH_BUFFER_BIT;
    assert_eq!(mask.gl(), gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    assert!(mask.contains(ClearMask::DEPTH_BUFFER_BIT) && !mask.contains(ClearMask::STENCIL_BUFFER_BIT));
    assert_eq!(AttribMask::ALL_ATTRIB_BITS.gl(), gl::ALL_ATTRIB_BITS);
    assert_eq!(AttribMask::empty().gl(), 0);
}

/// GL's spellings (comparisons, targets, lights, units, texgen capabilities) name the same
/// values, in expressions and patterns.
#[test]
fn compare_func_gl_spellings() {
    assert_eq!(CompareFunc::Lequal, CompareFunc::LessEqual);
    assert_eq!(CompareFunc::Gequal.gl(), gl::GEQUAL);
    assert_eq!(CompareFunc::Notequal.gl(), gl::NOTEQUAL);
    let mut ctx = context();
    ctx.depth(CompareFunc::Lequal);
    assert_eq!(int(&mut ctx, gl::DEPTH_FUNC), gl::LEQUAL as i32);
    assert!(matches!(CompareFunc::try_from(gl::LEQUAL), Ok(CompareFunc::Lequal)));
    assert_eq!(TextureTarget::Texture2D.gl(), gl::TEXTURE_2D);
    assert_eq!(TextureTarget::TextureCubeMap.gl(), gl::TEXTURE_CUBE_MAP);
    assert_eq!(ImageTarget::Texture2D.gl(), gl::TEXTURE_2D);
    assert_eq!(Capability::Light3.gl(), gl::LIGHT0 + 3);
    assert_eq!(Capability::TextureGenR.gl(), gl::TEXTURE_GEN_R);
    assert_eq!(LightId::Light7.gl(), gl::LIGHT0 + 7);
    assert_eq!(TextureUnit::Texture3.gl(), gl::TEXTURE0 + 3);
}

/// State set through raw `Gl` calls: lighting, materials, raster state, hints, pixel store,
/// texture images and parameters, client arrays, then one draw per draw call.
fn raw_scene(g: &mut GlContext<NullBackend>, draws: &mut Vec<Arc<DrawState>>) {
    g.alpha_func(gl::GEQUAL, 0.25);
    g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
    g.hint(gl::PERSPECTIVE_CORRECTION_HINT, gl::NICEST);
    g.push_attrib(gl::LIGHTING_BIT | gl::ENABLE_BIT);
    g.enable(gl::LIGHTING);
    g.pop_attrib();
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0 + 1);
    g.light_fv(gl::LIGHT0 + 1, gl::DIFFUSE, &[0.5, 0.25, 1.0, 1.0]);
    g.light_fv(gl::LIGHT0 + 1, gl::POSITION, &[1.0, 2.0, 3.0, 0.0]);
    g.light_fv(gl::LIGHT0 + 1, gl::SPOT_DIRECTION, &[0.0, 0.0, -1.0]);
    g.light_f(gl::LIGHT0 + 1, gl::SPOT_CUTOFF, 30.0);
    g.light_f(gl::LIGHT0 + 1, gl::LINEAR_ATTENUATION, 0.5);
    g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.1, 0.2, 0.3, 1.0]);
    g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
    g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
    g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
    g.material_fv(gl::BACK, gl::SPECULAR, &[0.9, 0.8, 0.7, 1.0]);
    g.material_f(gl::FRONT, gl::SHININESS, 42.0);
    g.color_material(gl::FRONT, gl::EMISSION);
    g.enable(gl::COLOR_MATERIAL);
    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    let tex = g.gen_textures(1)[0];
    g.active_texture(gl::TEXTURE0 + 1);
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 3, 3, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(&[7; 27]));
    g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 1, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, &[200; 6]);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, -2.0);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MAX_LOD, 5.0);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, 0.5);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, 0);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.multi_tex_coord4f(gl::TEXTURE0 + 1, 0.5, 0.25, 0.0, 1.0);
    g.client_active_texture(gl::TEXTURE0 + 1);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(2, 0, &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    g.draw_arrays(gl::TRIANGLES, 0, 3);
    draws.push(last_draw(g));
    g.draw_elements_u16(gl::LINE_LOOP, &[0, 1, 2]);
    draws.push(last_draw(g));
    g.draw_elements_u32(gl::POINTS, &[2, 1]);
    draws.push(last_draw(g));
    g.draw_elements_typed(gl::TRIANGLE_FAN, 3, gl::UNSIGNED_BYTE, &[2, 0, 1]);
    draws.push(last_draw(g));
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// [`raw_scene`] through `TypedGl`.
fn typed_scene(g: &mut GlContext<NullBackend>, draws: &mut Vec<Arc<DrawState>>) {
    let l1 = LightId::new(1).unwrap();
    let u1 = TextureUnit::new(1).unwrap();
    g.alpha(CompareFunc::Gequal, 0.25);
    g.polygon(Face::FrontAndBack, PolygonMode::Line);
    g.set_hint(HintTarget::PerspectiveCorrectionHint, HintMode::Nicest);
    g.push_attribs(AttribMask::LIGHTING_BIT | AttribMask::ENABLE_BIT);
    g.enable_cap(Capability::Lighting);
    g.pop_attrib();
    g.enable_cap(Capability::Lighting);
    g.enable_cap(Capability::Light(l1));
    g.light_vec(l1, LightVecParam::Diffuse, [0.5, 0.25, 1.0, 1.0]);
    g.light_vec(l1, LightVecParam::Position, [1.0, 2.0, 3.0, 0.0]);
    g.light_spot_direction(l1, [0.0, 0.0, -1.0]);
    g.light_scalar(l1, LightScalarParam::SpotCutoff, 30.0);
    g.light_scalar(l1, LightScalarParam::LinearAttenuation, 0.5);
    g.light_model_ambient([0.1, 0.2, 0.3, 1.0]);
    g.light_model_two_side(true);
    g.light_model_local_viewer(true);
    g.light_model_color_control(ColorControl::SeparateSpecularColor);
    g.material_color(Face::Back, MaterialColor::Specular, [0.9, 0.8, 0.7, 1.0]);
    g.material_shininess(Face::Front, 42.0);
    g.color_material_mode(Face::Front, ColorMaterialMode::Emission);
    g.enable_cap(Capability::ColorMaterial);
    g.pixel_store(PixelStoreParam::UnpackAlignment, 1);
    let tex = g.gen_textures(1)[0];
    g.active_unit(u1);
    g.bind_tex(TextureTarget::Tex2D, tex);
    let (rgb, ub) = (PixelFormat::Rgb, PixelType::UnsignedByte);
    g.tex_image(ImageTarget::Tex2D, 0, InternalFormat::Rgb, 3, 3, rgb, ub, Some(&[7; 27]));
    g.tex_sub_image(ImageTarget::Tex2D, 0, (1, 1), 2, 1, rgb, ub, &[200; 6]);
    g.set_min_lod(TextureTarget::Tex2D, -2.0);
    g.set_max_lod(TextureTarget::Tex2D, 5.0);
    g.set_lod_bias(TextureTarget::Tex2D, 0.5);
    g.set_max_level(TextureTarget::Tex2D, 0);
    g.set_min_filter(TextureTarget::Tex2D, MinFilter::Nearest);
    g.enable_cap(Capability::Texture2D);
    g.multi_tex_coord(u1, [0.5, 0.25, 0.0, 1.0]);
    g.client_active_unit(u1);
    g.enable_array(ClientArray::VertexArray);
    g.enable_array(ClientArray::TextureCoordArray);
    g.disable_array(ClientArray::TextureCoordArray);
    g.vertex_pointer(2, 0, &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    g.draw_arrays_mode(PrimitiveMode::Triangles, 0, 3);
    draws.push(last_draw(g));
    g.draw_elements_u16_mode(PrimitiveMode::LineLoop, &[0, 1, 2]);
    draws.push(last_draw(g));
    g.draw_elements_u32_mode(PrimitiveMode::Points, &[2, 1]);
    draws.push(last_draw(g));
    g.draw_elements_of(PrimitiveMode::TriangleFan, 3, IndexType::UnsignedByte, &[2, 0, 1]);
    draws.push(last_draw(g));
    g.clear_buffers(ClearMask::COLOR_BUFFER_BIT | ClearMask::DEPTH_BUFFER_BIT);
}

/// The state of the draw just issued, with no error recorded.
fn last_draw(ctx: &mut GlContext<NullBackend>) -> Arc<DrawState> {
    ctx.finish();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.backend_mut().last_draw.take().expect("the draw reached the backend")
}

/// Queries that the two scenes must answer alike (the rest of their state is in the
/// draws, which are compared whole).
const SCENE_QUERIES: &[GLenum] = &[
    gl::ALPHA_TEST_FUNC,
    gl::ALPHA_TEST_REF,
    gl::LIGHT_MODEL_AMBIENT,
    gl::LIGHT_MODEL_TWO_SIDE,
    gl::LIGHT_MODEL_LOCAL_VIEWER,
    gl::UNPACK_ALIGNMENT,
    gl::ACTIVE_TEXTURE,
    gl::CLIENT_ACTIVE_TEXTURE,
    gl::CURRENT_TEXTURE_COORDS,
];

#[test]
fn typed_calls_give_the_same_state_and_draws_as_raw_calls() {
    let (mut raw, mut typed) = (context(), context());
    let (mut raw_draws, mut typed_draws) = (Vec::new(), Vec::new());
    raw_scene(&mut raw, &mut raw_draws);
    typed_scene(&mut typed, &mut typed_draws);
    assert_eq!(raw.get_error(), gl::NO_ERROR);
    assert_eq!(typed.get_error(), gl::NO_ERROR);
    assert_eq!(raw_draws.len(), 4);
    for (i, (r, t)) in raw_draws.iter().zip(&typed_draws).enumerate() {
        assert_eq!(r, t, "draw {i}");
    }
    for &q in SCENE_QUERIES {
        assert_eq!(raw.get_float_v(q), typed.get_float_v(q), "query 0x{q:04X}");
    }
    for a in [gl::VERTEX_ARRAY, gl::TEXTURE_COORD_ARRAY] {
        assert_eq!(raw.is_enabled(a), typed.is_enabled(a), "0x{a:04X}");
    }
    assert_eq!(raw.get_error(), gl::NO_ERROR);
}

/// Framebuffer objects, copies, mipmaps, pixel transfers and lists: the typed calls give
/// the answers the raw calls give.
#[test]
fn typed_framebuffer_and_pixel_calls_match_raw_calls() {
    fn raw_calls(g: &mut GlContext<NullBackend>) -> Vec<i32> {
        let mut out = Vec::new();
        let tex = g.gen_textures(2);
        g.bind_texture(gl::TEXTURE_2D, tex[0]);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, 0);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
        g.generate_mipmap(gl::TEXTURE_2D);
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 2, gl::TEXTURE_WIDTH));
        let fb = g.gen_framebuffers(1)[0];
        let rb = g.gen_renderbuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        out.push(g.check_framebuffer_status(gl::FRAMEBUFFER) as i32);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex[0], 0);
        g.bind_renderbuffer(gl::RENDERBUFFER, rb);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, 8, 8);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb);
        out.push(g.check_framebuffer_status(gl::FRAMEBUFFER) as i32);
        out.push(g.get_integer_v(gl::FRAMEBUFFER_BINDING)[0]);
        out.push(g.get_integer_v(gl::RENDERBUFFER_BINDING)[0]);
        g.bind_texture(gl::TEXTURE_2D, tex[1]);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB, 0, 0, 4, 2, 0);
        g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 0, 0, 0, 2, 2);
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH));
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT));
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        out.push(g.read_pixels(0, 0, 3, 2, gl::RGB, gl::UNSIGNED_BYTE).len() as i32);
        g.window_pos2i(1, 1);
        g.draw_pixels(1, 1, gl::LUMINANCE, gl::FLOAT, &1.0f32.to_ne_bytes());
        out.push(g.glu_build_2d_mipmaps(gl::TEXTURE_2D, gl::RGBA as i32, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 16]));
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 1, gl::TEXTURE_HEIGHT));
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE_AND_EXECUTE);
        g.matrix_mode(gl::PROJECTION);
        g.end_list();
        out.push(g.get_integer_v(gl::MATRIX_MODE)[0]);
        out.push(g.get_error() as i32);
        out
    }
    fn typed_calls(g: &mut GlContext<NullBackend>) -> Vec<i32> {
        let mut out = Vec::new();
        let (t2d, img) = (TextureTarget::Tex2D, ImageTarget::Tex2D);
        let (fbt, rbt) = (FramebufferTarget::Framebuffer, RenderbufferTarget::Renderbuffer);
        let status = |s: Option<FramebufferStatus>| s.map_or(0, |s| s.gl() as i32);
        let tex = g.gen_textures(2);
        g.bind_tex(t2d, tex[0]);
        g.tex_image(img, 0, InternalFormat::Rgba, 8, 8, PixelFormat::Rgba, PixelType::UnsignedByte, None);
        g.set_base_level(t2d, 0);
        g.set_generate_mipmap(t2d, true);
        g.generate_mipmaps(t2d);
        out.push(g.tex_level_parameter(img, 2, TexLevelParam::TextureWidth));
        let fb = g.gen_framebuffers(1)[0];
        let rb = g.gen_renderbuffers(1)[0];
        g.bind_fbo(fbt, fb);
        out.push(status(g.framebuffer_status(fbt)));
        g.framebuffer_texture(fbt, Attachment::ColorAttachment0, img, tex[0], 0);
        g.bind_rbo(rbt, rb);
        g.renderbuffer_storage_as(rbt, RenderbufferFormat::DepthComponent24, 8, 8);
        g.framebuffer_rbo(fbt, Attachment::DepthAttachment, rbt, rb);
        out.push(status(g.framebuffer_status(fbt)));
        out.push(g.get_integer_v(gl::FRAMEBUFFER_BINDING)[0]);
        out.push(g.get_integer_v(gl::RENDERBUFFER_BINDING)[0]);
        g.bind_tex(t2d, tex[1]);
        g.copy_tex_image(img, 0, InternalFormat::Rgb, [0, 0, 4, 2]);
        g.copy_tex_sub_image(img, 0, (1, 0), [0, 0, 2, 2]);
        out.push(g.tex_level_parameter(img, 0, TexLevelParam::TextureWidth));
        out.push(g.tex_level_parameter(img, 0, TexLevelParam::TextureInternalFormat));
        g.pixel_store(PixelStoreParam::PackAlignment, 1);
        out.push(g.read_pixels_as([0, 0, 3, 2], PixelFormat::Rgb, PixelType::UnsignedByte).len() as i32);
        g.window_pos2i(1, 1);
        g.draw_pixels_as(1, 1, PixelFormat::Luminance, PixelType::Float, &1.0f32.to_ne_bytes());
        let (rgba, ub) = (PixelFormat::Rgba, PixelType::UnsignedByte);
        out.push(g.glu_build_mipmaps(img, InternalFormat::Rgba, 2, 2, rgba, ub, &[9; 16]));
        out.push(g.tex_level_parameter(img, 1, TexLevelParam::TextureHeight));
        g.bind_fbo(fbt, 0);
        let list = g.gen_lists(1);
        g.new_list_mode(list, ListMode::CompileAndExecute);
        g.set_matrix_mode(MatrixMode::Projection);
        g.end_list();
        out.push(g.get_integer_v(gl::MATRIX_MODE)[0]);
        out.push(g.get_error() as i32);
        out
    }
    let raw = raw_calls(&mut context());
    let typed = typed_calls(&mut context());
    assert_eq!(raw, typed);
    // The sequence means something: mip level 2 of 8×8 is 2 wide, the empty object is
    // incomplete, the attached one complete, the copy 4 wide, no error anywhere.
    assert_eq!(raw[0], 2);
    assert_eq!(raw[1] as GLenum, gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    assert_eq!(raw[2] as GLenum, gl::FRAMEBUFFER_COMPLETE);
    assert_eq!(raw[5], 4);
    assert_eq!(*raw.last().unwrap(), 0);
}

/// Every pixel-store parameter, client array and hint the typed API can name is accepted
/// without an error (a typed call never records INVALID_ENUM).
#[test]
fn every_typed_parameter_is_accepted() {
    let mut ctx = context();
    for &p in PixelStoreParam::ALL {
        let value = match p {
            PixelStoreParam::UnpackAlignment | PixelStoreParam::PackAlignment => 4,
            _ => 0,
        };
        ctx.pixel_store(p, value);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{p:?}");
    }
    for &a in ClientArray::ALL {
        ctx.enable_array(a);
        ctx.disable_array(a);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{a:?}");
    }
    for &t in HintTarget::ALL {
        for &m in HintMode::ALL {
            ctx.set_hint(t, m);
            assert_eq!(ctx.get_error(), gl::NO_ERROR, "{t:?} {m:?}");
        }
    }
    let light = LightId::new(0).unwrap();
    for &p in LightVecParam::ALL {
        ctx.light_vec(light, p, [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{p:?}");
    }
    for &p in LightScalarParam::ALL {
        ctx.light_scalar(light, p, 1.0);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{p:?}");
    }
    for &face in Face::ALL {
        for &c in MaterialColor::ALL {
            ctx.material_color(face, c, [0.5; 4]);
            ctx.color_material_mode(face, c);
        }
        ctx.material_shininess(face, 64.0);
        for &m in PolygonMode::ALL {
            ctx.polygon(face, m);
        }
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{face:?}");
    }
    for &c in ColorControl::ALL {
        ctx.light_model_color_control(c);
    }
    for &f in CompareFunc::ALL {
        ctx.alpha(f, 0.5);
    }
    let rb = ctx.gen_renderbuffers(1)[0];
    ctx.bind_rbo(RenderbufferTarget::Renderbuffer, rb);
    for &f in RenderbufferFormat::ALL {
        ctx.renderbuffer_storage_as(RenderbufferTarget::Renderbuffer, f, 4, 4);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{f:?}");
    }
    for &t in FramebufferTarget::ALL {
        ctx.bind_fbo(t, 0);
        assert_eq!(ctx.framebuffer_status(t), Some(FramebufferStatus::FramebufferComplete));
    }
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
}

#[test]
fn typed_combiner_calls_set_what_gl_tex_env_sets() {
    let mut ctx = context();
    ctx.active_unit(TextureUnit::ALL[3]);
    ctx.set_env_mode(EnvMode::Combine);
    ctx.set_combine_rgb(CombineFunc::Dot3Rgba);
    ctx.set_combine_alpha(CombineFunc::Interpolate);
    ctx.set_combine_rgb_arg(CombineArg::Arg1, CombineSource::Texture2, CombineOperand::OneMinusSrcAlpha);
    ctx.set_combine_alpha_arg(CombineArg::Arg2, CombineSource::PrimaryColor, CombineOperand::OneMinusSrcAlpha);
    ctx.set_combine_scale(CombineScale::Four, CombineScale::Two);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let f = |ctx: &mut GlContext<NullBackend>, p: TexEnvParam| ctx.tex_env_value(p);
    assert_eq!(f(&mut ctx, TexEnvParam::EnvMode), [gl::COMBINE as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::CombineRgb), [gl::DOT3_RGBA as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::CombineAlpha), [gl::INTERPOLATE as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Source1Rgb), [gl::TEXTURE2 as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Operand1Rgb), [gl::ONE_MINUS_SRC_ALPHA as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Source2Alpha), [gl::PRIMARY_COLOR as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Operand2Alpha), [gl::ONE_MINUS_SRC_ALPHA as f32]);
    assert_eq!(ctx.tex_env_ints(TexEnvParam::RgbScale), [4]);
    assert_eq!(ctx.tex_env_ints(TexEnvParam::AlphaScale), [2]);
    // What the types cannot rule out is still GL's error: DOT3 for alpha, a colour operand for alpha.
    ctx.set_combine_alpha(CombineFunc::Dot3Rgb);
    assert_eq!(ctx.get_error(), gl::INVALID_ENUM);
    ctx.set_combine_alpha_arg(CombineArg::Arg0, CombineSource::Texture, CombineOperand::SrcColor);
    assert_eq!(ctx.get_error(), gl::INVALID_ENUM);
    assert_eq!(f(&mut ctx, TexEnvParam::CombineAlpha), [gl::INTERPOLATE as f32]);
    // NV_texture_env_combine4's fourth argument.
    ctx.set_env_mode(EnvMode::Combine4Nv);
    ctx.set_combine_rgb_arg(CombineArg::Arg3, CombineSource::Zero, CombineOperand::OneMinusSrcColor);
    ctx.set_combine_alpha_arg(CombineArg::Arg3, CombineSource::Texture1, CombineOperand::SrcAlpha);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert_eq!(f(&mut ctx, TexEnvParam::EnvMode), [gl::COMBINE4_NV as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Source3RgbNv), [gl::ZERO as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Operand3RgbNv), [gl::ONE_MINUS_SRC_COLOR as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Source3AlphaNv), [gl::TEXTURE1 as f32]);
    assert_eq!(f(&mut ctx, TexEnvParam::Operand3AlphaNv), [gl::SRC_ALPHA as f32]);
}

#[test]
fn typed_3d_calls_define_what_gl_tex_image_3d_defines() {
    let mut ctx = context();
    ctx.bind_tex(TextureTarget::Tex3D, 5);
    let (rgba, ub) = (PixelFormat::Rgba, PixelType::UnsignedByte);
    ctx.tex_image_3d_as(0, InternalFormat::Rgba, (4, 2, 3), rgba, ub, Some(&[9; 96]));
    ctx.tex_sub_image_3d_as(0, (1, 0, 1), (2, 2, 2), rgba, ub, &[1; 32]);
    ctx.copy_tex_sub_image_3d_as(0, (0, 0, 2), [0, 0, 2, 2]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert_eq!(ctx.get_tex_level_parameter_i(gl::TEXTURE_3D, 0, gl::TEXTURE_DEPTH), 3);
    // Past the image's depth: GL's INVALID_VALUE.
    ctx.tex_sub_image_3d_as(0, (0, 0, 2), (1, 1, 2), rgba, ub, &[1; 8]);
    assert_eq!(ctx.get_error(), gl::INVALID_VALUE);
}

#[test]
fn typed_1d_calls_define_what_gl_tex_image_1d_defines() {
    let mut ctx = context();
    ctx.bind_tex(TextureTarget::Tex1D, 5);
    ctx.tex_image_1d_as(0, InternalFormat::Rgba, 8, PixelFormat::Rgba, PixelType::UnsignedByte, Some(&[9; 32]));
    ctx.tex_sub_image_1d_as(0, 2, 4, PixelFormat::Rgba, PixelType::UnsignedByte, &[1; 16]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert_eq!(ctx.tex_level_parameter(ImageTarget::Tex2D, 0, TexLevelParam::TextureWidth), 0);
    assert_eq!(ctx.get_tex_level_parameter_i(gl::TEXTURE_1D, 0, gl::TEXTURE_WIDTH), 8);
    assert_eq!(ctx.get_tex_level_parameter_i(gl::TEXTURE_1D, 0, gl::TEXTURE_HEIGHT), 1);
    // Past the image's width: GL's INVALID_VALUE.
    ctx.tex_sub_image_1d_as(0, 6, 4, PixelFormat::Rgba, PixelType::UnsignedByte, &[1; 16]);
    assert_eq!(ctx.get_error(), gl::INVALID_VALUE);
}
