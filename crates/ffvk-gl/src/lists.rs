//! Display lists: glGenLists, glNewList (COMPILE, COMPILE_AND_EXECUTE), glEndList,
//! glCallList, glDeleteLists, glIsList.
//!
//! A list is a sequence of [`ListOp`]s: the geometry of every glBegin/glEnd or array draw
//! (raw vertices with their captured attributes, assembled at call time so the shade model
//! then applies) and the common state calls (matrix ops, current colour / normal /
//! texcoords, material, lights, enables, bind texture, shade model, depth / blend / alpha
//! / cull / mask state, clears, attribute pushes, nested glCallList). The facade routes
//! each of those through [`GlContext::record`] first: while compiling it appends the op and,
//! in COMPILE mode, the call does not execute. Current-attribute calls do execute while
//! compiling (the list's vertices capture them) and the current values are restored at
//! glEndList. Calls not listed here execute immediately even while compiling (gap).

use std::collections::HashMap;

use glam::Mat4;

use crate::cmd::Vertex;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::Current;
use crate::{GLbitfield, GLenum, Gl};

/// GL_MAX_LIST_NESTING (Mesa: 64): deeper glCallList chains are ignored.
const MAX_NESTING: u32 = 64;

/// One recorded command.
#[derive(Clone, Debug)]
pub(crate) enum ListOp {
    /// glBegin/glEnd or an array draw: the mode and the raw vertices.
    Draw(GLenum, Vec<Vertex>),
    CallList(u32),
    Enable(GLenum, bool),
    MatrixMode(GLenum),
    LoadMatrix(Mat4),
    MultMatrix(Mat4),
    PushMatrix,
    PopMatrix,
    Color([f32; 4]),
    Normal([f32; 3]),
    TexCoord(usize, [f32; 4]),
    Material(GLenum, GLenum, Vec<f32>),
    Light(GLenum, GLenum, Vec<f32>),
    LightModel(GLenum, Vec<f32>),
    ColorMaterial(GLenum, GLenum),
    ShadeModel(GLenum),
    BindTexture(GLenum, u32),
    DepthFunc(GLenum),
    DepthMask(bool),
    BlendFunc(GLenum, GLenum),
    AlphaFunc(GLenum, f32),
    ColorMask([bool; 4]),
    CullFace(GLenum),
    FrontFace(GLenum),
    PointSize(f32),
    LineWidth(f32),
    Clear(GLbitfield),
    ClearColor([f32; 4]),
    PushAttrib(GLbitfield),
    PopAttrib,
}

/// A compiled list.
#[derive(Clone, Debug, Default)]
pub(crate) struct List {
    pub(crate) ops: Vec<ListOp>,
}

/// The list being compiled.
#[derive(Clone, Debug)]
pub(crate) struct Compiling {
    pub(crate) name: u32,
    mode: GLenum,
    list: List,
    /// Current attributes at glNewList, restored at glEndList in COMPILE mode.
    current: Current,
}

/// Display-list state of a context.
#[derive(Clone, Debug, Default)]
pub(crate) struct Lists {
    /// Shared so glCallList can replay a list without copying it.
    pub(crate) lists: HashMap<u32, std::rc::Rc<List>>,
    pub(crate) compiling: Option<Compiling>,
    /// glCallList nesting depth: ops replayed from a list are not recorded again.
    replaying: u32,
    next: u32,
}

impl<B: Backend> GlContext<B> {
    /// The display-list hook of a recordable call: while compiling (and not replaying a
    /// list), appends `op()`; returns true when the call must not execute now (COMPILE).
    pub(crate) fn record(&mut self, op: impl FnOnce() -> ListOp) -> bool {
        let l = &mut self.lists;
        match &mut l.compiling {
            Some(c) if l.replaying == 0 => {
                c.list.ops.push(op());
                c.mode == gl::COMPILE
            }
            _ => false,
        }
    }
}

/// Executes one recorded op through the facade (so validation and errors happen at call
/// time, as GL specifies for list execution).
fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &ListOp) {
    match op {
        ListOp::Draw(mode, verts) => crate::vertex::draw_vertices(ctx, *mode, verts),
        ListOp::CallList(l) => ctx.call_list(*l),
        ListOp::Enable(cap, on) => {
            if *on {
                ctx.enable(*cap)
            } else {
                ctx.disable(*cap)
            }
        }
        ListOp::MatrixMode(m) => ctx.matrix_mode(*m),
        ListOp::LoadMatrix(m) => ctx.load_matrix_f(&m.to_cols_array()),
        ListOp::MultMatrix(m) => ctx.mult_matrix_f(&m.to_cols_array()),
        ListOp::PushMatrix => ctx.push_matrix(),
        ListOp::PopMatrix => ctx.pop_matrix(),
        ListOp::Color(c) => ctx.current.color = *c,
        ListOp::Normal(n) => ctx.current.normal = *n,
        ListOp::TexCoord(u, t) => ctx.current.tex[*u] = *t,
        ListOp::Material(f, p, v) => ctx.material_fv(*f, *p, v),
        ListOp::Light(l, p, v) => ctx.light_fv(*l, *p, v),
        ListOp::LightModel(p, v) => ctx.light_model_fv(*p, v),
        ListOp::ColorMaterial(f, m) => ctx.color_material(*f, *m),
        ListOp::ShadeModel(m) => ctx.shade_model(*m),
        ListOp::BindTexture(t, n) => ctx.bind_texture(*t, *n),
        ListOp::DepthFunc(f) => ctx.depth_func(*f),
        ListOp::DepthMask(m) => ctx.depth_mask(*m),
        ListOp::BlendFunc(s, d) => ctx.blend_func(*s, *d),
        ListOp::AlphaFunc(f, r) => ctx.alpha_func(*f, *r),
        ListOp::ColorMask([r, g, b, a]) => ctx.color_mask(*r, *g, *b, *a),
        ListOp::CullFace(m) => ctx.cull_face(*m),
        ListOp::FrontFace(m) => ctx.front_face(*m),
        ListOp::PointSize(s) => ctx.point_size(*s),
        ListOp::LineWidth(w) => ctx.line_width(*w),
        ListOp::Clear(m) => ctx.clear(*m),
        ListOp::ClearColor([r, g, b, a]) => ctx.clear_color(*r, *g, *b, *a),
        ListOp::PushAttrib(m) => ctx.push_attrib(*m),
        ListOp::PopAttrib => ctx.pop_attrib(),
    }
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
        l.lists.insert(n, std::rc::Rc::new(List::default()));
    }
    first
}

pub(crate) fn new_list<B: Backend>(ctx: &mut GlContext<B>, list: u32, mode: GLenum) {
    if ctx.in_begin() {
        return;
    }
    if ctx.lists.compiling.is_some() {
        // Mesa checks this first: a nested glNewList is INVALID_OPERATION whatever its arguments.
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if list == 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if !matches!(mode, gl::COMPILE | gl::COMPILE_AND_EXECUTE) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    ctx.lists.compiling = Some(Compiling { name: list, mode, list: List::default(), current: ctx.current });
}

pub(crate) fn end_list<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() {
        return;
    }
    match ctx.lists.compiling.take() {
        Some(c) => {
            if c.mode == gl::COMPILE {
                ctx.current = c.current;
            }
            ctx.lists.lists.insert(c.name, std::rc::Rc::new(c.list));
        }
        None => ctx.set_error(gl::INVALID_OPERATION),
    }
}

pub(crate) fn call_list<B: Backend>(ctx: &mut GlContext<B>, list: u32) {
    if ctx.record(|| ListOp::CallList(list)) {
        return;
    }
    if ctx.lists.replaying >= MAX_NESTING {
        return;
    }
    let Some(l) = ctx.lists.lists.get(&list).cloned() else { return };
    ctx.lists.replaying += 1;
    for op in &l.ops {
        replay(ctx, op);
    }
    ctx.lists.replaying -= 1;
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
