//! A non-star-shaped mesh (a banana bent by 195°, which a single cube map folds on) with
//! one signal on the mesh (`ffvk_polycube::stripes`) through three representations, rendered
//! through ffvk into a PNG of four panels: its ffvk-atlas atlas (`ffvk_atlas::bake`, the
//! signal at each texel's mesh point), a single cube map (texture coordinate = position −
//! centroid, `central::bake_cube`: the signal where each direction leaves the mesh — the
//! folds show), the polycube texture (`SurfaceValues`: the signal at the mesh points, every
//! mip level's gutters baked), and the polycube itself as a wireframe of cubes around the
//! shaded mesh. All trilinear, modulated by the lighting. (In ffvk-atlas because the atlas
//! panel needs it; ffvk-atlas depends on ffvk-polycube.)
//!
//! `cargo run --release -p ffvk-atlas --example polycube_demo -- out.png [--time] [--mesh M]`
//!
//! With `--time`: ms/frame of the textured banana filling a 400×400 view, the polycube
//! texture against the same mesh and atlas as a plain 2D texture (coordinates s, t) and
//! as a cube map (direction s, t, r), and the polycube with the 2004 program's implicit
//! LOD, 5 alternating rounds of 20 frames, medians of wall and of CPU time (user + sys of
//! the process, lavapipe's threads included), and the same draws in a 1×1 viewport (the cost
//! outside the fragment shader). To compare shader versions, run one binary with
//! `FFVK_GLSL_DIR=DIR FFVK_CACHE=0` per source folder (docs/POLYCUBE.md, Cost).

mod scene;

use ffvk::{gl, Gl};
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::shapes::TriMesh;
use glam::Vec3;
use scene::{Demo, H, W};
use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(out) = std::env::args_os().nth(1) else {
        eprintln!("usage: polycube_demo OUT.png [--time] [--mesh MESH]");
        return ExitCode::from(2);
    };
    // `--mesh PATH`: a closed mesh of about 2 units (OBJ, PLY, OFF, STL) instead of the banana.
    let args: Vec<String> = std::env::args().collect();
    let mesh_path = args.iter().position(|a| a == "--mesh").and_then(|i| args.get(i + 1));
    let (name, m) = match mesh_path {
        None => ("banana".to_string(), scene::banana()),
        Some(path) => match ffvk_atlas::io::read_mesh(std::path::Path::new(path)) {
            Ok(raw) => {
                let positions = raw.positions.iter().map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32));
                (path.clone(), TriMesh { positions: positions.collect(), triangles: raw.triangles })
            }
            Err(e) => {
                eprintln!("{path}: {e}");
                return ExitCode::FAILURE;
            }
        },
    };
    let demo = match Demo::build(&m) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let mut ctx = match ffvk::create(&ffvk::Options::new(W, H)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("ffvk: {e}");
            return ExitCode::FAILURE;
        }
    };
    let g: &mut dyn Gl = &mut ctx;
    let tex = demo.draw(g);
    if g.get_error() != gl::NO_ERROR {
        eprintln!("a GL error while drawing");
        return ExitCode::FAILURE;
    }
    let img = ffvk::snapshot(g, W, H).expect("snapshot");
    if let Err(e) = img.save(&out) {
        eprintln!("cannot write {}: {e}", std::path::Path::new(&out).display());
        return ExitCode::FAILURE;
    }
    if std::env::args().any(|a| a == "--time") {
        g.bind_texture(gl::TEXTURE_2D, tex[0]);
        time_targets(g, tex[0], &demo.vp, &demo.vt, &demo.levels, &demo.layout.index);
    }
    println!(
        "{name}: {} triangles, {} cubes, polycube atlas {}x{} with {} levels, atlas {} charts {}², cube map {}² \
         (texel use {:.3}); wrote {}",
        demo.triangles,
        demo.cubes,
        demo.layout.size.x,
        demo.layout.size.y,
        demo.levels.len(),
        demo.charts,
        scene::ATLAS,
        scene::CUBE,
        demo.cube_texel_use,
        std::path::Path::new(&out).display()
    );
    ExitCode::SUCCESS
}

/// ms/frame of the banana drawn with unit 0 as polycube, 2D and cube map (see the header).
fn time_targets(
    g: &mut dyn Gl,
    polycube_tex: u32,
    vp: &[f32],
    vt: &[f32],
    levels: &[(glam::UVec2, Vec<[f32; 4]>)],
    ix: &ffvk_polycube::IndexVolume,
) {
    // Cells per class (index channel 3 = class + 1): the look-up compiles only these.
    let mut classes = [0usize; 8];
    for t in &ix.texels {
        classes[usize::from(t[3]).min(7)] += 1;
    }
    println!("cells per class (none, flat, crease, corner, saddle, tripod, twist right, twist left): {classes:?}");
    let names = g.gen_textures(3);
    g.bind_texture(gl::TEXTURE_2D, names[0]);
    scene::upload_levels(g, levels);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    // The same polycube sampled as the 2004 program does (implicit derivatives).
    g.bind_texture(gl::TEXTURE_2D, names[2]);
    scene::upload_levels(g, levels);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.polycube_image(Some(&PolycubeIndex {
        origin: ix.origin.to_array(),
        dims: ix.dims.to_array(),
        texels: &ix.texels,
        tile: 16,
        gutter: 2,
        implicit_lod: true,
    }));
    g.bind_texture(gl::TEXTURE_CUBE_MAP, names[1]);
    let face: Vec<u8> = (0..64 * 64).flat_map(|i| [(i % 256) as u8, 128, 64, 255]).collect();
    for f in 0..6 {
        g.tex_image_2d(
            gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
            0,
            gl::RGBA as i32,
            64,
            64,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&face),
        );
    }
    g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.viewport(0, 0, H as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, 1.0, 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, -0.1, 1.5, 0.0, 0.4, 0.0, 0.0, 1.0, 0.0);
    g.disable(gl::LIGHTING);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(3, 0, vp);
    g.tex_coord_pointer(3, 0, vt);
    let n = vp.len() as i32 / 3;
    // Each target with the full view and with a 1×1 viewport (the same draws with almost no
    // fragments: the per-frame cost outside the fragment shader), alternating.
    let mut rows = Vec::new();
    for edge in [H as i32, 1] {
        g.viewport(0, 0, edge, edge);
        let (wall, cpu) = time_rounds(g, polycube_tex, names[0], names[2], n);
        rows.push((edge, wall, cpu));
    }
    for (what, i) in [("wall", 0), ("CPU", 1)] {
        let [full, tiny] = [&rows[0], &rows[1]].map(|r| if i == 0 { r.1 } else { r.2 });
        let [a, b, c, d] = full;
        println!(
            "{what} ms/frame ({H}x{H}, {} triangles, {ROUNDS} rounds of {FRAMES}, medians): polycube {a:.2}, 2D {b:.2}, \
             cube map {c:.2}, polycube with the 2004 implicit LOD {d:.2}; polycube / 2D = {:.2}",
            n / 3,
            a / b
        );
        let f = |k: usize| full[k] - tiny[k];
        println!(
            "  1x1 viewport: {:.2} / {:.2} / {:.2} / {:.2}; fragment part (full - 1x1): polycube {:.2}, 2D {:.2}, \
             cube map {:.2}, 2004 {:.2}; polycube / 2D = {:.2}",
            tiny[0],
            tiny[1],
            tiny[2],
            tiny[3],
            f(0),
            f(1),
            f(2),
            f(3),
            f(0) / f(1)
        );
    }
}

/// Medians of wall and CPU ms/frame of the four targets (polycube, 2D, cube map, 2004
/// polycube), alternating within each round.
fn time_rounds(g: &mut dyn Gl, polycube_tex: u32, plain_tex: u32, implicit_tex: u32, n: i32) -> ([f64; 4], [f64; 4]) {
    let mut times: [Vec<f64>; 4] = Default::default();
    let mut cpu: [Vec<f64>; 4] = Default::default();
    for _round in 0..ROUNDS {
        for (k, (t, c)) in times.iter_mut().zip(cpu.iter_mut()).enumerate() {
            g.disable(gl::TEXTURE_2D);
            g.disable(gl::TEXTURE_CUBE_MAP);
            match k {
                0 => g.bind_texture(gl::TEXTURE_2D, polycube_tex),
                1 => g.bind_texture(gl::TEXTURE_2D, plain_tex),
                2 => g.enable(gl::TEXTURE_CUBE_MAP),
                _ => g.bind_texture(gl::TEXTURE_2D, implicit_tex),
            }
            if k != 2 {
                g.enable(gl::TEXTURE_2D);
            }
            // One frame outside the timing: pipeline creation for this key.
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.draw_arrays(gl::TRIANGLES, 0, n);
            g.finish();
            let (t0, c0) = (std::time::Instant::now(), cpu_ms());
            for _ in 0..FRAMES {
                g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                g.draw_arrays(gl::TRIANGLES, 0, n);
                g.finish();
            }
            t.push(t0.elapsed().as_secs_f64() * 1e3 / f64::from(FRAMES));
            c.push((cpu_ms() - c0) / f64::from(FRAMES));
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    (times.map(median), cpu.map(median))
}

/// Timed rounds (the four targets alternate within each) and frames per round.
const ROUNDS: usize = 5;
const FRAMES: u32 = 20;

/// CPU time (user + sys) of the whole process so far, in ms (Linux: /proc/self/stat,
/// clock ticks of 10 ms; 0 elsewhere).
fn cpu_ms() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else { return 0.0 };
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let Some(rest) = stat.rfind(')').map(|i| &stat[i + 2..]) else { return 0.0 };
    let f: Vec<f64> = rest.split(' ').skip(11).take(2).filter_map(|v| v.parse().ok()).collect();
    f.iter().sum::<f64>() * 10.0
}
