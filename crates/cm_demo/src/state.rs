//! The demo's state and its keys (slide 124 plus `f`, `e`, `p` and the arrows).
//!
//! Everything the picture depends on lives in [`DemoState`] so a scripted run, a window and
//! the contact sheet can reproduce any frame from the state and a time.

use ffvk::gl;

/// The reflective object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// UV sphere.
    Sphere,
    /// Torus.
    Torus,
    /// Cube with flat faces.
    Cube,
    /// A lathed teapot body with lid and knob.
    Teapot,
    /// The --mesh OBJ.
    Mesh,
}

impl Shape {
    /// Label.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Torus => "torus",
            Shape::Cube => "cube",
            Shape::Teapot => "teapot",
            Shape::Mesh => "mesh",
        }
    }
}

/// Texture-coordinate generation of the cube map (`space`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapMode {
    /// GL_REFLECTION_MAP: mirror.
    Reflection,
    /// GL_NORMAL_MAP: the normal indexes the map (diffuse-like look-up).
    Normal,
}

/// The six minification filters, in the order `f` cycles them.
pub const MIN_FILTERS: [(u32, &str); 6] = [
    (gl::NEAREST, "nearest"),
    (gl::LINEAR, "linear"),
    (gl::NEAREST_MIPMAP_NEAREST, "nearest_mipmap_nearest"),
    (gl::LINEAR_MIPMAP_NEAREST, "linear_mipmap_nearest"),
    (gl::NEAREST_MIPMAP_LINEAR, "nearest_mipmap_linear"),
    (gl::LINEAR_MIPMAP_LINEAR, "linear_mipmap_linear"),
];

/// The initial minification filter: LINEAR_MIPMAP_LINEAR (the LOD bias keys need a chain).
pub const DEFAULT_FILTER: usize = 5;

/// Whether a minification filter reads mipmaps (then the texture needs a full chain).
pub fn is_mipmap_filter(f: u32) -> bool {
    !matches!(f, gl::NEAREST | gl::LINEAR)
}

/// Which environment map the reflector uses (`e`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvKind {
    /// Rendered every frame from the reflector's centre: six passes + copy (slide 125).
    Dynamic,
    /// A fixed cube map (--cubemap or built in code).
    Static,
    /// A sphere map (GL_SPHERE_MAP on a 2D texture made from the static cube on the CPU).
    Sphere,
    /// Two paraboloid maps rendered each frame from the dynamic cube map on the GPU
    /// (`ffvk_gl::envmap`), looked up in one pass on two texture units.
    DualParaboloid,
}

impl EnvKind {
    /// Label.
    pub fn name(self) -> &'static str {
        match self {
            EnvKind::Dynamic => "dynamic cube",
            EnvKind::Static => "static cube",
            EnvKind::Sphere => "sphere map",
            EnvKind::DualParaboloid => "dual paraboloid",
        }
    }

    /// Whether a frame renders the moving scene into the dynamic cube map (six passes), so
    /// its faces are defined afterwards.
    pub fn renders_cube(self) -> bool {
        matches!(self, EnvKind::Dynamic | EnvKind::DualParaboloid)
    }
}

/// What the atlas mode (`t`) paints into the shape's texture atlas (`b` switches).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtlasBake {
    /// A checkerboard in atlas UV space: uneven squares show the parametrisation's stretch.
    Checker,
    /// The object-space normal as RGB, rasterised per chart and dilated into the gutter:
    /// colour jumps along chart borders show the seams.
    Normals,
}

impl AtlasBake {
    /// Label.
    pub fn name(self) -> &'static str {
        match self {
            AtlasBake::Checker => "checker",
            AtlasBake::Normals => "normals",
        }
    }
}

/// A key press (from a window or a `--keys` script).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// `s`: next shape.
    Shape,
    /// `space`: reflection map / normal map.
    MapMode,
    /// `c`: GL_CLAMP / GL_REPEAT.
    Wrap,
    /// `m`: texture matrix × scale(−1,−1,−1).
    TexMatrix,
    /// `a`: LOD bias +0.5.
    BiasUp,
    /// `z`: LOD bias −0.5.
    BiasDown,
    /// `f`: next minification filter.
    Filter,
    /// `e`: next environment.
    Env,
    /// `t`: atlas texturing of the shape on / off.
    Atlas,
    /// `b`: atlas checker / baked normals.
    Bake,
    /// `y`: polycube texturing of the shape (ffvk's PolyCube-Maps) on / off.
    Polycube,
    /// `p`: screenshot (handled by the runner; no state change).
    Screenshot,
    /// Arrow keys: orbit the camera.
    Left,
    /// Orbit right.
    Right,
    /// Orbit up.
    Up,
    /// Orbit down.
    Down,
    /// `Esc`: quit (handled by the runner).
    Quit,
}

impl Key {
    /// Parses one token of `--keys`.
    pub fn parse(token: &str) -> Result<Key, String> {
        Ok(match token.to_ascii_lowercase().as_str() {
            "s" => Key::Shape,
            "space" | " " => Key::MapMode,
            "c" => Key::Wrap,
            "m" => Key::TexMatrix,
            "a" => Key::BiasUp,
            "z" => Key::BiasDown,
            "f" => Key::Filter,
            "e" => Key::Env,
            "t" => Key::Atlas,
            "b" => Key::Bake,
            "y" => Key::Polycube,
            "p" => Key::Screenshot,
            "left" => Key::Left,
            "right" => Key::Right,
            "up" => Key::Up,
            "down" => Key::Down,
            "esc" | "escape" | "q" => Key::Quit,
            other => {
                return Err(format!(
                    "unknown key {other:?} (known: s space c m a z f e t b y p left right up down esc)"
                ))
            }
        })
    }

    /// Parses a whitespace-separated `--keys` script.
    pub fn parse_script(script: &str) -> Result<Vec<Key>, String> {
        script.split_whitespace().map(Key::parse).collect()
    }
}

/// Orbit step of an arrow key, degrees.
pub const ORBIT_STEP: f32 = 15.0;

/// Everything a frame depends on besides the time.
#[derive(Clone, Debug, PartialEq)]
pub struct DemoState {
    /// Framebuffer width.
    pub width: u32,
    /// Framebuffer height.
    pub height: u32,
    /// Dynamic cube-map face edge.
    pub cube_size: u32,
    /// Reflective object.
    pub shape: Shape,
    /// Whether a --mesh was loaded (so `s` offers it).
    pub has_mesh: bool,
    /// Texgen mode.
    pub map_mode: MapMode,
    /// GL_REPEAT instead of GL_CLAMP.
    pub repeat: bool,
    /// Texture matrix multiplied by scale(−1,−1,−1).
    pub negate: bool,
    /// GL_TEXTURE_LOD_BIAS.
    pub lod_bias: f32,
    /// Index into [`MIN_FILTERS`].
    pub filter: usize,
    /// Environment map kind.
    pub env: EnvKind,
    /// Camera orbit: yaw around +Y, degrees.
    pub yaw: f32,
    /// Camera orbit: elevation, degrees.
    pub pitch: f32,
    /// The dynamic cube map's faces were defined (glCopyTexImage2D) by an earlier frame,
    /// so this frame may update them with glCopyTexSubImage2D.
    pub cube_defined: bool,
    /// Atlas mode: the shape is textured through its ffvk-atlas UVs instead of an
    /// environment map.
    pub atlas: bool,
    /// What the atlas holds.
    pub bake: AtlasBake,
    /// Polycube mode: the shape is textured through ffvk's polycube texture (drawn inside
    /// its cubes' wireframe); takes precedence over the atlas mode.
    pub polycube: bool,
    /// Lens zoom: the field of view is 45° / zoom (the environment-map sheet's close-ups;
    /// no key).
    pub zoom: f32,
    /// Reflector looks up a checkerboard cube map instead of the environment (the contact
    /// sheet's "atlas vs cube map" comparison; no key).
    pub checker_cube: bool,
    /// The representations sheet's one signal (`ffvk_polycube::stripes` on the mesh): the
    /// atlas shows it baked into its charts instead of [`DemoState::bake`] (no key).
    pub atlas_signal: bool,
    /// The representations sheet's cube map: the shape's texture coordinate is its
    /// position minus the centroid, the cube map holds the signal where each direction
    /// leaves the mesh (`ffvk_polycube::central`; no key).
    pub central_cube: bool,
}

impl DemoState {
    /// The initial state: the slides' demo with a static environment (the state their keys
    /// are listed for): sphere, reflection map, clamp, identity, bias 0, and the static cube
    /// map mip-mapped with MIN LINEAR_MIPMAP_LINEAR, so that every key of the slides (s,
    /// space, c, m, a, z) changes the picture. The dynamic cube map is one `e` away.
    pub fn new(width: u32, height: u32, cube_size: u32, has_mesh: bool) -> Self {
        Self {
            width,
            height,
            cube_size: cube_size.min(width).min(height).max(1),
            shape: Shape::Sphere,
            has_mesh,
            map_mode: MapMode::Reflection,
            repeat: false,
            negate: false,
            lod_bias: 0.0,
            filter: DEFAULT_FILTER,
            env: EnvKind::Static,
            yaw: 0.0,
            pitch: 20.0,
            cube_defined: false,
            atlas: false,
            bake: AtlasBake::Checker,
            polycube: false,
            checker_cube: false,
            atlas_signal: false,
            central_cube: false,
            zoom: 1.0,
        }
    }

    /// Applies a key; returns whether the picture may change.
    pub fn apply(&mut self, key: Key) -> bool {
        match key {
            Key::Shape => {
                self.shape = match self.shape {
                    Shape::Sphere => Shape::Torus,
                    Shape::Torus => Shape::Cube,
                    Shape::Cube => Shape::Teapot,
                    Shape::Teapot if self.has_mesh => Shape::Mesh,
                    Shape::Teapot | Shape::Mesh => Shape::Sphere,
                }
            }
            Key::MapMode => {
                self.map_mode = match self.map_mode {
                    MapMode::Reflection => MapMode::Normal,
                    MapMode::Normal => MapMode::Reflection,
                }
            }
            Key::Wrap => self.repeat = !self.repeat,
            Key::TexMatrix => self.negate = !self.negate,
            Key::BiasUp => self.lod_bias += 0.5,
            Key::BiasDown => self.lod_bias -= 0.5,
            Key::Filter => self.filter = (self.filter + 1) % MIN_FILTERS.len(),
            Key::Env => {
                self.env = match self.env {
                    EnvKind::Static => EnvKind::Dynamic,
                    EnvKind::Dynamic => EnvKind::Sphere,
                    EnvKind::Sphere => EnvKind::DualParaboloid,
                    EnvKind::DualParaboloid => EnvKind::Static,
                }
            }
            Key::Atlas => self.atlas = !self.atlas,
            Key::Polycube => self.polycube = !self.polycube,
            Key::Bake => {
                self.bake = match self.bake {
                    AtlasBake::Checker => AtlasBake::Normals,
                    AtlasBake::Normals => AtlasBake::Checker,
                }
            }
            Key::Left => self.yaw -= ORBIT_STEP,
            Key::Right => self.yaw += ORBIT_STEP,
            // Stay short of the poles, where gluLookAt's up vector degenerates.
            Key::Up => self.pitch = (self.pitch + ORBIT_STEP).min(80.0),
            Key::Down => self.pitch = (self.pitch - ORBIT_STEP).max(-80.0),
            Key::Screenshot | Key::Quit => return false,
        }
        true
    }

    /// The GL minification filter.
    pub fn min_filter(&self) -> u32 {
        MIN_FILTERS[self.filter % MIN_FILTERS.len()].0
    }

    /// The window title: the whole state, and the frame rate when known.
    pub fn title(&self, fps: Option<f32>) -> String {
        let mut s = format!(
            "cm_demo - shape: {} | map: {} | wrap: {} | texmat: {} | lod bias: {:+.1} | min: {} | env: {}",
            self.shape.name(),
            match self.map_mode {
                MapMode::Reflection => "reflection",
                MapMode::Normal => "normal",
            },
            if self.repeat { "repeat" } else { "clamp" },
            if self.negate { "scale(-1,-1,-1)" } else { "identity" },
            self.lod_bias,
            MIN_FILTERS[self.filter % MIN_FILTERS.len()].1,
            self.env.name(),
        );
        if self.polycube {
            s.push_str(" | polycube");
        } else if self.atlas {
            s.push_str(&format!(" | atlas: {}", self.bake.name()));
        }
        if let Some(fps) = fps {
            s.push_str(&format!(" | {fps:.1} fps"));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_parses_and_rejects() {
        let k = Key::parse_script("s space c m a a z").unwrap();
        assert_eq!(k.len(), 7);
        assert!(Key::parse_script("s x").is_err());
    }

    #[test]
    fn toggles_restore() {
        let s0 = DemoState::new(64, 64, 32, false);
        for k in [Key::Wrap, Key::MapMode, Key::TexMatrix, Key::Atlas, Key::Bake, Key::Polycube] {
            let mut s = s0.clone();
            s.apply(k);
            assert_ne!(s, s0);
            s.apply(k);
            assert_eq!(s, s0);
        }
        let mut s = s0.clone();
        for _ in 0..4 {
            s.apply(Key::Shape);
        }
        assert_eq!(s.shape, Shape::Sphere, "no mesh: four shapes");
        let mut s = s0.clone();
        for _ in 0..4 {
            s.apply(Key::Env);
        }
        assert_eq!(s.env, EnvKind::Static, "four environments");
        let mut s = s0.clone();
        s.apply(Key::BiasUp);
        s.apply(Key::BiasDown);
        assert_eq!(s, s0);
    }

    #[test]
    fn title_has_everything() {
        let t = DemoState::new(64, 64, 32, false).title(Some(60.0));
        for part in ["sphere", "reflection", "clamp", "identity", "+0.0", "linear_mipmap_linear", "static", "60.0 fps"]
        {
            assert!(t.contains(part), "{t}");
        }
        let mut s = DemoState::new(64, 64, 32, false);
        s.env = EnvKind::DualParaboloid;
        s.atlas = true;
        let t = s.title(None);
        assert!(t.contains("dual paraboloid") && t.contains("atlas: checker"), "{t}");
    }
}
