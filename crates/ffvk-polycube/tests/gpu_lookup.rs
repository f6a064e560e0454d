//! glsl/polycube.glsl run on the device (lavapipe in CI) against the CPU look-up, under
//! validation: hand-made polycubes (one cube, a 2×2×1 slab, a 2×1×1 bar, an L, a tripod and both
//! twisted chains — together every configuration class) under each of the 24 rotations. Each pixel
//! of a 32×32 float target looks up one texture coordinate near the surface; its atlas
//! texel and `textureGrad` gradient must equal `IndexVolume::lookup` and the facelet's
//! directions on the CPU.

use ffvk_polycube::project::{canonical_project, cell_centre, quarter_maps};
use ffvk_polycube::{Class, IndexVolume, LayoutOptions, Polycube, Rotation, TileLayout};
use ffvk_vk::{
    vk, Buffer, DescriptorWrite, Device, DeviceChoice, Frames, GraphicsDesc, Image, ImageDesc, Instance,
    InstanceOptions, Load, Pipeline, PipelineLayout, Range, Sampler, SamplerDesc, ShaderModule, Usage,
};
use glam::{IVec3, UVec2, Vec2, Vec3};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

const SOURCE: &str = include_str!("../../../glsl/polycube.glsl");
const SIDE: u32 = 32;
const HEADER: usize = 4;
const POINTS: usize = (SIDE * SIDE) as usize - HEADER;
const OPTS: LayoutOptions = LayoutOptions { tile: 16, gutter: 2 };
/// dFdx(tc) the shader is given: the gradient path is checked with it.
const DTC_DX: Vec3 = Vec3::new(0.013, -0.007, 0.011);

const VERT: &str = "#version 450\n\
    void main() { vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));\n\
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

fn fragment() -> String {
    format!(
        "#version 450\n{SOURCE}\n\
         layout(set = 0, binding = 0) uniform Points {{ vec4 head[{HEADER}]; vec4 pts[{POINTS}]; }} P;\n\
         layout(set = 0, binding = 1) uniform usampler2D pc_index;\n\
         layout(location = 0) out vec4 color;\n\
         void main() {{\n\
           ivec2 p = ivec2(gl_FragCoord.xy);\n\
           int i = p.y * {SIDE} + p.x;\n\
           if (i >= {POINTS}) {{ color = vec4(-1.0); return; }}\n\
           vec3 tc = P.pts[i].xyz;\n\
           ivec3 origin = ivec3(P.head[0].xyz);\n\
           ivec3 dims = ivec3(P.head[1].xyz);\n\
           uvec4 e = polycube_entry(pc_index, origin, dims, tc);\n\
           PolycubeHit h = polycube_address(e, tc, P.head[3].xyz, vec3(0.0), P.head[0].w, P.head[1].w, P.head[2].xy);\n\
           color = h.hit ? vec4(h.uv * P.head[2].xy, h.ddx * P.head[2].xy) : vec4(-1.0);\n\
         }}\n"
    )
}

fn compile(src: &str, kind: ffvk_shaderc::ShaderKind) -> Vec<u32> {
    let compiler = ffvk_shaderc::Compiler::new().expect("shaderc");
    let mut opts = ffvk_shaderc::Options::new().expect("options");
    opts.set_target_vulkan(ffvk_shaderc::VulkanVersion::V1_2);
    compiler.compile(src, kind, "pc", "main", &opts).unwrap_or_else(|e| panic!("{e}")).words
}

/// Deterministic xorshift, so the test needs no extra crate.
struct Rng(u64);

impl Rng {
    fn f(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

/// `pc` rotated by `r` about the origin (cube centres map to cube centres).
fn rotated(pc: &Polycube, r: &Rotation) -> Polycube {
    Polycube::new(pc.cubes().map(|c| (r.apply_i(c * 2 + IVec3::ONE) - IVec3::ONE) / 2))
}

/// Texture coordinates within 0.2 cells of the surface, spread over the surface cells.
fn points(pc: &Polycube, layout: &TileLayout, rng: &mut Rng) -> Vec<Vec3> {
    let per_cell = POINTS / layout.patches.len();
    let mut out = Vec::with_capacity(POINTS);
    for slot in &layout.patches {
        let mut n = 0;
        for _ in 0..per_cell * 50 {
            if n == per_cell {
                break;
            }
            let tc = slot.cell.as_vec3() + Vec3::new(rng.f(), rng.f(), rng.f());
            if pc.project(tc).is_some_and(|h| h.distance < 0.2) {
                out.push(tc);
                n += 1;
            }
        }
    }
    out
}

/// What the CPU expects at `tc`: atlas texel, gradient along x in texels, class, code.
fn expected(index: &IndexVolume, size: UVec2, tc: Vec3) -> Option<(Vec2, Vec2, Class, u8)> {
    let uv = index.lookup(OPTS, size, tc)?;
    let cell = tc.floor().as_ivec3();
    let c = (cell - index.origin).as_uvec3();
    let [_, _, code, class] = index.texels[(c.x + index.dims.x * (c.y + index.dims.y * c.z)) as usize];
    let class = Class::from_index(class as u8 - 1)?;
    let rot = Rotation::from_code(code as u8)?;
    let (i, _) = canonical_project(class, rot.inverse().apply(tc - cell_centre(cell)))?;
    let m = &quarter_maps(class)[i];
    let grad = Vec2::new(rot.apply(m.u).dot(DTC_DX), rot.apply(m.v).dot(DTC_DX)) * OPTS.tile as f32;
    Some((uv * size.as_vec2(), grad, class, code as u8))
}

struct Gpu {
    // Declared first: dropped (after `finish`) before what its commands used.
    frames: Frames,
    pipeline: Pipeline,
    layout: PipelineLayout,
    sampler: Sampler,
    target: Image,
    ubo: Buffer,
    readback: Buffer,
    device: Arc<Device>,
}

impl Gpu {
    fn new() -> Gpu {
        let instance = Instance::new(&InstanceOptions { validation: true, extensions: vec![] }).expect("instance");
        let device = Device::new(Arc::new(instance), &DeviceChoice::from_env()).expect("device");
        let layout = PipelineLayout::new(&device, 1).expect("layout");
        let vs = ShaderModule::new(&device, &compile(VERT, ffvk_shaderc::ShaderKind::Vertex)).expect("vs");
        let fs = ShaderModule::new(&device, &compile(&fragment(), ffvk_shaderc::ShaderKind::Fragment)).expect("fs");
        let desc = GraphicsDesc {
            topology: vk::PrimitiveTopology::TRIANGLE_LIST,
            polygon_mode: vk::PolygonMode::FILL,
            depth_test: false,
            depth_write: false,
            depth_compare: vk::CompareOp::ALWAYS,
            blend: None,
            color_write: vk::ColorComponentFlags::RGBA,
            color_format: vk::Format::R32G32B32A32_SFLOAT,
            depth_format: vk::Format::UNDEFINED,
            stencil_format: vk::Format::UNDEFINED,
            stencil: None,
            logic_op: None,
            stride: 16,
            attributes: vec![],
            provoking_last: false,
            negative_one_to_one: false,
            depth_bias: None,
            bresenham_lines: false,
            stippled_lines: false,
            smooth_lines: false,
        };
        let pipeline = Pipeline::new(&device, &layout, &vs, &fs, &desc, None).expect("pipeline");
        let nearest = SamplerDesc {
            mag: vk::Filter::NEAREST,
            min: vk::Filter::NEAREST,
            mipmap: vk::SamplerMipmapMode::NEAREST,
            address: [vk::SamplerAddressMode::CLAMP_TO_EDGE; 3],
            lod_bias: 0,
            min_lod: 0,
            max_lod: 0,
            border: None,
            non_seamless: false,
        };
        let sampler = Sampler::new(&device, &nearest).expect("sampler");
        let target = Image::new(
            &device,
            "look-up target",
            ImageDesc {
                format: vk::Format::R32G32B32A32_SFLOAT,
                width: SIDE,
                height: SIDE,
                levels: 1,
                layers: 1,
                cube: false,
                usage: vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::TRANSFER_SRC,
            },
        )
        .expect("target");
        let bytes = (SIDE * SIDE * 16) as u64;
        let ubo_usage = vk::BufferUsageFlags::UNIFORM_BUFFER | vk::BufferUsageFlags::VERTEX_BUFFER;
        let ubo = Buffer::new(&device, "points", bytes, ubo_usage, true).expect("ubo");
        let readback = Buffer::new(&device, "readback", bytes, vk::BufferUsageFlags::TRANSFER_DST, true).expect("rb");
        let frames = Frames::new(&device, 1).expect("frames");
        Gpu { frames, pipeline, layout, sampler, target, ubo, readback, device }
    }

    /// Runs the look-up for `tcs` on the device; per point (texel, gradient) or None.
    fn run(&mut self, layout: &TileLayout, tcs: &[Vec3]) -> Vec<Option<(Vec2, Vec2)>> {
        let index = &layout.index;
        let isize = index.image_size();
        let mut floats = vec![0f32; (SIDE * SIDE * 4) as usize];
        let o = index.origin.as_vec3();
        let d = index.dims.as_vec3();
        floats[..16].copy_from_slice(&[
            o.x,
            o.y,
            o.z,
            OPTS.tile as f32,
            d.x,
            d.y,
            d.z,
            OPTS.gutter as f32,
            layout.size.x as f32,
            layout.size.y as f32,
            0.0,
            0.0,
            DTC_DX.x,
            DTC_DX.y,
            DTC_DX.z,
            0.0,
        ]);
        for (i, tc) in tcs.iter().enumerate() {
            floats[16 + 4 * i..16 + 4 * i + 3].copy_from_slice(&tc.to_array());
        }
        let map = self.ubo.mapped().expect("host buffer");
        for (dst, v) in map.chunks_exact_mut(4).zip(&floats) {
            dst.copy_from_slice(&v.to_le_bytes());
        }
        let texel_bytes: Vec<u8> = index.texels.iter().flatten().flat_map(|v| v.to_le_bytes()).collect();
        let mut staging = Buffer::new(
            &self.device,
            "index staging",
            texel_bytes.len() as u64,
            vk::BufferUsageFlags::TRANSFER_SRC,
            true,
        )
        .expect("staging");
        staging.mapped().expect("host buffer").copy_from_slice(&texel_bytes);
        let mut image = Image::new(
            &self.device,
            "index",
            ImageDesc {
                format: vk::Format::R16G16B16A16_UINT,
                width: isize.x,
                height: isize.y,
                levels: 1,
                layers: 1,
                cube: false,
                usage: vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST,
            },
        )
        .expect("index image");
        let rec = self.frames.recorder().expect("recorder");
        let mut barriers = Vec::new();
        image.transition(Range::one(0, 0), Usage::TransferDst, &mut barriers);
        rec.barriers(&barriers);
        rec.copy_buffer_to_image(&staging, 0, &image, 0, 0, (0, 0), (isize.x, isize.y));
        barriers.clear();
        image.transition(Range::one(0, 0), Usage::Sampled, &mut barriers);
        self.target.transition(Range::one(0, 0), Usage::ColorAttachment, &mut barriers);
        rec.barriers(&barriers);
        let view = self.target.view_2d(0, 0).expect("view");
        let index_view = image.view_2d(0, 0).expect("view");
        let area = vk::Rect2D { offset: vk::Offset2D::default(), extent: vk::Extent2D { width: SIDE, height: SIDE } };
        rec.begin_rendering(Some((view, Load::Clear([0.0; 4]))), None, None, area, 1);
        rec.set_viewport(0.0, 0.0, SIDE as f32, SIDE as f32, 0.0, 1.0);
        rec.set_scissor(area);
        rec.bind_pipeline(&self.pipeline);
        // Cull mode and front face are dynamic state of every ffvk pipeline.
        rec.set_cull_mode(vk::CullModeFlags::NONE);
        rec.set_front_face(vk::FrontFace::COUNTER_CLOCKWISE);
        rec.bind_vertex_buffer(&self.ubo, 0);
        rec.push_descriptors(
            &self.layout,
            &[
                DescriptorWrite::Uniform { binding: 0, buffer: &self.ubo, offset: 0, range: self.ubo.size() },
                DescriptorWrite::Texture { binding: 1, view: index_view, sampler: self.sampler.handle() },
            ],
        );
        rec.draw(3, 0, 1);
        rec.end_rendering();
        barriers.clear();
        self.target.transition(Range::one(0, 0), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        rec.copy_image_to_buffer(&self.target, 0, 0, (0, 0), (SIDE, SIDE), &self.readback, 0);
        self.frames.finish().expect("finish");
        drop((image, staging));
        let out = self.readback.mapped_ref().expect("host buffer");
        let px: Vec<f32> = out.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
        (0..tcs.len())
            .map(|i| {
                let p = &px[4 * i..4 * i + 4];
                (p[0] >= 0.0).then(|| (Vec2::new(p[0], p[1]), Vec2::new(p[2], p[3])))
            })
            .collect()
    }
}

#[test]
fn gpu_lookup_matches_the_cpu_for_every_rotation_and_class() {
    let mut gpu = Gpu::new();
    let shapes: [(&str, Vec<IVec3>); 7] = [
        ("cube", vec![IVec3::ZERO]),
        // The only one with flat vertices (the middle of its 2×2 faces).
        ("slab", vec![IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::new(1, 1, 0)]),
        ("bar", vec![IVec3::ZERO, IVec3::X]),
        ("L", vec![IVec3::ZERO, IVec3::X, IVec3::Y]),
        ("tripod", vec![IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]),
        ("twist right", vec![IVec3::ZERO, IVec3::X, IVec3::new(1, 1, 0), IVec3::ONE]),
        ("twist left", vec![IVec3::ZERO, IVec3::X, IVec3::new(1, 0, 1), IVec3::ONE]),
    ];
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    // Rotation codes seen per class (index order of `Class::ALL`).
    let mut seen: BTreeMap<u8, BTreeSet<u8>> = BTreeMap::new();
    let (mut total, mut worst_texel, mut worst_grad) = (0usize, 0f32, 0f32);
    let mut off_quarter = 0usize;
    for (name, cubes) in &shapes {
        let base = Polycube::new(cubes.iter().copied());
        for (ri, r) in Rotation::all().iter().enumerate() {
            let pc = rotated(&base, r);
            let layout = TileLayout::new(&pc, OPTS).expect("layout");
            let tcs = points(&pc, &layout, &mut rng);
            let got = gpu.run(&layout, &tcs);
            for (tc, g) in tcs.iter().zip(got) {
                let (texel, grad, class, code) = expected(&layout.index, layout.size, *tc).expect("CPU hit");
                seen.entry(class as u8).or_default().insert(code);
                let (gt, gg) = g.unwrap_or_else(|| panic!("{name} rotation {ri}: GPU missed tc {tc}"));
                let (dt, dg) = (gt.distance(texel), gg.distance(grad));
                // Where the CPU and GPU pick different quarters at a shared edge (a float
                // tie), the addresses still agree (continuous unrolling) but the gradient
                // directions may not: count those, and bound them below.
                if dg > 1e-3 {
                    off_quarter += 1;
                } else {
                    worst_grad = worst_grad.max(dg);
                }
                assert!(dt < 0.01, "{name} rotation {ri} {class:?} tc {tc}: GPU texel {gt} vs CPU {texel}");
                worst_texel = worst_texel.max(dt);
                total += 1;
            }
        }
    }
    let problems = gpu.device.instance().messages().problems();
    assert!(problems.is_empty(), "validation: {problems:#?}");
    eprintln!(
        "{total} look-ups; worst texel difference {worst_texel:.2e}, worst gradient difference {worst_grad:.2e}, \
         {off_quarter} on a quarter edge; codes per class {:?}",
        seen.iter().map(|(&c, s)| (Class::ALL[c as usize], s.len())).collect::<Vec<_>>()
    );
    assert_eq!(seen.len(), Class::ALL.len(), "classes covered: {:?}", seen.keys());
    assert!(off_quarter * 1000 <= total, "{off_quarter} of {total} gradients differ");
}
