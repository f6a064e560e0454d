//! Off-screen runs: scripted frames, screenshots and the contact sheet, on ffvk or (with
//! `--reference`) on real GL.

use std::path::Path;
use std::time::Instant;

use ffvk::{ContextExt, Gl, MessageLog};

use crate::cli::Args;
use crate::envmap::CubeImages;
use crate::error::DemoError;
use crate::scene::{self, Scene};
use crate::shapes;
use crate::state::{DemoState, Key};
use crate::{contact, TIME_STEP};

/// Edge of the built-in static cube map's faces.
pub const PROCEDURAL_CUBE_SIZE: u32 = 256;

/// What a headless run did.
#[derive(Debug, Clone)]
pub struct Report {
    /// Frames rendered (contact sheet excluded).
    pub frames: u32,
    /// Frames per second over the scripted frames (GPU work included).
    pub fps: f32,
    /// The state after the last key.
    pub state: DemoState,
    /// Validation problems (empty when clean or without validation).
    pub problems: Vec<String>,
    /// glGetError at the end of the run.
    pub gl_error: u32,
    /// The last frame, upright.
    pub image: image::RgbaImage,
    /// What drew it: real GL's GL_RENDERER with `--reference`, else "ffvk (validation B)".
    pub renderer: String,
}

/// The GL implementation a run draws with.
pub enum Backend {
    /// ffvk (Vulkan).
    Ffvk(Box<ffvk::Context>),
    /// Real GL through ffvk-ref.
    #[cfg(feature = "reference")]
    Reference(Box<ffvk_ref::RefGl>),
}

impl Backend {
    /// The `Gl` interface.
    pub fn gl(&mut self) -> &mut dyn Gl {
        match self {
            Backend::Ffvk(c) => c.as_mut(),
            #[cfg(feature = "reference")]
            Backend::Reference(r) => r.as_mut(),
        }
    }

    /// The validation log (ffvk only).
    pub fn messages(&self) -> Option<MessageLog> {
        match self {
            Backend::Ffvk(c) => Some(c.messages()),
            #[cfg(feature = "reference")]
            Backend::Reference(_) => None,
        }
    }
}

/// Whether to validate: a flag wins, else on in debug builds (or as FFVK_VALIDATION says).
pub fn want_validation(args: &Args) -> bool {
    args.validation_override().unwrap_or_else(|| ffvk::Options::new(1, 1).validation)
}

/// The ffvk backend of a run and its renderer name.
fn ffvk_backend(args: &Args, w: u32, h: u32) -> Result<(Backend, String), DemoError> {
    let c = create_ffvk(args, w, h)?;
    let renderer = format!("ffvk (validation {})", c.backend().device().instance().validation());
    Ok((Backend::Ffvk(Box::new(c)), renderer))
}

/// Creates an ffvk context; a missing validation layer is only fatal when asked for by flag.
pub fn create_ffvk(args: &Args, width: u32, height: u32) -> Result<ffvk::Context, DemoError> {
    let mut opts = ffvk::Options::new(width, height);
    opts.validation = want_validation(args);
    // Our own fallback below (with cm_demo's warning); a flag makes the layer mandatory.
    opts.require_validation = opts.validation;
    match ffvk::create(&opts) {
        Err(ffvk::Error::Vulkan(ffvk_vk::VkError::NoValidationLayer)) if args.validation_override().is_none() => {
            eprintln!("cm_demo: warning: VK_LAYER_KHRONOS_validation not found, running without validation");
            opts.validation = false;
            ffvk::create(&opts).map_err(|e| DemoError::new(format!("cannot create the ffvk context: {e}")))
        }
        r => r.map_err(|e| DemoError::new(format!("cannot create the ffvk context: {e}"))),
    }
}

/// Loads what the command line names: static environment and optional mesh.
pub fn load_assets(args: &Args) -> Result<(CubeImages, Option<shapes::Mesh>), DemoError> {
    let env = match &args.cubemap {
        Some(dir) => CubeImages::load(dir)?,
        None => CubeImages::procedural(PROCEDURAL_CUBE_SIZE),
    };
    let mesh = args.mesh.as_deref().map(shapes::load_obj).transpose()?;
    Ok((env, mesh))
}

/// Checks that the folder `path` would be written into exists: a mistyped folder is an
/// error (it is not created), found before any frame is rendered.
pub fn check_output_path(flag: &str, path: &Path) -> Result<(), DemoError> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) if !dir.is_dir() => Err(DemoError::new(format!(
            "{flag} {}: the folder {} does not exist (cm_demo does not create it)",
            path.display(),
            dir.display()
        ))),
        _ => Ok(()),
    }
}

/// Saves an image; the parent folder must exist ([`check_output_path`]).
/// Written small (the docs commit these): best compression, and RGB when every pixel is
/// opaque.
pub fn save_png(img: &image::RgbaImage, path: &Path) -> Result<(), DemoError> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    check_output_path("cannot write", path)?;
    let err = |e: &dyn std::fmt::Display| DemoError::new(format!("cannot write {}: {e}", path.display()));
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let enc = PngEncoder::new_with_quality(std::io::BufWriter::new(file), CompressionType::Best, FilterType::Adaptive);
    let r = if img.pixels().all(|p| p[3] == 255) {
        image::DynamicImage::ImageRgba8(img.clone()).to_rgb8().write_with_encoder(enc)
    } else {
        img.write_with_encoder(enc)
    };
    r.map_err(|e| err(&e))
}

/// Path of the n-th `p` screenshot.
pub fn key_screenshot_path(n: u32) -> std::path::PathBuf {
    std::path::PathBuf::from(format!("cm_demo-{n:03}.png"))
}

/// Runs the scripted frames off-screen and writes what was asked for.
pub fn run(args: &Args) -> Result<Report, DemoError> {
    let keys = Key::parse_script(&args.keys)?;
    let outputs = [
        ("--screenshot", &args.screenshot),
        ("--contact-sheet", &args.contact_sheet),
        ("--envmap-sheet", &args.envmap_sheet),
        ("--polycube-sheet", &args.polycube_sheet),
    ];
    for (flag, path) in outputs {
        if let Some(p) = path {
            check_output_path(flag, p)?;
        }
    }
    let (env, mesh) = load_assets(args)?;
    let (w, h) = args.size;
    #[cfg(not(feature = "reference"))]
    if args.reference {
        return Err(DemoError::new("--reference: cm_demo was built without the `reference` feature"));
    }
    #[cfg(feature = "reference")]
    let (mut backend, renderer) = if args.reference {
        // The reference is Mesa llvmpipe: another driver (a GPU's, softpipe) is an error,
        // not a silently different reference.
        let r = ffvk_ref::RefGl::new_with_driver(w, h, ffvk_ref::Driver::Llvmpipe)
            .map_err(|e| DemoError::new(format!("--reference: {e}")))?;
        let renderer = r.renderer();
        (Backend::Reference(Box::new(r)), renderer)
    } else {
        ffvk_backend(args, w, h)?
    };
    #[cfg(not(feature = "reference"))]
    let (mut backend, renderer) = ffvk_backend(args, w, h)?;
    let log = backend.messages();
    let mut state = DemoState::new(w, h, args.cube_size(), mesh.is_some());
    state.atlas = args.atlas;
    state.polycube = args.polycube;
    let scene = Scene::new(backend.gl(), &state, &env, mesh);

    // Every key gets its own frame, and the last frame shows the state after all of them.
    let frames = args.frames.unwrap_or(1).max(keys.len() as u32 + 1);
    let mut shots = 0;
    let start = Instant::now();
    for i in 0..frames {
        let key = keys.get(i as usize).copied();
        if let Some(k) = key {
            state.apply(k);
        }
        let g = backend.gl();
        scene::draw_frame(g, &scene, &state, i as f32 * TIME_STEP);
        g.flush();
        if state.env.renders_cube() {
            state.cube_defined = true;
        }
        if key == Some(Key::Screenshot) {
            shots += 1;
            save_png(&ffvk::snapshot(g, w, h)?, &key_screenshot_path(shots))?;
        }
    }
    backend.gl().finish();
    let fps = frames as f32 / start.elapsed().as_secs_f32().max(1e-6);

    let image = ffvk::snapshot(backend.gl(), w, h)?;
    if let Some(path) = &args.screenshot {
        save_png(&image, path)?;
    }
    if let Some(path) = &args.contact_sheet {
        let sheet = contact::render(backend.gl(), &scene, &state)?;
        save_png(&sheet, path)?;
    }
    if let Some(path) = &args.envmap_sheet {
        let sheet = contact::render_envmaps(backend.gl(), &scene, &state)?;
        save_png(&sheet, path)?;
    }
    if let Some(path) = &args.polycube_sheet {
        let sheet = contact::render_representations(backend.gl(), &scene, &state)?;
        save_png(&sheet, path)?;
    }
    let gl_error = backend.gl().get_error();
    drop(scene);
    // Dropping the context reports leaks at device destruction: read the log after.
    drop(backend);
    let problems: Vec<String> = log
        .map(|l| l.problems().into_iter().map(|m| format!("{}: {}", m.id_name, m.text)).collect())
        .unwrap_or_default();
    Ok(Report { frames, fps, state, problems, gl_error, image, renderer })
}
