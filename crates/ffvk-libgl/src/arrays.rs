//! Client-side vertex arrays with C semantics: gl*Pointer keeps the raw pointer, and each
//! draw reads the elements it uses from the program's memory *at draw time*, converting
//! them into the packed float arrays the [`Gl`] trait takes.

use ffvk::{gl, ArrayData, Gl};

/// Texture units whose coordinate arrays are tracked.
pub const UNITS: usize = 8;

/// One array as the program described it.
#[derive(Clone, Copy, Debug)]
pub struct Array {
    size: usize,
    ty: u32,
    stride: usize,
    ptr: *const u8,
    /// The pointer is an offset into the ARRAY_BUFFER bound at the call: ffvk reads it.
    in_buffer: bool,
}

/// Which arrays exist and are enabled.
#[derive(Clone, Debug, Default)]
pub struct ClientArrays {
    vertex: Option<Array>,
    normal: Option<Array>,
    color: Option<Array>,
    tex: [Option<Array>; UNITS],
    /// GL 1.4 secondary colour and fog coordinate arrays.
    secondary: Option<Array>,
    fog_coord: Option<Array>,
    edge_flag: Option<Array>,
    on_secondary: bool,
    on_fog_coord: bool,
    on_edge_flag: bool,
    on_vertex: bool,
    on_normal: bool,
    on_color: bool,
    on_tex: [bool; UNITS],
    /// Client-active texture unit (index).
    pub unit: usize,
    /// GL_ARRAY_BUFFER_BINDING (pointers are offsets while it is not 0).
    pub array_buffer: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING (index pointers are offsets while it is not 0).
    pub element_buffer: u32,
    /// GL_PIXEL_PACK_BUFFER_BINDING (glReadPixels' pointer is an offset while not 0).
    pub pack_buffer: u32,
    /// GL_PIXEL_UNPACK_BUFFER_BINDING (image pointers are offsets while not 0).
    pub unpack_buffer: u32,
}

/// Bytes per component, or `None` for a type arrays cannot hold.
fn comp_size(ty: u32) -> Option<usize> {
    Some(match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT => 2,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT => 4,
        gl::DOUBLE => 8,
        _ => return None,
    })
}

/// Which array a pointer call sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// glVertexPointer.
    Vertex,
    /// glNormalPointer.
    Normal,
    /// glColorPointer.
    Color,
    /// glTexCoordPointer (client-active unit).
    TexCoord,
    /// glSecondaryColorPointer.
    Secondary,
    /// glFogCoordPointer.
    FogCoord,
    /// glEdgeFlagPointer (GLboolean bytes).
    EdgeFlag,
}

impl ClientArrays {
    /// gl*Pointer: validates as GL does and stores the pointer; returns the GL error.
    pub fn set(&mut self, kind: Kind, size: i32, ty: u32, stride: i32, ptr: *const u8) -> u32 {
        let sizes = match kind {
            Kind::Vertex => 2..=4,
            Kind::Normal => 3..=3,
            Kind::Color => 3..=4,
            Kind::TexCoord => 1..=4,
            Kind::Secondary => 3..=4,
            Kind::FogCoord | Kind::EdgeFlag => 1..=1,
        };
        let ty_ok = match kind {
            Kind::Vertex | Kind::TexCoord => matches!(ty, gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE),
            Kind::Normal => matches!(ty, gl::BYTE | gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE),
            Kind::Color | Kind::Secondary => comp_size(ty).is_some(),
            Kind::FogCoord => matches!(ty, gl::FLOAT | gl::DOUBLE),
            Kind::EdgeFlag => ty == gl::UNSIGNED_BYTE,
        };
        if !sizes.contains(&size) || stride < 0 {
            return gl::INVALID_VALUE;
        }
        if !ty_ok {
            return gl::INVALID_ENUM;
        }
        let a =
            Some(Array { size: size as usize, ty, stride: stride as usize, ptr, in_buffer: self.array_buffer != 0 });
        match kind {
            Kind::Vertex => self.vertex = a,
            Kind::Normal => self.normal = a,
            Kind::Color => self.color = a,
            Kind::Secondary => self.secondary = a,
            Kind::FogCoord => self.fog_coord = a,
            Kind::EdgeFlag => self.edge_flag = a,
            Kind::TexCoord => {
                if let Some(t) = self.tex.get_mut(self.unit) {
                    *t = a
                }
            }
        }
        gl::NO_ERROR
    }

    /// glEnable/DisableClientState bookkeeping (the call is forwarded to ffvk too).
    pub fn set_enabled(&mut self, array: u32, on: bool) {
        match array {
            gl::VERTEX_ARRAY => self.on_vertex = on,
            gl::NORMAL_ARRAY => self.on_normal = on,
            gl::COLOR_ARRAY => self.on_color = on,
            gl::SECONDARY_COLOR_ARRAY => self.on_secondary = on,
            gl::FOG_COORDINATE_ARRAY => self.on_fog_coord = on,
            gl::EDGE_FLAG_ARRAY => self.on_edge_flag = on,
            gl::TEXTURE_COORD_ARRAY => {
                if let Some(t) = self.on_tex.get_mut(self.unit) {
                    *t = on
                }
            }
            _ => {}
        }
    }

    fn enabled(&self) -> impl Iterator<Item = (Kind, usize, Array)> + '_ {
        let fixed = [(self.on_vertex, Kind::Vertex, self.vertex), (self.on_normal, Kind::Normal, self.normal)];
        let fixed = fixed.into_iter().chain([
            (self.on_color, Kind::Color, self.color),
            (self.on_secondary, Kind::Secondary, self.secondary),
            (self.on_fog_coord, Kind::FogCoord, self.fog_coord),
            (self.on_edge_flag, Kind::EdgeFlag, self.edge_flag),
        ]);
        let fixed = fixed.filter_map(|(on, k, a)| Some((k, 0, a.filter(|_| on)?)));
        let tex = (0..UNITS).filter_map(|u| Some((Kind::TexCoord, u, self.tex[u].filter(|_| self.on_tex[u])?)));
        // Arrays in buffer objects are ffvk's to read.
        fixed.chain(tex).filter(|(_, _, a)| !a.in_buffer)
    }

    /// glGetPointerv for the four arrays kept here (None: another pname).
    pub fn pointer_of(&self, pname: u32) -> Option<*const u8> {
        let a = match pname {
            gl::VERTEX_ARRAY_POINTER => self.vertex,
            gl::NORMAL_ARRAY_POINTER => self.normal,
            gl::COLOR_ARRAY_POINTER => self.color,
            gl::TEXTURE_COORD_ARRAY_POINTER => self.tex.get(self.unit).copied().flatten(),
            gl::SECONDARY_COLOR_ARRAY_POINTER => self.secondary,
            gl::FOG_COORDINATE_ARRAY_POINTER => self.fog_coord,
            gl::EDGE_FLAG_ARRAY_POINTER => self.edge_flag,
            _ => return None,
        };
        Some(a.map_or(std::ptr::null(), |a| a.ptr))
    }

    /// Whether an enabled array reads a buffer object.
    pub fn buffer_enabled(&self) -> bool {
        let fixed = [
            (self.on_vertex, self.vertex),
            (self.on_normal, self.normal),
            (self.on_color, self.color),
            (self.on_secondary, self.secondary),
            (self.on_fog_coord, self.fog_coord),
            (self.on_edge_flag, self.edge_flag),
        ];
        let tex = (0..UNITS).map(|u| (self.on_tex[u], self.tex[u]));
        fixed.into_iter().chain(tex).any(|(on, a)| on && a.is_some_and(|a| a.in_buffer))
    }

    /// GL 2.1 §2.9: a deleted buffer's name leaves every binding it had.
    pub fn forget_buffer(&mut self, deleted: &[u32]) {
        if deleted.contains(&self.array_buffer) {
            self.array_buffer = 0;
        }
        for b in [&mut self.element_buffer, &mut self.pack_buffer, &mut self.unpack_buffer] {
            if deleted.contains(b) {
                *b = 0;
            }
        }
    }

    /// Whether an enabled array has a NULL pointer (a draw would read address 0).
    pub fn null_enabled(&self) -> bool {
        self.enabled().any(|(_, _, a)| a.ptr.is_null())
    }

    /// Hands ffvk the first `n` elements of every enabled array, read now.
    pub fn upload(&self, g: &mut dyn Gl, n: usize) {
        for (kind, unit, a) in self.enabled() {
            let data: Vec<f32> = (0..n).flat_map(|i| element(&a, i, normalised(kind))).collect();
            let size = a.size as i32;
            match kind {
                Kind::Vertex => g.vertex_pointer(size, 0, &data),
                Kind::Normal => g.normal_pointer(0, &data),
                Kind::Color => g.color_pointer(size, 0, &data),
                Kind::TexCoord => {
                    g.client_active_texture(gl::TEXTURE0 + unit as u32);
                    g.tex_coord_pointer(size, 0, &data);
                }
                Kind::EdgeFlag => {
                    let b: Vec<u8> = data.iter().map(|&f| u8::from(f != 0.0)).collect();
                    g.edge_flag_pointer_data(0, ArrayData::Client(&b))
                }
                Kind::Secondary | Kind::FogCoord => {
                    let b: Vec<u8> = data.iter().flat_map(|f| f.to_ne_bytes()).collect();
                    let b = ArrayData::Client(&b);
                    if kind == Kind::Secondary {
                        g.secondary_color_pointer_data(size, gl::FLOAT, 0, b)
                    } else {
                        g.fog_coord_pointer_data(gl::FLOAT, 0, b)
                    }
                }
            }
        }
        g.client_active_texture(gl::TEXTURE0 + self.unit as u32);
    }

    /// glArrayElement: the element's attributes as immediate-mode calls, vertex last.
    pub fn array_element(&self, g: &mut dyn Gl, i: usize) {
        let mut vertex = None;
        for (kind, unit, a) in self.enabled() {
            let v = element(&a, i, normalised(kind));
            match (kind, v.as_slice()) {
                (Kind::Vertex, _) => vertex = Some(v),
                (Kind::Normal, [x, y, z]) => g.normal3f(*x, *y, *z),
                (Kind::Color, [r, gg, b]) => g.color3f(*r, *gg, *b),
                (Kind::Color, [r, gg, b, al]) => g.color4f(*r, *gg, *b, *al),
                (Kind::Secondary, [r, gg, b, ..]) => g.secondary_color3f(*r, *gg, *b),
                (Kind::FogCoord, [f]) => g.fog_coord_f(*f),
                (Kind::EdgeFlag, [e]) => g.edge_flag(*e != 0.0),
                (Kind::TexCoord, c) => {
                    let mut t = [0.0, 0.0, 0.0, 1.0];
                    t[..c.len()].copy_from_slice(c);
                    g.multi_tex_coord4f(gl::TEXTURE0 + unit as u32, t[0], t[1], t[2], t[3]);
                }
                _ => {}
            }
        }
        match vertex.as_deref() {
            Some([x, y]) => g.vertex2f(*x, *y),
            Some([x, y, z]) => g.vertex3f(*x, *y, *z),
            Some([x, y, z, w]) => g.vertex4f(*x, *y, *z, *w),
            _ => {}
        }
    }
}

/// Whether integer components of `kind` are normalised (colours and normals).
fn normalised(kind: Kind) -> bool {
    matches!(kind, Kind::Normal | Kind::Color | Kind::Secondary)
}

/// Element `i` of `a` as floats; integer colours and normals are normalised as GL does.
fn element(a: &Array, i: usize, normalise: bool) -> Vec<f32> {
    let comp = comp_size(a.ty).unwrap_or(4);
    let stride = if a.stride == 0 { comp * a.size } else { a.stride };
    (0..a.size)
        .map(|c| {
            let at = a.ptr.wrapping_add(i * stride + c * comp);
            // SAFETY: GL's contract: the program keeps every element a draw uses readable at
            // the pointer it gave (this is the draw-time read C GL performs); unaligned
            // layouts are allowed, hence read_unaligned.
            let x: f64 = unsafe {
                match a.ty {
                    gl::FLOAT => f64::from(at.cast::<f32>().read_unaligned()),
                    gl::DOUBLE => at.cast::<f64>().read_unaligned(),
                    gl::BYTE => f64::from(at.cast::<i8>().read_unaligned()),
                    gl::UNSIGNED_BYTE => f64::from(at.read_unaligned()),
                    gl::SHORT => f64::from(at.cast::<i16>().read_unaligned()),
                    gl::UNSIGNED_SHORT => f64::from(at.cast::<u16>().read_unaligned()),
                    gl::INT => f64::from(at.cast::<i32>().read_unaligned()),
                    _ => f64::from(at.cast::<u32>().read_unaligned()),
                }
            };
            let x = if normalise { ffvk_gl::pixels::normalize_int(a.ty, x) } else { x };
            x as f32
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_read_with_stride_type_and_normalisation() {
        // Interleaved {u8 rgba, f32 xyz}: 16-byte stride.
        let mut mem = [0u8; 32];
        mem[0..4].copy_from_slice(&[255, 0, 51, 255]);
        mem[4..16].copy_from_slice(&[1.0f32, 2.0, 3.0].map(f32::to_ne_bytes).concat());
        mem[20..32].copy_from_slice(&[4.0f32, 5.0, 6.0].map(f32::to_ne_bytes).concat());
        let pos = Array { size: 3, ty: gl::FLOAT, stride: 16, ptr: mem[4..].as_ptr(), in_buffer: false };
        assert_eq!(element(&pos, 1, false), vec![4.0, 5.0, 6.0]);
        let col = Array { size: 4, ty: gl::UNSIGNED_BYTE, stride: 16, ptr: mem.as_ptr(), in_buffer: false };
        assert_eq!(element(&col, 0, true), vec![1.0, 0.0, 0.2, 1.0]);
    }

    #[test]
    fn pointer_calls_validate_like_gl() {
        let mut a = ClientArrays::default();
        let p = std::ptr::null();
        assert_eq!(a.set(Kind::Vertex, 1, gl::FLOAT, 0, p), gl::INVALID_VALUE);
        assert_eq!(a.set(Kind::Vertex, 3, gl::FLOAT, -4, p), gl::INVALID_VALUE);
        assert_eq!(a.set(Kind::Vertex, 3, gl::UNSIGNED_BYTE, 0, p), gl::INVALID_ENUM);
        assert_eq!(a.set(Kind::Color, 4, gl::UNSIGNED_BYTE, 0, p), gl::NO_ERROR);
        // An enabled array with a NULL pointer is caught before any read.
        a.set_enabled(gl::COLOR_ARRAY, true);
        assert!(a.null_enabled());
        a.set_enabled(gl::COLOR_ARRAY, false);
        assert!(!a.null_enabled());
    }
}
