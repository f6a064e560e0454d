//! Repair of vertex configurations the look-up cannot handle.

use crate::error::PolycubeError;
use crate::polycube::Polycube;
use glam::IVec3;
use std::collections::HashSet;

/// Repairs unsupported vertex configurations by toggling (adding or removing) one of the
/// vertex's 8 cubes at a time, choosing the toggle that leaves the fewest unsupported
/// vertices around it (adding preferred on ties, each cube toggled at most once).
/// Returns (added, removed).
pub fn repair(pc: &mut Polycube) -> Result<(usize, usize), PolycubeError> {
    let (mut added, mut removed) = (0, 0);
    let mut toggled: HashSet<IVec3> = HashSet::new();
    let limit = 4 * pc.len() + 64;
    for _ in 0..limit {
        let bad = pc.unsupported_vertices();
        let Some(&(v, _)) = bad.first() else {
            return Ok((added, removed));
        };
        let corners = |c: IVec3| (0..8).map(move |o| c + IVec3::new(o & 1, o >> 1 & 1, o >> 2 & 1));
        let mut best: Option<(usize, IVec3)> = None;
        for o in 0..8 {
            let c = v - IVec3::new(o & 1, o >> 1 & 1, o >> 2 & 1);
            if toggled.contains(&c) {
                continue;
            }
            let was = pc.contains(c);
            if was {
                pc.remove(c);
            } else {
                pc.insert(c);
            }
            let local =
                corners(c).filter(|&w| matches!(pc.vertex_kind(w), crate::config::VertexKind::Unsupported(_))).count();
            let cost = 2 * local + usize::from(was) + usize::from(pc.is_empty()) * 1000;
            if was {
                pc.insert(c);
            } else {
                pc.remove(c);
            }
            if best.is_none_or_cost(cost) {
                best = Some((cost, c));
            }
        }
        let Some((_, c)) = best else {
            return Err(PolycubeError::RepairFailed(bad.len()));
        };
        toggled.insert(c);
        if pc.remove(c) {
            removed += 1;
        } else {
            pc.insert(c);
            added += 1;
        }
    }
    Err(PolycubeError::RepairFailed(pc.unsupported_vertices().len()))
}

trait BestCost {
    fn is_none_or_cost(&self, cost: usize) -> bool;
}

impl BestCost for Option<(usize, IVec3)> {
    fn is_none_or_cost(&self, cost: usize) -> bool {
        !matches!(self, Some((b, _)) if *b <= cost)
    }
}
