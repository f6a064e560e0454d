//! Display lists: glGenLists, glNewList (COMPILE, COMPILE_AND_EXECUTE), glEndList,
//! glCallList, glDeleteLists, glIsList.
//!
//! A list is a sequence of [`ListOp`]s: the geometry of every glBegin/glEnd or array draw
//! (raw vertices, assembled at call time so the shade model then applies) and the state
//! calls. Each recorded vertex keeps only the attributes the list itself set before it
//! (glColor/glNormal/glTexCoord compiled into the list, or an enabled array): the others
//! are taken from the current state when the list executes, as GL replays the list's
//! commands and nothing else (GL 2.1 §5.4). Attribute calls between glBegin and glEnd are
//! replayed after the primitive, so the current values after the list are the last ones
//! it set. The state calls are: matrix ops, current colour / normal / texcoords,
//! material, lights, enables, bind texture, active texture, texture parameters, texture
//! environment, texgen, glTexImage2D / glTexSubImage2D (client bytes and unpack state of
//! compile time), glCopyTexImage2D / glCopyTexSubImage2D, viewport, scissor, depth range,
//! polygon mode, shade model, depth / blend / alpha / cull / mask state, clears, raster
//! position and glDrawPixels, attribute pushes, nested glCallList. The facade routes each
//! of those through [`GlContext::record`] first: while compiling it appends the op and, in
//! COMPILE mode, the call does not execute. Current-attribute calls do execute while
//! compiling (the list's vertices capture them) and the current values are restored at
//! glEndList. Queries, object creation/deletion, client state and pixel-store calls
//! execute immediately, as GL specifies (they are not compiled into lists).

use std::collections::HashMap;

use glam::Mat4;

use crate::cmd::Vertex;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::{Current, UNITS};
use crate::{GLbitfield, GLenum, Gl};

/// GL_MAX_LIST_NESTING (Mesa: 64): deeper glCallList chains are ignored.
pub(crate) const MAX_NESTING: u32 = 64;

/// Most commands one outermost glCallList executes, nested lists included. Nesting alone
/// does not bound the work: 40 lists that each call the next twice run 2^40 commands. Past
/// the budget the call stops and says so once (GL has no error for it).
pub const MAX_LIST_COMMANDS: u64 = 1 << 22;

/// Which current attributes a recorded vertex got from the list itself: [`SET_COLOR`],
/// [`SET_NORMAL`], and [`set_tex`] per unit.
pub(crate) type AttrMask = u16;
/// The colour was set by the list (glColor compiled into it, or a colour array).
pub(crate) const SET_COLOR: AttrMask = 1;
/// The normal was set by the list.
pub(crate) const SET_NORMAL: AttrMask = 2;
/// The secondary colour was set by the list (GL 1.4, `seccolor.rs`).
pub(crate) const SET_SECONDARY: AttrMask = 1 << (2 + UNITS);
/// The fog coordinate was set by the list.
pub(crate) const SET_FOG_COORD: AttrMask = 1 << (3 + UNITS);
/// The edge flag was set by the list.
pub(crate) const SET_EDGE_FLAG: AttrMask = 1 << (4 + UNITS);
/// Attribute bits: colour, normal, one per unit, secondary colour, fog coordinate, edge flag.
const ATTR_BITS: usize = 5 + UNITS;
const _: () = assert!(ATTR_BITS <= AttrMask::BITS as usize);
/// Every attribute.
pub(crate) const SET_ALL: AttrMask =
    SET_COLOR | SET_NORMAL | (((1 << UNITS) - 1) << 2) | SET_SECONDARY | SET_FOG_COORD | SET_EDGE_FLAG;

/// The texture coordinates of `unit` were set by the list.
pub(crate) const fn set_tex(unit: usize) -> AttrMask {
    4 << unit
}

/// The attribute bit a current-attribute op sets.
fn attr_bit(op: &ListOp) -> Option<AttrMask> {
    match op {
        ListOp::Color(_) => Some(SET_COLOR),
        ListOp::Normal(_) => Some(SET_NORMAL),
        ListOp::TexCoord(u, _) => Some(set_tex(*u)),
        ListOp::SecondaryColor(_) => Some(SET_SECONDARY),
        ListOp::FogCoord(_) => Some(SET_FOG_COORD),
        ListOp::EdgeFlag(_) => Some(SET_EDGE_FLAG),
        _ => None,
    }
}

/// `v` with the attributes not in `set` taken from `cur`.
pub(crate) fn fill(v: &Vertex, set: AttrMask, cur: &Current) -> Vertex {
    let mut out = *v;
    if set & SET_COLOR == 0 {
        out.color = cur.color;
    }
    if set & SET_NORMAL == 0 {
        out.normal = cur.normal;
    }
    for u in 0..UNITS {
        if set & set_tex(u) == 0 {
            out.tex[u] = cur.tex[u];
        }
    }
    if set & SET_SECONDARY == 0 {
        let [r, g, b, _] = cur.secondary;
        out.secondary = [r, g, b];
    }
    if set & SET_FOG_COORD == 0 {
        out.fog_coord = cur.fog_coord;
    }
    if set & SET_EDGE_FLAG == 0 {
        out.edge_flag = cur.edge_flag as u32;
    }
    out
}

/// A [`ListOp::DrawMaterials`]: mode, raw vertices, the attributes the list set per
/// vertex, the glMaterial calls between them.
pub(crate) type MaterialDraw =
    (crate::enums::PrimitiveMode, Vec<Vertex>, Vec<AttrMask>, Vec<crate::matdraw::MaterialChange>);

/// One vertex-issuing call of a [`ListOp::DrawEval`].
#[derive(Clone, Debug)]
pub(crate) enum EvalItem {
    /// A glVertex: the raw vertex and the attributes the list set.
    Vertex(Vertex, AttrMask),
    /// A glEvalCoord/glEvalPoint, and the current values it starts from (those in the
    /// mask set by the list, the others current at execution).
    Eval(crate::eval::EvalOp, Vertex, AttrMask),
    /// A glMaterial: the material of the vertices after it (`at` unused; GL 2.1 §2.14.2).
    Material(crate::matdraw::MaterialChange),
}

/// An evaluation compiled between the list's glBegin and glEnd (see [`EvalItem::Eval`]).
#[derive(Clone, Debug)]
struct EvalAt {
    /// Vertices of the primitive before it.
    at: usize,
    /// Whether it issued a vertex at compile time (vertex `at`, replaced at execution).
    issued: bool,
    op: crate::eval::EvalOp,
    base: Vertex,
    set: AttrMask,
    /// glMaterial calls of the primitive before it.
    materials: usize,
}

/// One recorded command.
#[derive(Clone, Debug)]
pub(crate) enum ListOp {
    /// glBegin/glEnd or an array draw: the mode, the raw vertices and, per vertex, the
    /// attributes the list set (the others come from the current state at execution).
    Draw(crate::enums::PrimitiveMode, Vec<Vertex>, Vec<AttrMask>),
    /// A call compiled between glBegin and glEnd that GL does not allow there: executing
    /// it records INVALID_OPERATION.
    NotInBegin,
    /// A glBegin the list leaves open at glEndList, with the vertices (and the attributes
    /// the list set per vertex) it issued: executing it begins the primitive (GL 2.1 §5.4
    /// compiles glBegin and glEnd as any call), which a later glEnd may close.
    Begin(crate::enums::PrimitiveMode, Vec<Vertex>, Vec<AttrMask>),
    /// A glEnd compiled without the list's own glBegin: it ends the primitive open when the
    /// list executes (the caller's, or another list's).
    End,
    /// A glBegin with an invalid mode: Mesa compiles its INVALID_ENUM (as an error node)
    /// instead of the call, recorded when the list executes.
    BadBegin(GLenum),
    /// [`ListOp::Draw`] of a glBegin/glEnd holding glMaterial calls (`matdraw.rs`): they
    /// apply per vertex from the materials current when the list executes.
    DrawMaterials(Box<MaterialDraw>),
    /// A glBegin/glEnd holding glEvalCoord/glEvalPoint calls: its vertices and
    /// evaluations in call order, evaluated with the maps of execution (GL 2.1 §5.4: the
    /// commands are compiled, not their results).
    DrawEval(crate::enums::PrimitiveMode, Box<[EvalItem]>),
    /// glVertex compiled outside a glBegin/glEnd of the list: at execution it is a vertex
    /// of the primitive the caller has begun (glBegin; glCallList; glEnd), with the
    /// current attributes of that moment, and nothing outside one.
    Vertex([f32; 4]),
    CallList(u32),
    /// glCallLists' arguments (the names' bytes; validated and offset by glListBase at
    /// execution, as Mesa compiles the call without checking it).
    CallLists(i32, GLenum, Vec<u8>),
    /// glListBase.
    ListBase(u32),
    Enable(GLenum, bool),
    MatrixMode(GLenum),
    LoadMatrix(Mat4),
    MultMatrix(Mat4),
    PushMatrix,
    PopMatrix,
    Color([f32; 4]),
    Normal([f32; 3]),
    TexCoord(usize, [f32; 4]),
    /// glSecondaryColor (RGBA, alpha 1).
    SecondaryColor([f32; 4]),
    /// glFogCoord.
    FogCoord(f32),
    Material(GLenum, GLenum, Vec<f32>),
    Light(GLenum, GLenum, Vec<f32>),
    LightModel(GLenum, Vec<f32>),
    /// glFog* (values as glFogfv takes them).
    Fog(GLenum, [f32; 4]),
    ColorMaterial(GLenum, GLenum),
    ShadeModel(GLenum),
    ProvokingVertex(GLenum),
    BindTexture(GLenum, u32),
    DepthFunc(GLenum),
    DepthMask(bool),
    BlendFunc(GLenum, GLenum),
    /// Blend equation / colour / separate factors, polygon offset (`blend.rs`).
    Blend(crate::blend::BlendOp),
    /// Stencil calls (`stencil.rs`).
    Stencil(crate::stencil::StencilListOp),
    /// glLogicOp, glDrawBuffer, glReadBuffer (`buffers.rs`).
    Buffers(crate::drawbuf::BufferOp),
    /// glClipPlane (the equation as given; transformed when executed).
    ClipPlane(GLenum, [f64; 4]),
    AlphaFunc(GLenum, f32),
    ColorMask([bool; 4]),
    CullFace(GLenum),
    FrontFace(GLenum),
    PointSize(f32),
    LineWidth(f32),
    LineStipple(i32, u16),
    EdgeFlag(bool),
    PolygonStipple(crate::stipple::Pattern),
    PointParameter(crate::points::PointParam),
    Clear(GLbitfield),
    ClearColor([f32; 4]),
    PushAttrib(GLbitfield),
    PopAttrib,
    Viewport([i32; 4]),
    Scissor([i32; 4]),
    DepthRange(f64, f64),
    ClearDepth(f64),
    /// glAccum (op, value) and glClearAccum.
    Accum(GLenum, f32),
    ClearAccum([f32; 4]),
    /// glBeginQuery (target, id) and glEndQuery (target).
    BeginQuery(GLenum, u32),
    EndQuery(GLenum),
    PolygonMode(GLenum, GLenum),
    Hint(GLenum, GLenum),
    ActiveTexture(GLenum),
    /// glTexParameter / glTexEnv / glTexGen: (target or coord, pname, values, integer form).
    TexParameter(GLenum, GLenum, Vec<f32>, Option<i32>),
    TexEnv(GLenum, GLenum, Vec<f32>, Option<i32>),
    TexGen(GLenum, GLenum, Vec<f32>, Option<i32>),
    /// Pixel calls keep the client bytes and the unpack state of compile time, as GL
    /// unpacks list pixel data when the list is compiled.
    TexImage2D(Box<TexImageOp>),
    TexSubImage2D(Box<TexImageOp>),
    /// glCompressedTexImage2D / glCompressedTexSubImage2D.
    Compressed(Box<crate::compressed::CompressedOp>),
    CopyTexImage2D(GLenum, i32, GLenum, [i32; 4], i32),
    CopyTexSubImage2D(GLenum, i32, (i32, i32), [i32; 4]),
    /// glTexImage1D / glTexSubImage1D / glCopyTexImage1D / glCopyTexSubImage1D, as the 2D
    /// forms with height 1.
    TexImage1D(Box<TexImageOp>),
    /// See [`ListOp::TexImage1D`].
    TexSubImage1D(Box<TexImageOp>),
    /// See [`ListOp::TexImage1D`].
    CopyTexImage1D(GLenum, i32, GLenum, [i32; 4], i32),
    /// See [`ListOp::TexImage1D`].
    CopyTexSubImage1D(GLenum, i32, (i32, i32), [i32; 4]),
    RasterPos([f32; 3]),
    WindowPos(i32, i32),
    DrawPixels(Box<TexImageOp>),
    /// Evaluator calls (`eval.rs`).
    Eval(crate::eval::EvalOp),
    /// glTexImage3D / glTexSubImage3D / glCopyTexSubImage3D.
    Tex3D(Box<crate::tex3d::Tex3DOp>),
    /// The small state calls (`statemore.rs`).
    More(crate::statemore::MoreOp),
    /// glInitNames, glLoadName, glPushName, glPopName, glPassThrough.
    Select(crate::select::NameOp),
    /// glPixelTransfer, glPixelZoom, glPixelMap, glBitmap, glCopyPixels (`pixelmap.rs`).
    Pixel(crate::pixelmap::PixelOp),
    /// The convolution calls (`imaging/convolution_calls.rs`).
    Conv(crate::imaging::convolution_calls::ConvOp),
}

/// A recorded pixel-upload call.
#[derive(Clone, Debug)]
pub(crate) struct TexImageOp {
    pub(crate) target: GLenum,
    pub(crate) level: i32,
    /// Internal format (TexImage), or x offset (TexSubImage).
    pub(crate) internal_or_x: i32,
    /// Border (TexImage), or y offset (TexSubImage).
    pub(crate) border_or_y: i32,
    pub(crate) size: (i32, i32),
    pub(crate) format: GLenum,
    pub(crate) ty: GLenum,
    pub(crate) pixels: Option<Vec<u8>>,
    pub(crate) unpack: crate::pixels::PixelStore,
}

/// A compiled list.
#[derive(Clone, Debug, Default)]
pub(crate) struct List {
    pub(crate) ops: Vec<ListOp>,
    /// Its draws' geometry, compiled at their first execution (`lists_compiled.rs`).
    pub(crate) compiled: crate::lists_compiled::Compiled,
}

/// The list being compiled.
#[derive(Clone, Debug)]
pub(crate) struct Compiling {
    pub(crate) name: u32,
    mode: GLenum,
    list: List,
    /// Current attributes at glNewList, restored at glEndList in COMPILE mode.
    current: Current,
    /// Vertices recorded so far.
    vertices: u64,
    /// Per attribute bit (colour, normal, texcoords per unit): the index of the first
    /// recorded vertex the list's own attribute calls reach (u64::MAX: none yet).
    first_set: [u64; ATTR_BITS],
    /// Attribute calls made between glBegin and glEnd: recorded after the primitive.
    pending: Vec<ListOp>,
    /// Vertices of the open glBegin issued by an evaluation (`evalcoord.rs`), with the
    /// attributes it supplied: compiled as set by the list.
    evaluated: Vec<(usize, AttrMask)>,
    /// Evaluations of the open glBegin (`evalcoord.rs`), compiled as calls.
    evals: Vec<EvalAt>,
}

impl Compiling {
    /// GL_LIST_MODE while compiling: COMPILE or COMPILE_AND_EXECUTE.
    pub(crate) fn mode(&self) -> GLenum {
        self.mode
    }
}

impl Compiling {
    /// The attributes vertex `index` (counted over the whole list) has from the list.
    fn set_at(&self, index: u64) -> AttrMask {
        (0..ATTR_BITS).filter(|&b| self.first_set[b] <= index).fold(0, |m, b| m | 1 << b)
    }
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
    /// Names glGenLists reserved that hold no compiled list yet, as `start -> end`
    /// (exclusive) ranges: glGenLists(2^30) costs one entry, not 2^30.
    reserved: std::collections::BTreeMap<u32, u32>,
    /// Commands executed so far by the outermost glCallList (see [`MAX_LIST_COMMANDS`]).
    executed: u64,
    /// The budget ran out during this outermost glCallList (reported once).
    exhausted: bool,
    /// The outermost glCallList's list.
    outer: u32,
    /// GL_LIST_BASE.
    pub(crate) base: u32,
}

impl Lists {
    /// Whether `n` is a reserved name without a list.
    fn is_reserved(&self, n: u32) -> bool {
        self.reserved.range(..=n).next_back().is_some_and(|(_, &end)| n < end)
    }

    /// Removes `[lo, hi)` from the reserved ranges (splitting the ranges it cuts).
    fn unreserve(&mut self, lo: u32, hi: u32) {
        // The ranges are disjoint and sorted: those ending after `lo` are the last ones
        // starting before `hi`.
        let cut: Vec<(u32, u32)> =
            self.reserved.range(..hi).rev().take_while(|(_, &e)| e > lo).map(|(&s, &e)| (s, e)).collect();
        for (s, e) in cut {
            self.reserved.remove(&s);
            if s < lo {
                self.reserved.insert(s, lo);
            }
            if e > hi {
                self.reserved.insert(hi, e);
            }
        }
    }
}

impl<B: Backend> GlContext<B> {
    /// The display-list hook of a recordable call: while compiling (and not replaying a
    /// list), appends `op()`; returns true when the call must not execute now (COMPILE).
    pub(crate) fn record(&mut self, op: impl FnOnce() -> ListOp) -> bool {
        let in_begin = self.immediate.mode.is_some().then_some(self.immediate.vertices.len() as u64);
        if !self.compiling() {
            return false;
        }
        let op = op();
        if in_begin.is_some() && !allowed_in_begin(&op) {
            self.refuse_compiled();
            return true;
        }
        let l = &mut self.lists;
        match &mut l.compiling {
            Some(c) => {
                if let Some(bit) = attr_bit(&op) {
                    let b = bit.trailing_zeros() as usize;
                    c.first_set[b] = c.first_set[b].min(c.vertices + in_begin.unwrap_or(0));
                }
                match (attr_bit(&op), in_begin) {
                    // glMaterial inside the list's glBegin/glEnd: the draw carries it per
                    // vertex (`matdraw.rs`); replayed after it, it leaves GL's final state.
                    (Some(_), Some(_)) => c.pending.push(op),
                    (None, Some(_)) if matches!(op, ListOp::Material(..)) => c.pending.push(op),
                    _ => c.list.ops.push(op),
                }
                c.mode == gl::COMPILE
            }
            _ => false,
        }
    }

    /// A call GL compiles, made between the glBegin and glEnd of a list being compiled:
    /// Mesa compiles the error GL records at execution (OPCODE_ERROR), not the call, and
    /// with COMPILE_AND_EXECUTE records it now too; the call does nothing.
    #[track_caller]
    pub(crate) fn refuse_compiled(&mut self) {
        let Some(c) = self.lists.compiling.as_mut().filter(|_| self.lists.replaying == 0) else { return };
        c.list.ops.push(ListOp::NotInBegin);
        if c.mode == gl::COMPILE_AND_EXECUTE {
            self.set_error_why(
                gl::INVALID_OPERATION,
                format_args!("not allowed between the glBegin and glEnd of a list being compiled"),
            );
        }
    }

    /// While a list is compiled (not replayed): vertex `index` of the open glBegin got
    /// the attributes `set` from an evaluation, so the list keeps them as its own.
    pub(crate) fn note_evaluated(&mut self, index: usize, set: AttrMask) {
        let l = &mut self.lists;
        if let Some(c) = l.compiling.as_mut().filter(|_| l.replaying == 0) {
            c.evaluated.push((index, set));
        }
    }

    /// While a list is compiled (not replayed), between its glBegin and glEnd: the
    /// evaluation `op` made with the current values `base` when the primitive had `at`
    /// vertices; `issued`: it added vertex `at`.
    pub(crate) fn note_eval(&mut self, at: usize, issued: bool, op: crate::eval::EvalOp, base: Vertex) {
        let materials = self.immediate.materials.len();
        let l = &mut self.lists;
        if let Some(c) = l.compiling.as_mut().filter(|_| l.replaying == 0) {
            let set = c.set_at(c.vertices + at as u64);
            c.evals.push(EvalAt { at, issued, op, base, set, materials });
        }
    }

    /// [`Self::record`] for a draw of `verts`; `from_arrays`: the attributes enabled
    /// arrays supplied (compiled into the list like the list's own attribute calls).
    pub(crate) fn record_draw(
        &mut self,
        mode: crate::enums::PrimitiveMode,
        verts: &[Vertex],
        from_arrays: AttrMask,
    ) -> bool {
        self.record_draw_as(mode, verts, from_arrays, &[])
    }

    /// [`Self::record_draw`] of a glBegin/glEnd with the glMaterial calls `changes`:
    /// evaluations between glBegin and glEnd are compiled as calls ([`ListOp::DrawEval`],
    /// the glMaterial calls among them in their order), else the vertices as drawn.
    fn record_draw_as(
        &mut self,
        mode: crate::enums::PrimitiveMode,
        verts: &[Vertex],
        from_arrays: AttrMask,
        changes: &[crate::matdraw::MaterialChange],
    ) -> bool {
        let inside = self.immediate.mode.is_some();
        let l = &mut self.lists;
        let compile = match &mut l.compiling {
            // An array draw between the list's glBegin and glEnd: GL's error, compiled.
            Some(c) if l.replaying == 0 && inside => {
                c.list.ops.push(ListOp::NotInBegin);
                c.mode == gl::COMPILE
            }
            Some(c) if l.replaying == 0 && !c.evals.is_empty() => {
                c.evaluated.clear();
                let mut items = Vec::with_capacity(verts.len() + c.evals.len() + changes.len());
                let (mut vi, mut mi) = (0, 0);
                let plain =
                    |c: &Compiling, i: usize| EvalItem::Vertex(verts[i], from_arrays | c.set_at(c.vertices + i as u64));
                // Each glMaterial goes before the first vertex after it and before the
                // evaluations made after it (an evaluation may issue no vertex now and
                // one at execution).
                let materials_to = |items: &mut Vec<EvalItem>, mi: &mut usize, upto: usize, vertex: usize| {
                    while let Some(m) = changes.get(*mi).filter(|m| *mi < upto && m.at as usize <= vertex) {
                        items.push(EvalItem::Material(*m));
                        *mi += 1;
                    }
                };
                for e in std::mem::take(&mut c.evals) {
                    while vi < e.at.min(verts.len()) {
                        materials_to(&mut items, &mut mi, changes.len(), vi);
                        items.push(plain(c, vi));
                        vi += 1;
                    }
                    materials_to(&mut items, &mut mi, e.materials, usize::MAX);
                    items.push(EvalItem::Eval(e.op, e.base, e.set));
                    vi += usize::from(e.issued);
                }
                while vi < verts.len() {
                    materials_to(&mut items, &mut mi, changes.len(), vi);
                    items.push(plain(c, vi));
                    vi += 1;
                }
                materials_to(&mut items, &mut mi, changes.len(), usize::MAX);
                c.vertices += verts.len() as u64;
                c.list.ops.push(ListOp::DrawEval(mode, items.into()));
                let pending = std::mem::take(&mut c.pending);
                c.list.ops.extend(pending);
                c.mode == gl::COMPILE
            }
            Some(c) if l.replaying == 0 => {
                let mut set: Vec<AttrMask> =
                    (0..verts.len() as u64).map(|i| from_arrays | c.set_at(c.vertices + i)).collect();
                for (i, m) in c.evaluated.drain(..) {
                    if let Some(s) = set.get_mut(i) {
                        *s |= m;
                    }
                }
                c.vertices += verts.len() as u64;
                c.list.ops.push(ListOp::Draw(mode, verts.to_vec(), set));
                let pending = std::mem::take(&mut c.pending);
                c.list.ops.extend(pending);
                c.mode == gl::COMPILE
            }
            _ => false,
        };
        compile
    }
}

impl<B: Backend> GlContext<B> {
    /// A list is being compiled in GL_COMPILE mode (calls are recorded, not executed).
    pub(crate) fn compile_only(&self) -> bool {
        self.lists.compiling.as_ref().is_some_and(|c| c.mode == gl::COMPILE) && self.lists.replaying == 0
    }

    /// Runs `f` with recording off: a call that re-enters the GL path with data it
    /// converted (already recorded in its original form) executes without recording again.
    pub(crate) fn unrecorded(&mut self, f: impl FnOnce(&mut Self)) {
        self.lists.replaying += 1;
        f(self);
        self.lists.replaying -= 1;
    }

    /// A list is being compiled (not replayed): calls are recorded by [`Self::record`].
    pub(crate) fn compiling(&self) -> bool {
        self.lists.compiling.is_some() && self.lists.replaying == 0
    }

    /// [`Self::record_draw`] for a glBegin/glEnd with glMaterial calls `changes`.
    pub(crate) fn record_draw_materials(
        &mut self,
        mode: crate::enums::PrimitiveMode,
        verts: &[Vertex],
        changes: &[crate::matdraw::MaterialChange],
    ) -> bool {
        let at = self.lists.compiling.as_ref().filter(|_| self.lists.replaying == 0).map(|c| c.list.ops.len());
        let compile = self.record_draw_as(mode, verts, 0, changes);
        if let (Some(i), Some(c)) = (at, self.lists.compiling.as_mut()) {
            if let Some(ListOp::Draw(m, v, set)) = c.list.ops.get_mut(i) {
                let draw = (*m, std::mem::take(v), std::mem::take(set), changes.to_vec());
                c.list.ops[i] = ListOp::DrawMaterials(Box::new(draw));
            }
        }
        compile
    }
}

/// The calls GL allows between glBegin and glEnd (GL 2.1 §2.6.3): compiled there into a
/// list, any other call is the INVALID_OPERATION it records at execution.
fn allowed_in_begin(op: &ListOp) -> bool {
    use crate::eval::EvalOp;
    attr_bit(op).is_some()
        || matches!(
            op,
            ListOp::Material(..)
                | ListOp::Vertex(_)
                | ListOp::CallList(_)
                | ListOp::CallLists(..)
                | ListOp::NotInBegin
                | ListOp::End
                | ListOp::More(crate::statemore::MoreOp::Index(_))
                | ListOp::Eval(EvalOp::Coord1(_) | EvalOp::Coord2(..) | EvalOp::Point1(_) | EvalOp::Point2(..))
        )
}

/// A listed call executed inside the caller's glBegin/glEnd that GL does not allow there.
fn not_in_begin<B: Backend>(ctx: &mut GlContext<B>) {
    ctx.set_error_why(
        gl::INVALID_OPERATION,
        format_args!("a listed call executed between glBegin and glEnd that GL does not allow there"),
    )
}

/// Executes a recorded glBegin/glEnd with evaluations: the primitive is rebuilt with the
/// maps, grid and enables of now, then drawn as a listed draw.
fn replay_draw_eval<B: Backend>(ctx: &mut GlContext<B>, mode: crate::enums::PrimitiveMode, items: &[EvalItem]) {
    let cur = ctx.current;
    ctx.immediate.mode = Some(mode);
    ctx.immediate.vertices.clear();
    ctx.immediate.materials.clear();
    let start = ctx.lighting.material;
    for item in items {
        match item {
            EvalItem::Material(m) => {
                let at = ctx.immediate.vertices.len() as u32;
                ctx.immediate.materials.push(crate::matdraw::MaterialChange { at, ..*m });
            }
            EvalItem::Vertex(v, set) => {
                let v = fill(v, *set, &cur);
                ctx.immediate.vertices.push(v);
            }
            EvalItem::Eval(op, base, set) => {
                let b = fill(base, *set, &cur);
                let [r, g, bl] = b.secondary;
                ctx.current = Current {
                    color: b.color,
                    normal: b.normal,
                    tex: b.tex,
                    secondary: [r, g, bl, cur.secondary[3]],
                    fog_coord: b.fog_coord,
                    edge_flag: b.edge_flag != 0,
                    ..cur
                };
                crate::eval::replay(ctx, op);
                ctx.current = cur;
            }
        }
    }
    ctx.immediate.mode = None;
    let verts = std::mem::take(&mut ctx.immediate.vertices);
    let changes = std::mem::take(&mut ctx.immediate.materials);
    if changes.is_empty() {
        crate::vertex::draw_listed(ctx, mode, &verts);
    } else {
        crate::matdraw::draw(ctx, mode, &verts, &changes, start, true);
    }
    ctx.immediate.vertices = verts;
    ctx.immediate.materials = changes;
    ctx.immediate.materials.clear();
}

/// Executes a recorded draw with glMaterial calls between its vertices.
fn replay_draw_materials<B: Backend>(ctx: &mut GlContext<B>, d: &MaterialDraw) {
    let (mode, verts, set, changes) = d;
    let cur = ctx.current;
    let filled: Vec<Vertex> = verts.iter().zip(set).map(|(v, &m)| fill(v, m, &cur)).collect();
    let start = ctx.lighting.material;
    crate::matdraw::draw(ctx, *mode, &filled, changes, start, true)
}

/// Executes a recorded draw: attributes the list did not set come from the current state.
fn replay_draw<B: Backend>(
    ctx: &mut GlContext<B>,
    mode: crate::enums::PrimitiveMode,
    verts: &[Vertex],
    set: &[AttrMask],
) {
    if set.iter().all(|&m| m == SET_ALL) {
        return crate::vertex::draw_listed(ctx, mode, verts);
    }
    let cur = ctx.current;
    let filled: Vec<Vertex> = verts.iter().zip(set).map(|(v, &m)| fill(v, m, &cur)).collect();
    crate::vertex::draw_listed(ctx, mode, &filled)
}

/// Executes one recorded op through the facade (so validation and errors happen at call
/// time, as GL specifies for list execution).
fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &ListOp) {
    match op {
        // A list's glBegin/glEnd or array draw inside the caller's glBegin: an error.
        ListOp::Draw(..) | ListOp::DrawMaterials(_) | ListOp::DrawEval(..) if ctx.in_begin() => {}
        ListOp::Draw(mode, verts, set) => replay_draw(ctx, *mode, verts, set),
        ListOp::DrawEval(mode, items) => replay_draw_eval(ctx, *mode, items),
        ListOp::DrawMaterials(d) => replay_draw_materials(ctx, d),
        ListOp::Begin(mode, verts, set) => {
            ctx.begin(mode.gl());
            if ctx.immediate.mode.is_some() {
                let cur = ctx.current;
                ctx.immediate.vertices.extend(verts.iter().zip(set).map(|(v, &m)| fill(v, m, &cur)));
            }
        }
        ListOp::End => ctx.end(),
        ListOp::BadBegin(mode) => ctx.begin(*mode),
        ListOp::NotInBegin => ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("a call compiled between glBegin and glEnd that GL does not allow there"),
        ),
        ListOp::Vertex([x, y, z, w]) => ctx.vertex4f(*x, *y, *z, *w),
        ListOp::CallList(l) => ctx.call_list(*l),
        ListOp::CallLists(n, ty, bytes) => call_lists(ctx, *n, *ty, bytes),
        ListOp::ListBase(b) => list_base(ctx, *b),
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
        ListOp::SecondaryColor(c) => ctx.current.secondary = *c,
        ListOp::FogCoord(f) => ctx.current.fog_coord = *f,
        ListOp::Material(f, p, v) => ctx.material_fv(*f, *p, v),
        ListOp::Light(l, p, v) => ctx.light_fv(*l, *p, v),
        ListOp::LightModel(p, v) => ctx.light_model_fv(*p, v),
        ListOp::Fog(p, v) => ctx.fog_fv(*p, v),
        ListOp::ColorMaterial(f, m) => ctx.color_material(*f, *m),
        ListOp::ShadeModel(m) => ctx.shade_model(*m),
        ListOp::ProvokingVertex(m) => ctx.provoking_vertex(*m),
        ListOp::BindTexture(t, n) => ctx.bind_texture(*t, *n),
        ListOp::DepthFunc(f) => ctx.depth_func(*f),
        ListOp::DepthMask(m) => ctx.depth_mask(*m),
        ListOp::BlendFunc(s, d) => ctx.blend_func(*s, *d),
        ListOp::Blend(op) => crate::blend::replay(ctx, op),
        ListOp::Stencil(op) => crate::stencil::replay(ctx, op),
        ListOp::Buffers(op) => crate::drawbuf::replay(ctx, op),
        ListOp::Pixel(op) => crate::pixelmap::replay(ctx, op),
        ListOp::ClipPlane(p, eq) => crate::clip::clip_plane(ctx, *p, *eq),
        ListOp::AlphaFunc(f, r) => ctx.alpha_func(*f, *r),
        ListOp::ColorMask([r, g, b, a]) => ctx.color_mask(*r, *g, *b, *a),
        ListOp::CullFace(m) => ctx.cull_face(*m),
        ListOp::FrontFace(m) => ctx.front_face(*m),
        ListOp::PointSize(s) => ctx.point_size(*s),
        ListOp::LineWidth(w) => ctx.line_width(*w),
        ListOp::LineStipple(f, p) => ctx.line_stipple(*f, *p),
        ListOp::EdgeFlag(f) => ctx.edge_flag(*f),
        ListOp::PolygonStipple(p) => crate::stipple::set_pattern(ctx, *p),
        ListOp::PointParameter(op) => crate::points::point_parameter(ctx, op.clone()),
        ListOp::Clear(m) => ctx.clear(*m),
        ListOp::ClearColor([r, g, b, a]) => ctx.clear_color(*r, *g, *b, *a),
        ListOp::PushAttrib(m) => ctx.push_attrib(*m),
        ListOp::PopAttrib => ctx.pop_attrib(),
        ListOp::Viewport([x, y, w, h]) => ctx.viewport(*x, *y, *w, *h),
        ListOp::Scissor([x, y, w, h]) => ctx.scissor(*x, *y, *w, *h),
        ListOp::DepthRange(n, f) => ctx.depth_range(*n, *f),
        ListOp::ClearDepth(d) => ctx.clear_depth(*d),
        ListOp::Accum(op, v) => crate::accum::accum(ctx, *op, *v),
        ListOp::ClearAccum([r, g, b, a]) => crate::accum::clear_accum(ctx, *r, *g, *b, *a),
        ListOp::BeginQuery(t, id) => crate::queries::begin_query(ctx, *t, *id),
        ListOp::EndQuery(t) => crate::queries::end_query(ctx, *t),
        ListOp::PolygonMode(f, m) => ctx.polygon_mode(*f, *m),
        ListOp::Hint(t, m) => ctx.hint(*t, *m),
        ListOp::ActiveTexture(u) => ctx.active_texture(*u),
        ListOp::TexParameter(t, p, v, i) => crate::texparams::tex_parameter(ctx, *t, *p, v, *i),
        ListOp::TexEnv(t, p, v, i) => crate::texparams::tex_env(ctx, *t, *p, v, *i),
        ListOp::TexGen(c, p, v, i) => crate::texparams::tex_gen(ctx, *c, *p, v, *i),
        ListOp::TexImage2D(img) | ListOp::TexImage1D(img) => with_unpack(ctx, img.unpack, |ctx| {
            let o = &**img;
            crate::texcalls::tex_image_2d(
                ctx,
                matches!(op, ListOp::TexImage1D(_)),
                o.target,
                o.level,
                o.internal_or_x,
                o.size,
                o.border_or_y,
                o.format,
                o.ty,
                o.pixels.as_deref(),
            )
        }),
        ListOp::TexSubImage2D(img) | ListOp::TexSubImage1D(img) => with_unpack(ctx, img.unpack, |ctx| {
            let o = &**img;
            let px = o.pixels.as_deref().unwrap_or(&[]);
            crate::texcalls::tex_sub_image_2d(
                ctx,
                matches!(op, ListOp::TexSubImage1D(_)),
                o.target,
                o.level,
                (o.internal_or_x, o.border_or_y),
                o.size,
                o.format,
                o.ty,
                px,
            )
        }),
        ListOp::Compressed(o) => crate::compressed::replay(ctx, o),
        ListOp::CopyTexImage2D(t, lv, i, r, b) => crate::texcopy::copy_tex_image_2d(ctx, false, *t, *lv, *i, *r, *b),
        ListOp::CopyTexSubImage2D(t, lv, o, r) => crate::texcopy::copy_tex_sub_image_2d(ctx, false, *t, *lv, *o, *r),
        ListOp::CopyTexImage1D(t, lv, i, r, b) => crate::texcopy::copy_tex_image_2d(ctx, true, *t, *lv, *i, *r, *b),
        ListOp::CopyTexSubImage1D(t, lv, o, r) => crate::texcopy::copy_tex_sub_image_2d(ctx, true, *t, *lv, *o, *r),
        ListOp::Tex3D(op) => crate::tex3d::replay(ctx, op),
        ListOp::RasterPos([x, y, z]) => ctx.raster_pos3f(*x, *y, *z),
        ListOp::WindowPos(x, y) => ctx.window_pos2i(*x, *y),
        ListOp::DrawPixels(op) => with_unpack(ctx, op.unpack, |ctx| {
            let o = &**op;
            let px = o.pixels.as_deref().unwrap_or(&[]);
            crate::drawpix::draw_pixels_unpacked(ctx, o.size.0, o.size.1, o.format, o.ty, px)
        }),
        ListOp::Eval(op) => crate::eval::replay(ctx, op),
        ListOp::More(op) => crate::statemore::replay(ctx, op),
        ListOp::Select(op) => crate::select::replay(ctx, *op),
        ListOp::Conv(op) => crate::imaging::convolution_calls::replay(ctx, op),
    }
}

/// Runs `f` with the unpack state a pixel call had when it was compiled; its image is kept
/// in the host's byte order (`packed::host_order`), so UNPACK_SWAP_BYTES is off meanwhile.
fn with_unpack<B: Backend>(
    ctx: &mut GlContext<B>,
    unpack: crate::pixels::PixelStore,
    f: impl FnOnce(&mut GlContext<B>),
) {
    let saved = std::mem::replace(&mut ctx.textures.unpack, unpack);
    let saved_swap = std::mem::replace(&mut ctx.raster.pixel.swap_bytes[0], false);
    f(ctx);
    ctx.textures.unpack = saved;
    ctx.raster.pixel.swap_bytes[0] = saved_swap;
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
    // Names after every name in use (as Mesa picks them); none left: 0, as GL returns when
    // no block of `range` names is free.
    let l = &mut ctx.lists;
    let first = l.next.max(1);
    let Some(end) = first.checked_add(range as u32) else { return 0 };
    l.next = end;
    l.reserved.insert(first, end);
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
    ctx.lists.compiling = Some(Compiling {
        name: list,
        mode,
        list: List::default(),
        current: ctx.current,
        vertices: 0,
        first_set: [u64::MAX; ATTR_BITS],
        pending: Vec::new(),
        evaluated: Vec::new(),
        evals: Vec::new(),
    });
}

pub(crate) fn end_list<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() {
        return;
    }
    // A glBegin of the list still open: the list keeps it (and its vertices) open for a
    // later list or the caller to end, and ends without an error (as on Mesa: a glEnd
    // after it is then the error, COMPILE_AND_EXECUTE included).
    if let (Some(mode), true) = (ctx.immediate.mode, ctx.compiling()) {
        let verts = std::mem::take(&mut ctx.immediate.vertices);
        ctx.immediate.mode = None;
        ctx.immediate.materials.clear();
        if let Some(c) = ctx.lists.compiling.as_mut() {
            let set: Vec<AttrMask> = (0..verts.len() as u64).map(|i| c.set_at(c.vertices + i)).collect();
            c.vertices += verts.len() as u64;
            c.list.ops.push(ListOp::Begin(mode, verts, set));
        }
    }
    match ctx.lists.compiling.take() {
        Some(mut c) => {
            // Attribute calls of a glBegin that never reached glEnd are still the list's.
            let pending = std::mem::take(&mut c.pending);
            c.list.ops.extend(pending);
            if c.mode == gl::COMPILE {
                ctx.current = c.current;
            }
            let l = &mut ctx.lists;
            l.next = l.next.max(c.name.saturating_add(1));
            l.unreserve(c.name, c.name + 1);
            l.lists.insert(c.name, std::rc::Rc::new(c.list));
        }
        None => ctx.set_error(gl::INVALID_OPERATION),
    }
}

pub(crate) fn call_list<B: Backend>(ctx: &mut GlContext<B>, list: u32) {
    if ctx.record(|| ListOp::CallList(list)) {
        return;
    }
    if list == 0 {
        // Mesa: list 0 is no list name.
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if ctx.lists.replaying >= MAX_NESTING {
        return;
    }
    let Some(l) = ctx.lists.lists.get(&list).cloned() else { return };
    if ctx.lists.replaying == 0 {
        ctx.lists.executed = 0;
        ctx.lists.exhausted = false;
        ctx.lists.outer = list;
    }
    ctx.lists.replaying += 1;
    for (index, op) in l.ops.iter().enumerate() {
        let s = &mut ctx.lists;
        s.executed += 1;
        if s.executed > MAX_LIST_COMMANDS {
            if !s.exhausted {
                s.exhausted = true;
                let outer = s.outer;
                ctx.report(format_args!(
                    "glCallList({outer}): the list and the lists it calls exceed the budget of \
                     {MAX_LIST_COMMANDS} commands per glCallList; the rest of the call is skipped"
                ));
            }
            break;
        }
        // The one rule of GL 2.1 §2.6.3 for listed calls: executed inside the caller's
        // glBegin/glEnd, a call GL does not allow there records INVALID_OPERATION and does
        // nothing, whatever its own checks would say (they run only outside Begin/End).
        if ctx.immediate.mode.is_some() && !allowed_in_begin(op) {
            not_in_begin(ctx);
            continue;
        }
        match op {
            ListOp::Draw(mode, verts, set)
                if crate::lists_compiled::draw(ctx, &l.compiled, index, *mode, verts, set) => {}
            _ => replay(ctx, op),
        }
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
    let end = list.saturating_add(range as u32);
    let l = &mut ctx.lists;
    // A huge range is cut from the lists that exist, not walked name by name.
    if (range as usize) < l.lists.len() {
        for n in list..end {
            l.lists.remove(&n);
        }
    } else {
        l.lists.retain(|&n, _| n < list || n >= end);
    }
    l.unreserve(list, end);
}

pub(crate) fn is_list<B: Backend>(ctx: &mut GlContext<B>, list: u32) -> bool {
    if ctx.in_begin() {
        return false;
    }
    ctx.lists.lists.contains_key(&list) || ctx.lists.is_reserved(list)
}

/// glCallLists (GL 2.1 §5.4; Mesa's order: type, then `n`). Compiled unchecked.
pub(crate) fn call_lists<B: Backend>(ctx: &mut GlContext<B>, n: i32, ty: GLenum, lists: &[u8]) {
    let t = crate::enums::ListNameType::try_from(ty);
    let want = t.map_or(0, |t| t.bytes()).saturating_mul(n.max(0) as usize);
    if ctx.record(|| ListOp::CallLists(n, ty, lists[..want.min(lists.len())].to_vec())) {
        return;
    }
    let Ok(t) = t else { return ctx.set_error(gl::INVALID_ENUM) };
    if n < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let names = t.decode(n as usize, lists);
    if names.len() < n as usize {
        ctx.report(format_args!("glCallLists({n}): only {} names given; the rest are not called", names.len()));
    }
    run_lists(ctx, &names)
}

/// Executes `names` + GL_LIST_BASE; name 0 and names without a list do nothing.
fn run_lists<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    for &id in names {
        let list = ctx.lists.base.wrapping_add(id);
        // As a nested call: the lists' commands are not recorded again (compile-and-execute).
        if list != 0 && ctx.lists.lists.contains_key(&list) {
            let outer = ctx.lists.replaying;
            ctx.lists.replaying = outer.max(1);
            if outer == 0 {
                ctx.lists.executed = 0;
                ctx.lists.exhausted = false;
                ctx.lists.outer = list;
            }
            call_list(ctx, list);
            ctx.lists.replaying = outer;
        }
    }
}

/// glListBase (compiled into lists).
pub(crate) fn list_base<B: Backend>(ctx: &mut GlContext<B>, base: u32) {
    if ctx.record(|| ListOp::ListBase(base)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    ctx.lists.base = base;
}
