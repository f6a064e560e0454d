//! Shader modules, the one pipeline layout, graphics pipelines and samplers.
//!
//! Every ffvk pipeline shares one layout: set 0 is a push-descriptor set with the
//! per-draw uniform block at binding 0 and one combined image sampler per texture unit at
//! bindings 1..=units. Viewport and scissor are dynamic, so pipelines depend only on the
//! state that really changes generated code or fixed raster state (the caller's key).

use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{check, VkResult};

/// A SPIR-V shader module.
pub struct ShaderModule {
    raw: vk::ShaderModule,
    device: Arc<Device>,
}

impl ShaderModule {
    /// Creates a module from SPIR-V words.
    pub fn new(device: &Arc<Device>, spirv: &[u32]) -> VkResult<Self> {
        let info = vk::ShaderModuleCreateInfo::default().code(spirv);
        // SAFETY: valid device; SPIR-V from shaderc (validated by the layer in tests).
        let raw = unsafe { device.raw().create_shader_module(&info, None) }.map_err(check("vkCreateShaderModule"))?;
        Ok(Self { raw, device: device.clone() })
    }
}

impl Drop for ShaderModule {
    fn drop(&mut self) {
        // SAFETY: modules are only needed during pipeline creation.
        unsafe { self.device.raw().destroy_shader_module(self.raw, None) };
    }
}

/// The shared pipeline layout (push-descriptor set 0).
pub struct PipelineLayout {
    set_layout: vk::DescriptorSetLayout,
    raw: vk::PipelineLayout,
    device: Arc<Device>,
}

impl PipelineLayout {
    /// Uniform block at binding 0 plus `samplers` combined image samplers at 1..=samplers.
    pub fn new(device: &Arc<Device>, samplers: u32) -> VkResult<Self> {
        let stages = vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT;
        Self::with_blocks(device, samplers, &[(0, stages)])
    }

    /// The vertex stage's uniform block at binding 0, `samplers` combined image samplers at
    /// 1..=samplers and the fragment stage's uniform block at `samplers + 1`: each block
    /// visible to its stage only, so a driver hands a stage only its own constants.
    pub fn with_fragment_block(device: &Arc<Device>, samplers: u32) -> VkResult<Self> {
        let blocks = [(0, vk::ShaderStageFlags::VERTEX), (samplers + 1, vk::ShaderStageFlags::FRAGMENT)];
        Self::with_blocks(device, samplers, &blocks)
    }

    fn with_blocks(device: &Arc<Device>, samplers: u32, blocks: &[(u32, vk::ShaderStageFlags)]) -> VkResult<Self> {
        let stages = vk::ShaderStageFlags::VERTEX | vk::ShaderStageFlags::FRAGMENT;
        let mut bindings: Vec<_> = blocks
            .iter()
            .map(|&(binding, stages)| {
                vk::DescriptorSetLayoutBinding::default()
                    .binding(binding)
                    .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                    .descriptor_count(1)
                    .stage_flags(stages)
            })
            .collect();
        for i in 0..samplers {
            bindings.push(
                vk::DescriptorSetLayoutBinding::default()
                    .binding(1 + i)
                    .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                    .descriptor_count(1)
                    .stage_flags(stages),
            );
        }
        let info = vk::DescriptorSetLayoutCreateInfo::default()
            .flags(vk::DescriptorSetLayoutCreateFlags::PUSH_DESCRIPTOR_KHR)
            .bindings(&bindings);
        let d = device.raw();
        // SAFETY: valid device; bindings are locals.
        let set_layout =
            unsafe { d.create_descriptor_set_layout(&info, None) }.map_err(check("vkCreateDescriptorSetLayout"))?;
        let sets = [set_layout];
        let info = vk::PipelineLayoutCreateInfo::default().set_layouts(&sets);
        // SAFETY: valid device and set layout.
        let raw = match unsafe { d.create_pipeline_layout(&info, None) } {
            Ok(l) => l,
            Err(r) => {
                // SAFETY: unused set layout.
                unsafe { d.destroy_descriptor_set_layout(set_layout, None) };
                return Err(check("vkCreatePipelineLayout")(r));
            }
        };
        Ok(Self { set_layout, raw, device: device.clone() })
    }

    pub(crate) fn raw(&self) -> vk::PipelineLayout {
        self.raw
    }
}

impl Drop for PipelineLayout {
    fn drop(&mut self) {
        // SAFETY: pipelines using this layout hold no reference after creation; owners
        // drop the layout after all command buffers using it completed.
        unsafe {
            self.device.raw().destroy_pipeline_layout(self.raw, None);
            self.device.raw().destroy_descriptor_set_layout(self.set_layout, None);
        }
    }
}

/// A VkPipelineCache, optionally seeded from bytes saved by an earlier run.
pub struct PipelineCache {
    raw: vk::PipelineCache,
    device: Arc<Device>,
}

impl PipelineCache {
    /// Creates a cache; `initial` may be empty or data from [`PipelineCache::data`] (the
    /// driver ignores data from another device or driver version).
    pub fn new(device: &Arc<Device>, initial: &[u8]) -> VkResult<Self> {
        let info = vk::PipelineCacheCreateInfo::default().initial_data(initial);
        // SAFETY: valid device; the driver validates the header of `initial`.
        let raw = match unsafe { device.raw().create_pipeline_cache(&info, None) } {
            Ok(c) => c,
            // Corrupt data: start empty rather than fail.
            Err(_) => {
                let empty = vk::PipelineCacheCreateInfo::default();
                // SAFETY: as above, without initial data.
                unsafe { device.raw().create_pipeline_cache(&empty, None) }.map_err(check("vkCreatePipelineCache"))?
            }
        };
        Ok(Self { raw, device: device.clone() })
    }

    /// The cache's contents, for saving.
    pub fn data(&self) -> VkResult<Vec<u8>> {
        // SAFETY: live cache of this device.
        unsafe { self.device.raw().get_pipeline_cache_data(self.raw) }.map_err(check("vkGetPipelineCacheData"))
    }
}

impl Drop for PipelineCache {
    fn drop(&mut self) {
        // SAFETY: pipeline creation using the cache has returned; the cache is not in use.
        unsafe { self.device.raw().destroy_pipeline_cache(self.raw, None) };
    }
}

/// One vertex attribute of the single interleaved vertex buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VertexAttribute {
    /// Shader location.
    pub location: u32,
    /// Format.
    pub format: vk::Format,
    /// Byte offset in the vertex.
    pub offset: u32,
}

/// Blend factors and operations of colour and alpha, and the blend constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Blend {
    /// Colour source factor.
    pub src: vk::BlendFactor,
    /// Colour destination factor.
    pub dst: vk::BlendFactor,
    /// Colour operation.
    pub op: vk::BlendOp,
    /// Alpha source factor.
    pub src_alpha: vk::BlendFactor,
    /// Alpha destination factor.
    pub dst_alpha: vk::BlendFactor,
    /// Alpha operation.
    pub alpha_op: vk::BlendOp,
    /// Blend constants as `f32` bits (hashable).
    pub constants: [u32; 4],
}

/// Fixed state of a graphics pipeline.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct GraphicsDesc {
    /// Primitive topology.
    pub topology: vk::PrimitiveTopology,
    /// Polygon mode.
    pub polygon_mode: vk::PolygonMode,
    /// Depth test enabled.
    pub depth_test: bool,
    /// Depth writes.
    pub depth_write: bool,
    /// Depth compare.
    pub depth_compare: vk::CompareOp,
    /// Blending (None = off).
    pub blend: Option<Blend>,
    /// Colour write mask.
    pub color_write: vk::ColorComponentFlags,
    /// Colour attachment format.
    pub color_format: vk::Format,
    /// Depth attachment format (UNDEFINED = none).
    pub depth_format: vk::Format,
    /// Stencil attachment format (UNDEFINED = none).
    pub stencil_format: vk::Format,
    /// Stencil test, front and back (None = off); compare mask, write mask and reference
    /// are dynamic state (`Recorder::set_stencil`).
    pub stencil: Option<[StencilFace; 2]>,
    /// Logic op replacing blending (None = off; needs the logicOp feature).
    pub logic_op: Option<vk::LogicOp>,
    /// Vertex stride in bytes.
    pub stride: u32,
    /// Vertex attributes.
    pub attributes: Vec<VertexAttribute>,
    /// GL flat shading takes the last vertex.
    pub provoking_last: bool,
    /// Clip z in [-1, 1] (VK_EXT_depth_clip_control).
    pub negative_one_to_one: bool,
    /// Depth bias: constant and slope factors as `f32` bits (None = off).
    pub depth_bias: Option<[u32; 2]>,
    /// Rasterise lines with Bresenham's rule (VK_EXT_line_rasterization), as GL does,
    /// instead of Vulkan's default parallelogram lines.
    pub bresenham_lines: bool,
    /// Stippled lines (GL's LINE_STIPPLE; factor and pattern are dynamic state). Needs
    /// `bresenham_lines` and the device's `stippledBresenhamLines`.
    pub stippled_lines: bool,
    /// Antialiased lines (GL's LINE_SMOOTH: VK_EXT_line_rasterization's smooth
    /// rectangular mode, replaces Bresenham).
    pub smooth_lines: bool,
}

/// One face's stencil operations and comparison (the masks and reference are dynamic).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StencilFace {
    /// Stencil test fails.
    pub fail: vk::StencilOp,
    /// Both tests pass.
    pub pass: vk::StencilOp,
    /// Stencil passes, depth fails.
    pub depth_fail: vk::StencilOp,
    /// Comparison.
    pub compare: vk::CompareOp,
}

impl StencilFace {
    fn state(&self) -> vk::StencilOpState {
        vk::StencilOpState {
            fail_op: self.fail,
            pass_op: self.pass,
            depth_fail_op: self.depth_fail,
            compare_op: self.compare,
            ..Default::default()
        }
    }
}

/// A graphics pipeline.
pub struct Pipeline {
    raw: vk::Pipeline,
    device: Arc<Device>,
}

impl Pipeline {
    /// Creates a graphics pipeline for dynamic rendering.
    pub fn new(
        device: &Arc<Device>,
        layout: &PipelineLayout,
        vs: &ShaderModule,
        fs: &ShaderModule,
        desc: &GraphicsDesc,
        cache: Option<&PipelineCache>,
    ) -> VkResult<Self> {
        let stages = [
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::VERTEX)
                .module(vs.raw)
                .name(c"main"),
            vk::PipelineShaderStageCreateInfo::default()
                .stage(vk::ShaderStageFlags::FRAGMENT)
                .module(fs.raw)
                .name(c"main"),
        ];
        let vb = [vk::VertexInputBindingDescription {
            binding: 0,
            stride: desc.stride,
            input_rate: vk::VertexInputRate::VERTEX,
        }];
        let attrs: Vec<_> = desc
            .attributes
            .iter()
            .map(|a| vk::VertexInputAttributeDescription {
                location: a.location,
                binding: 0,
                format: a.format,
                offset: a.offset,
            })
            .collect();
        let vertex_input = vk::PipelineVertexInputStateCreateInfo::default()
            .vertex_binding_descriptions(&vb)
            .vertex_attribute_descriptions(&attrs);
        let ia = vk::PipelineInputAssemblyStateCreateInfo::default().topology(desc.topology);
        let mut clip = vk::PipelineViewportDepthClipControlCreateInfoEXT::default().negative_one_to_one(true);
        let mut viewport = vk::PipelineViewportStateCreateInfo::default().viewport_count(1).scissor_count(1);
        if desc.negative_one_to_one {
            viewport = viewport.push_next(&mut clip);
        }
        let mut provoking = vk::PipelineRasterizationProvokingVertexStateCreateInfoEXT::default()
            .provoking_vertex_mode(vk::ProvokingVertexModeEXT::LAST_VERTEX);
        let mut raster =
            vk::PipelineRasterizationStateCreateInfo::default().polygon_mode(desc.polygon_mode).line_width(1.0);
        if let Some([constant, slope]) = desc.depth_bias {
            raster = raster
                .depth_bias_enable(true)
                .depth_bias_constant_factor(f32::from_bits(constant))
                .depth_bias_slope_factor(f32::from_bits(slope));
        }
        if desc.provoking_last {
            raster = raster.push_next(&mut provoking);
        }
        let caps = device.caps();
        let mode = if desc.smooth_lines && caps.smooth_lines {
            vk::LineRasterizationModeEXT::RECTANGULAR_SMOOTH
        } else {
            vk::LineRasterizationModeEXT::BRESENHAM
        };
        let mut line_state = vk::PipelineRasterizationLineStateCreateInfoEXT::default()
            .line_rasterization_mode(mode)
            .stippled_line_enable(
                desc.stippled_lines
                    && if mode == vk::LineRasterizationModeEXT::BRESENHAM {
                        caps.stippled_lines
                    } else {
                        caps.stippled_smooth_lines
                    },
            );
        if desc.bresenham_lines || (desc.smooth_lines && caps.smooth_lines) {
            raster = raster.push_next(&mut line_state);
        }
        let ms = vk::PipelineMultisampleStateCreateInfo::default().rasterization_samples(vk::SampleCountFlags::TYPE_1);
        let ds = vk::PipelineDepthStencilStateCreateInfo::default()
            .depth_test_enable(desc.depth_test)
            .depth_write_enable(desc.depth_write)
            .depth_compare_op(desc.depth_compare)
            .stencil_test_enable(desc.stencil.is_some())
            .front(desc.stencil.map_or(vk::StencilOpState::default(), |s| s[0].state()))
            .back(desc.stencil.map_or(vk::StencilOpState::default(), |s| s[1].state()));
        let mut att = vk::PipelineColorBlendAttachmentState::default().color_write_mask(desc.color_write);
        if let Some(b) = desc.blend {
            att = att
                .blend_enable(true)
                .src_color_blend_factor(b.src)
                .dst_color_blend_factor(b.dst)
                .color_blend_op(b.op)
                .src_alpha_blend_factor(b.src_alpha)
                .dst_alpha_blend_factor(b.dst_alpha)
                .alpha_blend_op(b.alpha_op);
        }
        let atts = [att];
        let constants = desc.blend.map_or([0.0; 4], |b| b.constants.map(f32::from_bits));
        let mut blend = vk::PipelineColorBlendStateCreateInfo::default().attachments(&atts).blend_constants(constants);
        if let Some(op) = desc.logic_op {
            blend = blend.logic_op_enable(true).logic_op(op);
        }
        // Line width, stipple, the stencil masks/reference, cull mode and front face are
        // dynamic so that GL's glLineWidth/glLineStipple/glStencilMask/glCullFace/glFrontFace
        // do not create pipelines (a program alternating windings between draws would
        // otherwise alternate pipelines); every pipeline has the same dynamic set, so values
        // set once stay valid across pipeline binds. Cull mode and front face are core in
        // Vulkan 1.3, which ffvk requires.
        let mut dynamic = vec![
            vk::DynamicState::VIEWPORT,
            vk::DynamicState::SCISSOR,
            vk::DynamicState::STENCIL_COMPARE_MASK,
            vk::DynamicState::STENCIL_WRITE_MASK,
            vk::DynamicState::STENCIL_REFERENCE,
            vk::DynamicState::CULL_MODE,
            vk::DynamicState::FRONT_FACE,
        ];
        if caps.wide_lines {
            dynamic.push(vk::DynamicState::LINE_WIDTH);
        }
        if caps.stippled_lines || caps.stippled_smooth_lines {
            dynamic.push(vk::DynamicState::LINE_STIPPLE_EXT);
        }
        let dyn_info = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic);
        let formats = [desc.color_format];
        let mut rendering = vk::PipelineRenderingCreateInfo::default()
            .color_attachment_formats(&formats)
            .depth_attachment_format(desc.depth_format)
            .stencil_attachment_format(desc.stencil_format);
        let info = vk::GraphicsPipelineCreateInfo::default()
            .stages(&stages)
            .vertex_input_state(&vertex_input)
            .input_assembly_state(&ia)
            .viewport_state(&viewport)
            .rasterization_state(&raster)
            .multisample_state(&ms)
            .depth_stencil_state(&ds)
            .color_blend_state(&blend)
            .dynamic_state(&dyn_info)
            .layout(layout.raw())
            .push_next(&mut rendering);
        // SAFETY: valid device; every struct the create info points to is a local alive
        // across the call.
        let raw = unsafe {
            device.raw().create_graphics_pipelines(cache.map_or(vk::PipelineCache::null(), |c| c.raw), &[info], None)
        }
        .map_err(|(_, r)| check("vkCreateGraphicsPipelines")(r))?[0];
        Ok(Self { raw, device: device.clone() })
    }

    pub(crate) fn raw(&self) -> vk::Pipeline {
        self.raw
    }
}

impl Drop for Pipeline {
    fn drop(&mut self) {
        // SAFETY: owners keep pipelines until all command buffers using them completed.
        unsafe { self.device.raw().destroy_pipeline(self.raw, None) };
    }
}

/// Sampler state, hashable (floats as bits) for the sampler cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SamplerDesc {
    /// Magnification filter.
    pub mag: vk::Filter,
    /// Minification filter.
    pub min: vk::Filter,
    /// Mip-map mode.
    pub mipmap: vk::SamplerMipmapMode,
    /// Address modes for u, v, w.
    pub address: [vk::SamplerAddressMode; 3],
    /// Bias bits (f32::to_bits).
    pub lod_bias: u32,
    /// minLod bits.
    pub min_lod: u32,
    /// maxLod bits.
    pub max_lod: u32,
    /// Custom border colour bits (RGBA f32), None = transparent black.
    pub border: Option<[u32; 4]>,
    /// Sample cube maps per face (GL 2.1).
    pub non_seamless: bool,
}

/// A sampler.
pub struct Sampler {
    raw: vk::Sampler,
    device: Arc<Device>,
}

impl Sampler {
    /// Creates a sampler; the caller clamps the bias to the device limit.
    pub fn new(device: &Arc<Device>, d: &SamplerDesc) -> VkResult<Self> {
        let mut info = vk::SamplerCreateInfo::default()
            .mag_filter(d.mag)
            .min_filter(d.min)
            .mipmap_mode(d.mipmap)
            .address_mode_u(d.address[0])
            .address_mode_v(d.address[1])
            .address_mode_w(d.address[2])
            .mip_lod_bias(f32::from_bits(d.lod_bias))
            .min_lod(f32::from_bits(d.min_lod))
            .max_lod(f32::from_bits(d.max_lod))
            .border_color(vk::BorderColor::FLOAT_TRANSPARENT_BLACK);
        let color = d.border.map(|c| c.map(f32::from_bits)).unwrap_or([0.0; 4]);
        let mut custom = vk::SamplerCustomBorderColorCreateInfoEXT::default()
            .custom_border_color(vk::ClearColorValue { float32: color })
            .format(vk::Format::UNDEFINED);
        if d.border.is_some() && device.caps().custom_border_color {
            info = info.border_color(vk::BorderColor::FLOAT_CUSTOM_EXT).push_next(&mut custom);
        }
        if d.non_seamless && device.caps().non_seamless_cube_map {
            info = info.flags(vk::SamplerCreateFlags::NON_SEAMLESS_CUBE_MAP_EXT);
        }
        // SAFETY: valid device; chained struct is a local.
        let raw = unsafe { device.raw().create_sampler(&info, None) }.map_err(check("vkCreateSampler"))?;
        Ok(Self { raw, device: device.clone() })
    }

    /// Raw handle for descriptor writes.
    pub fn handle(&self) -> vk::Sampler {
        self.raw
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        // SAFETY: samplers live in a cache dropped after the device is idle.
        unsafe { self.device.raw().destroy_sampler(self.raw, None) };
    }
}
