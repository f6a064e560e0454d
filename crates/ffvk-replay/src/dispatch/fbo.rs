//! Framebuffer and renderbuffer objects, with names mapped, plus the
//! attachment bookkeeping that sizes snapshots of an FBO.

use ffvk_gl::{consts as gl, Gl};

use super::texture::delete_names;
use super::{Attachment, GlState, Outcome};
use crate::args::{Args, Result};

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glGenFramebuffers" => {
            let traced = a.uints(1).unwrap_or_default();
            for (t, o) in traced.iter().zip(g.gen_framebuffers(a.i(0)?)) {
                st.names.framebuffers.insert(*t, o);
            }
        }
        "glDeleteFramebuffers" => {
            let Some(traced) = delete_names(a, g)? else { return Ok(Some(Outcome::Done)) };
            let ours: Vec<u32> = traced.iter().filter_map(|t| st.names.framebuffers.remove(*t)).collect();
            if traced.contains(&st.draw_framebuffer) {
                // GL reverts to the default framebuffer when the bound one is deleted.
                st.draw_framebuffer = 0;
            }
            g.delete_framebuffers(&ours);
        }
        "glBindFramebuffer" => {
            let (target, traced) = (a.u(0)?, a.u(1)?);
            let ours = st.names.framebuffers.get_or_gen(traced, || g.gen_framebuffers(1).first().copied().unwrap_or(0));
            if target == gl::FRAMEBUFFER || target == gl::DRAW_FRAMEBUFFER {
                st.draw_framebuffer = traced;
            }
            g.bind_framebuffer(target, ours);
        }
        "glFramebufferTexture2D" => {
            let (target, attachment, textarget, traced, level) = (a.u(0)?, a.u(1)?, a.u(2)?, a.u(3)?, a.i(4)?);
            st.note_color(attachment, Attachment::Texture(traced, textarget, level));
            let ours = st.names.textures.lookup(traced);
            g.framebuffer_texture_2d(target, attachment, textarget, if traced == 0 { 0 } else { ours }, level);
        }
        "glBlitFramebuffer" => {
            let v = |i: usize| a.i(i);
            let src = [v(0)?, v(1)?, v(2)?, v(3)?];
            let dst = [v(4)?, v(5)?, v(6)?, v(7)?];
            g.blit_framebuffer(src, dst, a.u(8)?, a.u(9)?);
        }
        "glCheckFramebufferStatus" => {
            let _ = g.check_framebuffer_status(a.u(0)?);
        }
        "glGenRenderbuffers" => {
            let traced = a.uints(1).unwrap_or_default();
            for (t, o) in traced.iter().zip(g.gen_renderbuffers(a.i(0)?)) {
                st.names.renderbuffers.insert(*t, o);
            }
        }
        "glDeleteRenderbuffers" => {
            let Some(traced) = delete_names(a, g)? else { return Ok(Some(Outcome::Done)) };
            let ours: Vec<u32> = traced.iter().filter_map(|t| st.names.renderbuffers.remove(*t)).collect();
            g.delete_renderbuffers(&ours);
        }
        "glBindRenderbuffer" => {
            let (target, traced) = (a.u(0)?, a.u(1)?);
            let ours =
                st.names.renderbuffers.get_or_gen(traced, || g.gen_renderbuffers(1).first().copied().unwrap_or(0));
            st.bound_renderbuffer = traced;
            g.bind_renderbuffer(target, ours);
        }
        "glRenderbufferStorage" => {
            let (target, internal, w, h) = (a.u(0)?, a.u(1)?, a.i(2)?, a.i(3)?);
            st.rb_sizes.insert(st.bound_renderbuffer, (w, h));
            g.renderbuffer_storage(target, internal, w, h);
        }
        "glFramebufferRenderbuffer" => {
            let (target, attachment, rbtarget, traced) = (a.u(0)?, a.u(1)?, a.u(2)?, a.u(3)?);
            st.note_color(attachment, Attachment::Renderbuffer(traced));
            let ours = if traced == 0 { 0 } else { st.names.renderbuffers.lookup(traced) };
            g.framebuffer_renderbuffer(target, attachment, rbtarget, ours);
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}
