//! Occlusion queries (GL 1.5 §4.1.7, ARB_occlusion_query): glGenQueries, glDeleteQueries,
//! glIsQuery, glBeginQuery/glEndQuery on SAMPLES_PASSED, glGetQueryiv and
//! glGetQueryObject{i,ui}v, with Mesa's checks in Mesa's order (`main/queryobj.c`).
//!
//! The renderer counts the samples with Vulkan occlusion queries ([`QueryCmd`]); a result is
//! asked of the backend once and kept until the query object is begun again.

use std::collections::HashMap;

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// GL_SAMPLES_PASSED.
pub const SAMPLES_PASSED: GLenum = 0x8914;
/// GL_QUERY_COUNTER_BITS.
pub const QUERY_COUNTER_BITS: GLenum = 0x8864;
/// GL_CURRENT_QUERY.
pub const CURRENT_QUERY: GLenum = 0x8865;
/// GL_QUERY_RESULT.
pub const QUERY_RESULT: GLenum = 0x8866;
/// GL_QUERY_RESULT_AVAILABLE.
pub const QUERY_RESULT_AVAILABLE: GLenum = 0x8867;

/// Bits of the sample counter (Vulkan's 64-bit results; llvmpipe reports 64 too).
pub const COUNTER_BITS: i32 = 64;

/// What the renderer does with its occlusion queries, by GL query name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QueryCmd {
    /// glBeginQuery: forget the name's old result, count samples of what follows.
    Begin(u32),
    /// glEndQuery.
    End(u32),
    /// glDeleteQueries: free the name's resources.
    Delete(u32),
    /// Stop counting for a while (ffvk's own draws: the quads of masked clears).
    Pause,
    /// Count for this active query again, adding to what it has.
    Resume(u32),
}

/// A query object (exists from glGenQueries, "ever bound" from its first glBeginQuery).
#[derive(Clone, Copy, Debug, Default)]
struct Query {
    ever_bound: bool,
    /// The result once read from the backend.
    result: Option<u64>,
}

/// The context's query objects.
#[derive(Debug)]
pub(crate) struct Queries {
    objects: HashMap<u32, Query>,
    next_name: u32,
    /// The SAMPLES_PASSED query between glBeginQuery and glEndQuery.
    active: Option<u32>,
}

impl Default for Queries {
    fn default() -> Self {
        Self { objects: HashMap::new(), next_name: 1, active: None }
    }
}

/// Pauses the active query around a draw GL does not count; returns it for [`resume`].
pub(crate) fn pause<B: Backend>(ctx: &mut GlContext<B>) -> Option<u32> {
    let id = ctx.queries.active?;
    ctx.list.cmds.push(Cmd::Query(QueryCmd::Pause));
    Some(id)
}

/// Resumes the query [`pause`] returned.
pub(crate) fn resume<B: Backend>(ctx: &mut GlContext<B>, paused: Option<u32>) {
    if let Some(id) = paused {
        ctx.list.cmds.push(Cmd::Query(QueryCmd::Resume(id)));
    }
}

/// glGenQueries.
pub(crate) fn gen_queries<B: Backend>(ctx: &mut GlContext<B>, n: i32) -> Vec<u32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    if n < 0 {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("n = {n} < 0"));
        return Vec::new();
    }
    let q = &mut ctx.queries;
    if !crate::alloc::room_for(q.objects.len(), n as usize) || q.objects.try_reserve(n as usize).is_err() {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    }
    let mut names = Vec::with_capacity(n as usize);
    while names.len() < n as usize {
        let name = q.next_name;
        q.next_name = q.next_name.wrapping_add(1).max(1);
        if q.objects.contains_key(&name) {
            continue;
        }
        q.objects.insert(name, Query::default());
        names.push(name);
    }
    names
}

/// glDeleteQueries (an active query is ended first, as Mesa does).
pub(crate) fn delete_queries<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    if ctx.in_begin() {
        return;
    }
    for &name in names {
        if name == 0 || ctx.queries.objects.remove(&name).is_none() {
            continue;
        }
        if ctx.queries.active == Some(name) {
            ctx.queries.active = None;
            ctx.list.cmds.push(Cmd::Query(QueryCmd::End(name)));
        }
        ctx.list.cmds.push(Cmd::Query(QueryCmd::Delete(name)));
    }
}

/// glIsQuery: true once the name has been begun (Mesa's EverBound).
pub(crate) fn is_query<B: Backend>(ctx: &mut GlContext<B>, name: u32) -> bool {
    if ctx.in_begin() {
        return false;
    }
    ctx.queries.objects.get(&name).is_some_and(|q| q.ever_bound)
}

#[track_caller]
fn check_target<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) -> bool {
    if target == SAMPLES_PASSED {
        return true;
    }
    ctx.set_error_why(
        gl::INVALID_ENUM,
        format_args!("target {} is not a query target ffvk has (SAMPLES_PASSED)", crate::debug::enum_label(target)),
    );
    false
}

/// glBeginQuery.
pub(crate) fn begin_query<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, id: u32) {
    if ctx.record(|| crate::lists::ListOp::BeginQuery(target, id)) {
        return;
    }
    if ctx.in_begin() || !check_target(ctx, target) {
        return;
    }
    if id == 0 {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("id 0 is not a query name"));
    }
    if let Some(a) = ctx.queries.active {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("query {a} is already active"));
    }
    // A compatibility context creates the object for an unused name (Mesa).
    let q = ctx.queries.objects.entry(id).or_default();
    *q = Query { ever_bound: true, result: None };
    ctx.queries.active = Some(id);
    ctx.sync_target();
    ctx.list.cmds.push(Cmd::Query(QueryCmd::Begin(id)));
}

/// glEndQuery.
pub(crate) fn end_query<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) {
    if ctx.record(|| crate::lists::ListOp::EndQuery(target)) {
        return;
    }
    if ctx.in_begin() || !check_target(ctx, target) {
        return;
    }
    let Some(id) = ctx.queries.active.take() else {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("no query is active (no matching glBeginQuery)"));
    };
    ctx.list.cmds.push(Cmd::Query(QueryCmd::End(id)));
}

/// glGetQueryiv.
pub(crate) fn get_query_iv<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Option<i32> {
    if ctx.in_begin() || !check_target(ctx, target) {
        return None;
    }
    match pname {
        QUERY_COUNTER_BITS => Some(COUNTER_BITS),
        CURRENT_QUERY => Some(ctx.queries.active.unwrap_or(0) as i32),
        _ => {
            ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("pname {} is not a query parameter", crate::debug::enum_label(pname)),
            );
            None
        }
    }
}

/// glGetQueryObject{i,ui}v's value before the integer clamp (None after an error).
#[track_caller]
pub(crate) fn get_query_object<B: Backend>(ctx: &mut GlContext<B>, id: u32, pname: GLenum) -> Option<u64> {
    if ctx.in_begin() {
        return None;
    }
    let q = ctx.queries.objects.get(&id).copied().filter(|q| q.ever_bound && ctx.queries.active != Some(id));
    let Some(q) = q.filter(|_| id != 0) else {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("query {id} is not a query object, or is active"));
        return None;
    };
    let wait = match pname {
        QUERY_RESULT => true,
        QUERY_RESULT_AVAILABLE => false,
        _ => {
            ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("pname {} is not a query object parameter", crate::debug::enum_label(pname)),
            );
            return None;
        }
    };
    let result = match q.result {
        Some(r) => Some(r),
        None if ctx.lost => Some(0),
        None => {
            let r = ctx.backend.query_result(&mut ctx.list, id, wait);
            ctx.list.reset();
            match r {
                Ok(v) => v,
                Err(e) => {
                    ctx.backend_result(Err(e));
                    Some(0)
                }
            }
        }
    };
    if let (Some(r), Some(o)) = (result, ctx.queries.objects.get_mut(&id)) {
        o.result = Some(r);
    }
    Some(if wait { result.unwrap_or(0) } else { u64::from(result.is_some()) })
}
