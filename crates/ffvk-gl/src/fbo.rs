//! Framebuffer and renderbuffer objects (ARB/EXT_framebuffer_object): render to a 2D
//! texture level or a cube face — the direct path for dynamic cube maps.
//!
//! Two bindings, as GL 3.0 §4.4.1: DRAW_FRAMEBUFFER (`bound`: what draws, clears and
//! glDrawPixels write) and READ_FRAMEBUFFER (`read_bound`: what glReadPixels, glCopyPixels,
//! glCopyTex* and glBlitFramebuffer read); FRAMEBUFFER binds both. The backend has one
//! current target: a read switches it to the read framebuffer (`sync_read_target`) and the
//! next draw switches it back (`sync_target`), so equal bindings cost nothing.

use crate::names::NameMap;

use crate::cmd::{Cmd, RenderTarget};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::texture::image_target;
use crate::GLenum;

/// A colour attachment: texture name, image target (2D or cube face) and level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexAttachment {
    /// Texture name.
    pub texture: u32,
    /// TEXTURE_2D or a cube face target.
    pub target: GLenum,
    /// Level.
    pub level: i32,
}

/// GL_MAX_COLOR_ATTACHMENTS: COLOR_ATTACHMENT0…7, as llvmpipe.
pub const MAX_COLOR: usize = 8;

/// The attachment index `buf` (a draw or read buffer) names on a framebuffer object.
pub(crate) fn color_index(buf: GLenum) -> Option<usize> {
    let i = buf.wrapping_sub(gl::COLOR_ATTACHMENT0) as usize;
    (i < MAX_COLOR).then_some(i)
}

/// A framebuffer object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fbo {
    /// COLOR_ATTACHMENT0…7 as texture images.
    pub colors: [Option<TexAttachment>; MAX_COLOR],
    /// COLOR_ATTACHMENT0…7 as renderbuffers (an index has a texture or a renderbuffer).
    pub color_rbs: [Option<u32>; MAX_COLOR],
    /// DEPTH_ATTACHMENT renderbuffer.
    pub depth_rb: Option<u32>,
    /// STENCIL_ATTACHMENT renderbuffer (DEPTH_STENCIL_ATTACHMENT sets both).
    pub stencil_rb: Option<u32>,
    /// DEPTH_ATTACHMENT depth texture (name, level, cube face or 0): see `depthtex.rs`.
    pub depth_tex: Option<(u32, i32, u32)>,
    /// STENCIL_ATTACHMENT depth-stencil texture (name, level, cube face or 0).
    pub stencil_tex: Option<(u32, i32, u32)>,
    /// glDrawBuffer of this framebuffer (GL 3.0: per framebuffer; None = the initial
    /// COLOR_ATTACHMENT0).
    pub draw_buffer: Option<GLenum>,
    /// glReadBuffer of this framebuffer.
    pub read_buffer: Option<GLenum>,
}

impl Fbo {
    /// The attachment index draws write: the draw buffer's (None for NONE).
    pub(crate) fn draw_index(&self) -> Option<usize> {
        color_index(self.draw_buffer.unwrap_or(gl::COLOR_ATTACHMENT0))
    }

    /// The attachment index reads read: the read buffer's (None for NONE).
    pub(crate) fn read_index(&self) -> Option<usize> {
        color_index(self.read_buffer.unwrap_or(gl::COLOR_ATTACHMENT0))
    }

    /// Whether colour attachment `i` has an image attached (of whatever kind).
    pub(crate) fn has_color(&self, i: usize) -> bool {
        self.colors[i].is_some() || self.color_rbs[i].is_some()
    }

    /// The colour texture attachment draws write, if the draw buffer names one.
    pub(crate) fn draw_color(&self) -> Option<TexAttachment> {
        self.colors[self.draw_index()?]
    }

    /// The colour texture attachment reads read, if the read buffer names one.
    pub(crate) fn read_color(&self) -> Option<TexAttachment> {
        self.colors[self.read_index()?]
    }
}

/// A renderbuffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Renderbuffer {
    /// Backend id.
    pub id: u64,
    /// Storage (0 before glRenderbufferStorage).
    pub internal: GLenum,
    /// Size.
    pub size: (u32, u32),
}

/// Framebuffer-object state of a context.
#[derive(Clone, Debug, Default)]
pub struct Framebuffers {
    pub(crate) fbos: NameMap<Option<Fbo>>,
    pub(crate) rbs: NameMap<Option<Renderbuffer>>,
    /// DRAW_FRAMEBUFFER_BINDING.
    pub(crate) bound: u32,
    /// READ_FRAMEBUFFER_BINDING.
    pub(crate) read_bound: u32,
    pub(crate) bound_rb: u32,
    next_fbo: u32,
    next_rb: u32,
    /// The target last sent to the backend.
    pub(crate) sent: RenderTarget,
    /// The default framebuffer's buffer choice last sent to the backend.
    pub(crate) sent_buffers: crate::cmd::DefaultBuffers,
}

/// GL_DEPTH_STENCIL (EXT_packed_depth_stencil's unsized format).
const DEPTH_STENCIL: GLenum = 0x84F9;

/// Whether a renderbuffer internal format has depth.
fn is_depth_format(internal: GLenum) -> bool {
    matches!(
        internal,
        gl::DEPTH_COMPONENT
            | gl::DEPTH_COMPONENT16
            | gl::DEPTH_COMPONENT24
            | gl::DEPTH_COMPONENT32
            | crate::depthtex::DEPTH_COMPONENT32F
            | gl::DEPTH24_STENCIL8
            | crate::depthtex::DEPTH32F_STENCIL8
            | DEPTH_STENCIL
    )
}

/// Whether a renderbuffer internal format has stencil.
fn has_stencil(internal: GLenum) -> bool {
    matches!(internal, gl::DEPTH24_STENCIL8 | crate::depthtex::DEPTH32F_STENCIL8 | DEPTH_STENCIL)
        || crate::stencil::is_stencil_format(internal)
}

/// Whether a texture level of `internal` attached as depth has depth (the renderbuffer
/// formats').
fn tex_has_depth(internal: GLenum) -> bool {
    is_depth_format(internal)
}

/// Whether a texture level of `internal` attached as stencil has stencil.
fn tex_has_stencil(internal: GLenum) -> bool {
    has_stencil(internal)
}

/// Whether the backend stores a renderbuffer format in its depth-stencil image kind.
fn is_depth_stencil_storage(internal: GLenum) -> bool {
    is_depth_format(internal) || has_stencil(internal)
}

pub(crate) fn fb_target(t: GLenum) -> bool {
    matches!(t, gl::FRAMEBUFFER | gl::DRAW_FRAMEBUFFER | gl::READ_FRAMEBUFFER)
}

impl<B: Backend> GlContext<B> {
    /// The render target GL's draw binding describes.
    pub(crate) fn render_target(&self) -> RenderTarget {
        if let Some(c) = &self.capture {
            return c.target;
        }
        self.target_of(self.fbo.bound, false)
    }

    /// The render target GL's read binding describes (a capture replaces both).
    pub(crate) fn read_target(&self) -> RenderTarget {
        if let Some(c) = &self.capture {
            return c.target;
        }
        self.target_of(self.fbo.read_bound, true)
    }

    /// The backend image of colour attachment `i` of `f` as a texture level (id, face,
    /// level, size), if a usable one is attached there.
    fn color_texture(&self, f: &Fbo, i: usize) -> Option<(u64, u32, u32, (u32, u32))> {
        f.colors[i].and_then(|a| {
            let (t, face) = image_target(a.target)?;
            let obj = self.textures.objects.get(&a.texture)?;
            (obj.target == Some(t)).then_some(())?;
            let l = obj.level(face, a.level as usize)?;
            // A depth image on a colour attachment point attaches nothing (incomplete), nor
            // does a 16-bit chain the backend cannot render into, nor an sRGB luminance image
            // (llvmpipe renders into neither; FRAMEBUFFER_UNSUPPORTED, `unsupported`).
            (!crate::depthtex::is_depth_internal(l.internal)).then_some(())?;
            (!crate::srgb::is_luminance(l.internal)).then_some(())?;
            let wide = obj.chain_storage() == crate::cmd::ChainStorage::Rgba16;
            (!wide || self.wide_attachable(l.internal, l.base)).then_some(())?;
            Some((obj.id, face as u32, a.level as u32, (l.width, l.height)))
        })
    }

    /// Colour renderbuffer `i` of `f` (id, size), if one with colour storage is attached.
    fn color_renderbuffer(&self, f: &Fbo, i: usize) -> Option<(u64, (u32, u32))> {
        let r = f.color_rbs[i].and_then(|n| self.fbo.rbs.get(&n).copied().flatten())?;
        (r.internal != 0 && r.size.0 > 0 && r.size.1 > 0 && !is_depth_stencil_storage(r.internal))
            .then_some((r.id, r.size))
    }

    /// The render target framebuffer `name` describes (0: the window), with the colour
    /// attachment its draw buffer (or, for `read`, its read buffer) selects. ffvk renders
    /// one colour attachment at a time: where the buffer is NONE or names an empty index,
    /// the lowest attached index stands in (its size and format shape the pass;
    /// `draws_color`/`reads_color` then keep colour out of it).
    pub(crate) fn target_of(&self, name: u32, read: bool) -> RenderTarget {
        let Some(Some(f)) = self.fbo.fbos.get(&name) else { return RenderTarget::Default };
        let selected = if read { f.read_index() } else { f.draw_index() };
        let index = selected.filter(|&i| f.has_color(i)).or_else(|| (0..MAX_COLOR).find(|&i| f.has_color(i)));
        let color = index.and_then(|i| self.color_texture(f, i));
        let color_rb = index.and_then(|i| self.color_renderbuffer(f, i));
        // Only storage of the attachment point's kind counts: a renderbuffer re-specified as
        // depth while attached as colour (or the reverse) is no attachment the backend sees.
        let rb = |n: Option<u32>, kind: fn(GLenum) -> bool| {
            n.and_then(|n| self.fbo.rbs.get(&n).copied().flatten())
                .filter(|r| r.internal != 0 && r.size.0 > 0 && r.size.1 > 0 && kind(r.internal))
        };
        // A depth texture's level of its depth-stencil chain (`depthtex.rs`).
        let tex = |a: Option<(u32, i32, u32)>, kind: fn(GLenum) -> bool| {
            a.and_then(|k| crate::depthtex::attached(self, k)).filter(|r| kind(r.0.internal))
        };
        let depth = rb(f.depth_rb, is_depth_format).map(|r| (r, 0, 0)).or_else(|| tex(f.depth_tex, tex_has_depth));
        let stencil = rb(f.stencil_rb, has_stencil).map(|r| (r, 0, 0)).or_else(|| tex(f.stencil_tex, tex_has_stencil));
        // One depth-stencil image serves both aspects; two different renderbuffers (or
        // levels) are FRAMEBUFFER_UNSUPPORTED (as on llvmpipe), so no image is used then.
        let (image, (depth_level, depth_layer), aspects) = match (depth, stencil) {
            (Some(d), Some(s)) if (d.0.id, d.1, d.2) != (s.0.id, s.1, s.2) => (None, (0, 0), [false; 2]),
            (d, s) => {
                let one = d.or(s);
                (one.map(|r| (r.0.id, r.0.size)), one.map_or((0, 0), |r| (r.1, r.2)), [d.is_some(), s.is_some()])
            }
        };
        RenderTarget::Fbo { color, color_rb, depth: image, depth_level, depth_layer, aspects }
    }

    /// Size of the draw framebuffer (attachment minimum, as GL 3.0 defines).
    pub(crate) fn target_size(&self) -> (u32, u32) {
        self.size_of(self.render_target())
    }

    /// Size of the read framebuffer (the default one's may be a read drawable's).
    pub(crate) fn read_size(&self) -> (u32, u32) {
        match self.read_target() {
            RenderTarget::Default => self.backend.read_framebuffer_size(),
            t => self.size_of(t),
        }
    }

    /// Size of a target (attachment minimum).
    pub(crate) fn size_of(&self, t: RenderTarget) -> (u32, u32) {
        match t {
            RenderTarget::Default => self.backend.framebuffer_size(),
            RenderTarget::LayeredCube { size, .. } | RenderTarget::Paraboloid { size, .. } => (size, size),
            RenderTarget::Fbo { color, color_rb, depth, .. } => {
                let sizes = color.map(|c| c.3).into_iter().chain(color_rb.map(|c| c.1)).chain(depth.map(|d| d.1));
                sizes
                    .fold(None, |m: Option<(u32, u32)>, s| Some(m.map_or(s, |m| (m.0.min(s.0), m.1.min(s.1)))))
                    .unwrap_or((0, 0))
            }
        }
    }

    /// GL_STENCIL_BITS of the current draw framebuffer.
    pub(crate) fn stencil_bits(&self) -> u32 {
        match self.render_target() {
            RenderTarget::Default => self.backend.default_stencil_bits(),
            // The attached stencil renderbuffer's bits, complete framebuffer or not (Mesa).
            RenderTarget::Fbo { .. } => {
                let Some(Some(f)) = self.fbo.fbos.get(&self.fbo.bound) else { return 0 };
                let rb = f.stencil_rb.and_then(|n| self.fbo.rbs.get(&n).copied().flatten());
                let tex = f.stencil_tex.and_then(|k| crate::depthtex::attached(self, k)).map(|r| r.0);
                if rb.or(tex).is_some_and(|r| r.size.0 > 0 && r.size.1 > 0 && tex_has_stencil(r.internal)) {
                    crate::stencil::STENCIL_BITS
                } else {
                    0
                }
            }
            _ => 0,
        }
    }

    /// GL_DEPTH_BITS of the current draw framebuffer: the window's 24, or the bits the
    /// attached depth image keeps (0 without one), as Mesa reports them.
    pub(crate) fn depth_bits(&self) -> u32 {
        if !matches!(self.render_target(), RenderTarget::Fbo { .. }) {
            return 24;
        }
        let Some(Some(f)) = self.fbo.fbos.get(&self.fbo.bound) else { return 0 };
        let rb = f.depth_rb.and_then(|n| self.fbo.rbs.get(&n).copied().flatten());
        let tex = f.depth_tex.and_then(|k| crate::depthtex::attached(self, k)).map(|r| r.0);
        match rb.or(tex).filter(|r| r.size.0 > 0 && r.size.1 > 0 && tex_has_depth(r.internal)) {
            Some(r) => {
                crate::depthtex::depth_bits(r.internal as i32, (self.backend.depth32(), self.backend.depth32_stencil()))
                    as u32
            }
            None => 0,
        }
    }

    /// Loads the bound objects' draw and read buffers into the context's copy
    /// (`Buffers::fbo_draw`/`fbo_read`, which glGet and glPushAttrib see), as Mesa mirrors
    /// the bound framebuffer's buffers; after a bind.
    pub(crate) fn load_fbo_buffers(&mut self) {
        let of = |n: u32| self.fbo.fbos.get(&n).copied().flatten();
        let draw = of(self.fbo.bound).and_then(|f| f.draw_buffer);
        let read = of(self.fbo.read_bound).and_then(|f| f.read_buffer);
        let b = &mut self.raster.buffers;
        b.fbo_draw = draw.unwrap_or(gl::COLOR_ATTACHMENT0);
        b.fbo_read = read.unwrap_or(gl::COLOR_ATTACHMENT0);
    }

    /// Stores the context's copy back into the bound objects: after glDrawBuffer(s),
    /// glReadBuffer and glPopAttrib.
    pub(crate) fn store_fbo_buffers(&mut self) {
        let (draw, read) = (self.raster.buffers.fbo_draw, self.raster.buffers.fbo_read);
        if let Some(Some(f)) = self.fbo.fbos.get_mut(&self.fbo.bound) {
            f.draw_buffer = Some(draw);
        }
        if let Some(Some(f)) = self.fbo.fbos.get_mut(&self.fbo.read_bound) {
            f.read_buffer = Some(read);
        }
    }

    /// Sends the draw target to the backend if it changed.
    pub(crate) fn sync_target(&mut self) {
        let t = self.render_target();
        self.send_target(t);
    }

    /// Sends the read target to the backend before a read (the next draw sends the draw
    /// target again).
    pub(crate) fn sync_read_target(&mut self) {
        let t = self.read_target();
        self.send_target(t);
    }

    fn send_target(&mut self, t: RenderTarget) {
        // One compare a draw: programs that never select the front send nothing.
        let b = self.default_buffers();
        if b != self.fbo.sent_buffers {
            self.list.cmds.push(Cmd::DefaultBuffers(b));
            self.fbo.sent_buffers = b;
        }
        if t != self.fbo.sent {
            self.list.cmds.push(Cmd::SetTarget(t));
            self.fbo.sent = t;
        }
    }

    /// Whether the read framebuffer can be read from; records INVALID_FRAMEBUFFER_OPERATION
    /// when it cannot (GL 3.0 §4.3.1).
    #[track_caller]
    pub(crate) fn read_framebuffer_complete(&mut self) -> bool {
        let fbo = self.fbo.read_bound;
        if fbo == 0 || self.capture.is_some() || self.status_of(fbo) == gl::FRAMEBUFFER_COMPLETE {
            return true;
        }
        let status = crate::debug::enum_label(self.status_of(fbo));
        self.set_error_why(
            gl::INVALID_FRAMEBUFFER_OPERATION,
            format_args!("read framebuffer {fbo} is incomplete: {status}"),
        );
        false
    }

    /// Whether the read framebuffer has the buffers a depth/stencil read of `format` needs
    /// (as `has_buffers_for` for the draw framebuffer).
    pub(crate) fn read_has_buffers_for(&self, format: GLenum) -> bool {
        let [d, s] = match self.read_target() {
            // A window whose config has no stencil has no stencil buffer to read.
            RenderTarget::Default => [true, self.backend.default_stencil_bits() > 0],
            RenderTarget::Fbo { depth: Some(_), aspects, .. } => aspects,
            _ => [false; 2],
        };
        match format {
            gl::DEPTH_COMPONENT | gl::DEPTH => d,
            gl::STENCIL_INDEX | gl::STENCIL => s,
            _ => d && s,
        }
    }

    /// glCheckFramebufferStatus of the draw binding.
    pub(crate) fn fbo_status(&self) -> GLenum {
        self.status_of(self.fbo.bound)
    }

    /// glCheckFramebufferStatus of framebuffer `name`.
    pub(crate) fn status_of(&self, name: u32) -> GLenum {
        let Some(Some(f)) = self.fbo.fbos.get(&name) else { return gl::FRAMEBUFFER_COMPLETE };
        let t = self.target_of(name, false);
        let RenderTarget::Fbo { depth, aspects, .. } = t else { return gl::FRAMEBUFFER_COMPLETE };
        let kind_ok = |n: Option<u32>, kind: fn(GLenum) -> bool| {
            n.is_none_or(|n| {
                let r = self.fbo.rbs.get(&n).copied().flatten();
                r.is_some_and(|r| r.internal != 0 && r.size.0 > 0 && r.size.1 > 0 && kind(r.internal))
            })
        };
        let tex_ok = |a: Option<(u32, i32, u32)>, kind: fn(GLenum) -> bool| {
            a.is_none_or(|k| crate::depthtex::attached(self, k).is_some_and(|r| kind(r.0.internal)))
        };
        // A texture stored at 16 bits a component (`wide.rs`; llvmpipe renders into it)
        // that ffvk cannot render at its precision makes the framebuffer unsupported, which
        // GL allows and the draw's INVALID_FRAMEBUFFER_OPERATION reports; so does an sRGB
        // luminance(-alpha) image, as on llvmpipe (`srgb.rs`).
        let unsupported = f.colors.iter().flatten().any(|a| {
            let obj = self.textures.objects.get(&a.texture);
            let level = obj.and_then(|o| Some((o, o.level(image_target(a.target)?.1, a.level as usize)?)));
            level.is_some_and(|(o, l)| {
                o.chain_storage() == crate::cmd::ChainStorage::Rgba16 && !self.wide_attachable(l.internal, l.base)
                    || crate::srgb::is_luminance(l.internal)
            })
        });
        if unsupported {
            return gl::FRAMEBUFFER_UNSUPPORTED;
        }
        let colors_ok = (0..MAX_COLOR).all(|i| {
            (f.colors[i].is_none() || self.color_texture(f, i).is_some())
                && (f.color_rbs[i].is_none() || self.color_renderbuffer(f, i).is_some())
        });
        if !colors_ok
            || !kind_ok(f.depth_rb, is_depth_format)
            || !kind_ok(f.stencil_rb, has_stencil)
            || !tex_ok(f.depth_tex, tex_has_depth)
            || !tex_ok(f.stencil_tex, tex_has_stencil)
        {
            return gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        }
        let ds_attached =
            f.depth_rb.is_some() || f.stencil_rb.is_some() || f.depth_tex.is_some() || f.stencil_tex.is_some();
        if depth.is_none() && ds_attached && aspects == [false; 2] {
            // Depth and stencil in two different renderbuffers.
            return gl::FRAMEBUFFER_UNSUPPORTED;
        }
        let any_color =
            (0..MAX_COLOR).any(|i| self.color_texture(f, i).is_some() || self.color_renderbuffer(f, i).is_some());
        if !any_color && depth.is_none() {
            return gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
        }
        // Depth and/or stencil without colour is complete, and so is a draw or read buffer
        // naming an empty attachment: Mesa checks neither (no INCOMPLETE_DRAW_BUFFER /
        // READ_BUFFER) under ARB_ES2_compatibility, which llvmpipe has (a shadow map's
        // set-up); the backend renders the pipelines' colour into a scratch image
        // (ffvk-render `attach.rs`).
        gl::FRAMEBUFFER_COMPLETE
    }
}

/// glGenFramebuffers / glGenRenderbuffers.
pub(crate) fn gen<B: Backend>(ctx: &mut GlContext<B>, n: i32, renderbuffers: bool) -> Vec<u32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    if n < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return Vec::new();
    }
    let f = &mut ctx.fbo;
    let names = if renderbuffers {
        gen_names(&mut f.rbs, &mut f.next_rb, n)
    } else {
        gen_names(&mut f.fbos, &mut f.next_fbo, n)
    };
    names.unwrap_or_else(|| {
        ctx.set_error(gl::OUT_OF_MEMORY);
        Vec::new()
    })
}

/// `n` unused names, reserved in `map` (None: over the cap, or out of memory).
fn gen_names<T>(map: &mut NameMap<Option<T>>, next: &mut u32, n: i32) -> Option<Vec<u32>> {
    let n = n as usize;
    // The cap is checked before anything is reserved.
    if !crate::alloc::room_for(map.len(), n) {
        return None;
    }
    let mut names = crate::alloc::try_with_capacity(n, crate::alloc::MAX_NAMES)?;
    map.try_reserve(n).ok()?;
    // Fewer than 2^32 - 1 names are live (the cap), so the search ends.
    while names.len() < n {
        *next = next.wrapping_add(1).max(1);
        if !map.contains_key(next) {
            map.insert(*next, None);
            names.push(*next);
        }
    }
    Some(names)
}

/// glBindFramebuffer.
pub(crate) fn bind_framebuffer<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, name: u32) {
    if ctx.in_begin() {
        return;
    }
    if !fb_target(target) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if name != 0 {
        // Binding an unused name creates the object (compatibility behaviour).
        let e = ctx.fbo.fbos.entry(name).or_insert(None);
        e.get_or_insert_with(Fbo::default);
        ctx.fbo.next_fbo = ctx.fbo.next_fbo.max(name);
    }
    match target {
        gl::READ_FRAMEBUFFER => ctx.fbo.read_bound = name,
        gl::DRAW_FRAMEBUFFER => ctx.fbo.bound = name,
        _ => (ctx.fbo.bound, ctx.fbo.read_bound) = (name, name),
    }
    ctx.load_fbo_buffers();
    ctx.dirty();
}

/// glBindRenderbuffer.
pub(crate) fn bind_renderbuffer<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, name: u32) {
    if ctx.in_begin() {
        return;
    }
    if target != gl::RENDERBUFFER {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if name != 0 {
        let id = ctx.textures.next_id;
        let e = ctx.fbo.rbs.entry(name).or_insert(None);
        if e.is_none() {
            *e = Some(Renderbuffer { id, internal: 0, size: (0, 0) });
            ctx.textures.next_id += 1;
        }
        ctx.fbo.next_rb = ctx.fbo.next_rb.max(name);
    }
    ctx.fbo.bound_rb = name;
}

/// glRenderbufferStorage.
pub(crate) fn renderbuffer_storage<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    internal: GLenum,
    w: i32,
    h: i32,
) {
    if ctx.in_begin() {
        return;
    }
    if target != gl::RENDERBUFFER {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    // Mesa checks the binding before the format and the size.
    if !matches!(ctx.fbo.rbs.get(&ctx.fbo.bound_rb), Some(Some(_))) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let depth = is_depth_stencil_storage(internal);
    let color = crate::pixels::BaseFormat::from_internal(internal as i32).is_some() && !matches!(internal, 1..=4);
    if !depth && !color {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let max = crate::texture::MAX_TEXTURE_SIZE;
    if w < 0 || h < 0 || w > max || h > max {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let bound = ctx.fbo.bound_rb;
    let Some(Some(rb)) = ctx.fbo.rbs.get_mut(&bound) else { return ctx.set_error(gl::INVALID_OPERATION) };
    rb.internal = internal;
    rb.size = (w as u32, h as u32);
    let (id, size) = (rb.id, rb.size);
    if w > 0 && h > 0 {
        let stencil = has_stencil(internal);
        // DEPTH32F_STENCIL8 (ARB_depth_buffer_float, as llvmpipe): float depth with stencil.
        let depth32 = crate::depthtex::is_depth32(internal as i32) || internal == crate::depthtex::DEPTH32F_STENCIL8;
        ctx.list.cmds.push(Cmd::RenderbufferAlloc { id, size, depth, stencil, depth32 });
    }
    ctx.dirty();
}

fn bound_fbo<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) -> Option<&mut Fbo> {
    if !fb_target(target) {
        ctx.set_error(gl::INVALID_ENUM);
        return None;
    }
    let bound = if target == gl::READ_FRAMEBUFFER { ctx.fbo.read_bound } else { ctx.fbo.bound };
    if bound == 0 || !matches!(ctx.fbo.fbos.get(&bound), Some(Some(_))) {
        ctx.set_error(gl::INVALID_OPERATION);
        return None;
    }
    ctx.fbo.fbos.get_mut(&bound).and_then(|f| f.as_mut())
}

/// Every texture target Mesa knows as a textarget (the ones GL 2.1 lacks, e.g. arrays and
/// multisample, are INVALID_OPERATION there, not INVALID_ENUM).
fn known_textarget(t: GLenum) -> bool {
    image_target(t).is_some()
        || matches!(t, 0x0DE0 | 0x806F | 0x84F5 | 0x8513 | 0x8C18 | 0x8C1A | 0x9009 | 0x9100 | 0x9102)
}

/// Whether `attachment` is an attachment point of a framebuffer object; records Mesa's
/// error when not: COLOR_ATTACHMENT8…15 (beyond MAX_COLOR_ATTACHMENTS) are
/// INVALID_OPERATION, anything else INVALID_ENUM.
fn attachment_known<B: Backend>(ctx: &mut GlContext<B>, attachment: GLenum) -> bool {
    if color_index(attachment).is_some()
        || matches!(attachment, gl::DEPTH_ATTACHMENT | gl::STENCIL_ATTACHMENT | gl::DEPTH_STENCIL_ATTACHMENT)
    {
        return true;
    }
    if (gl::COLOR_ATTACHMENT0..gl::COLOR_ATTACHMENT0 + 16).contains(&attachment) {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("MAX_COLOR_ATTACHMENTS is {MAX_COLOR}"));
    } else {
        ctx.set_error(gl::INVALID_ENUM);
    }
    false
}

/// glFramebufferTexture2D.
pub(crate) fn framebuffer_texture_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: u32,
    level: i32,
) {
    if ctx.in_begin() {
        return;
    }
    // Mesa's order: target, the texture (name, kind, level), a bound framebuffer object,
    // the attachment.
    if !fb_target(target) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if texture != 0 {
        // The texture must exist with a target, then textarget must be a texture target
        // at all (INVALID_ENUM) before it must be one this texture has (INVALID_OPERATION).
        let Some(has) = ctx.textures.objects.get(&texture).and_then(|t| t.target) else {
            return ctx.set_error(gl::INVALID_OPERATION);
        };
        if !known_textarget(textarget) {
            return ctx.set_error(gl::INVALID_ENUM);
        }
        match image_target(textarget) {
            Some((kind, _)) if kind == has => {}
            _ => return ctx.set_error(gl::INVALID_OPERATION),
        }
        if level < 0 || level as usize >= crate::texture::MAX_LEVELS {
            return ctx.set_error(gl::INVALID_VALUE);
        }
    }
    if bound_fbo(ctx, target).is_none() {
        return;
    }
    if !attachment_known(ctx, attachment) {
        return;
    }
    let Some(f) = bound_fbo(ctx, target) else { return };
    // A depth attachment is a depth texture image (depthtex.rs), by name, level and face.
    let face = image_target(textarget).map_or(0, |(_, face)| face as u32);
    let ds = (texture != 0).then_some((texture, level, face));
    match attachment {
        _ if color_index(attachment).is_some() => {
            let i = attachment as usize - gl::COLOR_ATTACHMENT0 as usize;
            f.colors[i] = (texture != 0).then_some(TexAttachment { texture, target: textarget, level });
            f.color_rbs[i] = None;
        }
        gl::DEPTH_ATTACHMENT => (f.depth_tex, f.depth_rb) = (ds, None),
        gl::STENCIL_ATTACHMENT => (f.stencil_tex, f.stencil_rb) = (ds, None),
        _ => (f.depth_tex, f.depth_rb, f.stencil_tex, f.stencil_rb) = (ds, None, ds, None),
    }
    ctx.dirty();
}

/// glFramebufferRenderbuffer.
pub(crate) fn framebuffer_renderbuffer<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    attachment: GLenum,
    rbtarget: GLenum,
    rb: u32,
) {
    if ctx.in_begin() {
        return;
    }
    // Mesa's order: the renderbuffer name, target, renderbuffer target, a bound
    // framebuffer object, the attachment.
    if rb != 0 && !matches!(ctx.fbo.rbs.get(&rb), Some(Some(_))) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if !fb_target(target) || rbtarget != gl::RENDERBUFFER && rb != 0 {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if bound_fbo(ctx, target).is_none() {
        return;
    }
    if !attachment_known(ctx, attachment) {
        return;
    }
    let Some(f) = bound_fbo(ctx, target) else { return };
    let v = (rb != 0).then_some(rb);
    match attachment {
        _ if color_index(attachment).is_some() => {
            let i = attachment as usize - gl::COLOR_ATTACHMENT0 as usize;
            f.color_rbs[i] = v;
            f.colors[i] = None;
        }
        gl::STENCIL_ATTACHMENT => (f.stencil_rb, f.stencil_tex) = (v, None),
        gl::DEPTH_STENCIL_ATTACHMENT => (f.depth_rb, f.stencil_rb, f.depth_tex, f.stencil_tex) = (v, v, None, None),
        _ => (f.depth_rb, f.depth_tex) = (v, None),
    }
    ctx.dirty();
}

/// glDeleteFramebuffers.
pub(crate) fn delete_framebuffers<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    if ctx.in_begin() {
        return;
    }
    for n in names {
        if *n != 0 && ctx.fbo.fbos.remove(n).is_some() {
            // Deleting a bound framebuffer reverts that binding to the window.
            if ctx.fbo.bound == *n {
                ctx.fbo.bound = 0;
            }
            if ctx.fbo.read_bound == *n {
                ctx.fbo.read_bound = 0;
            }
        }
    }
    ctx.load_fbo_buffers();
    ctx.dirty();
}

/// glDeleteRenderbuffers: detaches from the bound framebuffer, frees after in-flight work.
pub(crate) fn delete_renderbuffers<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    if ctx.in_begin() {
        return;
    }
    for n in names {
        let Some(Some(rb)) = ctx.fbo.rbs.remove(n) else { continue };
        if ctx.fbo.bound_rb == *n {
            ctx.fbo.bound_rb = 0;
        }
        for bound in [ctx.fbo.bound, ctx.fbo.read_bound] {
            let Some(Some(f)) = ctx.fbo.fbos.get_mut(&bound) else { continue };
            if f.depth_rb == Some(*n) {
                f.depth_rb = None;
            }
            if f.stencil_rb == Some(*n) {
                f.stencil_rb = None;
            }
            for c in f.color_rbs.iter_mut().filter(|c| **c == Some(*n)) {
                *c = None;
            }
        }
        ctx.list.cmds.push(Cmd::DeleteTexture { id: rb.id });
    }
    ctx.dirty();
}

/// Deleting a texture detaches it from the bound draw and read framebuffers (GL 3.0 §4.4.2).
pub(crate) fn detach_texture<B: Backend>(ctx: &mut GlContext<B>, name: u32) {
    for bound in [ctx.fbo.bound, ctx.fbo.read_bound] {
        let Some(Some(f)) = ctx.fbo.fbos.get_mut(&bound) else { continue };
        for c in f.colors.iter_mut().filter(|c| c.is_some_and(|c| c.texture == name)) {
            *c = None;
        }
        if f.depth_tex.is_some_and(|d| d.0 == name) {
            f.depth_tex = None;
        }
        if f.stencil_tex.is_some_and(|d| d.0 == name) {
            f.stencil_tex = None;
        }
    }
}

/// glCheckFramebufferStatus.
pub(crate) fn check_framebuffer_status<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) -> GLenum {
    if ctx.in_begin() {
        return 0;
    }
    if !matches!(target, gl::FRAMEBUFFER | gl::DRAW_FRAMEBUFFER | gl::READ_FRAMEBUFFER) {
        ctx.set_error(gl::INVALID_ENUM);
        return 0;
    }
    ctx.status_of(if target == gl::READ_FRAMEBUFFER { ctx.fbo.read_bound } else { ctx.fbo.bound })
}

/// glIsFramebuffer.
pub(crate) fn is_framebuffer<B: Backend>(ctx: &mut GlContext<B>, fb: u32) -> bool {
    matches!(ctx.fbo.fbos.get(&fb), Some(Some(_)))
}

/// glIsRenderbuffer.
pub(crate) fn is_renderbuffer<B: Backend>(ctx: &mut GlContext<B>, rb: u32) -> bool {
    matches!(ctx.fbo.rbs.get(&rb), Some(Some(_)))
}
