//! Default framebuffers kept per drawable: a GLX/EGL context moving between drawables
//! parks the one it leaves and takes back the one it returns to (their pixels kept, as each
//! GLX drawable has its own buffers), and reads of the default framebuffer (glReadPixels,
//! glCopyPixels, glCopyTexImage, depth and stencil reads; glAccum LOAD/ACCUM, which
//! ffvk-libgl refuses then, as Mesa) come from a parked one while a read drawable other
//! than the draw drawable is bound (GLX 1.3 §3.3.7, EGL 1.5 §3.7.3). Keys are the window
//! system's drawable handles. The accumulation buffer parks with its framebuffer: GLX
//! gives each drawable its own ancillary buffers, so a context moving between windows
//! accumulates into each window's own (Mesa keeps it in the drawable's framebuffer).

use crate::{RenderError, Renderer, Target};

/// A drawable's buffers while the context draws elsewhere.
struct Parked {
    key: u64,
    target: Target,
    /// Its accumulation buffer (None until glAccum or glClear(ACCUM) used it).
    accum: Option<ffvk_vk::Image>,
}

/// The parked framebuffers and the read drawable.
#[derive(Default)]
pub(crate) struct Drawables {
    /// Framebuffers of drawables not drawn to now.
    parked: Vec<Parked>,
    /// The drawable reads come from, when not the draw drawable (parked under that key).
    read: Option<u64>,
}

/// The target reads of the default framebuffer come from: the read drawable's while one
/// is bound, else the draw framebuffer.
pub(crate) fn read_target<'a>(target: &'a mut Target, drawables: &'a mut Drawables) -> &'a mut Target {
    let key = drawables.read;
    match drawables.parked.iter_mut().find(|p| Some(p.key) == key) {
        Some(p) => &mut p.target,
        None => target,
    }
}

impl Renderer {
    /// Leaves the draw framebuffer parked under `current` and makes drawable `next`'s the
    /// draw framebuffer: its parked one when it has one of `width`×`height` with that stencil
    /// choice, else a new one (contents undefined), each with its own accumulation buffer.
    /// The draw/read buffer selection carries over. Reads come from the new draw
    /// framebuffer afterwards ([`Self::read_from`]).
    pub fn switch_framebuffer(
        &mut self,
        current: u64,
        next: u64,
        width: u32,
        height: u32,
        stencil: bool,
    ) -> Result<(), RenderError> {
        self.drawables.read = None;
        if current == next {
            return self.refit_framebuffer(width, height, stencil);
        }
        let (width, height) = (width.max(1), height.max(1));
        let fits = |t: &Target| (t.width(), t.height(), t.has_stencil()) == (width, height, stencil);
        let Some(i) = self.drawables.parked.iter().position(|p| p.key == next) else {
            let target = Target::with_formats(&self.device, width, height, self.target.color_format(), stencil)?;
            return self.install(current, target, None);
        };
        let parked = self.drawables.parked.swap_remove(i);
        if !fits(&parked.target) {
            self.retire_parked(parked);
            let target = Target::with_formats(&self.device, width, height, self.target.color_format(), stencil)?;
            return self.install(current, target, None);
        }
        self.install(current, parked.target, parked.accum)
    }

    /// `t` (with its accumulation buffer `accum`) becomes the draw framebuffer; the old
    /// one is parked under `current` with the accumulation buffer drawn into until now.
    fn install(&mut self, current: u64, mut t: Target, accum: Option<ffvk_vk::Image>) -> Result<(), RenderError> {
        t.buffers.single = self.target.buffers.single;
        let old = std::mem::replace(&mut self.target, t);
        let buffers = old.buffers.buffers;
        let old_accum = self.accum.swap_image(accum);
        self.drawables.parked.push(Parked { key: current, target: old, accum: old_accum });
        self.select_buffers(buffers)
    }

    /// Retires a parked drawable's images (pending frames may still use them).
    fn retire_parked(&mut self, p: Parked) {
        self.frames.retire(p.target);
        if let Some(a) = p.accum {
            self.frames.retire(a);
        }
    }

    /// How many drawables' framebuffers are parked (a context's drawables but the current
    /// one): what `forget_framebuffer` frees.
    pub fn parked_framebuffers(&self) -> usize {
        self.drawables.parked.len()
    }

    /// Reads of the default framebuffer come from drawable `key`'s parked framebuffer (None:
    /// from the draw framebuffer). False, and reads unchanged, when `key` has none.
    pub fn read_from(&mut self, key: Option<u64>) -> bool {
        let known = key.is_none_or(|k| self.drawables.parked.iter().any(|p| p.key == k));
        if known {
            self.drawables.read = key;
        }
        known
    }

    /// Size of the framebuffer reads of the default framebuffer come from (GL clips
    /// reads to it).
    pub(crate) fn read_size(&self) -> (u32, u32) {
        let key = self.drawables.read;
        let t = self.drawables.parked.iter().find(|p| Some(p.key) == key).map_or(&self.target, |p| &p.target);
        (t.width(), t.height())
    }

    /// Whether reads come from another drawable's framebuffer than the draw one (glAccum is
    /// then GL_INVALID_OPERATION, as Mesa makes it after GLX_SGI_make_current_read).
    pub fn reads_elsewhere(&self) -> bool {
        self.drawables.read.is_some()
    }

    /// Drops drawable `key`'s parked framebuffer and accumulation buffer (the drawable was
    /// destroyed).
    pub fn forget_framebuffer(&mut self, key: u64) {
        if let Some(i) = self.drawables.parked.iter().position(|p| p.key == key) {
            let p = self.drawables.parked.swap_remove(i);
            if self.drawables.read == Some(key) {
                self.drawables.read = None;
            }
            self.retire_parked(p);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use ffvk_gl::cmd::{Cmd, CommandList};
    use ffvk_gl::Backend;

    use crate::Renderer;

    fn clear(r: &mut Renderer, rgba: [f32; 4]) {
        let mut list = CommandList::default();
        list.cmds.push(Cmd::Clear {
            color: Some(rgba),
            depth: None,
            stencil: None,
            scissor: None,
            color_mask: [true; 4],
        });
        r.execute(&mut list).expect("execute");
    }

    /// A drawable left keeps its pixels and comes back with them; reads follow the read
    /// drawable (at its own size), and not after it is forgotten.
    #[test]
    fn parked_framebuffers_keep_their_pixels_and_serve_reads() {
        let instance = match ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions::default()) {
            Ok(i) => Arc::new(i),
            Err(e) => return eprintln!("no Vulkan: {e}"),
        };
        let device = ffvk_vk::Device::new(instance, &ffvk_vk::DeviceChoice::from_env()).expect("device");
        let mut r = Renderer::new(&device, 4, 2).expect("renderer");
        let (red, blue) = ([255, 0, 0, 255], [0, 0, 255, 255]);
        let pixel = |r: &mut Renderer| r.read_back([1, 1, 1, 1]).expect("read")[..4].to_vec();
        clear(&mut r, [1.0, 0.0, 0.0, 1.0]);
        r.switch_framebuffer(1, 2, 4, 2, true).expect("switch");
        clear(&mut r, [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(pixel(&mut r), blue);
        assert!(r.read_from(Some(1)));
        assert_eq!(pixel(&mut r), red, "reads come from drawable 1");
        assert!(!r.read_from(Some(3)), "drawable 3 has no framebuffer");
        r.switch_framebuffer(2, 1, 4, 2, true).expect("switch back");
        assert_eq!(pixel(&mut r), red, "drawable 1 kept its pixels");
        assert!(r.read_from(Some(2)));
        assert_eq!(pixel(&mut r), blue);
        r.switch_framebuffer(1, 3, 8, 8, false).expect("a third drawable");
        assert!(r.read_from(Some(1)), "another size than the draw framebuffer");
        assert_eq!((ffvk_gl::Backend::framebuffer_size(&r), r.read_size()), ((8, 8), (4, 2)));
        assert_eq!(pixel(&mut r), red);
        assert_eq!(r.parked_framebuffers(), 2, "drawables 1 and 2 parked");
        r.forget_framebuffer(2);
        assert_eq!(r.parked_framebuffers(), 1);
        assert!(!r.read_from(Some(2)), "forgotten");
        r.switch_framebuffer(3, 2, 4, 2, true).expect("drawable 2 again");
        assert!(r.read_from(Some(1)));
        assert_eq!(pixel(&mut r), red);
    }
}
