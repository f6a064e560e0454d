//! GL 1.5 buffer objects and vertex-array completeness against real GL (llvmpipe):
//! vertex arrays as offsets into ARRAY_BUFFERs (bound per array at pointer time), indices
//! from ELEMENT_ARRAY_BUFFERs, glBufferSubData and glMapBuffer between draws, every array
//! type GL allows (integer colours and normals normalised), the 14 interleaved formats,
//! glArrayElement, glMultiDraw*, glDrawRangeElements, glRect, glCallLists with every
//! name type and glListBase, each image with a negative control; and the errors, glGet
//! values, glGetString and glGetPointerv of these calls as llvmpipe's.

use std::cell::RefCell;

use ffvk::{gl, ArrayData, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

fn bytes_f32(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// Interleaved xyz FLOAT + rgba UNSIGNED_BYTE vertices of `quads` window-space quads.
fn vertex_block(quads: &[([f32; 4], [u8; 4])]) -> Vec<u8> {
    let mut out = Vec::new();
    for &([x0, y0, x1, y1], c) in quads {
        for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
            out.extend(bytes_f32(&[x, y, 0.0]));
            out.extend(c);
        }
    }
    out
}

/// A VBO of interleaved positions and colours drawn through offsets, an IBO, a
/// glBufferSubData between draws and a second buffer bound for the colours only.
fn vbo_scene(use_buffers: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let quads = [
            ([8.0, 8.0, 40.0, 40.0], [255, 40, 40, 255]),
            ([48.0, 8.0, 80.0, 40.0], [40, 255, 40, 255]),
            ([88.0, 8.0, 120.0, 40.0], [40, 40, 255, 255]),
        ];
        let block = vertex_block(&quads);
        let idx: Vec<u8> = (0u16..12).flat_map(|i| i.to_ne_bytes()).collect();
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        if use_buffers {
            let b = g.gen_buffers(3);
            g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
            g.buffer_data(gl::ARRAY_BUFFER, block.len() as isize, Some(&block), gl::STATIC_DRAW);
            g.vertex_pointer_data(3, gl::FLOAT, 16, ArrayData::Offset(0));
            g.color_pointer_data(4, gl::UNSIGNED_BYTE, 16, ArrayData::Offset(12));
            g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, b[1]);
            g.buffer_data(gl::ELEMENT_ARRAY_BUFFER, idx.len() as isize, Some(&idx), gl::STATIC_DRAW);
            // Unbinding ARRAY_BUFFER keeps the arrays reading b[0] (bound at pointer time).
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
            g.draw_elements_data(gl::QUADS, 12, gl::UNSIGNED_SHORT, ArrayData::Offset(0));
            // Move the three quads up through glBufferSubData: the next draw reads the new data.
            g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
            let moved: Vec<_> =
                quads.iter().map(|&([x0, y0, x1, y1], c)| ([x0, y0 + 44.0, x1, y1 + 44.0], c)).collect();
            g.buffer_sub_data(gl::ARRAY_BUFFER, 0, &vertex_block(&moved));
            // Colours from a second buffer, mapped WRITE_ONLY and filled, drawn from the
            // second quad on (an offset in glDrawElements' index buffer).
            g.bind_buffer(gl::ARRAY_BUFFER, b[2]);
            g.buffer_data(gl::ARRAY_BUFFER, 48, None, gl::DYNAMIC_DRAW);
            if let Some(mut m) = g.map_buffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY) {
                for (i, px) in m.chunks_exact_mut(4).enumerate() {
                    px.copy_from_slice(&[255, (i * 20) as u8, 200, 255]);
                }
                g.unmap_buffer(gl::ARRAY_BUFFER, Some(&m));
            }
            g.color_pointer_data(4, gl::UNSIGNED_BYTE, 0, ArrayData::Offset(0));
            g.draw_elements_data(gl::QUADS, 8, gl::UNSIGNED_SHORT, ArrayData::Offset(8));
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
            g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
            g.delete_buffers(&b);
        } else {
            // Control: the same first draw from client memory, nothing after it.
            g.vertex_pointer_data(3, gl::FLOAT, 16, ArrayData::Client(&block));
            g.color_pointer_data(4, gl::UNSIGNED_BYTE, 16, ArrayData::Client(&block[12..]));
            g.draw_elements_data(gl::QUADS, 12, gl::UNSIGNED_SHORT, ArrayData::Client(&idx));
        }
        g.disable_client_state(gl::VERTEX_ARRAY);
        g.disable_client_state(gl::COLOR_ARRAY);
    }
}

#[test]
fn vbo_offsets_sub_data_and_map() {
    judge("vbo_offsets_sub_data_and_map", W, H, Tolerance::DEFAULT, &vbo_scene(true), &vbo_scene(false));
}

/// Native bytes of `v` as `ty`.
fn encode(ty: u32, v: &[f64]) -> Vec<u8> {
    v.iter()
        .flat_map(|&x| match ty {
            gl::BYTE => vec![x as i8 as u8],
            gl::UNSIGNED_BYTE => vec![x as u8],
            gl::SHORT => (x as i16).to_ne_bytes().to_vec(),
            gl::UNSIGNED_SHORT => (x as u16).to_ne_bytes().to_vec(),
            gl::INT => (x as i32).to_ne_bytes().to_vec(),
            gl::UNSIGNED_INT => (x as u32).to_ne_bytes().to_vec(),
            gl::FLOAT => (x as f32).to_ne_bytes().to_vec(),
            _ => x.to_ne_bytes().to_vec(),
        })
        .collect()
}

const COLOR_TYPES: [(u32, f64); 8] = [
    (gl::BYTE, 127.0),
    (gl::UNSIGNED_BYTE, 255.0),
    (gl::SHORT, 32767.0),
    (gl::UNSIGNED_SHORT, 65535.0),
    (gl::INT, 2147483647.0),
    (gl::UNSIGNED_INT, 4294967295.0),
    (gl::FLOAT, 1.0),
    (gl::DOUBLE, 1.0),
];

/// One column per colour type (normalised), vertices in SHORT/INT/DOUBLE, lit quads with
/// BYTE/SHORT/INT normals, and texture coordinates of INT and DOUBLE over a checker.
fn types_scene(normalised: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        let vtypes = [gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE];
        for (i, &(ty, max)) in COLOR_TYPES.iter().enumerate() {
            let x0 = 4.0 + 15.0 * i as f64;
            let verts = [x0, 4.0, x0 + 12.0, 4.0, x0 + 12.0, 40.0, x0, 40.0];
            let vt = vtypes[i % 4];
            g.vertex_pointer_data(2, vt, 0, ArrayData::Client(&encode(vt, &verts)));
            // A different fraction of full scale per channel and vertex; signed types get
            // a negative red that GL clamps.
            let scale = if normalised { max } else { 1.0 };
            let cols: Vec<f64> = (0..4)
                .flat_map(|v| [0.9 - 0.2 * v as f64, 0.3 + 0.15 * v as f64, 0.6, 1.0])
                .map(|c| (c * scale).floor())
                .collect();
            g.color_pointer_data(4, ty, 0, ArrayData::Client(&encode(ty, &cols)));
            g.draw_arrays(gl::QUADS, 0, 4);
        }
        g.disable_client_state(gl::COLOR_ARRAY);
        // Lit quads: normals of BYTE, SHORT, INT (normalised) and DOUBLE.
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
        g.enable_client_state(gl::NORMAL_ARRAY);
        for (i, &(ty, max)) in
            [(gl::BYTE, 127.0), (gl::SHORT, 32767.0), (gl::INT, 2147483647.0), (gl::DOUBLE, 1.0)].iter().enumerate()
        {
            let x0 = 4.0 + 30.0 * i as f64;
            let verts = [x0, 48.0, x0 + 26.0, 48.0, x0 + 26.0, 70.0, x0, 70.0];
            g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&encode(gl::FLOAT, &verts)));
            let scale = if normalised { max } else { 1.0 };
            let ns: Vec<f64> =
                (0..4).flat_map(|v| [0.2 * v as f64 - 0.3, 0.4, 0.8]).map(|c| (c * scale).round()).collect();
            g.normal_pointer_data(ty, 0, ArrayData::Client(&encode(ty, &ns)));
            g.draw_arrays(gl::QUADS, 0, 4);
        }
        g.disable_client_state(gl::NORMAL_ARRAY);
        g.disable(gl::LIGHTING);
        // Textured quads: INT and DOUBLE texture coordinates (3 components: r unused).
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        let checker: Vec<u8> = (0..16)
            .flat_map(|i| if (i % 4 + i / 4) % 2 == 0 { [250, 250, 250, 255] } else { [30, 90, 200, 255] })
            .collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&checker));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_2D);
        g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
        for (i, &ty) in [gl::INT, gl::DOUBLE, gl::SHORT].iter().enumerate() {
            let x0 = 4.0 + 40.0 * i as f64;
            let verts = [x0, 74.0, x0 + 36.0, 74.0, x0 + 36.0, 92.0, x0, 92.0];
            g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&encode(gl::FLOAT, &verts)));
            let k = if normalised { 2.0 } else { 1.0 };
            let tc = [0.0, 0.0, 0.0, k, 0.0, 0.0, k, k, 0.0, 0.0, k, 0.0];
            g.tex_coord_pointer_data(3, ty, 0, ArrayData::Client(&encode(ty, &tc)));
            g.draw_arrays(gl::QUADS, 0, 4);
        }
        g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
        g.disable(gl::TEXTURE_2D);
        g.disable_client_state(gl::VERTEX_ARRAY);
    }
}

#[test]
fn every_array_type() {
    judge("every_array_type", W, H, Tolerance::DEFAULT, &types_scene(true), &types_scene(false));
}

const FORMATS: [u32; 14] = [
    gl::V2F,
    gl::V3F,
    gl::C4UB_V2F,
    gl::C4UB_V3F,
    gl::C3F_V3F,
    gl::N3F_V3F,
    gl::C4F_N3F_V3F,
    gl::T2F_V3F,
    gl::T4F_V4F,
    gl::T2F_C4UB_V3F,
    gl::T2F_C3F_V3F,
    gl::T2F_N3F_V3F,
    gl::T2F_C4F_N3F_V3F,
    gl::T4F_C4F_N3F_V4F,
];

/// The block of one interleaved format for the quad (x0,y0)-(x1,y1), with `pad` bytes
/// after each vertex (a stride beyond the packed one).
fn interleaved_block(format: u32, q: [f32; 4], pad: usize) -> Vec<u8> {
    let l = ffvk_gl::enums::InterleavedFormat::try_from(format).unwrap().layout();
    let mut out = Vec::new();
    for (k, (x, y, s, t)) in
        [(q[0], q[1], 0.0, 0.0), (q[2], q[1], 1.0, 0.0), (q[2], q[3], 1.0, 1.0), (q[0], q[3], 0.0, 1.0)]
            .into_iter()
            .enumerate()
    {
        let tc = [s, t, 0.0, 1.0];
        out.extend(bytes_f32(&tc[..l.tex]));
        let c = [0.2 + 0.2 * k as f32, 0.9 - 0.2 * k as f32, 0.5, 1.0];
        if l.color_ubyte {
            out.extend(c.map(|v| (v * 255.0) as u8));
        } else {
            out.extend(bytes_f32(&c[..l.color]));
        }
        if l.normal {
            out.extend(bytes_f32(&[0.0, 0.0, 1.0]));
        }
        let v = [x, y, 0.0, 1.0];
        out.extend(bytes_f32(&v[..l.vertex]));
        out.extend(std::iter::repeat_n(0u8, pad));
    }
    out
}

/// Each format in its own cell (textured where it has coordinates), half of them with a
/// padded stride, half of them from a buffer object.
fn interleaved_scene(formats: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        let checker: Vec<u8> =
            (0..4).flat_map(|i| if i % 3 == 0 { [255, 255, 255, 255] } else { [200, 60, 60, 255] }).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&checker));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_2D);
        let buf = g.gen_buffers(1)[0];
        for (i, &f) in FORMATS.iter().enumerate() {
            let (cx, cy) = ((i % 5) as f32 * 25.0 + 3.0, (i / 5) as f32 * 30.0 + 4.0);
            let q = [cx, cy, cx + 20.0, cy + 24.0];
            let f = if formats { f } else { gl::V2F };
            let pad = if i % 2 == 0 { 0 } else { 8 };
            let block = interleaved_block(f, q, pad);
            let packed = ffvk_gl::enums::InterleavedFormat::try_from(f).unwrap().layout().offsets().3;
            let stride = if pad == 0 { 0 } else { (packed + pad) as i32 };
            if i % 4 < 2 {
                g.interleaved_arrays(f, stride, ArrayData::Client(&block));
            } else {
                g.bind_buffer(gl::ARRAY_BUFFER, buf);
                g.buffer_data(gl::ARRAY_BUFFER, block.len() as isize, Some(&block), gl::STREAM_DRAW);
                g.interleaved_arrays(f, stride, ArrayData::Offset(0));
                g.bind_buffer(gl::ARRAY_BUFFER, 0);
            }
            g.draw_arrays(gl::QUADS, 0, 4);
        }
        g.delete_buffers(&[buf]);
        g.disable_client_state(gl::VERTEX_ARRAY);
        g.disable_client_state(gl::COLOR_ARRAY);
        g.disable_client_state(gl::NORMAL_ARRAY);
        g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
        g.disable(gl::TEXTURE_2D);
    }
}

#[test]
fn interleaved_formats() {
    judge("interleaved_formats", W, H, Tolerance::DEFAULT, &interleaved_scene(true), &interleaved_scene(false));
}

/// glArrayElement in glBegin/glEnd (also compiled into a list, whose copy survives the
/// array's change), glMultiDrawArrays, glMultiDrawElements (client and buffer indices),
/// glDrawRangeElements.
fn draws_scene(full: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        // 4 rows of 6 vertices each forming two quads (strip order) per row.
        let mut pos = Vec::new();
        let mut col = Vec::new();
        for r in 0..4 {
            for k in 0..6 {
                let x = 8.0 + 20.0 * (k / 2) as f32 + 0.0 * r as f32;
                let y = 6.0 + 22.0 * r as f32 + 16.0 * (k % 2) as f32;
                pos.extend([x, y]);
                col.extend([0.3 + 0.1 * k as f32, 0.2 * r as f32, 0.9 - 0.1 * k as f32]);
            }
        }
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&pos)));
        g.color_pointer_data(3, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&col)));
        if !full {
            g.draw_arrays(gl::TRIANGLE_STRIP, 0, 6);
            return;
        }
        // Row 0: glArrayElement, compiled into a list too.
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.begin(gl::TRIANGLE_STRIP);
        for i in 0..6 {
            g.array_element(i);
        }
        g.end();
        g.end_list();
        // The list keeps the elements as they were: shift the array and call it.
        let shifted: Vec<f32> = pos.iter().enumerate().map(|(i, &v)| if i % 2 == 0 { v + 64.0 } else { v }).collect();
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&shifted)));
        g.call_list(list);
        g.begin(gl::TRIANGLE_STRIP);
        for i in 0..6 {
            g.array_element(i);
        }
        g.end();
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&pos)));
        // Row 1: two strips of one multi-draw.
        g.multi_draw_arrays(gl::TRIANGLE_STRIP, &[6, 8], &[4, 4]);
        // Row 2: multi-draw elements, the second list from an element buffer.
        let idx: Vec<u8> = (12u32..18).flat_map(|i| i.to_ne_bytes()).collect();
        let ibo = g.gen_buffers(1)[0];
        g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, ibo);
        g.buffer_data(gl::ELEMENT_ARRAY_BUFFER, idx.len() as isize, Some(&idx), gl::STATIC_DRAW);
        g.multi_draw_elements(
            gl::TRIANGLE_STRIP,
            &[4, 4],
            gl::UNSIGNED_INT,
            &[ArrayData::Client(&idx), ArrayData::Offset(8)],
        );
        g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
        // Row 3: glDrawRangeElements with UNSIGNED_BYTE indices.
        let r3: Vec<u8> = (18u8..24).collect();
        g.draw_range_elements(gl::TRIANGLE_STRIP, 18, 23, 6, gl::UNSIGNED_BYTE, ArrayData::Client(&r3));
        g.disable_client_state(gl::VERTEX_ARRAY);
        g.disable_client_state(gl::COLOR_ARRAY);
        g.delete_buffers(&[ibo]);
    }
}

#[test]
fn array_element_multi_draw_and_range() {
    judge("array_element_multi_draw_and_range", W, H, Tolerance::DEFAULT, &draws_scene(true), &draws_scene(false));
}

/// glRect in every form, glCallLists with every name type offset by glListBase, and a
/// list that itself sets the base and calls lists.
fn lists_scene(full: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let base = g.gen_lists(8);
        for i in 0..8u32 {
            g.new_list(base + i, gl::COMPILE);
            g.color3f(0.2 + 0.1 * i as f32, 1.0 - 0.1 * i as f32, 0.4);
            g.rect_f(4.0 + 15.0 * i as f32, 4.0, 16.0 + 15.0 * i as f32, 16.0);
            g.translate_f(0.0, 0.0, 0.0);
            g.end_list();
        }
        if !full {
            g.call_list(base);
            return;
        }
        g.list_base(base);
        let types: [(u32, Vec<u8>); 10] = [
            (gl::BYTE, vec![0, 1]),
            (gl::UNSIGNED_BYTE, vec![2]),
            (gl::SHORT, 3i16.to_ne_bytes().to_vec()),
            (gl::UNSIGNED_SHORT, 4u16.to_ne_bytes().to_vec()),
            (gl::INT, 5i32.to_ne_bytes().to_vec()),
            (gl::UNSIGNED_INT, 6u32.to_ne_bytes().to_vec()),
            (gl::FLOAT, 7.0f32.to_ne_bytes().to_vec()),
            (gl::_2_BYTES, vec![0, 1]),
            (gl::_3_BYTES, vec![0, 0, 3]),
            (gl::_4_BYTES, vec![0, 0, 0, 5]),
        ];
        for (row, (ty, names)) in types.iter().enumerate() {
            g.push_matrix();
            g.translate_f(0.0, 8.0 * row as f32 % 72.0, 0.0);
            let n = (names.len() / ffvk_gl::enums::ListNameType::try_from(*ty).unwrap().bytes()) as i32;
            g.call_lists(n, *ty, names);
            g.pop_matrix();
        }
        // A list that sets the base to 0 and calls names relative to it.
        let outer = g.gen_lists(1);
        g.new_list(outer, gl::COMPILE);
        g.list_base(0);
        g.translate_f(0.0, 74.0, 0.0);
        g.call_lists(
            2,
            gl::UNSIGNED_INT,
            &[base + 1, base + 6].iter().flat_map(|v| v.to_ne_bytes()).collect::<Vec<u8>>(),
        );
        g.end_list();
        g.call_list(outer);
        g.load_identity();
        g.color3f(0.9, 0.9, 0.2);
        g.rect_d(100.0, 40.0, 124.0, 60.0);
        g.rect_f(124.0, 62.0, 100.0, 70.0);
    }
}

#[test]
fn rect_call_lists_and_list_base() {
    judge("rect_call_lists_and_list_base", W, H, Tolerance::DEFAULT, &lists_scene(true), &lists_scene(false));
}

/// One non-parallelogram quad with four vertex colours drawn by glDrawArrays,
/// glDrawElements (client and element-buffer indices) and glBegin/glEnd: the diagonal
/// each splits along shows in the colours.
fn quad_split_scene(smooth: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let mut pos = Vec::new();
        for i in 0..4 {
            let x = 4.0 + 31.0 * i as f32;
            pos.extend([x, 10.0, x + 28.0, 4.0, x + 22.0, 80.0, x + 2.0, 60.0]);
        }
        let cols: Vec<f32> = (0..16)
            .flat_map(|v| {
                if smooth {
                    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]][v % 4]
                } else {
                    [0.5; 3]
                }
            })
            .collect();
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.enable_client_state(gl::COLOR_ARRAY);
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&pos)));
        g.color_pointer_data(3, gl::FLOAT, 0, ArrayData::Client(&bytes_f32(&cols)));
        g.draw_arrays(gl::QUADS, 0, 4);
        let idx: Vec<u8> = (4u32..12).flat_map(|i| i.to_ne_bytes()).collect();
        g.draw_elements_data(gl::QUADS, 4, gl::UNSIGNED_INT, ArrayData::Client(&idx));
        let ibo = g.gen_buffers(1)[0];
        g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, ibo);
        g.buffer_data(gl::ELEMENT_ARRAY_BUFFER, idx.len() as isize, Some(&idx), gl::STATIC_DRAW);
        g.draw_elements_data(gl::QUADS, 4, gl::UNSIGNED_INT, ArrayData::Offset(16));
        g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
        g.delete_buffers(&[ibo]);
        g.disable_client_state(gl::COLOR_ARRAY);
        g.disable_client_state(gl::VERTEX_ARRAY);
        g.begin(gl::QUADS);
        for v in 12..16 {
            g.color3f(cols[3 * v], cols[3 * v + 1], cols[3 * v + 2]);
            g.vertex2f(pos[2 * (v - 12) + 24], pos[2 * (v - 12) + 25]);
        }
        g.end();
    }
}

#[test]
fn quads_split_as_real_gl_in_every_draw() {
    judge(
        "quads_split_as_real_gl_in_every_draw",
        W,
        H,
        Tolerance::DEFAULT,
        &quad_split_scene(true),
        &quad_split_scene(false),
    );
}

// ---- errors and queries, compared with llvmpipe ----------------------------------------

thread_local! {
    static TRACE: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

fn log(s: String) {
    TRACE.with(|t| t.borrow_mut().push(s));
}

/// Records glGetError under `what`.
fn e(g: &mut dyn Gl, what: &str) {
    let v = g.get_error();
    log(format!("{what}: {:#x}", v));
}

fn q(g: &mut dyn Gl, pname: u32) {
    let v = g.get_integer_v(pname);
    log(format!("get {}: {v:?}", ffvk::enum_name(pname).unwrap_or("?")));
}

fn parity(name: &str, prog: &dyn Fn(&mut dyn Gl)) {
    let run = |g: &mut dyn Gl| {
        TRACE.with(|t| t.borrow_mut().clear());
        prog(g);
        e(g, "end");
        TRACE.with(|t| std::mem::take(&mut *t.borrow_mut()))
    };
    let theirs = run(&mut ref_gl(W, H));
    let (mut ctx, msgs) = validated_context(W, H);
    let ours = run(&mut ctx);
    teardown(ctx, &msgs);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(
            a, b,
            "{name}: step {i} differs (ffvk left, llvmpipe right)\nffvk: {ours:#?}\nllvmpipe: {theirs:#?}"
        );
    }
    assert_eq!(ours.len(), theirs.len(), "{name}: trace lengths");
}

#[test]
fn buffer_errors_and_state_match_real_gl() {
    parity("buffers", &|g| {
        let b = g.gen_buffers(2);
        log(format!("is before bind: {}", g.is_buffer(b[0])));
        g.bind_buffer(0x1234, b[0]);
        e(g, "bind bad target");
        g.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::STATIC_DRAW);
        e(g, "data with 0 bound");
        g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
        log(format!("is after bind: {}", g.is_buffer(b[0])));
        g.buffer_data(gl::ARRAY_BUFFER, -1, None, gl::STATIC_DRAW);
        e(g, "negative size");
        g.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::RGBA);
        e(g, "bad usage");
        g.buffer_data(0x1234, -1, None, gl::RGBA);
        e(g, "bad target and size");
        for (p, _) in [(gl::BUFFER_SIZE, 0), (gl::BUFFER_USAGE, 0), (gl::BUFFER_ACCESS, 0), (gl::BUFFER_MAPPED, 0)] {
            let v = g.get_buffer_parameter_i(gl::ARRAY_BUFFER, p);
            log(format!("param {p:#x} initial = {v:#x}"));
        }
        let data: Vec<u8> = (0..16).collect();
        g.buffer_data(gl::ARRAY_BUFFER, 16, Some(&data), gl::DYNAMIC_COPY);
        for p in [gl::BUFFER_SIZE, gl::BUFFER_USAGE, gl::BUFFER_ACCESS, gl::BUFFER_MAPPED] {
            let v = g.get_buffer_parameter_i(gl::ARRAY_BUFFER, p);
            log(format!("param {p:#x} = {v:#x}"));
        }
        let _ = g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::RGBA);
        e(g, "bad param pname");
        let _ = g.get_buffer_parameter_i(gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_SIZE);
        e(g, "param with 0 bound");
        g.buffer_sub_data(gl::ARRAY_BUFFER, 4, &[99, 98]);
        log(format!("sub data: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 2, 6)));
        e(g, "sub data ok");
        g.buffer_sub_data(gl::ARRAY_BUFFER, 15, &[1, 2]);
        e(g, "sub data past end");
        g.buffer_sub_data(gl::ARRAY_BUFFER, -1, &[1]);
        e(g, "sub data negative offset");
        let _ = g.get_buffer_sub_data(gl::ARRAY_BUFFER, 10, 7);
        e(g, "get sub data past end");
        let m = g.map_buffer(gl::ARRAY_BUFFER, gl::RGBA);
        log(format!("map bad access: {}", m.is_some()));
        e(g, "map bad access");
        let m = g.map_buffer(gl::ARRAY_BUFFER, gl::READ_WRITE);
        log(format!("map: {m:?}"));
        e(g, "map");
        for p in [gl::BUFFER_ACCESS, gl::BUFFER_MAPPED] {
            let v = g.get_buffer_parameter_i(gl::ARRAY_BUFFER, p);
            log(format!("mapped param {p:#x} = {v:#x}"));
        }
        let _ = g.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY);
        e(g, "map twice");
        g.buffer_sub_data(gl::ARRAY_BUFFER, 0, &[1]);
        e(g, "sub data while mapped");
        // A draw reading a mapped buffer.
        g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Offset(0));
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.draw_arrays(gl::POINTS, 0, 1);
        e(g, "draw from mapped buffer");
        let mut w = m.unwrap_or_default();
        if let Some(x) = w.first_mut() {
            *x = 77;
        }
        log(format!("unmap: {}", g.unmap_buffer(gl::ARRAY_BUFFER, Some(&w))));
        log(format!("after unmap: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 3)));
        log(format!("unmap again: {}", g.unmap_buffer(gl::ARRAY_BUFFER, None)));
        e(g, "unmap unmapped");
        // Read-only maps do not write back.
        let r = g.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).unwrap_or_default();
        log(format!("unmap ro: {}", g.unmap_buffer(gl::ARRAY_BUFFER, Some(&vec![0; r.len()]))));
        log(format!("after ro: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 2)));
        // Bindings and deletion.
        g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, b[1]);
        g.bind_buffer(gl::PIXEL_PACK_BUFFER, b[1]);
        g.bind_buffer(gl::PIXEL_UNPACK_BUFFER, b[0]);
        for p in [
            gl::ARRAY_BUFFER_BINDING,
            gl::ELEMENT_ARRAY_BUFFER_BINDING,
            gl::PIXEL_PACK_BUFFER_BINDING,
            gl::PIXEL_UNPACK_BUFFER_BINDING,
            gl::VERTEX_ARRAY_BUFFER_BINDING,
        ] {
            q(g, p);
        }
        g.delete_buffers(&[b[0], 0, 12345]);
        e(g, "delete");
        for p in [gl::ARRAY_BUFFER_BINDING, gl::PIXEL_UNPACK_BUFFER_BINDING, gl::VERTEX_ARRAY_BUFFER_BINDING] {
            q(g, p);
        }
        log(format!("is deleted: {}", g.is_buffer(b[0])));
        g.disable_client_state(gl::VERTEX_ARRAY);
        let _ = g.gen_buffers(-1);
        e(g, "gen negative");
        g.begin(gl::POINTS);
        g.bind_buffer(gl::ARRAY_BUFFER, b[1]);
        g.end();
        e(g, "bind in begin");
        // GL 2.1 §5.4: buffer and array calls are not compiled into lists; they execute
        // while a list is being compiled.
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        let nb = g.gen_buffers(1)[0];
        g.bind_buffer(gl::ARRAY_BUFFER, nb);
        g.buffer_data(gl::ARRAY_BUFFER, 8, Some(&[1, 2, 3, 4, 5, 6, 7, 8]), gl::STATIC_DRAW);
        g.vertex_pointer_data(2, gl::SHORT, 0, ArrayData::Offset(2));
        g.end_list();
        e(g, "compile buffer calls");
        q(g, gl::ARRAY_BUFFER_BINDING);
        q(g, gl::VERTEX_ARRAY_BUFFER_BINDING);
        q(g, gl::VERTEX_ARRAY_TYPE);
        log(format!("data: {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 8)));
        g.bind_buffer(gl::ARRAY_BUFFER, 0);
        g.call_list(list);
        q(g, gl::ARRAY_BUFFER_BINDING);
        g.delete_buffers(&[nb]);
    });
}

#[test]
fn array_errors_and_state_match_real_gl() {
    parity("arrays", &|g| {
        let f = bytes_f32(&[0.0; 16]);
        g.vertex_pointer_data(3, gl::BYTE, 0, ArrayData::Client(&f));
        e(g, "vertex BYTE");
        g.vertex_pointer_data(1, gl::FLOAT, 0, ArrayData::Client(&f));
        e(g, "vertex size 1");
        g.vertex_pointer_data(1, gl::BYTE, -4, ArrayData::Client(&f));
        e(g, "vertex size, type and stride");
        g.vertex_pointer_data(5, gl::UNSIGNED_BYTE, 0, ArrayData::Client(&f));
        e(g, "vertex size and type");
        g.normal_pointer_data(gl::UNSIGNED_BYTE, 0, ArrayData::Client(&f));
        e(g, "normal UNSIGNED_BYTE");
        g.color_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&f));
        e(g, "color size 2");
        g.color_pointer_data(4, 0x1234, 0, ArrayData::Client(&f));
        e(g, "color bad type");
        g.tex_coord_pointer_data(4, gl::UNSIGNED_SHORT, 0, ArrayData::Client(&f));
        e(g, "texcoord UNSIGNED_SHORT");
        let b = g.gen_buffers(1)[0];
        g.bind_buffer(gl::ARRAY_BUFFER, b);
        g.buffer_data(gl::ARRAY_BUFFER, 64, None, gl::STATIC_DRAW);
        g.vertex_pointer_data(3, gl::SHORT, 12, ArrayData::Offset(4));
        g.color_pointer_data(3, gl::UNSIGNED_INT, 0, ArrayData::Offset(8));
        g.normal_pointer_data(gl::INT, 20, ArrayData::Offset(0));
        g.client_active_texture(gl::TEXTURE2);
        g.tex_coord_pointer_data(2, gl::DOUBLE, 0, ArrayData::Offset(16));
        g.bind_buffer(gl::ARRAY_BUFFER, 0);
        e(g, "pointers");
        for p in [
            gl::VERTEX_ARRAY_SIZE,
            gl::VERTEX_ARRAY_TYPE,
            gl::VERTEX_ARRAY_STRIDE,
            gl::VERTEX_ARRAY_BUFFER_BINDING,
            gl::NORMAL_ARRAY_TYPE,
            gl::NORMAL_ARRAY_STRIDE,
            gl::NORMAL_ARRAY_BUFFER_BINDING,
            gl::COLOR_ARRAY_SIZE,
            gl::COLOR_ARRAY_TYPE,
            gl::COLOR_ARRAY_STRIDE,
            gl::COLOR_ARRAY_BUFFER_BINDING,
            gl::TEXTURE_COORD_ARRAY_SIZE,
            gl::TEXTURE_COORD_ARRAY_TYPE,
            gl::TEXTURE_COORD_ARRAY_STRIDE,
            gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING,
            gl::ARRAY_BUFFER_BINDING,
            gl::MAX_ELEMENTS_VERTICES,
            gl::MAX_ELEMENTS_INDICES,
        ] {
            q(g, p);
        }
        for p in [
            gl::VERTEX_ARRAY_POINTER,
            gl::NORMAL_ARRAY_POINTER,
            gl::COLOR_ARRAY_POINTER,
            gl::TEXTURE_COORD_ARRAY_POINTER,
        ] {
            log(format!("pointer {p:#x}: {:?}", g.get_pointer_v(p)));
        }
        g.client_active_texture(gl::TEXTURE0);
        q(g, gl::TEXTURE_COORD_ARRAY_SIZE);
        log(format!("pointer tex0: {:?}", g.get_pointer_v(gl::TEXTURE_COORD_ARRAY_POINTER)));
        let _ = g.get_pointer_v(gl::RGBA);
        e(g, "pointer bad pname");
        // glInterleavedArrays: errors, then the enables each format sets.
        g.interleaved_arrays(gl::RGBA, 0, ArrayData::Client(&f));
        e(g, "interleaved bad format");
        g.interleaved_arrays(gl::V3F, -1, ArrayData::Client(&f));
        e(g, "interleaved negative stride");
        for fmt in FORMATS {
            g.interleaved_arrays(fmt, 0, ArrayData::Client(&[0; 256]));
            let on: Vec<bool> = [gl::VERTEX_ARRAY, gl::NORMAL_ARRAY, gl::COLOR_ARRAY, gl::TEXTURE_COORD_ARRAY]
                .iter()
                .map(|&a| g.is_enabled(a))
                .collect();
            log(format!("interleaved {fmt:#x}: {on:?}"));
            for p in [gl::VERTEX_ARRAY_SIZE, gl::VERTEX_ARRAY_STRIDE, gl::COLOR_ARRAY_TYPE, gl::COLOR_ARRAY_STRIDE] {
                q(g, p);
            }
        }
        for a in [gl::VERTEX_ARRAY, gl::NORMAL_ARRAY, gl::COLOR_ARRAY, gl::TEXTURE_COORD_ARRAY] {
            g.disable_client_state(a);
        }
        // Draw-call errors.
        g.draw_range_elements(gl::TRIANGLES, 5, 2, 3, gl::UNSIGNED_BYTE, ArrayData::Client(&[0, 1, 2]));
        e(g, "range end < start");
        g.draw_range_elements(gl::TRIANGLES, 0, 2, 3, gl::FLOAT, ArrayData::Client(&[0; 12]));
        e(g, "range bad type");
        g.draw_range_elements(0x77, 0, 2, -1, gl::UNSIGNED_BYTE, ArrayData::Client(&[0, 1, 2]));
        e(g, "range bad mode and count");
        g.multi_draw_arrays(gl::TRIANGLES, &[0, 0], &[3, -1]);
        e(g, "multi arrays negative count");
        g.multi_draw_arrays(0x77, &[0], &[3]);
        e(g, "multi arrays bad mode");
        g.multi_draw_elements(gl::TRIANGLES, &[3, -3], gl::UNSIGNED_BYTE, &[ArrayData::Client(&[0, 1, 2]); 2]);
        e(g, "multi elements negative count");
        g.begin(gl::POINTS);
        g.vertex_pointer_data(3, gl::FLOAT, 0, ArrayData::Client(&f));
        g.end();
        e(g, "pointer in begin");
        g.begin(gl::TRIANGLES);
        g.draw_range_elements(gl::TRIANGLES, 0, 2, 3, gl::UNSIGNED_BYTE, ArrayData::Client(&[0, 1, 2]));
        g.end();
        e(g, "range in begin");
        g.delete_buffers(&[b]);
    });
}

#[test]
fn lists_strings_and_queries_match_real_gl() {
    parity("lists_strings", &|g| {
        let l = g.gen_lists(3);
        for i in 0..3 {
            g.new_list(l + i, gl::COMPILE);
            g.translate_f(1.0, 0.0, 0.0);
            g.end_list();
        }
        g.call_lists(-1, gl::UNSIGNED_BYTE, &[0]);
        e(g, "call lists negative");
        g.call_lists(1, gl::DOUBLE, &[0; 8]);
        e(g, "call lists bad type");
        g.call_lists(-1, gl::DOUBLE, &[0; 8]);
        e(g, "call lists both");
        // Errors of a compiled glCallLists: at compile time or at execution?
        let bad = g.gen_lists(1);
        g.new_list(bad, gl::COMPILE);
        g.call_lists(1, gl::DOUBLE, &[0; 8]);
        g.call_lists(-2, gl::UNSIGNED_BYTE, &[0]);
        g.end_list();
        e(g, "compile bad call lists");
        g.call_list(bad);
        e(g, "execute bad call lists");
        g.list_base(l);
        q(g, gl::LIST_BASE);
        g.call_lists(4, gl::UNSIGNED_BYTE, &[0, 1, 2, 200]);
        e(g, "call lists");
        log(format!("moved: {:?}", g.get_float_v(gl::MODELVIEW_MATRIX)[12]));
        // glListBase is compiled into a list; glCallLists inside a list uses the base of
        // execution time.
        let outer = g.gen_lists(1);
        g.new_list(outer, gl::COMPILE);
        g.list_base(0);
        g.call_lists(1, gl::UNSIGNED_INT, &l.to_ne_bytes());
        g.end_list();
        q(g, gl::LIST_BASE);
        g.call_list(outer);
        q(g, gl::LIST_BASE);
        log(format!("moved: {:?}", g.get_float_v(gl::MODELVIEW_MATRIX)[12]));
        g.push_attrib(gl::LIST_BIT);
        g.list_base(9);
        g.pop_attrib();
        q(g, gl::LIST_BASE);
        g.begin(gl::POINTS);
        g.list_base(3);
        g.end();
        e(g, "list base in begin");
        log(format!("is list: {} {} {}", g.is_list(l), g.is_list(0), g.is_list(l + 50)));
        log(format!("is texture 0: {}", g.is_texture(0)));
        let _ = g.get_string(0x1234);
        e(g, "string bad name");
        g.begin(gl::POINTS);
        let s = g.get_string(gl::VENDOR);
        g.end();
        log(format!("string in begin: {}", s.is_some()));
        e(g, "string in begin");
        log(format!("version given: {}", g.get_string(gl::VERSION).is_some()));
        // glGetBooleanv / glGetDoublev conversions.
        g.clear_color(0.0, 0.5, -0.25, 1.0);
        g.depth_range(0.25, 1.0);
        for p in
            [gl::COLOR_CLEAR_VALUE, gl::DEPTH_RANGE, gl::VIEWPORT, gl::DEPTH_WRITEMASK, gl::CULL_FACE, gl::LINE_WIDTH]
        {
            log(format!("bool {p:#x}: {:?}", g.get_boolean_v(p)));
            log(format!("double {p:#x}: {:?}", g.get_double_v(p)));
        }
        let _ = g.get_boolean_v(0x1234);
        e(g, "boolean bad pname");
        g.begin(gl::POINTS);
        g.rect_f(0.0, 0.0, 1.0, 1.0);
        g.end();
        e(g, "rect in begin");
    });
}

/// The extension string is ffvk's single list, and every name in it is one Mesa's
/// llvmpipe exposes too (ffvk claims nothing real GL 2.1 drivers do not have).
#[test]
fn extensions_are_the_single_list() {
    let (mut ctx, msgs) = validated_context(W, H);
    let ours = ctx.get_string(gl::EXTENSIONS).unwrap();
    teardown(ctx, &msgs);
    assert_eq!(ours, ffvk_gl::strings::EXTENSIONS.join(" "));
    assert!(ffvk_gl::strings::VERSION.starts_with("2.1 "));
    let mut r = ref_gl(W, H);
    let theirs = r.get_string(gl::EXTENSIONS).unwrap();
    // GL_ARB_imaging is the one exception: optional in GL 2.1, not in llvmpipe, implemented
    // by ffvk (tested analytically, tests/tests/imaging_convolution.rs).
    for ext in ffvk_gl::strings::EXTENSIONS.iter().filter(|e| **e != "GL_ARB_imaging") {
        assert!(theirs.split(' ').any(|t| t == *ext), "{ext} is not an extension llvmpipe has");
    }
}
