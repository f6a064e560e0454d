//! PolyCube-Maps (Tarini, Hormann, Cignoni, Montani, SIGGRAPH 2004) on the CPU.
//!
//! A polycube is a union of unit cubes on an integer grid. Texture space is divided into
//! unit cells, `cell = floor(tc)`; the polycube's lattice vertex `v` sits at the centre of
//! cell `v`, so polycube point `p` has texture coordinate `tc = p + 0.5`. Inside a cell the
//! polycube surface is the set of quarter facelets around that vertex; which of the 8
//! octants are inside decides one of seven canonical configurations ([`Class`]; every
//! manifold one) up to one of the 24 proper rotations ([`Rotation`]). The look-up
//! ([`Polycube::project`]) projects a texture coordinate centrally onto those facelets and
//! unrolls them into a patch of S×S tiles.
//!
//! Pipeline: [`build()`] (closed mesh → voxelization → repair → genus check → per-vertex 3D
//! coordinates), [`split_out_of_band`] (triangles whose interpolated coordinate leaves the
//! continuity band), [`TileLayout`] (atlas of tiles with gutters, [`IndexVolume`] for the
//! shader, baking, mip chain). `glsl/polycube.glsl` is the same look-up for the GPU.
//! See `docs/POLYCUBE.md`.

pub mod build;
pub mod central;
pub mod config;
pub mod error;
pub mod glsl;
pub mod layout;
pub mod polycube;
pub mod project;
pub mod relax;
pub mod repair;
pub mod resample;
pub mod rotation;
pub mod shapes;
pub mod split;
pub mod stretch;
pub mod voxel;

pub use build::{build, BuildOptions, BuildReport, PolycubeFit};
pub use config::{classify, Class, Config, Quarter, Unsupported, VertexKind};
pub use error::PolycubeError;
pub use layout::{IndexVolume, LayoutOptions, PatchSlot, TileLayout};
pub use polycube::Polycube;
pub use project::{Hit, PatchPoint};
pub use resample::{bake_levels_from_mesh, stripes, SurfaceValues};
pub use rotation::Rotation;
pub use split::{split_out_of_band, FittedMesh, SplitReport};
