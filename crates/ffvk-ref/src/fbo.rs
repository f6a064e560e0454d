//! The off-screen "window": an FBO with an RGBA8 colour and a depth24/stencil8
//! renderbuffer, standing in for the default framebuffer a windowed GL program draws to.

use crate::bindings as gl;
use crate::error::RefError;

/// Which framebuffer-object entry points the driver offers (ARB/core first, EXT fallback).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Flavor {
    Arb,
    Ext,
}

/// Framebuffer object plus its two renderbuffers.
pub(crate) struct Framebuffer {
    flavor: Flavor,
    fbo: u32,
    color: u32,
    depth_stencil: u32,
}

impl Framebuffer {
    /// The GL name of the FBO standing in for the default framebuffer.
    pub(crate) fn name(&self) -> u32 {
        self.fbo
    }

    /// Creates the framebuffer and binds it for drawing and reading.
    ///
    /// The GL context must be current on this thread.
    pub(crate) fn new(g: &gl::Gl, width: i32, height: i32) -> Result<Self, RefError> {
        let flavor = if g.GenFramebuffers.is_loaded()
            && g.BindFramebuffer.is_loaded()
            && g.GenRenderbuffers.is_loaded()
            && g.RenderbufferStorage.is_loaded()
            && g.FramebufferRenderbuffer.is_loaded()
            && g.CheckFramebufferStatus.is_loaded()
            && g.DeleteFramebuffers.is_loaded()
            && g.DeleteRenderbuffers.is_loaded()
        {
            Flavor::Arb
        } else if g.GenFramebuffersEXT.is_loaded()
            && g.BindFramebufferEXT.is_loaded()
            && g.GenRenderbuffersEXT.is_loaded()
            && g.RenderbufferStorageEXT.is_loaded()
            && g.FramebufferRenderbufferEXT.is_loaded()
            && g.CheckFramebufferStatusEXT.is_loaded()
            && g.DeleteFramebuffersEXT.is_loaded()
            && g.DeleteRenderbuffersEXT.is_loaded()
        {
            Flavor::Ext
        } else {
            return Err(RefError::MissingGlFunction(
                "glGenFramebuffers (ARB_framebuffer_object or EXT_framebuffer_object)",
            ));
        };

        let mut fb = Framebuffer { flavor, fbo: 0, color: 0, depth_stencil: 0 };
        // SAFETY: the context is current (caller contract); the entry points were checked
        // above; every pointer passed is to a live local `u32`, and GL writes one name each.
        let status = unsafe {
            match flavor {
                Flavor::Arb => {
                    g.GenFramebuffers(1, &mut fb.fbo);
                    g.GenRenderbuffers(1, &mut fb.color);
                    g.GenRenderbuffers(1, &mut fb.depth_stencil);
                    g.BindFramebuffer(gl::FRAMEBUFFER, fb.fbo);
                    g.BindRenderbuffer(gl::RENDERBUFFER, fb.color);
                    g.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, width, height);
                    g.BindRenderbuffer(gl::RENDERBUFFER, fb.depth_stencil);
                    g.RenderbufferStorage(gl::RENDERBUFFER, gl::DEPTH24_STENCIL8, width, height);
                    g.BindRenderbuffer(gl::RENDERBUFFER, 0);
                    g.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, fb.color);
                    for attachment in [gl::DEPTH_ATTACHMENT, gl::STENCIL_ATTACHMENT] {
                        g.FramebufferRenderbuffer(gl::FRAMEBUFFER, attachment, gl::RENDERBUFFER, fb.depth_stencil);
                    }
                    g.CheckFramebufferStatus(gl::FRAMEBUFFER)
                }
                Flavor::Ext => {
                    g.GenFramebuffersEXT(1, &mut fb.fbo);
                    g.GenRenderbuffersEXT(1, &mut fb.color);
                    g.GenRenderbuffersEXT(1, &mut fb.depth_stencil);
                    g.BindFramebufferEXT(gl::FRAMEBUFFER_EXT, fb.fbo);
                    g.BindRenderbufferEXT(gl::RENDERBUFFER_EXT, fb.color);
                    g.RenderbufferStorageEXT(gl::RENDERBUFFER_EXT, gl::RGBA8, width, height);
                    g.BindRenderbufferEXT(gl::RENDERBUFFER_EXT, fb.depth_stencil);
                    // DEPTH24_STENCIL8 (EXT_packed_depth_stencil has the same value).
                    g.RenderbufferStorageEXT(gl::RENDERBUFFER_EXT, gl::DEPTH24_STENCIL8, width, height);
                    g.BindRenderbufferEXT(gl::RENDERBUFFER_EXT, 0);
                    g.FramebufferRenderbufferEXT(
                        gl::FRAMEBUFFER_EXT,
                        gl::COLOR_ATTACHMENT0_EXT,
                        gl::RENDERBUFFER_EXT,
                        fb.color,
                    );
                    for attachment in [gl::DEPTH_ATTACHMENT_EXT, gl::STENCIL_ATTACHMENT_EXT] {
                        g.FramebufferRenderbufferEXT(
                            gl::FRAMEBUFFER_EXT,
                            attachment,
                            gl::RENDERBUFFER_EXT,
                            fb.depth_stencil,
                        );
                    }
                    g.CheckFramebufferStatusEXT(gl::FRAMEBUFFER_EXT)
                }
            }
        };
        if status != gl::FRAMEBUFFER_COMPLETE {
            let err = RefError::Framebuffer(format!(
                "glCheckFramebufferStatus returned 0x{status:04X} for a {width}x{height} RGBA8 + DEPTH24_STENCIL8 FBO"
            ));
            fb.delete(g);
            return Err(err);
        }
        // SAFETY: context current; scalar arguments only. With an FBO bound the read and
        // draw buffers already default to COLOR_ATTACHMENT0; set them anyway so the choice
        // does not depend on driver defaults.
        unsafe {
            g.DrawBuffer(gl::COLOR_ATTACHMENT0);
            g.ReadBuffer(gl::COLOR_ATTACHMENT0);
        }
        Ok(fb)
    }

    /// Deletes the FBO and renderbuffers (idempotent). The context must be current.
    pub(crate) fn delete(&mut self, g: &gl::Gl) {
        // SAFETY: context current (caller contract); the pointers are to live `u32` fields
        // holding names this struct created (0 is silently ignored by GL).
        unsafe {
            match self.flavor {
                Flavor::Arb => {
                    g.BindFramebuffer(gl::FRAMEBUFFER, 0);
                    g.DeleteFramebuffers(1, &self.fbo);
                    g.DeleteRenderbuffers(1, &self.color);
                    g.DeleteRenderbuffers(1, &self.depth_stencil);
                }
                Flavor::Ext => {
                    g.BindFramebufferEXT(gl::FRAMEBUFFER_EXT, 0);
                    g.DeleteFramebuffersEXT(1, &self.fbo);
                    g.DeleteRenderbuffersEXT(1, &self.color);
                    g.DeleteRenderbuffersEXT(1, &self.depth_stencil);
                }
            }
        }
        self.fbo = 0;
        self.color = 0;
        self.depth_stencil = 0;
    }
}
