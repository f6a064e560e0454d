//! Default framebuffers kept per drawable: a GLX/EGL context moving between drawables
//! parks the one it leaves and takes back the one it returns to (their pixels kept, as each
//! GLX drawable has its own buffers), and reads of the default framebuffer (glReadPixels,
//! glCopyPixels, glCopyTexImage, glAccum LOAD/ACCUM, depth and stencil reads) come from a
//! parked one while a read drawable other than the draw drawable is bound (GLX 1.3
//! §3.3.7, EGL 1.5 §3.7.3). Keys are the window system's drawable handles.

use crate::{RenderError, Renderer, Target};

/// The parked framebuffers and the read drawable.
#[derive(Default)]
pub(crate) struct Drawables {
    /// Framebuffers of drawables not drawn to now, by key.
    parked: Vec<(u64, Target)>,
    /// The drawable reads come from, when not the draw drawable (parked under that key).
    read: Option<u64>,
}

/// The target reads of the default framebuffer come from: the read drawable's while one
/// is bound, else the draw framebuffer.
pub(crate) fn read_target<'a>(target: &'a mut Target, drawables: &'a mut Drawables) -> &'a mut Target {
    let key = drawables.read;
    match drawables.parked.iter_mut().find(|p| Some(p.0) == key) {
        Some(p) => &mut p.1,
        None => target,
    }
}

impl Renderer {
    /// Leaves the draw framebuffer parked under `current` and makes drawable `next`'s the
    /// draw framebuffer: its parked one when it has one of `width`×`height` with that stencil
    /// choice, else a new one (contents undefined). The draw/read buffer selection carries
    /// over. Reads come from the new draw framebuffer afterwards ([`Self::read_from`]).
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
        let Some(i) = self.drawables.parked.iter().position(|p| p.0 == next) else {
            let parked = Target::with_formats(&self.device, width, height, self.target.color_format(), stencil)?;
            return self.install(current, parked);
        };
        let (_, parked) = self.drawables.parked.swap_remove(i);
        if !fits(&parked) {
            self.frames.retire(parked);
            let fresh = Target::with_formats(&self.device, width, height, self.target.color_format(), stencil)?;
            return self.install(current, fresh);
        }
        self.install(current, parked)
    }

    /// `t` becomes the draw framebuffer; the old one is parked under `current`.
    fn install(&mut self, current: u64, mut t: Target) -> Result<(), RenderError> {
        t.buffers.single = self.target.buffers.single;
        let old = std::mem::replace(&mut self.target, t);
        let buffers = old.buffers.buffers;
        self.drawables.parked.push((current, old));
        // The accumulation buffer and elision depth are sized to the draw framebuffer.
        self.select_buffers(buffers)
    }

    /// Reads of the default framebuffer come from drawable `key`'s parked framebuffer (None:
    /// from the draw framebuffer). False, and reads unchanged, when `key` has none of the
    /// draw framebuffer's size (the GL layer clips reads to that size).
    pub fn read_from(&mut self, key: Option<u64>) -> bool {
        let size = (self.target.width(), self.target.height());
        match key {
            None => {
                self.drawables.read = None;
                true
            }
            Some(k) => {
                let fits = self.drawables.parked.iter().any(|p| p.0 == k && (p.1.width(), p.1.height()) == size);
                if fits {
                    self.drawables.read = Some(k);
                }
                fits
            }
        }
    }

    /// Whether reads come from another drawable's framebuffer than the draw one.
    pub(crate) fn reads_elsewhere(&self) -> bool {
        self.drawables.read.is_some()
    }

    /// Drops drawable `key`'s parked framebuffer (the drawable was destroyed).
    pub fn forget_framebuffer(&mut self, key: u64) {
        if let Some(i) = self.drawables.parked.iter().position(|p| p.0 == key) {
            let (_, t) = self.drawables.parked.swap_remove(i);
            if self.drawables.read == Some(key) {
                self.drawables.read = None;
            }
            self.frames.retire(t);
        }
    }
}
