//! Copies of the client vertex arrays GL points at.
//!
//! GL keeps the *pointer* passed to `gl*Pointer` and dereferences it at draw time, while
//! the trait's slices die when the call returns; RefGl therefore owns a copy per array
//! (and per client texture unit) and hands GL the copy's address. A copy is replaced only
//! once GL has accepted the new pointer, so GL never holds a pointer to freed memory.

/// Which fixed-function array a copy feeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ArrayKind {
    Vertex,
    Normal,
    Color,
    /// Texture coordinates of the given client texture unit (0-based).
    TexCoord(usize),
    /// GL_SECONDARY_COLOR_ARRAY (GL 1.4).
    Secondary,
    /// GL_FOG_COORDINATE_ARRAY (GL 1.4).
    FogCoord,
    /// GL_EDGE_FLAG_ARRAY.
    EdgeFlag,
}

/// One owned array and the layout GL was told about, or the marker of an array that
/// reads a buffer object (GL owns that memory; draws are not bounds-checked here —
/// llvmpipe's vertex fetch clamps to the buffer's size).
#[derive(Clone, Debug)]
pub(crate) struct ClientArray {
    /// Shared, so that a glPushClientAttrib snapshot keeps alive the memory GL points at
    /// again after glPopClientAttrib.
    data: std::rc::Rc<[u8]>,
    /// Bytes of one element.
    elem: usize,
    stride: i32,
    in_buffer: bool,
}

impl ClientArray {
    /// Copies FLOAT `data` for use with `size` floats per vertex and a byte `stride`.
    #[cfg(test)]
    pub(crate) fn new(size: i32, stride: i32, data: &[f32]) -> Self {
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
        Self::from_bytes(usize::try_from(size).unwrap_or(0) * 4, stride, &bytes)
    }

    /// Copies `data`, elements of `elem` bytes `stride` bytes apart.
    pub(crate) fn from_bytes(elem: usize, stride: i32, data: &[u8]) -> Self {
        ClientArray { data: data.into(), elem, stride, in_buffer: false }
    }

    /// An array that reads the bound ARRAY_BUFFER.
    pub(crate) fn in_buffer() -> Self {
        ClientArray { data: std::rc::Rc::new([]), elem: 0, stride: 0, in_buffer: true }
    }

    /// Address handed to GL; stays valid while `self` lives (the heap block never moves).
    pub(crate) fn ptr(&self) -> *const u8 {
        self.data.as_ptr()
    }

    /// How many whole vertices GL can read from the copy without running past its end.
    pub(crate) fn vertex_capacity(&self) -> usize {
        if self.in_buffer {
            return usize::MAX;
        }
        let elem = self.elem;
        let stride = match usize::try_from(self.stride) {
            Ok(0) | Err(_) => elem,
            Ok(s) => s,
        };
        let bytes = self.data.len();
        if elem == 0 || bytes < elem {
            0
        } else {
            // stride is never 0 here (0 means tightly packed: `elem`).
            (bytes - elem).checked_div(stride).map_or(usize::MAX, |n| n + 1)
        }
    }
}

/// Whether GL will accept a FLOAT array of this layout (GL 2.1 §2.8): GL rejects bad sizes
/// and negative strides with INVALID_VALUE and keeps its previous pointer.
pub(crate) fn gl_accepts(kind: ArrayKind, size: i32, stride: i32) -> bool {
    let size_ok = match kind {
        ArrayKind::Vertex => (2..=4).contains(&size),
        ArrayKind::Normal => size == 3,
        ArrayKind::Color => (3..=4).contains(&size),
        ArrayKind::TexCoord(_) => (1..=4).contains(&size),
        ArrayKind::Secondary => (3..=4).contains(&size),
        ArrayKind::FogCoord | ArrayKind::EdgeFlag => size == 1,
    };
    size_ok && stride >= 0
}

/// All owned arrays.
#[derive(Clone, Debug, Default)]
pub(crate) struct ClientArrays {
    vertex: Option<ClientArray>,
    normal: Option<ClientArray>,
    color: Option<ClientArray>,
    tex_coords: Vec<Option<ClientArray>>,
    /// The colour-index array (never read by draws in RGBA mode, but GL points at it).
    pub(crate) index: Option<ClientArray>,
    secondary: Option<ClientArray>,
    fog_coord: Option<ClientArray>,
    edge_flag: Option<ClientArray>,
}

impl ClientArrays {
    /// The copy GL currently points at for `kind`, if any.
    pub(crate) fn get(&self, kind: ArrayKind) -> Option<&ClientArray> {
        match kind {
            ArrayKind::Vertex => self.vertex.as_ref(),
            ArrayKind::Normal => self.normal.as_ref(),
            ArrayKind::Color => self.color.as_ref(),
            ArrayKind::TexCoord(unit) => self.tex_coords.get(unit).and_then(Option::as_ref),
            ArrayKind::Secondary => self.secondary.as_ref(),
            ArrayKind::FogCoord => self.fog_coord.as_ref(),
            ArrayKind::EdgeFlag => self.edge_flag.as_ref(),
        }
    }

    /// Records that GL now points at `array` for `kind`, freeing the previous copy.
    pub(crate) fn set(&mut self, kind: ArrayKind, array: ClientArray) {
        let slot = match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::TexCoord(unit) => {
                if self.tex_coords.len() <= unit {
                    self.tex_coords.resize_with(unit + 1, || None);
                }
                &mut self.tex_coords[unit]
            }
            ArrayKind::Secondary => &mut self.secondary,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
        };
        *slot = Some(array);
    }

    /// Removes and returns `kind`'s copy.
    pub(crate) fn take(&mut self, kind: ArrayKind) -> Option<ClientArray> {
        match kind {
            ArrayKind::Vertex => self.vertex.take(),
            ArrayKind::Normal => self.normal.take(),
            ArrayKind::Color => self.color.take(),
            ArrayKind::TexCoord(unit) => self.tex_coords.get_mut(unit).and_then(Option::take),
            ArrayKind::Secondary => self.secondary.take(),
            ArrayKind::FogCoord => self.fog_coord.take(),
            ArrayKind::EdgeFlag => self.edge_flag.take(),
        }
    }

    /// Whether every copy held (enabled or not: GL cannot be asked inside glBegin/glEnd)
    /// covers `vertices` vertices.
    pub(crate) fn all_cover(&self, vertices: usize) -> bool {
        let fixed = [&self.vertex, &self.normal, &self.color, &self.secondary, &self.fog_coord, &self.edge_flag];
        let fixed = fixed.into_iter();
        fixed.chain(self.tex_coords.iter()).flatten().all(|a| a.vertex_capacity() >= vertices)
    }

    /// Vertices available from `kind`'s copy (0 when GL has no pointer from us).
    pub(crate) fn capacity(&self, kind: ArrayKind) -> usize {
        self.get(kind).map_or(0, ClientArray::vertex_capacity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capacity_honours_stride() {
        assert_eq!(ClientArray::new(3, 0, &[0.0; 9]).vertex_capacity(), 3);
        // Interleaved xyz + rgb: 24-byte stride, last vertex needs only its 12 bytes.
        assert_eq!(ClientArray::new(3, 24, &[0.0; 15]).vertex_capacity(), 3);
        assert_eq!(ClientArray::new(4, 0, &[0.0; 3]).vertex_capacity(), 0);
        assert_eq!(ClientArray::new(2, 0, &[]).vertex_capacity(), 0);
    }

    #[test]
    fn acceptance() {
        assert!(gl_accepts(ArrayKind::Vertex, 3, 0));
        assert!(!gl_accepts(ArrayKind::Vertex, 1, 0));
        assert!(!gl_accepts(ArrayKind::Color, 4, -4));
        assert!(gl_accepts(ArrayKind::TexCoord(2), 1, 8));
    }
}
