//! Draws share one `Arc<DrawState>` (and so merge in the backend) while no state they
//! capture changes: a glMaterial that sets the current value changes nothing.

use std::sync::Arc;

use ffvk_gl::cmd::{Cmd, CommandList, DrawState};
use ffvk_gl::consts as gl;
use ffvk_gl::{Backend, BackendError, Gl, GlContext};

/// Keeps the state of every draw it executes.
#[derive(Default)]
struct Collect {
    draws: Vec<Arc<DrawState>>,
}

impl Backend for Collect {
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        for cmd in &list.cmds {
            if let Cmd::Draw { state, .. } = cmd {
                self.draws.push(state.clone());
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

fn polygon(ctx: &mut GlContext<Collect>) {
    ctx.begin(gl::POLYGON);
    ctx.vertex3f(0.0, 0.0, 0.0);
    ctx.vertex3f(1.0, 0.0, 0.0);
    ctx.vertex3f(1.0, 1.0, 0.0);
    ctx.end();
}

#[test]
fn an_unchanged_material_keeps_the_draw_state() {
    let mut ctx = GlContext::new(Collect::default());
    ctx.enable(gl::LIGHTING);
    ctx.enable(gl::LIGHT0);
    let red = [0.6, 0.1, 0.1, 1.0];
    // As xscreensaver's superquadrics: the same glMaterial before every primitive.
    for _ in 0..3 {
        ctx.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &red);
        polygon(&mut ctx);
    }
    // A changed value is a new state with the new uniforms.
    let green = [0.1, 0.6, 0.1, 1.0];
    ctx.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &green);
    polygon(&mut ctx);
    // -0.0 is another bit pattern than 0.0: a change (the uniforms would differ).
    ctx.material_fv(gl::FRONT, gl::EMISSION, &[-0.0, 0.0, 0.0, 1.0]);
    polygon(&mut ctx);
    ctx.finish();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let d = &ctx.backend().draws;
    assert_eq!(d.len(), 5);
    assert!(Arc::ptr_eq(&d[0], &d[1]) && Arc::ptr_eq(&d[1], &d[2]), "equal glMaterial calls share one state");
    assert!(!Arc::ptr_eq(&d[2], &d[3]) && !Arc::ptr_eq(&d[3], &d[4]));
    assert_eq!(d[0].uniforms.mat_diffuse, [red, red]);
    assert_eq!(d[3].uniforms.mat_diffuse, [green, green]);
    assert_eq!(d[4].uniforms.mat_emission[0][0].to_bits(), (-0.0f32).to_bits());
    assert_eq!(ctx.get_material_fv(gl::BACK, gl::DIFFUSE), green.to_vec());
}
