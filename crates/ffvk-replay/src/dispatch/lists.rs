//! Display lists, with trace list names mapped to ffvk's.

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// Largest list range walked by glDeleteLists (a corrupt range must not hang the replay).
const MAX_RANGE: u32 = 1 << 20;

/// What glCallList does to the open primitive, per trace list: a list may leave its
/// glBegin open or hold a glEnd alone (GL 2.1 §5.4), so a glEnd of the trace is not the
/// only call that ends a primitive (snapshots must know: no readback between Begin/End).
#[derive(Debug, Default)]
pub struct Prims {
    /// Lists that begin a primitive and leave it open (true) or end one they did not begin.
    effect: std::collections::HashMap<u32, bool>,
    /// The list being compiled: its name, `in_begin` outside it, and whether it ended a
    /// primitive it did not begin.
    compiling: Option<(u32, bool, bool)>,
}

impl Prims {
    /// A glEnd of the trace (the replay's `in_begin` before it).
    pub fn end(&mut self, in_begin: bool) {
        if let Some(c) = self.compiling.as_mut().filter(|_| !in_begin) {
            c.2 = true;
        }
    }

    /// `in_begin` after glCallList(`list`) from `in_begin`.
    fn call(&mut self, list: u32, in_begin: bool) -> bool {
        match self.effect.get(&list) {
            Some(&true) => true,
            Some(&false) => {
                self.end(in_begin);
                false
            }
            None => in_begin,
        }
    }
}

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    let lists = &mut st.names.lists;
    match name {
        "glGenLists" => {
            let range = a.i(0)?;
            let ours = g.gen_lists(range);
            // ret = 0 means the traced driver failed: nothing to map.
            if let Ok(base) = a.ret_i64() {
                if base > 0 && ours != 0 {
                    for i in 0..range.clamp(0, MAX_RANGE as i32) as u32 {
                        lists.insert(base as u32 + i, ours + i);
                    }
                }
            }
        }
        "glNewList" => {
            let name = a.u(0)?;
            let ours = lists.get_or_gen(name, || g.gen_lists(1));
            g.new_list(ours, a.u(1)?);
            if st.list_prims.compiling.is_none() {
                st.list_prims.compiling = Some((name, st.in_begin, false));
                st.in_begin = false;
            }
        }
        "glEndList" => {
            g.end_list();
            if let Some((name, outside, ends)) = st.list_prims.compiling.take() {
                let p = &mut st.list_prims.effect;
                match (st.in_begin, ends) {
                    (true, _) => p.insert(name, true),
                    (false, true) => p.insert(name, false),
                    (false, false) => p.remove(&name),
                };
                // The list's open glBegin stays the list's (ffvk ends no primitive then).
                st.in_begin = outside;
            }
        }
        "glCallList" => {
            let name = a.u(0)?;
            g.call_list(lists.lookup(name));
            st.in_begin = st.list_prims.call(name, st.in_begin);
        }
        "glListBase" => {
            // The replay maps glCallLists' names itself (trace names are not ffvk's), but
            // ffvk gets the call too: it is compiled into lists and refused between
            // glBegin and glEnd as GL does.
            let base = a.u(0)?;
            st.list_base = base;
            g.list_base(base);
        }
        "glCallLists" => {
            let (n, ty) = (a.i(0)?, a.u(1)?);
            let names = call_lists_names(a, ty)?;
            if names.len() < n.max(0) as usize {
                return Err(ReplayError::at(a.call, "fewer list names recorded than n"));
            }
            for &name in &names[..n.max(0) as usize] {
                let traced = st.list_base.wrapping_add(name);
                let ours = st.names.lists.lookup(traced);
                g.call_list(ours);
                st.in_begin = st.list_prims.call(traced, st.in_begin);
            }
        }
        "glDeleteLists" => {
            let (first, range) = (a.u(0)?, a.i(1)?);
            // GL's own checks (a negative range, inside Begin/End) even when
            // none of the names is a list ffvk knows.
            g.delete_lists(0, range.min(0));
            for i in 0..(range.max(0) as u32).min(MAX_RANGE) {
                if let Some(ours) = lists.remove(first.wrapping_add(i)) {
                    g.delete_lists(ours, 1);
                }
            }
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// The list offsets of glCallLists, recorded as a blob of `ty` values (every type of
/// GL 2.1 §5.4, the big-endian 2_BYTES/3_BYTES/4_BYTES included).
fn call_lists_names(a: &Args, ty: u32) -> Result<Vec<u32>> {
    let bytes = a.blob(2)?.unwrap_or(&[]);
    let t = ffvk_gl::enums::ListNameType::try_from(ty)
        .map_err(|_| ReplayError::at(a.call, format!("list name type 0x{ty:x} is not one of GL's")))?;
    Ok(t.decode(usize::MAX, bytes))
}
