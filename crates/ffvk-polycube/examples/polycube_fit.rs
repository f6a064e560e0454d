//! Builds polycubes for the test sphere and torus at 3..=12 cells and prints the time and
//! statistics of each step (used for docs/POLYCUBE.md).

use ffvk_polycube::shapes::{sphere, torus, TriMesh};
use ffvk_polycube::{build, build::voxelize, split_out_of_band, BuildOptions};
use std::time::Instant;

fn run(name: &str, m: &TriMesh) {
    println!("{name}: {} vertices, {} triangles", m.positions.len(), m.triangles.len());
    println!("cells  voxelize_ms  build_ms  voxels  cubes  +/-    euler  refit  max_d  mean_d  tri_max_d  tris>band");
    for cells in 3..=12 {
        let t0 = Instant::now();
        let vox = voxelize(&m.positions, &m.triangles, cells).map(|v| v.0.len());
        let t_vox = t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        let fit = build(&m.positions, &m.triangles, &BuildOptions { cells });
        let t_build = t1.elapsed().as_secs_f64() * 1e3;
        match fit {
            Ok(f) => {
                let mut tcs = f.texcoords.clone();
                let t3 = Instant::now();
                let rr = ffvk_polycube::relax::relax(&f.polycube, &m.positions, &m.triangles, &mut tcs, 5, 0.5)
                    .expect("valid mesh");
                let t_relax = t3.elapsed().as_secs_f64() * 1e3;
                let t2 = Instant::now();
                // Split after relaxing.
                let mut relaxed = f.clone();
                relaxed.texcoords = tcs;
                let (_, sr) = split_out_of_band(&relaxed, &m.positions, &m.triangles, 6).expect("valid mesh");
                let t_split = t2.elapsed().as_secs_f64() * 1e3;
                let r = &f.report;
                println!(
                    "{cells:5}  {t_vox:11.2}  {t_build:8.2}  {:6}  {:5}  +{}/-{}  {:5}  {:5}  {:5.3}  {:6.3}  {:9.3}  {}/{}",
                    r.voxel_cubes,
                    r.cubes,
                    r.added,
                    r.removed,
                    r.euler,
                    r.refitted_vertices,
                    r.max_distance,
                    r.mean_distance,
                    r.max_interior_distance,
                    r.triangles_outside_band,
                    m.triangles.len()
                );
                println!(
                    "       relax: {} moves, out of band {} -> {}, flipped {} -> {} ({t_relax:.0} ms)",
                    rr.moves, rr.outside_before, rr.outside_after, rr.flipped_before, rr.flipped_after
                );
                println!(
                    "       split: {} rounds, +{} vertices, out of band {} -> {} ({t_split:.0} ms)",
                    sr.rounds, sr.added_vertices, sr.outside_before, sr.outside_after
                );
            }
            Err(e) => println!("{cells:5}  {t_vox:11.2}  {t_build:8.2}  {:6?}  error: {e}", vox.ok()),
        }
    }
}

fn main() {
    run("sphere r=1", &sphere(1.0, 64, 128));
    run("torus R=1 r=0.4", &torus(1.0, 0.4, 128, 64));
}
