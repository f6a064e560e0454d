//! Windowed mode: winit 0.30 and a Vulkan swapchain (X11 or Wayland).
//!
//! Each frame: draw through the GL layer, flush it to the renderer, then
//! [`ffvk::Renderer::present`] blits the framebuffer upright into an acquired swapchain
//! image. A resize (or VK_ERROR_OUT_OF_DATE / SUBOPTIMAL) recreates the swapchain and the
//! framebuffer; a minimised (0×0) window renders nothing. `--frames` and `--keys` work as
//! headless (one key per frame, fixed time step), so a scripted windowed run reproduces the
//! headless image of the same state.

use std::sync::Arc;
use std::time::Instant;

use ffvk::{ContextExt, Gl, MessageLog};
use ffvk_vk::swapchain::{PresentOutcome, PresentPreference, Surface, Swapchain, WindowHandles};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, KeyEvent, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key as WKey, NamedKey};
use winit::window::{Window, WindowId};

use crate::cli::{Args, PresentMode};
use crate::envmap::CubeImages;
use crate::error::DemoError;
use crate::headless::{self, Report};
use crate::scene::{self, Scene};
use crate::shapes::Mesh;
use crate::state::{DemoState, Key};
use crate::TIME_STEP;

/// Runs the demo in a window until Esc, the window closes, or `--frames` are done.
pub fn run(args: &Args) -> Result<Report, DemoError> {
    let keys = Key::parse_script(&args.keys)?;
    if let Some(p) = &args.screenshot {
        headless::check_output_path("--screenshot", p)?;
    }
    let (env, mesh) = headless::load_assets(args)?;
    let event_loop = EventLoop::new().map_err(|e| DemoError::new(format!("no window system: {e} (try --headless)")))?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let scripted = args.frames.is_some() || !keys.is_empty();
    let total = args.frames.filter(|&n| n > 0).map(|n| n.max(keys.len() as u32 + 1));
    let mut app = App { args: args.clone(), keys, env, mesh, scripted, total, gfx: None, error: None, run: None };
    event_loop.run_app(&mut app).map_err(|e| DemoError::new(format!("event loop: {e}")))?;
    if let Some(e) = app.error {
        return Err(e);
    }
    let run = app.run.ok_or_else(|| DemoError::new("the window never opened"))?;
    let problems = run.log.map(|l| l.problems().into_iter().map(|m| format!("{}: {}", m.id_name, m.text)).collect());
    Ok(Report {
        frames: run.frames,
        fps: run.frames as f32 / run.start.elapsed().as_secs_f32().max(1e-6),
        state: run.state,
        problems: problems.unwrap_or_default(),
        gl_error: run.gl_error,
        image: run.image,
        renderer: format!("ffvk (validation {})", run.validation),
    })
}

/// Vulkan and GL objects of the window. Field order is drop order: the swapchain (and its
/// surface) before the context's device, and everything before the window.
struct Gfx {
    chain: Swapchain,
    scene: Scene,
    ctx: ffvk::Context,
    window: Arc<Window>,
}

/// Progress of the run (kept after the window is gone, for the report).
struct RunState {
    state: DemoState,
    frames: u32,
    start: Instant,
    shots: u32,
    needs_recreate: bool,
    last_title: Instant,
    title_frames: u32,
    log: Option<MessageLog>,
    /// Whether the validation layer is on.
    validation: bool,
    gl_error: u32,
    image: image::RgbaImage,
}

struct App {
    args: Args,
    keys: Vec<Key>,
    env: CubeImages,
    mesh: Option<Mesh>,
    scripted: bool,
    total: Option<u32>,
    gfx: Option<Gfx>,
    error: Option<DemoError>,
    run: Option<RunState>,
}

impl App {
    fn open(&mut self, el: &ActiveEventLoop) -> Result<(), DemoError> {
        let (w, h) = self.args.size;
        let attrs = Window::default_attributes().with_title("cm_demo").with_inner_size(PhysicalSize::new(w, h));
        let window =
            Arc::new(el.create_window(attrs).map_err(|e| DemoError::new(format!("cannot open a window: {e}")))?);
        let handles = WindowHandles::from_window(&*window).map_err(|e| DemoError::new(format!("{e}")))?;
        let mut validation = headless::want_validation(&self.args);
        let vk_err = |e: ffvk_vk::VkError| DemoError::new(format!("Vulkan: {e}"));
        let instance = loop {
            let opts =
                ffvk_vk::InstanceOptions { validation, extensions: ffvk_vk::swapchain::required_extensions(&handles) };
            match ffvk_vk::Instance::new(&opts) {
                Err(ffvk_vk::VkError::NoValidationLayer) if validation && self.args.validation_override().is_none() => {
                    eprintln!("cm_demo: warning: VK_LAYER_KHRONOS_validation not found, running without validation");
                    validation = false;
                }
                r => break Arc::new(r.map_err(vk_err)?),
            }
        };
        let surface = Surface::for_window(&instance, window.clone()).map_err(vk_err)?;
        let device =
            ffvk_vk::Device::new_with_extensions(instance, &ffvk::DeviceChoice::from_env(), &[c"VK_KHR_swapchain"])
                .map_err(vk_err)?;
        let size = window.inner_size();
        let (fw, fh) = (size.width.max(1), size.height.max(1));
        let preference = match self.args.present_mode {
            PresentMode::Fifo => PresentPreference::Vsync,
            PresentMode::Immediate => PresentPreference::Immediate,
        };
        let chain = Swapchain::new(&device, surface, (fw, fh), preference).map_err(vk_err)?;
        log::info!("cm_demo: present mode {:?}, {} images", chain.present_mode(), chain.image_count());
        let renderer = ffvk::Renderer::new(&device, fw, fh).map_err(|e| DemoError::new(format!("renderer: {e}")))?;
        let mut ctx = ffvk::GlContext::new(renderer);
        let mut state = DemoState::new(fw, fh, self.args.cube_size.unwrap_or(512), self.mesh.is_some());
        state.atlas = self.args.atlas;
        state.polycube = self.args.polycube;
        let scene = Scene::new(&mut ctx, &state, &self.env, self.mesh.take());
        let log = Some(ctx.messages());
        self.run = Some(RunState {
            state,
            frames: 0,
            start: Instant::now(),
            shots: 0,
            needs_recreate: false,
            last_title: Instant::now(),
            title_frames: 0,
            log,
            validation,
            gl_error: 0,
            image: image::RgbaImage::new(1, 1),
        });
        window.set_title(&self.run.as_ref().map(|r| r.state.title(None)).unwrap_or_default());
        self.gfx = Some(Gfx { chain, scene, ctx, window });
        Ok(())
    }

    /// Applies a key; returns false when it asks to quit.
    fn key(&mut self, key: Key) -> Result<bool, DemoError> {
        let (Some(gfx), Some(run)) = (self.gfx.as_mut(), self.run.as_mut()) else { return Ok(true) };
        match key {
            Key::Quit => return Ok(false),
            Key::Screenshot => {
                run.shots += 1;
                let (w, h) = (run.state.width, run.state.height);
                headless::save_png(&ffvk::snapshot(&mut gfx.ctx, w, h)?, &headless::key_screenshot_path(run.shots))?;
            }
            k => {
                run.state.apply(k);
                gfx.window.set_title(&run.state.title(None));
            }
        }
        Ok(true)
    }

    /// Renders and presents one frame; returns false when the run is over.
    fn frame(&mut self) -> Result<bool, DemoError> {
        let scripted_key = self.run.as_ref().and_then(|r| self.keys.get(r.frames as usize).copied());
        let (Some(gfx), Some(run)) = (self.gfx.as_mut(), self.run.as_mut()) else { return Ok(true) };
        let size = gfx.window.inner_size();
        if size.width == 0 || size.height == 0 {
            // Minimised: nothing to show; the swapchain is rebuilt on restore.
            run.needs_recreate = true;
            return Ok(true);
        }
        let vk_err = |e: ffvk_vk::VkError| DemoError::new(format!("Vulkan: {e}"));
        if run.needs_recreate || gfx.chain.extent() != (size.width, size.height) {
            gfx.chain.recreate((size.width, size.height)).map_err(vk_err)?;
            run.needs_recreate = false;
            let (w, h) = gfx.chain.extent();
            if w == 0 || h == 0 {
                return Ok(true);
            }
            if (w, h) != (run.state.width, run.state.height) {
                gfx.ctx.backend_mut().resize_framebuffer(w, h).map_err(|e| DemoError::new(format!("resize: {e}")))?;
                let cube = self.args.cube_size.unwrap_or(512).min(w).min(h).max(1);
                if cube != run.state.cube_size {
                    // A new face size must be defined again with glCopyTexImage2D.
                    run.state.cube_defined = false;
                }
                (run.state.width, run.state.height, run.state.cube_size) = (w, h, cube);
            }
        }
        let frame = run.frames;
        if let Some(k) = scripted_key {
            if !self.key(k)? {
                return Ok(false);
            }
        }
        let (Some(gfx), Some(run)) = (self.gfx.as_mut(), self.run.as_mut()) else { return Ok(true) };
        let t = if self.scripted { frame as f32 * TIME_STEP } else { run.start.elapsed().as_secs_f32() };
        scene::draw_frame(&mut gfx.ctx, &gfx.scene, &run.state, t);
        gfx.ctx.flush_commands();
        if run.state.env.renders_cube() {
            run.state.cube_defined = true;
        }
        match gfx.ctx.backend_mut().present(&mut gfx.chain) {
            Ok(PresentOutcome::Presented) | Ok(PresentOutcome::Skipped) => {}
            Ok(PresentOutcome::Suboptimal) | Ok(PresentOutcome::OutOfDate) => run.needs_recreate = true,
            Err(e) => return Err(DemoError::new(format!("present: {e}"))),
        }
        run.frames += 1;
        run.title_frames += 1;
        let since = run.last_title.elapsed().as_secs_f32();
        if since >= 0.5 {
            gfx.window.set_title(&run.state.title(Some(run.title_frames as f32 / since)));
            (run.last_title, run.title_frames) = (Instant::now(), 0);
        }
        if self.total.is_some_and(|n| run.frames >= n) {
            return Ok(false);
        }
        Ok(true)
    }

    /// Reads the last frame back (the framebuffer that was presented) and closes.
    fn finish(&mut self, el: &ActiveEventLoop) {
        if let (Some(gfx), Some(run)) = (self.gfx.as_mut(), self.run.as_mut()) {
            let (w, h) = (run.state.width, run.state.height);
            gfx.ctx.finish();
            match ffvk::snapshot(&mut gfx.ctx, w, h) {
                Ok(img) => run.image = img,
                Err(e) => {
                    self.error.get_or_insert(e.into());
                }
            }
            run.gl_error = gfx.ctx.get_error();
            if let Some(path) = &self.args.screenshot {
                if let Err(e) = headless::save_png(&run.image, path) {
                    self.error.get_or_insert(e);
                }
            }
        }
        // Drop the Vulkan objects now (leaks are reported at device destruction).
        self.gfx = None;
        el.exit();
    }

    fn fail(&mut self, el: &ActiveEventLoop, e: DemoError) {
        self.error.get_or_insert(e);
        self.gfx = None;
        el.exit();
    }
}

fn map_key(event: &KeyEvent) -> Option<Key> {
    match &event.logical_key {
        WKey::Named(NamedKey::Escape) => Some(Key::Quit),
        WKey::Named(NamedKey::Space) => Some(Key::MapMode),
        WKey::Named(NamedKey::ArrowLeft) => Some(Key::Left),
        WKey::Named(NamedKey::ArrowRight) => Some(Key::Right),
        WKey::Named(NamedKey::ArrowUp) => Some(Key::Up),
        WKey::Named(NamedKey::ArrowDown) => Some(Key::Down),
        WKey::Character(c) => Key::parse(c.as_str()).ok(),
        _ => None,
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, el: &ActiveEventLoop) {
        if self.gfx.is_none() && self.run.is_none() {
            if let Err(e) = self.open(el) {
                self.fail(el, e);
            }
        }
    }

    fn window_event(&mut self, el: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => self.finish(el),
            WindowEvent::Resized(_) => {
                if let Some(run) = self.run.as_mut() {
                    run.needs_recreate = true;
                }
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed && !event.repeat => {
                if let Some(k) = map_key(&event) {
                    match self.key(k) {
                        Ok(true) => {}
                        Ok(false) => self.finish(el),
                        Err(e) => self.fail(el, e),
                    }
                }
            }
            WindowEvent::RedrawRequested => match self.frame() {
                Ok(true) => {}
                Ok(false) => self.finish(el),
                Err(e) => self.fail(el, e),
            },
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _el: &ActiveEventLoop) {
        if let Some(gfx) = &self.gfx {
            gfx.window.request_redraw();
        }
    }
}
