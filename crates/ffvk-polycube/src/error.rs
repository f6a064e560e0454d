//! Error types.

use crate::config::Unsupported;
use glam::IVec3;

/// Errors of polycube construction and validation.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PolycubeError {
    /// The polycube has no cubes.
    #[error("the polycube is empty")]
    Empty,
    /// Some lattice vertices have configurations the look-up cannot project onto.
    #[error("{} lattice vertices have unsupported configurations (first: {:?} at {})",
        .0.len(), .0[0].1, .0[0].0)]
    UnsupportedVertices(Vec<(IVec3, Unsupported)>),
    /// The cubes are not one 6-connected solid.
    #[error("the polycube has {0} 6-connected components, not 1")]
    Disconnected(usize),
    /// The input mesh is not closed (an edge is not shared by exactly two triangles with
    /// opposite orientation).
    #[error(
        "the mesh is not closed and consistently oriented: edge {0}-{1} is used by {2} triangle(s) in that direction"
    )]
    OpenMesh(u32, u32, usize),
    /// The triangles around a vertex form more than one fan (surfaces touching at a point).
    #[error("the mesh is non-manifold at vertex {0} (its triangles form {1} separate fans)")]
    NonManifoldVertex(u32, usize),
    /// A triangle refers to a vertex that does not exist, or is degenerate.
    #[error("triangle {0} is invalid (index out of range or repeated vertex)")]
    BadTriangle(usize),
    /// The mesh has a non-finite position or no triangles.
    #[error("the mesh is empty or has non-finite positions")]
    BadMesh,
    /// The requested resolution is outside 1..=64.
    #[error("cells along the longest side must be in 1..=64, got {0}")]
    BadResolution(u32),
    /// The mesh is not a single connected surface.
    #[error("the mesh has {0} connected components; one closed surface is required")]
    MeshComponents(usize),
    /// The voxelization does not keep the mesh's topology.
    #[error("the polycube surface has Euler characteristic {polycube} (genus {}), the mesh {mesh} (genus {}): try more cells",
        (2 - .polycube) / 2, (2 - .mesh) / 2)]
    GenusMismatch {
        /// Euler characteristic of the mesh.
        mesh: i64,
        /// Euler characteristic of the polycube surface.
        polycube: i64,
    },
    /// The repair step did not converge.
    #[error("repairing unsupported vertex configurations did not converge ({0} left)")]
    RepairFailed(usize),
    /// A tile size or gutter that cannot be laid out.
    #[error("invalid tile layout parameters: tile {tile}, gutter {gutter}")]
    BadLayout {
        /// Tile size S in texels.
        tile: u32,
        /// Gutter G in texels.
        gutter: u32,
    },
}
