//! The default framebuffer's accumulation buffer, on the GPU.
//!
//! An RGBA32F image the size of the framebuffer holds each channel in Mesa's signed 16-bit
//! units (1.0 = 32767), so the values and truncations of Mesa's `main/accum.c` (what
//! llvmpipe does on its RGBA_SNORM16 buffer) are exact in float. Each operation is one
//! rendering of a triangle over the scissored region (`glsl/accum.frag`):
//! - clear: `vkCmdClearAttachments` on the accumulation image;
//! - GL_LOAD / GL_ACCUM: the colour image is sampled (texelFetch) and `trunc(colour × value
//!   × 32767)` written, for GL_ACCUM added by blending (ONE, ONE);
//! - GL_ADD / GL_MULT: the value written with blending (ONE, ONE) / (ZERO, SRC_COLOR);
//! - GL_RETURN: the accumulation image is sampled and `acc × value / 32767` written into
//!   the colour image under GL's colour mask (the attachment's UNORM conversion clamps and
//!   rounds as Mesa's packing does).
//!
//! Layouts move through the images' tracked usages (`Image::transition`), so every
//! read-after-write between the passes and the draws around them has its barrier.
//! Differences from Mesa, outside any sane program's range: values are not wrapped at
//! 16 bits, and GL_MULT does not truncate.

use std::collections::HashMap;

use ffvk_gl::accum::AccumCmd;
use ffvk_gl::cmd::{RenderTarget, Vertex};
use ffvk_shadergen::Stage;
use ffvk_vk::{vk, Blend, DescriptorWrite, GraphicsDesc, Image, ImageDesc, Load, Pipeline, Range, Recorder, Sampler};
use ffvk_vk::{SamplerDesc, ShaderModule, Usage, VertexAttribute};

use crate::exec::rect;
use crate::{RenderError, Renderer};

/// Format of the accumulation image: float, so Mesa's 16-bit integer values are exact.
const FORMAT: vk::Format = vk::Format::R32G32B32A32_SFLOAT;

/// The passes' pipelines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Pass {
    /// Reads the colour buffer into the accumulation image (replacing or adding).
    Read { add: bool },
    /// Writes the value into the accumulation image with blending (add, or multiply).
    Value { mult: bool },
    /// Writes the accumulation into the colour image under a colour mask (bits RGBA).
    Return { mask: u8 },
}

/// The accumulation image and its pipelines (created at first use).
#[derive(Default)]
pub(crate) struct AccumBuffer {
    image: Option<Image>,
    /// Vertex, read, value and return modules.
    modules: Option<[ShaderModule; 4]>,
    pipelines: HashMap<Pass, Pipeline>,
}

impl AccumBuffer {
    /// Puts `image` (another drawable's accumulation buffer, or None) in place of this
    /// one's, which is returned (`drawables.rs` parks it with its framebuffer).
    pub(crate) fn swap_image(&mut self, image: Option<Image>) -> Option<Image> {
        std::mem::replace(&mut self.image, image)
    }
}

impl Renderer {
    /// Executes one accumulation command (outside a rendering).
    pub(crate) fn accum(
        &mut self,
        rec: &Recorder,
        op: AccumCmd,
        scissor: Option<[i32; 4]>,
        color_mask: [bool; 4],
    ) -> Result<(), RenderError> {
        // Only the default framebuffer has an accumulation buffer; ffvk-gl sends no
        // accumulation command while an FBO or a capture is the target (INVALID_OPERATION).
        if self.current != RenderTarget::Default {
            return Ok(());
        }
        let fb = (self.target.width(), self.target.height());
        // GL_LOAD / GL_ACCUM read a read drawable (`drawables.rs`) only where it has pixels:
        // the pass fetches texels at the fragment's position.
        let within = match op {
            AccumCmd::Read { .. } => {
                let r = self.read_size();
                (r.0.min(fb.0), r.1.min(fb.1))
            }
            _ => fb,
        };
        let area =
            scissor.map_or(rect(0, 0, fb.0 as i32, fb.1 as i32, within), |[x, y, w, h]| rect(x, y, w, h, within));
        if area.extent.width == 0 || area.extent.height == 0 {
            return Ok(());
        }
        self.ensure_accum_image(fb)?;
        let mut barriers = Vec::new();
        let (pass, value) = match op {
            AccumCmd::Clear(v) => {
                let Some(img) = self.accum.image.as_mut() else { return Ok(()) };
                img.transition(Range::one(0, 0), Usage::ColorAttachment, &mut barriers);
                let view = img.view_2d(0, 0)?;
                rec.barriers(&barriers);
                rec.begin_rendering(Some((view, Load::Keep)), None, None, area, 1);
                rec.clear_attachments(Some(v), None, None, area, 1);
                rec.end_rendering();
                self.stats.renderings += 1;
                return Ok(());
            }
            AccumCmd::Read { scale, add } => (Pass::Read { add }, [scale; 4]),
            AccumCmd::Add(incr) => (Pass::Value { mult: false }, [incr; 4]),
            AccumCmd::Mult(m) => (Pass::Value { mult: true }, [m; 4]),
            AccumCmd::Return(scale) => {
                let mask = color_mask.iter().enumerate().fold(0u8, |m, (i, &on)| m | (u8::from(on) << i));
                (Pass::Return { mask }, [scale; 4])
            }
        };
        self.accum_pipeline(pass)?;
        let sampler = self.nearest_sampler()?;
        // GL_RETURN writes the buffer this pass draws; the others read the read buffer.
        let color = if matches!(pass, Pass::Return { .. }) {
            self.target.drawn()
        } else {
            crate::drawables::read_target(&mut self.target, &mut self.drawables).read()
        };
        let (Some(img), color) = (self.accum.image.as_mut(), color) else { return Ok(()) };
        // Source (sampled) and destination (attached) of the pass.
        let (src, dst) = match pass {
            Pass::Return { .. } => (img, color),
            Pass::Read { .. } => (color, img),
            Pass::Value { .. } => {
                img.transition(Range::one(0, 0), Usage::ColorAttachment, &mut barriers);
                (color, img)
            }
        };
        let src_view = if matches!(pass, Pass::Value { .. }) {
            None
        } else {
            src.transition(Range::one(0, 0), Usage::Sampled, &mut barriers);
            Some(src.view_2d(0, 0)?)
        };
        dst.transition(Range::one(0, 0), Usage::ColorAttachment, &mut barriers);
        let dst_view = dst.view_2d(0, 0)?;
        rec.barriers(&barriers);

        let slot = self.frames.slot();
        let v = |x: f32, y: f32| Vertex { position: [x, y, 0.0, 1.0], color: value, ..Vertex::default() };
        let verts = [v(-1.0, -1.0), v(3.0, -1.0), v(-1.0, 3.0)];
        let bytes: &[u8] = bytemuck::cast_slice(&verts);
        let size = std::mem::size_of::<Vertex>() as u64;
        let offset = self.rings[slot].vertices.push(&self.device, &mut self.frames, bytes, size)?;

        rec.begin_rendering(Some((dst_view, Load::Keep)), None, None, area, 1);
        self.stats.renderings += 1;
        let Some(p) = self.accum.pipelines.get(&pass) else {
            rec.end_rendering();
            return Ok(());
        };
        rec.bind_pipeline(p);
        rec.set_viewport(0.0, 0.0, fb.0 as f32, fb.1 as f32, 0.0, 1.0);
        rec.set_scissor(area);
        rec.set_stencil([[0; 3]; 2]);
        rec.set_line_width(1.0);
        rec.set_line_stipple(1, 0xFFFF);
        rec.set_cull_mode(vk::CullModeFlags::NONE);
        rec.set_front_face(vk::FrontFace::COUNTER_CLOCKWISE);
        if let Some(view) = src_view {
            rec.push_descriptors(&self.layout, &[DescriptorWrite::Texture { binding: 1, view, sampler }]);
        }
        rec.bind_vertex_buffer(self.rings[slot].vertices.buffer(), offset);
        rec.draw(3, 0, 1);
        self.stats.vk_draws += 1;
        rec.end_rendering();
        Ok(())
    }

    /// (Re)creates the accumulation image at the framebuffer's size (contents are
    /// undefined after a resize, as GL's).
    fn ensure_accum_image(&mut self, (w, h): (u32, u32)) -> Result<(), RenderError> {
        if self.accum.image.as_ref().is_some_and(|i| (i.desc().width, i.desc().height) == (w, h)) {
            return Ok(());
        }
        let desc = ImageDesc {
            format: FORMAT,
            width: w,
            height: h,
            levels: 1,
            layers: 1,
            cube: false,
            usage: vk::ImageUsageFlags::COLOR_ATTACHMENT | vk::ImageUsageFlags::SAMPLED,
        };
        let fresh = Image::new(&self.device, "accumulation buffer", desc)?;
        if let Some(old) = self.accum.image.replace(fresh) {
            self.frames.retire(old);
        }
        Ok(())
    }

    /// A nearest sampler (texelFetch ignores it, but the descriptor needs one).
    fn nearest_sampler(&mut self) -> Result<vk::Sampler, RenderError> {
        let sd = SamplerDesc {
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
        if !self.samplers.contains_key(&sd) {
            self.samplers.insert(sd, Sampler::new(&self.device, &sd)?);
        }
        Ok(self.samplers[&sd].handle())
    }

    /// Creates the pass's pipeline on first use.
    fn accum_pipeline(&mut self, pass: Pass) -> Result<(), RenderError> {
        if self.accum.pipelines.contains_key(&pass) {
            return Ok(());
        }
        if self.accum.modules.is_none() {
            let module = |stage: Stage, file: &str, pass: u32| -> Result<ShaderModule, RenderError> {
                let defines = [("ACCUM_PASS".to_string(), pass.to_string())];
                let words = self.compiler.compile(file, stage, &defines)?;
                Ok(ShaderModule::new(&self.device, &words)?)
            };
            let vs = module(Stage::Vertex, "accum.vert", 0)?;
            let read = module(Stage::Fragment, "accum.frag", 0)?;
            let value = module(Stage::Fragment, "accum.frag", 1)?;
            let ret = module(Stage::Fragment, "accum.frag", 2)?;
            self.accum.modules = Some([vs, read, value, ret]);
        }
        let add = Blend {
            src: vk::BlendFactor::ONE,
            dst: vk::BlendFactor::ONE,
            op: vk::BlendOp::ADD,
            src_alpha: vk::BlendFactor::ONE,
            dst_alpha: vk::BlendFactor::ONE,
            alpha_op: vk::BlendOp::ADD,
            constants: [0; 4],
        };
        let mult = Blend {
            src: vk::BlendFactor::ZERO,
            dst: vk::BlendFactor::SRC_COLOR,
            src_alpha: vk::BlendFactor::ZERO,
            dst_alpha: vk::BlendFactor::SRC_ALPHA,
            ..add
        };
        let (blend, write, format) = match pass {
            Pass::Read { add: true } | Pass::Value { mult: false } => {
                (Some(add), vk::ColorComponentFlags::RGBA, FORMAT)
            }
            Pass::Value { mult: true } => (Some(mult), vk::ColorComponentFlags::RGBA, FORMAT),
            Pass::Read { add: false } => (None, vk::ColorComponentFlags::RGBA, FORMAT),
            // Into the window's framebuffer, in its format (fixed for the renderer's life).
            Pass::Return { mask } => {
                (None, vk::ColorComponentFlags::from_raw(u32::from(mask)), self.target.color_format())
            }
        };
        let desc = GraphicsDesc {
            topology: vk::PrimitiveTopology::TRIANGLE_LIST,
            polygon_mode: vk::PolygonMode::FILL,
            depth_test: false,
            depth_write: false,
            depth_compare: vk::CompareOp::ALWAYS,
            blend,
            color_write: write,
            color_format: format,
            depth_format: vk::Format::UNDEFINED,
            stencil_format: vk::Format::UNDEFINED,
            stencil: None,
            logic_op: None,
            stride: std::mem::size_of::<Vertex>() as u32,
            attributes: vec![
                VertexAttribute {
                    location: 0,
                    format: vk::Format::R32G32B32A32_SFLOAT,
                    offset: std::mem::offset_of!(Vertex, position) as u32,
                },
                VertexAttribute {
                    location: 1,
                    format: vk::Format::R32G32B32A32_SFLOAT,
                    offset: std::mem::offset_of!(Vertex, color) as u32,
                },
            ],
            provoking_last: false,
            negative_one_to_one: false,
            depth_bias: None,
            bresenham_lines: false,
            stippled_lines: false,
            smooth_lines: false,
        };
        let Some([vs, read, value, ret]) = &self.accum.modules else { return Ok(()) };
        let fs = match pass {
            Pass::Read { .. } => read,
            Pass::Value { .. } => value,
            Pass::Return { .. } => ret,
        };
        let p = Pipeline::new(&self.device, &self.layout, vs, fs, &desc, self.pipeline_cache.as_ref())?;
        self.stats.pipelines += 1;
        self.accum.pipelines.insert(pass, p);
        Ok(())
    }
}
