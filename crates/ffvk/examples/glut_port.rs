//! A GLUT program ported to ffvk: the classic lit, mip-mapped, blended crate (NeHe
//! lessons 7–8) drawn from a display list, in a window, animated, with GLUT's callbacks
//! (`init`, `reshape`, `display`, `keyboard`, `idle`) kept as plain functions.
//!
//! ```sh
//! cargo run --release -p ffvk --example glut_port
//! cargo run -p ffvk --example glut_port -- --frames 30 --keys "l b" --screenshot out.png
//! cargo run -p ffvk --example glut_port -- --headless --frames 30 --screenshot out.png
//! ```
//!
//! Keys: `l` lighting, `b` blending, `f` texture filter (nearest / linear / mip-mapped),
//! arrows spin speed, PageUp/PageDown zoom, Esc quits. `--frames N` stops after N frames
//! with a fixed time step and `--keys` presses one key per frame, so a windowed run and a
//! headless run of the same arguments draw the same last frame. `--present
//! fifo|mailbox|immediate` picks the vsync mode.

use std::sync::Arc;

use ffvk::{gl, ContextExt, Gl};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::platform::run_on_demand::EventLoopExtRunOnDemand;
use winit::window::{Window, WindowId};

/// What the program's globals were in C.
pub(crate) struct Scene {
    list: u32,
    textures: [u32; 3],
    filter: usize,
    light: bool,
    blend: bool,
    xrot: f32,
    yrot: f32,
    xspeed: f32,
    yspeed: f32,
    z: f32,
}

/// GLUT's keys, as the C program's `keyboard`/`special` callbacks saw them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Press {
    Char(char),
    Up,
    Down,
    Left,
    Right,
    PageUp,
    PageDown,
    Escape,
}

/// A 64×64 RGBA "crate": planks with a darker frame, and a translucent alpha for blending.
fn crate_texture() -> Vec<u8> {
    let mut px = Vec::with_capacity(64 * 64 * 4);
    for y in 0..64u32 {
        for x in 0..64u32 {
            let frame = x < 6 || y < 6 || x >= 58 || y >= 58 || (x + y) % 64 < 4 || (x + 64 - y) % 64 < 4;
            let grain = ((y / 8) % 2 * 20 + (x * 7 + y * 3) % 13) as u8;
            let (r, g, b) = if frame { (90, 60, 25) } else { (200 - grain, 150 - grain, 80) };
            px.extend_from_slice(&[r, g, b, 200]);
        }
    }
    px
}

/// glutInit's part: textures (three filters, as NeHe lesson 7), lights, the display list.
pub(crate) fn init(g: &mut dyn Gl) -> Scene {
    let textures = g.gen_textures(3);
    let px = crate_texture();
    let filters = [(gl::NEAREST, gl::NEAREST), (gl::LINEAR, gl::LINEAR), (gl::LINEAR, gl::LINEAR_MIPMAP_NEAREST)];
    for (i, (mag, min)) in filters.into_iter().enumerate() {
        g.bind_texture(gl::TEXTURE_2D, textures[i]);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, mag as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min as i32);
        if i == 2 {
            g.glu_build_2d_mipmaps(gl::TEXTURE_2D, gl::RGBA as i32, 64, 64, gl::RGBA, gl::UNSIGNED_BYTE, &px);
        } else {
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        }
    }
    g.enable(gl::TEXTURE_2D);
    g.shade_model(gl::SMOOTH);
    g.clear_color(0.0, 0.0, 0.0, 0.5);
    g.clear_depth(1.0);
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::LEQUAL);
    g.light_fv(gl::LIGHT1, gl::AMBIENT, &[0.5, 0.5, 0.5, 1.0]);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
    g.light_fv(gl::LIGHT1, gl::POSITION, &[0.0, 0.0, 2.0, 1.0]);
    g.enable(gl::LIGHT1);
    g.color4f(1.0, 1.0, 1.0, 0.5);
    g.blend_func(gl::SRC_ALPHA, gl::ONE);

    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.begin(gl::QUADS);
    // Each face: its normal, then four corners counter-clockwise seen from outside.
    let faces: [([f32; 3], [[f32; 3]; 4]); 6] = [
        ([0.0, 0.0, 1.0], [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]]),
        ([0.0, 0.0, -1.0], [[-1., -1., -1.], [-1., 1., -1.], [1., 1., -1.], [1., -1., -1.]]),
        ([0.0, 1.0, 0.0], [[-1., 1., -1.], [-1., 1., 1.], [1., 1., 1.], [1., 1., -1.]]),
        ([0.0, -1.0, 0.0], [[-1., -1., -1.], [1., -1., -1.], [1., -1., 1.], [-1., -1., 1.]]),
        ([1.0, 0.0, 0.0], [[1., -1., -1.], [1., 1., -1.], [1., 1., 1.], [1., -1., 1.]]),
        ([-1.0, 0.0, 0.0], [[-1., -1., -1.], [-1., -1., 1.], [-1., 1., 1.], [-1., 1., -1.]]),
    ];
    for (n, corners) in faces {
        g.normal3f(n[0], n[1], n[2]);
        for (c, st) in corners.iter().zip([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]) {
            g.tex_coord2f(st.0, st.1);
            g.vertex3f(c[0], c[1], c[2]);
        }
    }
    g.end();
    g.end_list();
    Scene {
        list,
        textures: [textures[0], textures[1], textures[2]],
        filter: 2,
        light: false,
        blend: false,
        xrot: 0.0,
        yrot: 0.0,
        xspeed: 0.6,
        yspeed: 0.9,
        z: -5.0,
    }
}

/// glutReshapeFunc.
pub(crate) fn reshape(g: &mut dyn Gl, w: u32, h: u32) {
    let h = h.max(1);
    g.viewport(0, 0, w as i32, h as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(45.0, w as f64 / h as f64, 0.1, 100.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// glutDisplayFunc (without the swap, which the caller does).
fn display(g: &mut dyn Gl, s: &Scene) {
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.load_identity();
    g.translate_f(0.0, 0.0, s.z);
    g.rotate_f(s.xrot, 1.0, 0.0, 0.0);
    g.rotate_f(s.yrot, 0.0, 1.0, 0.0);
    g.bind_texture(gl::TEXTURE_2D, s.textures[s.filter]);
    g.call_list(s.list);
}

/// glutKeyboardFunc / glutSpecialFunc; false quits.
fn keyboard(g: &mut dyn Gl, s: &mut Scene, key: Press) -> bool {
    let toggle = |g: &mut dyn Gl, on: bool, cap| if on { g.enable(cap) } else { g.disable(cap) };
    match key {
        Press::Escape => return false,
        Press::Char('l') => {
            s.light = !s.light;
            toggle(g, s.light, gl::LIGHTING);
        }
        Press::Char('b') => {
            s.blend = !s.blend;
            toggle(g, s.blend, gl::BLEND);
            toggle(g, !s.blend, gl::DEPTH_TEST);
        }
        Press::Char('f') => s.filter = (s.filter + 1) % 3,
        Press::PageUp => s.z -= 0.2,
        Press::PageDown => s.z += 0.2,
        Press::Up => s.xspeed -= 0.1,
        Press::Down => s.xspeed += 0.1,
        Press::Right => s.yspeed += 0.1,
        Press::Left => s.yspeed -= 0.1,
        Press::Char(_) => {}
    }
    true
}

/// glutIdleFunc: one animation step.
fn idle(s: &mut Scene) {
    s.xrot += s.xspeed;
    s.yrot += s.yspeed;
}

/// Command line: `--frames N`, `--keys "l b f"`, `--screenshot PATH`, `--size WxH`,
/// `--headless`, `--present fifo|mailbox|immediate`.
#[derive(Clone, Debug, Default)]
pub(crate) struct Args {
    pub(crate) frames: Option<u32>,
    pub(crate) keys: Vec<Press>,
    pub(crate) screenshot: Option<String>,
    pub(crate) size: (u32, u32),
    pub(crate) headless: bool,
    pub(crate) present: ffvk::PresentMode,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args { size: (640, 480), ..Args::default() };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--frames" => a.frames = Some(value()?.parse().map_err(|e| format!("--frames: {e}"))?),
            "--keys" => a.keys = value()?.split_whitespace().map(parse_key).collect::<Result<_, _>>()?,
            "--screenshot" => a.screenshot = Some(value()?),
            "--headless" => a.headless = true,
            "--size" => {
                let v = value()?;
                let (w, h) = v.split_once('x').ok_or("--size takes WxH")?;
                a.size = (w.parse().map_err(|_| "--size: bad width")?, h.parse().map_err(|_| "--size: bad height")?);
            }
            "--present" => {
                a.present = match value()?.as_str() {
                    "fifo" => ffvk::PresentMode::Fifo,
                    "mailbox" => ffvk::PresentMode::Mailbox,
                    "immediate" => ffvk::PresentMode::Immediate,
                    m => return Err(format!("--present: {m}? (fifo, mailbox, immediate)")),
                }
            }
            f => return Err(format!("unknown argument {f}")),
        }
    }
    Ok(a)
}

pub(crate) fn parse_key(k: &str) -> Result<Press, String> {
    Ok(match k {
        "up" => Press::Up,
        "down" => Press::Down,
        "left" => Press::Left,
        "right" => Press::Right,
        "pageup" => Press::PageUp,
        "pagedown" => Press::PageDown,
        "esc" => Press::Escape,
        c if c.chars().count() == 1 => Press::Char(c.chars().next().unwrap_or(' ')),
        _ => return Err(format!("--keys: unknown key {k}")),
    })
}

/// One frame of the scripted or free-running loop: key of this frame, idle, display.
/// False when the program asks to quit.
pub(crate) fn step(g: &mut dyn Gl, s: &mut Scene, args: &Args, frame: u32) -> bool {
    if let Some(&k) = args.keys.get(frame as usize) {
        if !keyboard(g, s, k) {
            return false;
        }
    }
    idle(s);
    display(g, s);
    true
}

fn save(g: &mut dyn Gl, args: &Args, size: (u32, u32)) -> Result<(), String> {
    if let Some(path) = &args.screenshot {
        g.finish();
        let img = ffvk::snapshot(g, size.0, size.1).map_err(|e| e.to_string())?;
        img.save(path).map_err(|e| format!("{path}: {e}"))?;
    }
    Ok(())
}

/// Fails on any validation warning or error the context's instance reported.
pub(crate) fn check_clean(log: &ffvk::MessageLog) -> Result<(), String> {
    let problems = log.problems();
    if problems.is_empty() {
        return Ok(());
    }
    Err(problems.iter().map(|m| format!("validation: {}: {}", m.id_name, m.text)).collect::<Vec<_>>().join("\n"))
}

pub(crate) fn run_headless(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let mut ctx = ffvk::Context::headless(args.size.0, args.size.1)?;
    let log = ctx.messages();
    let mut scene = init(&mut ctx);
    reshape(&mut ctx, args.size.0, args.size.1);
    let frames = args.frames.unwrap_or(1);
    for frame in 0..frames {
        if !step(&mut ctx, &mut scene, args, frame) {
            break;
        }
    }
    save(&mut ctx, args, args.size)?;
    drop(ctx);
    Ok(check_clean(&log)?)
}

/// The window's state: GLUT's hidden globals.
struct App {
    args: Args,
    ctx: Option<ffvk::WindowContext>,
    window: Option<Arc<Window>>,
    scene: Option<Scene>,
    log: Option<ffvk::MessageLog>,
    frame: u32,
    error: Option<String>,
}

impl App {
    fn open(&mut self, el: &ActiveEventLoop) -> Result<(), Box<dyn std::error::Error>> {
        let (w, h) = self.args.size;
        let attrs = Window::default_attributes().with_title("ffvk: GLUT port").with_inner_size(PhysicalSize::new(w, h));
        let window = Arc::new(el.create_window(attrs)?);
        let size = window.inner_size();
        let opts = ffvk::Options { present_mode: self.args.present, ..ffvk::Options::new(size.width, size.height) };
        let mut ctx = ffvk::WindowContext::new(window.clone(), &opts)?;
        self.window = Some(window);
        self.log = Some(ctx.messages());
        let scene = init(&mut *ctx);
        let (fw, fh) = ctx.size();
        reshape(&mut *ctx, fw, fh);
        self.scene = Some(scene);
        self.ctx = Some(ctx);
        Ok(())
    }

    /// Draws and swaps one frame; false when done.
    fn frame(&mut self) -> Result<bool, Box<dyn std::error::Error>> {
        let (Some(ctx), Some(scene)) = (self.ctx.as_mut(), self.scene.as_mut()) else { return Ok(true) };
        if !step(&mut **ctx, scene, &self.args, self.frame) {
            return Ok(false);
        }
        ctx.swap_buffers()?;
        self.frame += 1;
        Ok(self.args.frames.is_none_or(|n| self.frame < n))
    }

    /// Saves the screenshot, destroys the context (the layer reports leaks then) and exits.
    fn quit(&mut self, el: &ActiveEventLoop) {
        if let Some(mut ctx) = self.ctx.take() {
            let size = ctx.size();
            if let Err(e) = save(&mut *ctx, &self.args, size) {
                self.error.get_or_insert(e);
            }
        }
        self.window = None;
        if let Some(Err(e)) = self.log.as_ref().map(check_clean) {
            self.error.get_or_insert(e);
        }
        el.exit();
    }

    fn fail(&mut self, el: &ActiveEventLoop, e: impl std::fmt::Display) {
        self.error.get_or_insert(e.to_string());
        self.quit(el);
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, el: &ActiveEventLoop) {
        if self.ctx.is_none() && self.log.is_none() {
            if let Err(e) = self.open(el) {
                self.fail(el, e);
            }
        }
    }

    fn window_event(&mut self, el: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            WindowEvent::CloseRequested => self.quit(el),
            WindowEvent::Resized(size) => {
                if let Some(ctx) = self.ctx.as_mut() {
                    let r = ctx.resize(size.width, size.height).map(|()| {
                        let (w, h) = ctx.size();
                        reshape(&mut **ctx, w, h);
                    });
                    if let Err(e) = r {
                        self.fail(el, e);
                    }
                }
            }
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                let key = match event.logical_key {
                    Key::Named(NamedKey::Escape) => Press::Escape,
                    Key::Named(NamedKey::ArrowUp) => Press::Up,
                    Key::Named(NamedKey::ArrowDown) => Press::Down,
                    Key::Named(NamedKey::ArrowLeft) => Press::Left,
                    Key::Named(NamedKey::ArrowRight) => Press::Right,
                    Key::Named(NamedKey::PageUp) => Press::PageUp,
                    Key::Named(NamedKey::PageDown) => Press::PageDown,
                    Key::Character(c) => match c.chars().next() {
                        Some(c) => Press::Char(c),
                        None => return,
                    },
                    _ => return,
                };
                if let (Some(ctx), Some(scene)) = (self.ctx.as_mut(), self.scene.as_mut()) {
                    if !keyboard(&mut **ctx, scene, key) {
                        self.quit(el);
                    }
                }
            }
            WindowEvent::RedrawRequested => match self.frame() {
                Ok(true) => {}
                Ok(false) => self.quit(el),
                Err(e) => self.fail(el, e),
            },
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _el: &ActiveEventLoop) {
        // glutPostRedisplay from the idle callback: draw continuously.
        if let (Some(w), Some(_)) = (&self.window, &self.ctx) {
            w.request_redraw();
        }
    }
}

/// glutMainLoop: runs the window until Esc, its close button or `--frames`.
pub(crate) fn run_window(event_loop: &mut EventLoop<()>, args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    event_loop.set_control_flow(ControlFlow::Poll);
    let mut app = App { args: args.clone(), ctx: None, window: None, scene: None, log: None, frame: 0, error: None };
    // On demand (not run_app): the window test runs it more than once in one process.
    event_loop.run_app_on_demand(&mut app)?;
    match app.error {
        Some(e) => Err(e.into()),
        None => Ok(()),
    }
}

#[allow(dead_code)] // The window test includes this file as a module and has its own main.
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = parse_args()?;
    if args.headless {
        return run_headless(&args);
    }
    run_window(&mut EventLoop::new()?, &args)
}
