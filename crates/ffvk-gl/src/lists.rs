//! Display lists: glGenLists, glNewList (COMPILE, COMPILE_AND_EXECUTE), glEndList,
//! glCallList, glDeleteLists, glIsList.
//!
//! What a list records: the geometry of every draw issued while compiling (assembled
//! vertices with their captured attributes), replayed under the state current at
//! glCallList time. Matrix and state calls inside a list execute immediately instead of
//! being recorded (documented gap: legacy meshes compiled into lists work; lists that
//! carry their own transforms do not yet).

use std::collections::HashMap;

use crate::cmd::{Prim, Vertex};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// A compiled list.
#[derive(Clone, Debug, Default)]
pub(crate) struct List {
    pub(crate) draws: Vec<(Prim, Vec<Vertex>)>,
}

/// Display-list state of a context.
#[derive(Clone, Debug, Default)]
pub(crate) struct Lists {
    pub(crate) lists: HashMap<u32, List>,
    /// (name, mode, list) while between glNewList and glEndList.
    pub(crate) compiling: Option<(u32, GLenum, List)>,
    next: u32,
}

pub(crate) fn gen_lists<B: Backend>(ctx: &mut GlContext<B>, range: i32) -> u32 {
    if ctx.in_begin() {
        return 0;
    }
    if range < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return 0;
    }
    if range == 0 {
        return 0;
    }
    let l = &mut ctx.lists;
    let first = l.next.max(1);
    l.next = first.saturating_add(range as u32);
    for n in first..l.next {
        l.lists.insert(n, List::default());
    }
    first
}

pub(crate) fn new_list<B: Backend>(ctx: &mut GlContext<B>, list: u32, mode: GLenum) {
    if ctx.in_begin() {
        return;
    }
    if list == 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if !matches!(mode, gl::COMPILE | gl::COMPILE_AND_EXECUTE) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if ctx.lists.compiling.is_some() {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    ctx.lists.compiling = Some((list, mode, List::default()));
}

pub(crate) fn end_list<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() {
        return;
    }
    match ctx.lists.compiling.take() {
        Some((name, _, list)) => {
            ctx.lists.lists.insert(name, list);
        }
        None => ctx.set_error(gl::INVALID_OPERATION),
    }
}

pub(crate) fn call_list<B: Backend>(ctx: &mut GlContext<B>, list: u32) {
    let Some(l) = ctx.lists.lists.get(&list).cloned() else { return };
    for (prim, verts) in &l.draws {
        ctx.emit_draw(*prim, verts);
    }
}

pub(crate) fn delete_lists<B: Backend>(ctx: &mut GlContext<B>, list: u32, range: i32) {
    if ctx.in_begin() {
        return;
    }
    if range < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    for n in list..list.saturating_add(range as u32) {
        ctx.lists.lists.remove(&n);
    }
}

pub(crate) fn is_list<B: Backend>(ctx: &mut GlContext<B>, list: u32) -> bool {
    if ctx.in_begin() {
        return false;
    }
    ctx.lists.lists.contains_key(&list)
}

/// Called by draw emission: records into the list being compiled; returns whether the
/// draw should also execute now.
pub(crate) fn capture(lists: &mut Lists, prim: Prim, verts: &[Vertex]) -> bool {
    match &mut lists.compiling {
        Some((_, mode, list)) => {
            list.draws.push((prim, verts.to_vec()));
            *mode == gl::COMPILE_AND_EXECUTE
        }
        None => true,
    }
}
