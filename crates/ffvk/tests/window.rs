//! Windowed contexts under Xvfb (X11): the GLUT-style example runs scripted in a window and
//! its last frame equals the headless run's; what the X server shows in the window
//! (XGetImage) is that frame, before and after a resize; everything validation-clean.
//!
//! One test function: winit allows one event loop per process. Without Xvfb it skips with
//! a note, except under CI (`CI` set), where it fails.

use std::sync::Arc;
use std::time::{Duration, Instant};

use ffvk::{ContextExt, Gl};
use raw_window_handle::{HasWindowHandle, RawWindowHandle};
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::platform::run_on_demand::EventLoopExtRunOnDemand;
use winit::platform::x11::EventLoopBuilderExtX11;
use winit::window::{Window, WindowId};
use x11rb::connection::Connection;
use x11rb::protocol::xproto::{ConnectionExt, ImageFormat, ImageOrder};

#[allow(dead_code, unreachable_pub)]
#[path = "../examples/glut_port.rs"]
mod glut_port;

/// What the X server shows in `window` (XGetImage), as top-first RGB.
fn window_pixels(window: &Window, w: u32, h: u32) -> Vec<u8> {
    let RawWindowHandle::Xlib(handle) = window.window_handle().expect("handle").as_raw() else {
        panic!("not an Xlib window")
    };
    let (conn, _) = x11rb::connect(None).expect("X connection");
    assert_eq!(conn.setup().image_byte_order, ImageOrder::LSB_FIRST, "BGRX pixels expected");
    let reply = conn
        .get_image(ImageFormat::Z_PIXMAP, handle.window as u32, 0, 0, w as u16, h as u16, !0)
        .expect("GetImage")
        .reply()
        .expect("GetImage reply");
    assert_eq!(reply.data.len(), (w * h * 4) as usize, "32 bits per pixel expected (depth {})", reply.depth);
    reply.data.chunks(4).flat_map(|p| [p[2], p[1], p[0]]).collect()
}

fn rgb(img: &image::RgbaImage) -> Vec<u8> {
    img.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect()
}

/// Draws the example's scene in a window it opens itself, then checks the presented pixels.
struct Presented {
    args: glut_port::Args,
    want: Vec<u8>,
    error: Option<String>,
    done: bool,
}

impl Presented {
    fn run(&mut self, el: &ActiveEventLoop) -> Result<(), String> {
        let (w, h) = self.args.size;
        let attrs = Window::default_attributes().with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = Arc::new(el.create_window(attrs).map_err(|e| e.to_string())?);
        let mut ctx =
            ffvk::WindowContext::new(window.clone(), &ffvk::Options::validated(w, h)).map_err(|e| e.to_string())?;
        let log = ctx.messages();
        assert_eq!(ctx.size(), (w, h));
        let mut scene = glut_port::init(&mut *ctx);
        glut_port::reshape(&mut *ctx, w, h);
        for frame in 0..self.args.frames.unwrap_or(1) {
            assert!(glut_port::step(&mut *ctx, &mut scene, &self.args, frame));
            ctx.swap_buffers().map_err(|e| e.to_string())?;
        }
        ctx.finish();
        let shot = rgb(&ffvk::snapshot(&mut *ctx, w, h).map_err(|e| e.to_string())?);
        assert!(shot == self.want, "the windowed framebuffer differs from the headless frame");
        // Presentation may finish after the queue does (the X11 WSI's own thread): poll.
        let start = Instant::now();
        while window_pixels(&window, w, h) != shot {
            assert!(start.elapsed() < Duration::from_secs(5), "the window does not show the presented frame");
            std::thread::sleep(Duration::from_millis(20));
        }
        // Resize: a new swapchain and framebuffer; the window shows the new frame.
        let (w2, h2) = (w + 40, h - 20);
        let _ = window.request_inner_size(winit::dpi::PhysicalSize::new(w2, h2));
        let start = Instant::now();
        while window.inner_size() != winit::dpi::PhysicalSize::new(w2, h2) {
            assert!(start.elapsed() < Duration::from_secs(5), "the X server did not resize the window");
            std::thread::sleep(Duration::from_millis(20));
        }
        ctx.resize(w2, h2).map_err(|e| e.to_string())?;
        assert_eq!(ctx.size(), (w2, h2));
        glut_port::reshape(&mut *ctx, w2, h2);
        assert!(glut_port::step(&mut *ctx, &mut scene, &self.args, 999));
        ctx.swap_buffers().map_err(|e| e.to_string())?;
        ctx.finish();
        let shot = rgb(&ffvk::snapshot(&mut *ctx, w2, h2).map_err(|e| e.to_string())?);
        let start = Instant::now();
        while window_pixels(&window, w2, h2) != shot {
            assert!(start.elapsed() < Duration::from_secs(5), "after a resize the window does not show the frame");
            std::thread::sleep(Duration::from_millis(20));
        }
        assert_eq!(ctx.get_error(), 0);
        drop(ctx);
        let problems = log.problems();
        assert!(problems.is_empty(), "validation: {problems:?}");
        Ok(())
    }
}

impl ApplicationHandler for Presented {
    fn resumed(&mut self, el: &ActiveEventLoop) {
        if !self.done {
            self.done = true;
            if let Err(e) = self.run(el) {
                self.error = Some(e);
            }
            el.exit();
        }
    }
    fn window_event(&mut self, _: &ActiveEventLoop, _: WindowId, _: WindowEvent) {}
}

#[test]
fn window_presents_the_headless_frame() {
    let xvfb = match ffvk_xvfb::Xvfb::start(640, 480) {
        Ok(x) => x,
        Err(e) if std::env::var_os("CI").is_some() => panic!("{e} (CI is set: Xvfb is required)"),
        Err(e) => {
            eprintln!("SKIPPED (not under CI): {e}");
            return;
        }
    };
    std::env::set_var("DISPLAY", xvfb.display());
    std::env::remove_var("WAYLAND_DISPLAY");
    std::env::set_var("FFVK_VALIDATION", "1");
    let dir = std::env::temp_dir().join(format!("ffvk_window_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (head, win) = (dir.join("headless.png"), dir.join("window.png"));
    let keys = ["x", "l", "x", "f", "b", "right", "pageup"];
    let mut args = glut_port::Args {
        frames: Some(12),
        keys: keys.iter().map(|k| glut_port::parse_key(k).unwrap()).collect(),
        size: (160, 120),
        ..Default::default()
    };
    args.screenshot = Some(head.to_string_lossy().into_owned());
    glut_port::run_headless(&args).expect("headless run");
    let want = image::open(&head).unwrap().to_rgba8();

    // The example's own window loop, scripted: its last frame equals the headless one.
    let mut el = EventLoop::builder().with_any_thread(true).build().expect("event loop");
    args.screenshot = Some(win.to_string_lossy().into_owned());
    glut_port::run_window(&mut el, &args).expect("windowed run");
    let got = image::open(&win).unwrap().to_rgba8();
    assert!(got == want, "the example's windowed frame differs from its headless frame");

    let mut app = Presented { args, want: rgb(&want), error: None, done: false };
    el.run_app_on_demand(&mut app).expect("event loop");
    if let Some(e) = app.error {
        panic!("{e}");
    }
    std::fs::remove_dir_all(dir).ok();
}
