//! Draws one frame headless and, when `DISPLAY` is set (Xvfb in CI), the same frame in a
//! window through `swap_buffers`; the window's framebuffer must equal the headless image.
//! Prints the time from start to each first frame. Validation follows ffvk's defaults (on
//! in debug builds); any validation message fails the run.

use std::sync::Arc;
use std::time::Instant;

use ffvk::{gl, ContextExt, Gl};
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::window::{Window, WindowId};

const W: u32 = 128;
const H: u32 = 96;

/// A smooth-shaded triangle over a mip-mapped checkerboard quad.
fn draw(g: &mut dyn Gl) {
    let checker: Vec<u8> = (0..16 * 16)
        .flat_map(|i| if (i % 16 / 4 + i / 64) % 2 == 0 { [255, 255, 255, 255] } else { [40, 40, 160, 255] })
        .collect();
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.glu_build_2d_mipmaps(gl::TEXTURE_2D, gl::RGBA as i32, 16, 16, gl::RGBA, gl::UNSIGNED_BYTE, &checker);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.enable(gl::TEXTURE_2D);
    g.begin(gl::QUADS);
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s * 3.0, t * 3.0);
        g.vertex2f(s * 1.6 - 0.8, t * 1.6 - 0.8);
    }
    g.end();
    g.disable(gl::TEXTURE_2D);
    g.begin(gl::TRIANGLES);
    g.color3f(1.0, 0.0, 0.0);
    g.vertex2f(-0.6, -0.5);
    g.color3f(0.0, 1.0, 0.0);
    g.vertex2f(0.6, -0.5);
    g.color3f(0.0, 0.0, 1.0);
    g.vertex2f(0.0, 0.6);
    g.end();
}

fn clean(log: &ffvk::MessageLog) -> Result<(), String> {
    match log.problems() {
        p if p.is_empty() => Ok(()),
        p => Err(format!("validation: {p:?}")),
    }
}

struct App {
    start: Instant,
    want: ffvk::image::RgbaImage,
    result: Option<Result<(), String>>,
}

impl App {
    fn frame(&self, el: &ActiveEventLoop) -> Result<(), Box<dyn std::error::Error>> {
        let attrs = Window::default_attributes().with_inner_size(winit::dpi::PhysicalSize::new(W, H));
        let window = Arc::new(el.create_window(attrs)?);
        let mut ctx = ffvk::WindowContext::new(window, &ffvk::Options::new(W, H))?;
        let log = ctx.messages();
        draw(&mut *ctx);
        ctx.swap_buffers()?;
        let got = ffvk::snapshot(&mut *ctx, W, H)?;
        println!("window: first frame presented after {} ms", self.start.elapsed().as_millis());
        drop(ctx);
        clean(&log)?;
        if got != self.want {
            return Err("the window's frame differs from the headless frame".into());
        }
        Ok(())
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, el: &ActiveEventLoop) {
        if self.result.is_none() {
            self.result = Some(self.frame(el).map_err(|e| e.to_string()));
            el.exit();
        }
    }
    fn window_event(&mut self, _: &ActiveEventLoop, _: WindowId, _: WindowEvent) {}
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let start = Instant::now();
    let mut ctx = ffvk::Context::headless(W, H)?;
    let log = ctx.messages();
    draw(&mut ctx);
    let want = ffvk::snapshot(&mut ctx, W, H)?;
    println!("headless: first frame after {} ms", start.elapsed().as_millis());
    drop(ctx);
    clean(&log)?;
    if std::env::var_os("DISPLAY").is_none() {
        println!("no DISPLAY: window frame not drawn");
        return Ok(());
    }
    let start = Instant::now();
    let mut app = App { start, want, result: None };
    EventLoop::new()?.run_app(&mut app)?;
    app.result.unwrap_or(Err("the window never opened".into()))?;
    println!("ffvk-downstream: ok");
    Ok(())
}
