//! glGetFramebufferAttachmentParameteriv against real GL (llvmpipe): every pname of
//! EXT_framebuffer_object (and an unknown one) × every attachment point
//! (COLOR_ATTACHMENT0…7 and beyond, DEPTH, STENCIL, DEPTH_STENCIL, non-attachment names)
//! × every attachment kind ffvk can attach (none, 2D texture level, cube face,
//! renderbuffer, depth texture, packed depth-stencil renderbuffer), on the draw and read
//! bindings, with a bad target, and on the default framebuffer with its own names. Values
//! and glGetError must match call for call. (No 3D slice: glFramebufferTexture3D is not
//! implemented, so TEXTURE_3D_ZOFFSET is asked only of 2D and cube attachments.)

use ffvk::{gl, Gl};
use ffvk_tests::*;

const PNAMES: [u32; 6] = [0x8CD0, 0x8CD1, 0x8CD2, 0x8CD3, 0x8CD4, gl::TEXTURE_WIDTH];
const FRONT_LEFT: u32 = 0x400;
const FRONT_RIGHT: u32 = 0x401;
const BACK_LEFT: u32 = 0x402;

/// One query's answer: (label, value or None where GL wrote nothing, glGetError).
type Row = (String, Option<i32>, u32);

/// The texture and renderbuffer names of a trace.
type Names = (Vec<u32>, Vec<u32>);

/// Asks every pname of every attachment; OBJECT_NAME answers are written as the position
/// of the name (+1; 0 stays 0) in `textures` or `rbs` by the OBJECT_TYPE asked just
/// before, since the two implementations number apart (the reference's own framebuffer
/// holds renderbuffers too).
fn ask(g: &mut dyn Gl, rows: &mut Vec<Row>, label: &str, target: u32, attachments: &[u32], names: &Names) {
    for &a in attachments {
        let mut ty = None;
        for p in PNAMES {
            let mut v = g.get_framebuffer_attachment_parameter_i(target, a, p);
            if p == 0x8CD0 {
                ty = v;
            }
            if p == 0x8CD1 {
                let list: &[u32] = if ty == Some(gl::RENDERBUFFER as i32) { &names.1 } else { &names.0 };
                v = v.map(|n| match list.iter().position(|&m| m as i32 == n) {
                    _ if n == 0 => 0,
                    Some(i) => i as i32 + 1,
                    None => -n,
                });
            }
            rows.push((format!("{label} target {target:#x} attachment {a:#x} pname {p:#x}"), v, g.get_error()));
        }
    }
}

fn texture(g: &mut dyn Gl, target: u32, images: &[u32], internal: u32, format: u32, ty: u32) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(target, t);
    for &i in images {
        for level in 0..3 {
            let s = 8 >> level;
            g.tex_image_2d(i, level, internal as i32, s, s, 0, format, ty, None);
        }
    }
    t
}

fn renderbuffer(g: &mut dyn Gl, internal: u32) -> u32 {
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, internal, 8, 8);
    rb
}

fn trace(g: &mut dyn Gl) -> Vec<Row> {
    let mut rows = Vec::new();
    let fbo_points: Vec<u32> = (0..9)
        .map(|i| gl::COLOR_ATTACHMENT0 + i)
        .chain([
            gl::COLOR_ATTACHMENT0 + 15,
            gl::COLOR_ATTACHMENT0 + 16,
            gl::DEPTH_ATTACHMENT,
            gl::STENCIL_ATTACHMENT,
            gl::DEPTH_STENCIL_ATTACHMENT,
            gl::FRONT,
            BACK_LEFT,
            gl::DEPTH,
            gl::TEXTURE_2D,
        ])
        .collect();
    let t2d = texture(g, gl::TEXTURE_2D, &[gl::TEXTURE_2D], gl::RGBA8, gl::RGBA, gl::UNSIGNED_BYTE);
    let faces: Vec<u32> = (0..6).map(|f| gl::TEXTURE_CUBE_MAP_POSITIVE_X + f).collect();
    let cube = texture(g, gl::TEXTURE_CUBE_MAP, &faces, gl::RGBA8, gl::RGBA, gl::UNSIGNED_BYTE);
    let depth = texture(g, gl::TEXTURE_2D, &[gl::TEXTURE_2D], gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::FLOAT);
    let colour_rb = renderbuffer(g, gl::RGBA8);
    let ds_rb = renderbuffer(g, gl::DEPTH24_STENCIL8);
    let fbos = g.gen_framebuffers(2);
    let names = (vec![t2d, cube, depth], vec![colour_rb, ds_rb]);
    rows.push(("set-up".into(), None, g.get_error()));

    // Framebuffer A: 2D level 0 and 2, cube faces, a colour renderbuffer, packed
    // depth-stencil renderbuffer on DEPTH_STENCIL_ATTACHMENT.
    g.bind_framebuffer(gl::FRAMEBUFFER, fbos[0]);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t2d, 0);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0 + 1, gl::TEXTURE_CUBE_MAP_NEGATIVE_Y, cube, 1);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0 + 2, gl::RENDERBUFFER, colour_rb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0 + 3, gl::TEXTURE_2D, t2d, 2);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0 + 7, gl::TEXTURE_CUBE_MAP_POSITIVE_X, cube, 0);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, ds_rb);
    rows.push(("attach A".into(), None, g.get_error()));
    ask(g, &mut rows, "A", gl::FRAMEBUFFER, &fbo_points, &names);
    ask(g, &mut rows, "A", gl::DRAW_FRAMEBUFFER, &[gl::COLOR_ATTACHMENT0], &names);

    // Framebuffer B on the read binding only: a depth texture on DEPTH, nothing on
    // STENCIL (DEPTH_STENCIL_ATTACHMENT names two different things), a cube face on 0.
    g.bind_framebuffer(gl::READ_FRAMEBUFFER, fbos[1]);
    g.framebuffer_texture_2d(gl::READ_FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, depth, 1);
    g.framebuffer_texture_2d(gl::READ_FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_CUBE_MAP_POSITIVE_Z, cube, 2);
    rows.push(("attach B".into(), None, g.get_error()));
    ask(g, &mut rows, "B", gl::READ_FRAMEBUFFER, &fbo_points, &names);
    ask(g, &mut rows, "A draw", gl::DRAW_FRAMEBUFFER, &[gl::COLOR_ATTACHMENT0 + 1], &names);
    ask(g, &mut rows, "bad target", gl::TEXTURE_2D, &[gl::COLOR_ATTACHMENT0], &names);

    // Detaching and deleting: the point is empty again.
    g.framebuffer_texture_2d(gl::READ_FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, 0, 0);
    g.delete_renderbuffers(&[colour_rb]);
    g.delete_textures(&[depth]);
    rows.push(("detach".into(), None, g.get_error()));
    ask(g, &mut rows, "B detached", gl::READ_FRAMEBUFFER, &[gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT], &names);
    ask(g, &mut rows, "A deleted", gl::DRAW_FRAMEBUFFER, &[gl::COLOR_ATTACHMENT0 + 2], &names);
    rows
}

/// The default framebuffer, by its own names, as Mesa answers for a window-system
/// framebuffer (Mesa's `get_fb0_attachment`): not compared with llvmpipe, whose
/// surfaceless reference context draws into a framebuffer object of the harness.
#[test]
fn default_framebuffer_answers_as_mesa() {
    let (mut ctx, log) = validated_context(8, 8);
    let g: &mut dyn Gl = &mut ctx;
    let stencil = g.get_integer_v(gl::STENCIL_BITS)[0] > 0;
    let default = 0x8218;
    let present = |b: bool| if b { default } else { gl::NONE as i32 };
    for (a, ty) in [
        (FRONT_LEFT, default),
        (BACK_LEFT, default),
        (gl::FRONT, default),
        (FRONT_RIGHT, gl::NONE as i32),
        (gl::DEPTH, default),
        (gl::STENCIL, present(stencil)),
    ] {
        assert_eq!(g.get_framebuffer_attachment_parameter_i(gl::FRAMEBUFFER, a, 0x8CD0), Some(ty), "{a:#x}");
        assert_eq!(g.get_framebuffer_attachment_parameter_i(gl::FRAMEBUFFER, a, 0x8CD1), Some(0), "{a:#x}");
        // Texture pnames: INVALID_ENUM for a buffer, INVALID_OPERATION for none.
        let e = if ty == default { gl::INVALID_ENUM } else { gl::INVALID_OPERATION };
        assert_eq!((g.get_framebuffer_attachment_parameter_i(gl::FRAMEBUFFER, a, 0x8CD2), g.get_error()), (None, e));
    }
    for a in [gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT, gl::BACK] {
        assert_eq!(g.get_framebuffer_attachment_parameter_i(gl::FRAMEBUFFER, a, 0x8CD0), None);
        assert_eq!(g.get_error(), gl::INVALID_ENUM);
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

#[test]
fn attachment_queries_match_llvmpipe() {
    let (mut ctx, log) = validated_context(8, 8);
    let ours = trace(&mut ctx);
    teardown(ctx, &log);
    let theirs = trace(&mut ref_gl(8, 8));
    let diff: Vec<String> =
        ours.iter().zip(&theirs).filter(|(a, b)| a != b).map(|(a, b)| format!("ffvk {a:?}\n  GL {b:?}")).collect();
    assert_eq!(ours.len(), theirs.len());
    assert!(diff.is_empty(), "{} of {} rows differ:\n{}", diff.len(), ours.len(), diff.join("\n"));
    // The answers themselves, analytically: a cube face attachment names its face.
    let face = ours.iter().find(|r| r.0 == "A target 0x8d40 attachment 0x8ce1 pname 0x8cd3").unwrap();
    assert_eq!((face.1, face.2), (Some(gl::TEXTURE_CUBE_MAP_NEGATIVE_Y as i32), gl::NO_ERROR));
}
