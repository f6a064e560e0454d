//! Display-list draws executed from geometry compiled once (issue 20): the first time a
//! list's glBegin/glEnd (or array draw) executes, its vertices — with the attributes the
//! list did not set filled in from the current state of that call — are assembled once
//! into a [`ListGeometry`] the list keeps; every later call with the same filled-in values
//! emits a `Cmd::DrawList` that references it, and the backend draws it from a buffer
//! uploaded once. Nothing is assembled or copied per call.
//!
//! GL semantics kept: attributes the list's vertices do not set come from the current
//! state at call time — the geometry is keyed by exactly those current values (bit
//! patterns), up to [`VARIANTS`] per draw; vertices stay in object space, so the
//! matrices, lighting, texgen and texture matrices of the call apply (they are the draw
//! state). The current values after the list, nesting, and calls inside glBegin/glEnd are
//! the op replay's (`lists.rs`), unchanged. What this path does not cover takes the
//! re-assembling path (`lists::replay_draw`): a call inside glBegin/glEnd (its vertices
//! join the caller's primitive), selection and feedback (CPU), polygon mode LINE/POINT
//! (CPU outlines), and a draw whose filled-in values change on most calls (colour per
//! call: after [`DYNAMIC_MISSES`] misses it stays on the re-assembling path).
//! `FFVK_LIST_BUFFERS=0` turns the path off (measurements).

use std::cell::RefCell;
use std::sync::Arc;

use crate::cmd::{ListGeometry, Prim, Vertex};
use crate::context::{Backend, GlContext};
use crate::enums::{PolygonMode, PrimitiveMode};
use crate::lists::{set_tex, AttrMask, SET_ALL, SET_COLOR, SET_EDGE_FLAG, SET_FOG_COORD, SET_NORMAL, SET_SECONDARY};
use crate::state::{Current, UNITS};

/// Geometries kept per draw (one per distinct set of filled-in current values).
pub(crate) const VARIANTS: usize = 8;
/// Misses after which a draw whose filled-in values keep changing stays on the
/// re-assembling path (when they also outnumber the hits).
pub(crate) const DYNAMIC_MISSES: u32 = 16;

/// Words of a [`FillKey`]: colour, normal, texcoords per unit, secondary, fog, edge flag,
/// line stipple.
const FILL_WORDS: usize = 4 + 3 + 4 * UNITS + 3 + 1 + 1 + 1;

/// The current values a draw's geometry was filled with (bit patterns; zero where the list
/// sets the attribute itself), and whether line stipple was on (it changes the assembly).
type FillKey = [u32; FILL_WORDS];

/// One compiled variant.
#[derive(Clone, Debug)]
struct Variant {
    key: FillKey,
    prim: Prim,
    geometry: Arc<ListGeometry>,
}

/// The compiled state of one draw op of a list.
#[derive(Clone, Debug, Default)]
struct DrawCache {
    /// Attributes some vertex of the draw takes from the current state.
    need: AttrMask,
    variants: Vec<Variant>,
    /// Next variant to replace when all [`VARIANTS`] are taken.
    next: usize,
    hits: u32,
    misses: u32,
    /// The filled-in values change too often: always re-assemble.
    dynamic: bool,
}

/// Compiled draws of one list, by op index (built lazily at the first call).
#[derive(Clone, Debug, Default)]
pub(crate) struct Compiled {
    draws: RefCell<Vec<Option<DrawCache>>>,
}

/// Whether the path is on (`FFVK_LIST_BUFFERS=0` turns it off).
fn enabled() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| std::env::var("FFVK_LIST_BUFFERS").map_or(true, |v| v != "0"))
}

fn fill_key(cur: &Current, need: AttrMask, stipple: bool) -> FillKey {
    let mut k = [0u32; FILL_WORDS];
    let mut put = |at: usize, vals: &[f32]| {
        for (i, v) in vals.iter().enumerate() {
            k[at + i] = v.to_bits();
        }
    };
    if need & SET_COLOR != 0 {
        put(0, &cur.color);
    }
    if need & SET_NORMAL != 0 {
        put(4, &cur.normal);
    }
    for u in 0..UNITS {
        if need & set_tex(u) != 0 {
            put(7 + 4 * u, &cur.tex[u]);
        }
    }
    let after_tex = 7 + 4 * UNITS;
    if need & SET_SECONDARY != 0 {
        put(after_tex, &cur.secondary[..3]);
    }
    if need & SET_FOG_COORD != 0 {
        put(after_tex + 3, &[cur.fog_coord]);
    }
    if need & SET_EDGE_FLAG != 0 {
        k[after_tex + 4] = cur.edge_flag as u32;
    }
    k[after_tex + 5] = stipple as u32;
    k
}

/// Draws op `index` of `list` (a recorded draw of `verts`, `set` per vertex) from its
/// compiled geometry; false when this call is one the path does not cover (the caller
/// re-assembles).
pub(crate) fn draw<B: Backend>(
    ctx: &mut GlContext<B>,
    compiled: &Compiled,
    index: usize,
    mode: PrimitiveMode,
    verts: &[Vertex],
    set: &[AttrMask],
) -> bool {
    if !enabled()
        || ctx.immediate.mode.is_some()
        || ctx.select.diverts()
        || ctx.raster.fixed.polygon_mode != [PolygonMode::Fill; 2]
        // Geometry is assembled for the last-vertex convention.
        || ctx.raster.fixed.provoking_first
    {
        return false;
    }
    let stipple = ctx.raster.lines.stipple;
    let Some((prim, geometry)) = geometry_for(ctx, compiled, index, mode, verts, set, stipple) else { return false };
    ctx.emit_geometry(prim, &geometry);
    true
}

/// The geometry of op `index` for the current values (compiled now on a miss); None when
/// the draw is dynamic.
fn geometry_for<B: Backend>(
    ctx: &GlContext<B>,
    compiled: &Compiled,
    index: usize,
    mode: PrimitiveMode,
    verts: &[Vertex],
    set: &[AttrMask],
    stipple: bool,
) -> Option<(Prim, Arc<ListGeometry>)> {
    let mut draws = compiled.draws.borrow_mut();
    if draws.len() <= index {
        draws.resize(index + 1, None);
    }
    let cache = draws[index].get_or_insert_with(|| DrawCache {
        need: set.iter().fold(0, |m, &s| m | (!s & SET_ALL)),
        ..DrawCache::default()
    });
    if cache.dynamic {
        return None;
    }
    let key = fill_key(&ctx.current, cache.need, stipple);
    if let Some(v) = cache.variants.iter().find(|v| v.key == key) {
        cache.hits += 1;
        return Some((v.prim, v.geometry.clone()));
    }
    cache.misses += 1;
    if cache.misses > DYNAMIC_MISSES && cache.misses > cache.hits {
        cache.dynamic = true;
        cache.variants.clear();
        return None;
    }
    let cur = ctx.current;
    let filled: Vec<Vertex> = verts.iter().zip(set).map(|(v, &m)| crate::lists::fill(v, m, &cur)).collect();
    let mut out = Vec::new();
    let prim = crate::assemble::assemble_stippled(mode, &filled, true, stipple, &mut out);
    let variant = Variant { key, prim, geometry: Arc::new(ListGeometry::new(out)) };
    let found = (variant.prim, variant.geometry.clone());
    if cache.variants.len() < VARIANTS {
        cache.variants.push(variant);
    } else {
        let at = cache.next % VARIANTS;
        cache.variants[at] = variant;
        cache.next = at + 1;
    }
    Some(found)
}
