//! The GL-named facade: [`crate::Gl`] for [`GlContext`]. Every method is one forward into
//! its family module, which records it into a display list, validates it exactly as Mesa
//! (the reference) does, records GL errors (a failing call changes nothing) and writes the
//! state (docs/ARCHITECTURE.md lists the modules).

use glam::{DVec3, Vec4};

use crate::arrays::Which;
use crate::context::{Backend, GlContext};
use crate::imaging::convolution_calls as conv;
use crate::{ArrayData, GLbitfield, GLenum, Gl};

// These helpers live in raster.rs now; the old path stays for code written against it.
#[allow(unused_imports)]
pub(crate) use crate::raster::{clamp01, clamp01_f64, MAX_VIEWPORT, VIEWPORT_BOUNDS};

impl<B: Backend> Gl for GlContext<B> {
    // ---- sampler objects (samplers.rs) ----------------------------------------------
    fn gen_samplers(&mut self, n: i32) -> Vec<u32> {
        crate::samplers::gen(self, n)
    }

    fn delete_samplers(&mut self, names: &[u32]) {
        crate::samplers::delete(self, names)
    }

    fn is_sampler(&mut self, name: u32) -> bool {
        crate::samplers::is(self, name)
    }

    fn bind_sampler(&mut self, unit: u32, sampler: u32) {
        crate::samplers::bind(self, unit, sampler)
    }

    fn sampler_parameter_i(&mut self, sampler: u32, pname: GLenum, param: i32) {
        crate::samplers::parameter(self, sampler, pname, crate::samplers::Value::Ints(vec![param], false))
    }

    fn sampler_parameter_f(&mut self, sampler: u32, pname: GLenum, param: f32) {
        crate::samplers::parameter(self, sampler, pname, crate::samplers::Value::Floats(vec![param], false))
    }

    fn sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum, params: &[i32]) {
        crate::samplers::parameter(self, sampler, pname, crate::samplers::Value::Ints(params.to_vec(), true))
    }

    fn sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum, params: &[f32]) {
        crate::samplers::parameter(self, sampler, pname, crate::samplers::Value::Floats(params.to_vec(), true))
    }

    fn get_sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum) -> Vec<i32> {
        crate::samplers::get(self, sampler, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn get_sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum) -> Vec<f32> {
        crate::samplers::get(self, sampler, pname).map(|v| v.floats()).unwrap_or_default()
    }

    // ---- small state completeness ----------------------------------------------------
    fn index_f(&mut self, c: f32) {
        crate::index::index_f(self, c)
    }

    fn clear_index(&mut self, c: f32) {
        crate::index::clear_index(self, c)
    }

    fn index_mask(&mut self, mask: u32) {
        crate::index::index_mask(self, mask)
    }

    fn index_pointer(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::index::index_pointer(self, ty, stride, data)
    }

    fn raster_pos4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        crate::drawpix::raster_pos(self, Vec4::new(x, y, z, w))
    }

    fn window_pos3f(&mut self, x: f32, y: f32, z: f32) {
        crate::rasterpos::window_pos3f(self, x, y, z)
    }

    fn prioritize_textures(&mut self, n: i32, textures: &[u32], priorities: &[f32]) {
        crate::residency::prioritize_textures(self, n, textures, priorities)
    }

    fn are_textures_resident(&mut self, n: i32, textures: &[u32]) -> bool {
        crate::residency::are_textures_resident(self, n, textures)
    }

    fn sample_coverage(&mut self, value: f32, invert: bool) {
        crate::drawbufs::sample_coverage(self, value, invert)
    }

    fn draw_buffers(&mut self, n: i32, bufs: &[GLenum]) {
        crate::drawbufs::draw_buffers(self, n, bufs)
    }

    fn push_client_attrib(&mut self, mask: GLbitfield) {
        crate::clientattrib::push_client_attrib(self, mask)
    }

    fn pop_client_attrib(&mut self) {
        crate::clientattrib::pop_client_attrib(self)
    }

    fn convolution_filter_1d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        conv::filter(self, conv::Kind::One, target, internal, (width, 1), (format, ty), data, None)
    }
    fn convolution_filter_2d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        conv::filter(self, conv::Kind::Two, target, internal, (w, h), (format, ty), data, None)
    }
    #[rustfmt::skip]
    fn separable_filter_2d(&mut self, target: GLenum, internal: GLenum, w: i32, h: i32, format: GLenum, ty: GLenum, row: &[u8], column: &[u8]) {
        conv::filter(self, conv::Kind::Separable, target, internal, (w, h), (format, ty), row, Some(column))
    }
    fn copy_convolution_filter_1d(&mut self, target: GLenum, internal: GLenum, x: i32, y: i32, width: i32) {
        conv::copy_filter(self, conv::Kind::One, target, internal, [x, y, width, 1])
    }
    fn copy_convolution_filter_2d(&mut self, target: GLenum, internal: GLenum, x: i32, y: i32, w: i32, h: i32) {
        conv::copy_filter(self, conv::Kind::Two, target, internal, [x, y, w, h])
    }
    fn convolution_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        conv::parameter(self, target, pname, &[param], true)
    }
    fn convolution_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        conv::parameter(self, target, pname, params, false)
    }
    fn get_convolution_filter(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> Vec<u8> {
        conv::get_filter(self, target, format, ty)
    }
    fn get_separable_filter(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> (Vec<u8>, Vec<u8>) {
        conv::get_separable_filter(self, target, format, ty)
    }
    fn get_convolution_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        conv::get_parameter(self, target, pname)
    }

    // GL_ARB_imaging (`imaging/`).
    fn color_table(&mut self, target: GLenum, internal: i32, width: i32, format: GLenum, ty: GLenum, table: &[u8]) {
        crate::imaging::tables::color_table(self, target, internal, width, format, ty, table)
    }
    fn color_sub_table(&mut self, target: GLenum, start: i32, count: i32, format: GLenum, ty: GLenum, data: &[u8]) {
        crate::imaging::tables::color_sub_table(self, target, start, count, format, ty, data)
    }
    fn copy_color_table(&mut self, target: GLenum, internal: i32, x: i32, y: i32, width: i32) {
        crate::imaging::tables::copy_color_table(self, target, internal, x, y, width)
    }
    fn copy_color_sub_table(&mut self, target: GLenum, start: i32, x: i32, y: i32, width: i32) {
        crate::imaging::tables::copy_color_sub_table(self, target, start, x, y, width)
    }
    fn color_table_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        crate::imaging::tables::color_table_parameter(self, target, pname, params)
    }
    fn get_color_table(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> Vec<u8> {
        crate::imaging::tables::get_color_table(self, target, format, ty)
    }
    fn get_color_table_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        crate::imaging::tables::get_color_table_parameter(self, target, pname)
    }
    fn histogram(&mut self, target: GLenum, width: i32, internal: i32, sink: bool) {
        crate::imaging::histogram::histogram(self, target, width, internal, sink)
    }
    fn reset_histogram(&mut self, target: GLenum) {
        crate::imaging::histogram::reset_histogram(self, target)
    }
    fn get_histogram(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Vec<u8> {
        crate::imaging::histogram::get_histogram(self, target, reset, format, ty)
    }
    fn get_histogram_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        crate::imaging::histogram::get_histogram_parameter(self, target, pname)
    }
    fn minmax(&mut self, target: GLenum, internal: i32, sink: bool) {
        crate::imaging::histogram::minmax(self, target, internal, sink)
    }
    fn reset_minmax(&mut self, target: GLenum) {
        crate::imaging::histogram::reset_minmax(self, target)
    }
    fn get_minmax(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Vec<u8> {
        crate::imaging::histogram::get_minmax(self, target, reset, format, ty)
    }
    fn get_minmax_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        crate::imaging::histogram::get_minmax_parameter(self, target, pname)
    }

    fn get_error(&mut self) -> GLenum {
        crate::query::get_error(self)
    }

    fn finish(&mut self) {
        crate::query::finish(self)
    }

    fn flush(&mut self) {
        crate::query::flush(self)
    }

    fn framebuffer_size(&mut self) -> Option<(u32, u32)> {
        Some(self.target_size())
    }

    fn enable(&mut self, cap: GLenum) {
        crate::caps::set_cap(self, cap, true)
    }

    fn disable(&mut self, cap: GLenum) {
        crate::caps::set_cap(self, cap, false)
    }

    fn is_enabled(&mut self, cap: GLenum) -> bool {
        crate::query::is_enabled(self, cap)
    }

    fn get_integer_v(&mut self, pname: GLenum) -> Vec<i32> {
        crate::query::get_integer_v(self, pname)
    }

    fn get_float_v(&mut self, pname: GLenum) -> Vec<f32> {
        crate::query::get_float_v(self, pname)
    }

    fn push_attrib(&mut self, mask: GLbitfield) {
        crate::attrib::push_attrib(self, mask)
    }

    fn pop_attrib(&mut self) {
        crate::attrib::pop_attrib(self)
    }

    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::raster::clear_color(self, r, g, b, a)
    }

    fn clear_depth(&mut self, d: f64) {
        crate::raster::clear_depth(self, d)
    }

    fn clear(&mut self, mask: GLbitfield) {
        crate::raster::clear(self, mask)
    }

    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        crate::raster::viewport(self, x, y, w, h)
    }

    fn depth_range(&mut self, near: f64, far: f64) {
        crate::raster::depth_range(self, near, far)
    }

    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        crate::raster::scissor(self, x, y, w, h)
    }

    fn depth_func(&mut self, func: GLenum) {
        crate::raster::depth_func(self, func)
    }

    fn depth_mask(&mut self, flag: bool) {
        crate::raster::depth_mask(self, flag)
    }

    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        crate::raster::color_mask(self, r, g, b, a)
    }

    fn cull_face(&mut self, mode: GLenum) {
        crate::raster::cull_face(self, mode)
    }

    fn front_face(&mut self, mode: GLenum) {
        crate::raster::front_face(self, mode)
    }

    fn shade_model(&mut self, mode: GLenum) {
        crate::raster::shade_model(self, mode)
    }

    fn provoking_vertex(&mut self, mode: GLenum) {
        crate::provoking::provoking_vertex(self, mode)
    }

    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        crate::raster::blend_func(self, sfactor, dfactor)
    }
    fn blend_func_separate(&mut self, src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
        crate::blend::blend_func_separate(self, src_rgb, dst_rgb, src_alpha, dst_alpha)
    }
    fn blend_equation(&mut self, mode: GLenum) {
        crate::blend::blend_equation_separate(self, mode, mode)
    }
    fn blend_equation_separate(&mut self, mode_rgb: GLenum, mode_alpha: GLenum) {
        crate::blend::blend_equation_separate(self, mode_rgb, mode_alpha)
    }
    fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::blend::blend_color(self, r, g, b, a)
    }
    fn stencil_func_separate(&mut self, face: GLenum, func: GLenum, reference: i32, mask: u32) {
        crate::stencil::func_separate(self, face, func, reference, mask)
    }

    fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        crate::stencil::func_faces(self, crate::stencil::Faces::Active, func, reference, mask)
    }

    fn stencil_op(&mut self, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        crate::stencil::op_faces(self, crate::stencil::Faces::Active, sfail, dpfail, dppass)
    }

    fn stencil_mask(&mut self, mask: u32) {
        crate::stencil::mask_faces(self, crate::stencil::Faces::Active, mask)
    }

    fn active_stencil_face(&mut self, face: GLenum) {
        crate::stencil::active_face(self, face)
    }

    fn stencil_func_separate_ati(&mut self, front: GLenum, back: GLenum, reference: i32, mask: u32) {
        crate::stencil::func_separate_ati(self, front, back, reference, mask)
    }

    fn stencil_op_separate(&mut self, face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        crate::stencil::op_separate(self, face, sfail, dpfail, dppass)
    }

    fn stencil_mask_separate(&mut self, face: GLenum, mask: u32) {
        crate::stencil::mask_separate(self, face, mask)
    }

    fn clear_stencil(&mut self, s: i32) {
        crate::stencil::clear_stencil(self, s)
    }

    fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::accum::clear_accum(self, r, g, b, a)
    }

    fn accum(&mut self, op: GLenum, value: f32) {
        crate::accum::accum(self, op, value)
    }

    fn gen_queries(&mut self, n: i32) -> Vec<u32> {
        crate::queries::gen_queries(self, n)
    }

    fn delete_queries(&mut self, names: &[u32]) {
        crate::queries::delete_queries(self, names)
    }

    fn is_query(&mut self, name: u32) -> bool {
        crate::queries::is_query(self, name)
    }

    fn begin_query(&mut self, target: GLenum, id: u32) {
        crate::queries::begin_query(self, target, id)
    }

    fn end_query(&mut self, target: GLenum) {
        crate::queries::end_query(self, target)
    }

    fn get_query_iv(&mut self, target: GLenum, pname: GLenum) -> i32 {
        crate::queries::get_query_iv(self, target, pname).unwrap_or(0)
    }

    fn get_query_object_iv(&mut self, id: u32, pname: GLenum) -> i32 {
        crate::queries::get_query_object(self, id, pname).map_or(0, |v| v.min(i32::MAX as u64) as i32)
    }

    fn get_query_object_uiv(&mut self, id: u32, pname: GLenum) -> u32 {
        crate::queries::get_query_object(self, id, pname).map_or(0, |v| v.min(u32::MAX as u64) as u32)
    }

    fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) {
        crate::clip::clip_plane(self, plane, equation)
    }

    fn get_clip_plane(&mut self, plane: GLenum) -> Vec<f64> {
        crate::clip::get_clip_plane(self, plane)
    }

    fn logic_op(&mut self, op: GLenum) {
        crate::drawbuf::logic_op(self, op)
    }

    fn draw_buffer(&mut self, buf: GLenum) {
        crate::drawbuf::draw_buffer(self, buf)
    }

    fn read_buffer(&mut self, buf: GLenum) {
        crate::drawbuf::read_buffer(self, buf)
    }

    fn polygon_offset(&mut self, factor: f32, units: f32) {
        crate::blend::polygon_offset(self, factor, units)
    }

    fn alpha_func(&mut self, func: GLenum, reference: f32) {
        crate::raster::alpha_func(self, func, reference)
    }

    fn point_size(&mut self, size: f32) {
        crate::raster::point_size(self, size)
    }

    fn line_width(&mut self, width: f32) {
        crate::lines::line_width(self, width)
    }

    fn point_parameter_f(&mut self, pname: GLenum, param: f32) {
        crate::points::point_parameter(self, crate::points::PointParam::Float(pname, vec![param]))
    }

    fn point_parameter_fv(&mut self, pname: GLenum, params: &[f32]) {
        crate::points::point_parameter(self, crate::points::PointParam::Float(pname, params.to_vec()))
    }

    fn point_parameter_i(&mut self, pname: GLenum, param: i32) {
        crate::points::point_parameter(self, crate::points::PointParam::Int(pname, vec![param]))
    }

    fn point_parameter_iv(&mut self, pname: GLenum, params: &[i32]) {
        crate::points::point_parameter(self, crate::points::PointParam::Int(pname, params.to_vec()))
    }

    fn polygon_stipple(&mut self, mask: &[u8]) {
        crate::stipple::polygon_stipple(self, mask)
    }

    fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        crate::stipple::get_polygon_stipple(self, out)
    }

    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        crate::lines::line_stipple(self, factor, pattern)
    }

    fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        crate::raster::polygon_mode(self, face, mode)
    }

    fn hint(&mut self, target: GLenum, mode: GLenum) {
        crate::raster::hint(self, target, mode)
    }

    fn matrix_mode(&mut self, mode: GLenum) {
        crate::transform::matrix_mode(self, mode)
    }

    fn load_identity(&mut self) {
        crate::transform::load_identity(self)
    }

    fn load_matrix_f(&mut self, m: &[f32; 16]) {
        crate::transform::load_matrix_f(self, m)
    }

    fn load_matrix_d(&mut self, m: &[f64; 16]) {
        crate::transform::load_matrix_d(self, m)
    }

    fn mult_matrix_f(&mut self, m: &[f32; 16]) {
        crate::transform::mult_matrix_f(self, m)
    }

    fn mult_matrix_d(&mut self, m: &[f64; 16]) {
        crate::transform::mult_matrix_d(self, m)
    }

    fn translate_f(&mut self, x: f32, y: f32, z: f32) {
        crate::transform::translate_f(self, x, y, z)
    }

    fn rotate_f(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        crate::transform::rotate_f(self, angle, x, y, z)
    }

    fn scale_f(&mut self, x: f32, y: f32, z: f32) {
        crate::transform::scale_f(self, x, y, z)
    }

    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        crate::transform::frustum(self, l, r, b, t, n, f)
    }

    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        crate::transform::ortho(self, l, r, b, t, n, f)
    }

    fn push_matrix(&mut self) {
        crate::transform::push_matrix(self)
    }

    fn pop_matrix(&mut self) {
        crate::transform::pop_matrix(self)
    }

    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        crate::transform::glu_perspective(self, fovy, aspect, near, far)
    }

    fn glu_look_at(&mut self, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        crate::transform::glu_look_at(self, DVec3::new(ex, ey, ez), DVec3::new(cx, cy, cz), DVec3::new(ux, uy, uz))
    }

    fn glu_ortho_2d(&mut self, l: f64, r: f64, b: f64, t: f64) {
        crate::transform::glu_ortho_2d(self, l, r, b, t)
    }

    fn begin(&mut self, mode: GLenum) {
        crate::vertex::begin(self, mode)
    }

    fn end(&mut self) {
        crate::vertex::end(self)
    }

    fn vertex2f(&mut self, x: f32, y: f32) {
        crate::vertex::vertex2f(self, x, y)
    }

    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        crate::vertex::vertex3f(self, x, y, z)
    }

    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        crate::vertex::vertex4f(self, x, y, z, w)
    }

    fn edge_flag(&mut self, flag: bool) {
        crate::edges::edge_flag(self, flag)
    }

    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        crate::vertex::normal3f(self, x, y, z)
    }

    fn color3f(&mut self, r: f32, g: f32, b: f32) {
        crate::vertex::color3f(self, r, g, b)
    }

    fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::vertex::color4f(self, r, g, b, a)
    }

    fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) {
        crate::vertex::color4ub(self, r, g, b, a)
    }

    fn tex_coord1f(&mut self, s: f32) {
        crate::vertex::tex_coord1f(self, s)
    }

    fn tex_coord2f(&mut self, s: f32, t: f32) {
        crate::vertex::tex_coord2f(self, s, t)
    }

    fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        crate::vertex::tex_coord3f(self, s, t, r)
    }

    fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        crate::vertex::tex_coord4f(self, s, t, r, q)
    }

    fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
        crate::vertex::multi_tex_coord4f(self, unit, s, t, r, q)
    }

    fn enable_client_state(&mut self, array: GLenum) {
        crate::vertex::enable_client_state(self, array)
    }

    fn disable_client_state(&mut self, array: GLenum) {
        crate::vertex::disable_client_state(self, array)
    }

    fn vertex_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::vertex_pointer(self, size, stride, data)
    }

    fn normal_pointer(&mut self, stride: i32, data: &[f32]) {
        crate::vertex::normal_pointer(self, stride, data)
    }

    fn color_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::color_pointer(self, size, stride, data)
    }

    fn tex_coord_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::tex_coord_pointer(self, size, stride, data)
    }

    fn client_active_texture(&mut self, unit: GLenum) {
        crate::vertex::client_active_texture(self, unit)
    }

    fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32) {
        crate::vertex::draw_arrays(self, mode, first, count)
    }

    fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]) {
        crate::vertex::draw_elements_u32(self, mode, indices)
    }

    fn draw_elements_u16(&mut self, mode: GLenum, indices: &[u16]) {
        crate::vertex::draw_elements_u16(self, mode, indices)
    }

    fn gen_lists(&mut self, range: i32) -> u32 {
        crate::lists::gen_lists(self, range)
    }

    fn new_list(&mut self, list: u32, mode: GLenum) {
        crate::lists::new_list(self, list, mode)
    }

    fn end_list(&mut self) {
        crate::lists::end_list(self)
    }

    fn call_list(&mut self, list: u32) {
        crate::lists::call_list(self, list)
    }

    fn delete_lists(&mut self, list: u32, range: i32) {
        crate::lists::delete_lists(self, list, range)
    }

    fn is_list(&mut self, list: u32) -> bool {
        crate::lists::is_list(self, list)
    }

    fn light_fv(&mut self, light: GLenum, pname: GLenum, params: &[f32]) {
        crate::lighting::light(self, light, pname, params)
    }

    fn light_f(&mut self, light: GLenum, pname: GLenum, param: f32) {
        // As Mesa: glLightf is glLightfv of (param, 0, 0, 0), so a vector pname is accepted.
        crate::lighting::light(self, light, pname, &[param, 0.0, 0.0, 0.0])
    }

    fn light_model_fv(&mut self, pname: GLenum, params: &[f32]) {
        crate::lighting::light_model(self, pname, params)
    }

    fn light_model_i(&mut self, pname: GLenum, param: i32) {
        // As Mesa: glLightModeli is glLightModeliv of (param, 0, 0, 0).
        crate::lighting::light_model(self, pname, &[param as f32, 0.0, 0.0, 0.0])
    }

    fn fog_f(&mut self, pname: GLenum, param: f32) {
        crate::fog::fog_scalar(self, pname, param)
    }

    fn fog_i(&mut self, pname: GLenum, param: i32) {
        crate::fog::fog_scalar(self, pname, param as f32)
    }

    fn fog_fv(&mut self, pname: GLenum, params: &[f32]) {
        crate::fog::fog_fv(self, pname, params)
    }

    fn fog_iv(&mut self, pname: GLenum, params: &[i32]) {
        crate::fog::fog_iv(self, pname, params)
    }

    fn material_fv(&mut self, face: GLenum, pname: GLenum, params: &[f32]) {
        crate::lighting::material(self, face, pname, params)
    }

    fn material_f(&mut self, face: GLenum, pname: GLenum, param: f32) {
        // As Mesa: glMaterialf is glMaterialfv of (param, 0, 0, 0).
        crate::lighting::material(self, face, pname, &[param, 0.0, 0.0, 0.0])
    }

    fn color_material(&mut self, face: GLenum, mode: GLenum) {
        crate::lighting::color_material(self, face, mode)
    }

    fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        crate::texcalls::gen_textures(self, n)
    }

    fn delete_textures(&mut self, names: &[u32]) {
        crate::texcalls::delete_textures(self, names)
    }

    fn bind_texture(&mut self, target: GLenum, name: u32) {
        crate::texcalls::bind_texture(self, target, name)
    }

    fn is_texture(&mut self, name: u32) -> bool {
        crate::texcalls::is_texture(self, name)
    }

    fn active_texture(&mut self, unit: GLenum) {
        crate::texcalls::active_texture(self, unit)
    }

    fn pixel_store_i(&mut self, pname: GLenum, param: i32) {
        crate::texcalls::pixel_store(self, pname, param)
    }

    fn tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        crate::texcalls::tex_image_2d(
            self,
            false,
            target,
            level,
            internal_format,
            (width, height),
            border,
            format,
            ty,
            pixels,
        )
    }

    fn tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        crate::texcalls::tex_sub_image_2d(
            self,
            false,
            target,
            level,
            (xoffset, yoffset),
            (width, height),
            format,
            ty,
            pixels,
        )
    }

    fn copy_tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) {
        crate::texcopy::copy_tex_image_2d(self, false, target, level, internal_format, [x, y, width, height], border)
    }

    fn copy_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        crate::texcopy::copy_tex_sub_image_2d(self, false, target, level, (xoffset, yoffset), [x, y, width, height])
    }

    #[allow(clippy::too_many_arguments)]
    fn tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        crate::texcalls::with_1d_unpack(self, |g| {
            crate::texcalls::tex_image_2d(
                g,
                true,
                target,
                level,
                internal_format,
                (width, 1),
                border,
                format,
                ty,
                pixels,
            )
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        width: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        crate::texcalls::with_1d_unpack(self, |g| {
            crate::texcalls::tex_sub_image_2d(g, true, target, level, (xoffset, 0), (width, 1), format, ty, pixels)
        })
    }

    fn copy_tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        x: i32,
        y: i32,
        width: i32,
        border: i32,
    ) {
        crate::texcopy::copy_tex_image_2d(self, true, target, level, internal_format, [x, y, width, 1], border)
    }

    fn copy_tex_sub_image_1d(&mut self, target: GLenum, level: i32, xoffset: i32, x: i32, y: i32, width: i32) {
        crate::texcopy::copy_tex_sub_image_2d(self, true, target, level, (xoffset, 0), [x, y, width, 1])
    }

    fn tex_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let size = (width, height, depth);
        crate::tex3d::tex_image_3d(self, target, level, internal_format, size, border, format, ty, pixels)
    }

    fn tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        let (offset, size) = ((xoffset, yoffset, zoffset), (width, height, depth));
        crate::tex3d::tex_sub_image_3d(self, target, level, offset, size, format, ty, pixels)
    }

    fn copy_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        crate::tex3d::copy_tex_sub_image_3d(self, target, level, (xoffset, yoffset, zoffset), [x, y, width, height])
    }

    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        crate::texparams::tex_parameter_scalar(self, target, pname, param as f32, Some(param))
    }

    fn tex_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        crate::texparams::tex_parameter_scalar(self, target, pname, param, None)
    }

    fn tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_parameter(self, target, pname, params, None)
    }

    fn tex_env_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        crate::texparams::tex_env(self, target, pname, &[param as f32, 0.0, 0.0, 0.0], Some(param))
    }

    fn tex_env_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        crate::texparams::tex_env(self, target, pname, &[param, 0.0, 0.0, 0.0], None)
    }

    fn tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_env(self, target, pname, params, None)
    }

    fn tex_gen_i(&mut self, coord: GLenum, pname: GLenum, param: i32) {
        crate::texparams::tex_gen(self, coord, pname, &[param as f32, 0.0, 0.0, 0.0], Some(param))
    }

    fn tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_gen(self, coord, pname, params, None)
    }

    fn generate_mipmap(&mut self, target: GLenum) {
        crate::texcalls::generate_mipmap(self, target)
    }

    fn glu_build_2d_mipmaps(
        &mut self,
        target: GLenum,
        internal_format: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) -> i32 {
        crate::glu::build_2d_mipmaps(self, target, internal_format, width, height, format, ty, data)
    }

    fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum) -> Vec<u8> {
        crate::texcopy::read_pixels(self, [x, y, w, h], format, ty)
    }

    fn read_pixels_to_pack_buffer(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        offset: usize,
    ) {
        crate::packbuf::read_pixels(self, [x, y, w, h], format, ty, offset)
    }

    fn raster_pos3f(&mut self, x: f32, y: f32, z: f32) {
        crate::drawpix::raster_pos(self, Vec4::new(x, y, z, 1.0))
    }

    fn window_pos2i(&mut self, x: i32, y: i32) {
        crate::drawpix::window_pos2i(self, x, y)
    }

    fn draw_pixels(&mut self, w: i32, h: i32, format: GLenum, ty: GLenum, pixels: &[u8]) {
        crate::drawpix::draw_pixels(self, w, h, format, ty, pixels)
    }

    fn bitmap(&mut self, w: i32, h: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bitmap: Option<&[u8]>) {
        crate::bitmap::bitmap(self, w, h, [xorig, yorig], [xmove, ymove], bitmap)
    }

    fn pixel_zoom(&mut self, x: f32, y: f32) {
        crate::pixelmap::pixel_zoom(self, x, y)
    }

    fn pixel_transfer_f(&mut self, pname: GLenum, param: f32) {
        crate::pixelmap::pixel_transfer(self, pname, param)
    }

    fn pixel_map_fv(&mut self, map: GLenum, mapsize: i32, values: &[f32]) {
        crate::pixelmap::pixel_map(self, map, mapsize, values)
    }

    fn get_pixel_map_fv(&mut self, map: GLenum) -> Vec<f32> {
        crate::pixelmap::get_pixel_map(self, map)
    }

    fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: GLenum) {
        crate::copypix::copy_pixels(self, [x, y, w, h], ty)
    }

    fn gen_framebuffers(&mut self, n: i32) -> Vec<u32> {
        crate::fbo::gen(self, n, false)
    }

    fn delete_framebuffers(&mut self, names: &[u32]) {
        crate::fbo::delete_framebuffers(self, names)
    }

    fn bind_framebuffer(&mut self, target: GLenum, fb: u32) {
        crate::fbo::bind_framebuffer(self, target, fb)
    }

    fn framebuffer_texture_2d(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        textarget: GLenum,
        texture: u32,
        level: i32,
    ) {
        crate::fbo::framebuffer_texture_2d(self, target, attachment, textarget, texture, level)
    }

    fn draw_elements_typed(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: &[u8]) {
        crate::vertex::draw_elements_typed(self, mode, count, ty, indices)
    }

    fn get_tex_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        crate::texparams::get_tex_parameter(self, target, pname).map(|v| v.floats()).unwrap_or_default()
    }

    fn get_tex_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        crate::texparams::get_tex_parameter(self, target, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn get_tex_gen_fv(&mut self, coord: GLenum, pname: GLenum) -> Vec<f32> {
        crate::texparams::get_tex_gen(self, coord, pname).map(|v| v.floats()).unwrap_or_default()
    }

    fn get_tex_gen_iv(&mut self, coord: GLenum, pname: GLenum) -> Vec<i32> {
        crate::texparams::get_tex_gen(self, coord, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn get_tex_env_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        crate::texparams::get_tex_env(self, target, pname).map(|v| v.floats()).unwrap_or_default()
    }

    fn get_tex_env_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        crate::texparams::get_tex_env(self, target, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn get_light_fv(&mut self, light: GLenum, pname: GLenum) -> Vec<f32> {
        crate::lighting::get_light(self, light, pname).map(|v| v.floats()).unwrap_or_default()
    }

    fn get_light_iv(&mut self, light: GLenum, pname: GLenum) -> Vec<i32> {
        crate::lighting::get_light(self, light, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn get_material_fv(&mut self, face: GLenum, pname: GLenum) -> Vec<f32> {
        crate::lighting::get_material(self, face, pname).map(|v| v.floats()).unwrap_or_default()
    }

    fn get_material_iv(&mut self, face: GLenum, pname: GLenum) -> Vec<i32> {
        crate::lighting::get_material(self, face, pname).map(|v| v.ints()).unwrap_or_default()
    }

    fn compressed_tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        width: i32,
        height: i32,
        border: i32,
        data: &[u8],
    ) {
        crate::compressed::tex_image_2d(self, target, level, internal_format, (width, height), border, data)
    }

    fn compressed_tex_image_1d(&mut self, target: GLenum, _: i32, _: GLenum, _: i32, _: i32, _: &[u8]) {
        crate::compressed::no_1d_3d_form(self, crate::compressed::Call::Image1D, target)
    }

    fn compressed_tex_sub_image_1d(&mut self, target: GLenum, _: i32, _: i32, _: i32, _: GLenum, _: &[u8]) {
        crate::compressed::no_1d_3d_form(self, crate::compressed::Call::SubImage1D, target)
    }

    fn compressed_tex_image_3d(&mut self, target: GLenum, _: i32, _: GLenum, _: (i32, i32, i32), _: i32, _: &[u8]) {
        crate::compressed::no_1d_3d_form(self, crate::compressed::Call::Image3D, target)
    }

    fn compressed_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        _: i32,
        _: (i32, i32, i32),
        _: (i32, i32, i32),
        _: GLenum,
        _: &[u8],
    ) {
        crate::compressed::no_1d_3d_form(self, crate::compressed::Call::SubImage3D, target)
    }

    fn compressed_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: GLenum,
        data: &[u8],
    ) {
        crate::compressed::tex_sub_image_2d(self, target, level, (xoffset, yoffset), (width, height), format, data)
    }

    fn get_tex_level_parameter_i(&mut self, target: GLenum, level: i32, pname: GLenum) -> i32 {
        crate::proxy::get_tex_level_parameter(self, target, level, pname)
    }

    fn gen_buffers(&mut self, n: i32) -> Vec<u32> {
        crate::buffers::gen(self, n)
    }
    fn delete_buffers(&mut self, names: &[u32]) {
        crate::buffers::delete(self, names)
    }
    fn is_buffer(&mut self, name: u32) -> bool {
        crate::buffers::is(self, name)
    }
    fn bind_buffer(&mut self, target: GLenum, buffer: u32) {
        crate::buffers::bind(self, target, buffer)
    }
    fn buffer_data(&mut self, target: GLenum, size: isize, data: Option<&[u8]>, usage: GLenum) {
        crate::buffers::data(self, target, size, data, usage)
    }
    fn buffer_sub_data(&mut self, target: GLenum, offset: isize, data: &[u8]) {
        crate::buffers::sub_data(self, target, offset, data)
    }
    fn get_buffer_sub_data(&mut self, target: GLenum, offset: isize, size: isize) -> Vec<u8> {
        crate::buffers::get_sub_data(self, target, offset, size)
    }
    fn map_buffer(&mut self, target: GLenum, access: GLenum) -> Option<Vec<u8>> {
        crate::buffers::map(self, target, access)
    }
    fn unmap_buffer(&mut self, target: GLenum, written: Option<&[u8]>) -> bool {
        crate::buffers::unmap(self, target, written)
    }
    fn get_buffer_parameter_i(&mut self, target: GLenum, pname: GLenum) -> i32 {
        crate::buffers::parameter(self, target, pname)
    }
    fn vertex_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::arrays::pointer(self, Which::Vertex, size, ty, stride, data)
    }
    fn normal_pointer_data(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::arrays::pointer(self, Which::Normal, 3, ty, stride, data)
    }
    fn color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::arrays::pointer(self, Which::Color, size, ty, stride, data)
    }
    fn tex_coord_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::arrays::pointer(self, Which::TexCoord, size, ty, stride, data)
    }
    fn interleaved_arrays(&mut self, format: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::arrays::interleaved(self, format, stride, data)
    }
    fn array_element(&mut self, i: i32) {
        crate::arrays::array_element(self, i)
    }
    fn secondary_color3f(&mut self, r: f32, g: f32, b: f32) {
        crate::seccolor::secondary_color3f(self, r, g, b)
    }
    fn secondary_color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::seccolor::secondary_color_pointer(self, size, ty, stride, data)
    }
    fn fog_coord_f(&mut self, coord: f32) {
        crate::seccolor::fog_coord_f(self, coord)
    }
    fn fog_coord_pointer_data(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        crate::seccolor::fog_coord_pointer(self, ty, stride, data)
    }
    fn edge_flag_pointer_data(&mut self, stride: i32, data: ArrayData<'_>) {
        crate::seccolor::edge_flag_pointer(self, stride, data)
    }
    fn draw_elements_data(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: ArrayData<'_>) {
        crate::arrays::draw_elements(self, mode, count, ty, indices)
    }
    fn draw_range_elements(
        &mut self,
        mode: GLenum,
        start: u32,
        end: u32,
        count: i32,
        ty: GLenum,
        indices: ArrayData<'_>,
    ) {
        crate::arrays::draw_range_elements(self, mode, start, end, count, ty, indices)
    }
    fn multi_draw_arrays(&mut self, mode: GLenum, first: &[i32], count: &[i32]) {
        crate::arrays::multi_draw_arrays(self, mode, first, count)
    }
    fn multi_draw_elements(&mut self, mode: GLenum, count: &[i32], ty: GLenum, indices: &[ArrayData<'_>]) {
        crate::arrays::multi_draw_elements(self, mode, count, ty, indices)
    }
    fn get_pointer_v(&mut self, pname: GLenum) -> Option<usize> {
        crate::arrays::get_pointer(self, pname)
    }
    fn render_mode(&mut self, mode: GLenum) -> i32 {
        crate::select::render_mode(self, mode)
    }
    fn select_buffer(&mut self, size: i32) {
        crate::select::select_buffer(self, size)
    }
    fn feedback_buffer(&mut self, size: i32, ty: GLenum) {
        crate::select::feedback_buffer(self, size, ty)
    }
    fn init_names(&mut self) {
        crate::select::init_names(self)
    }
    fn load_name(&mut self, name: u32) {
        crate::select::load_name(self, name)
    }
    fn push_name(&mut self, name: u32) {
        crate::select::push_name(self, name)
    }
    fn pop_name(&mut self) {
        crate::select::pop_name(self)
    }
    fn pass_through(&mut self, token: f32) {
        crate::select::pass_through(self, token)
    }
    fn selection_buffer_data(&mut self) -> Vec<u32> {
        crate::select::selection_data(self)
    }
    fn feedback_buffer_data(&mut self) -> Vec<f32> {
        crate::select::feedback_data(self)
    }
    fn rect_f(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        crate::vertex::rect(self, x1, y1, x2, y2)
    }
    fn call_lists(&mut self, n: i32, ty: GLenum, lists: &[u8]) {
        crate::lists::call_lists(self, n, ty, lists)
    }
    fn list_base(&mut self, base: u32) {
        crate::lists::list_base(self, base)
    }
    fn get_string(&mut self, name: GLenum) -> Option<String> {
        crate::strings::get_string(self, name)
    }

    fn check_framebuffer_status(&mut self, target: GLenum) -> GLenum {
        crate::fbo::check_framebuffer_status(self, target)
    }

    fn is_framebuffer(&mut self, fb: u32) -> bool {
        crate::fbo::is_framebuffer(self, fb)
    }

    fn gen_renderbuffers(&mut self, n: i32) -> Vec<u32> {
        crate::fbo::gen(self, n, true)
    }

    fn delete_renderbuffers(&mut self, names: &[u32]) {
        crate::fbo::delete_renderbuffers(self, names)
    }

    fn bind_renderbuffer(&mut self, target: GLenum, rb: u32) {
        crate::fbo::bind_renderbuffer(self, target, rb)
    }

    fn renderbuffer_storage(&mut self, target: GLenum, internal: GLenum, w: i32, h: i32) {
        crate::fbo::renderbuffer_storage(self, target, internal, w, h)
    }

    fn framebuffer_renderbuffer(&mut self, target: GLenum, attachment: GLenum, rbtarget: GLenum, rb: u32) {
        crate::fbo::framebuffer_renderbuffer(self, target, attachment, rbtarget, rb)
    }

    fn is_renderbuffer(&mut self, rb: u32) -> bool {
        crate::fbo::is_renderbuffer(self, rb)
    }
    fn get_framebuffer_attachment_parameter_i(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> Option<i32> {
        crate::fbquery::get(self, target, attachment, pname)
    }

    fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: GLbitfield, filter: GLenum) {
        crate::blit::blit_framebuffer(self, crate::blit::Blit { src, dst, mask, filter })
    }

    fn polycube_image(&mut self, index: Option<&crate::polycube::PolycubeIndex<'_>>) {
        crate::polycube::polycube_image(self, index);
    }

    // Evaluators.
    fn map1_f(&mut self, target: GLenum, u1: f32, u2: f32, stride: i32, order: i32, points: &[f32]) {
        crate::eval::map(
            self,
            false,
            target,
            [u1, u2, 0.0, 1.0],
            [stride, 0],
            [order, 1],
            crate::eval::Points::F32(points),
        )
    }

    fn map1_d(&mut self, target: GLenum, u1: f64, u2: f64, stride: i32, order: i32, points: &[f64]) {
        let d = [u1 as f32, u2 as f32, 0.0, 1.0];
        crate::eval::map(self, false, target, d, [stride, 0], [order, 1], crate::eval::Points::F64(points))
    }

    fn map2_f(
        &mut self,
        target: GLenum,
        u1: f32,
        u2: f32,
        ustride: i32,
        uorder: i32,
        v1: f32,
        v2: f32,
        vstride: i32,
        vorder: i32,
        points: &[f32],
    ) {
        let p = crate::eval::Points::F32(points);
        crate::eval::map(self, true, target, [u1, u2, v1, v2], [ustride, vstride], [uorder, vorder], p)
    }

    fn map2_d(
        &mut self,
        target: GLenum,
        u1: f64,
        u2: f64,
        ustride: i32,
        uorder: i32,
        v1: f64,
        v2: f64,
        vstride: i32,
        vorder: i32,
        points: &[f64],
    ) {
        let d = [u1 as f32, u2 as f32, v1 as f32, v2 as f32];
        let p = crate::eval::Points::F64(points);
        crate::eval::map(self, true, target, d, [ustride, vstride], [uorder, vorder], p)
    }

    fn map_grid1_f(&mut self, un: i32, u1: f32, u2: f32) {
        crate::eval::map_grid1(self, un, u1, u2)
    }

    fn map_grid2_f(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
        crate::eval::map_grid2(self, un, u1, u2, vn, v1, v2)
    }

    fn eval_coord1_f(&mut self, u: f32) {
        crate::evalcoord::eval_coord1(self, u)
    }

    fn eval_coord2_f(&mut self, u: f32, v: f32) {
        crate::evalcoord::eval_coord2(self, u, v)
    }

    fn eval_point1(&mut self, i: i32) {
        crate::evalcoord::eval_point1(self, i)
    }

    fn eval_point2(&mut self, i: i32, j: i32) {
        crate::evalcoord::eval_point2(self, i, j)
    }

    fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        crate::evalcoord::eval_mesh1(self, mode, i1, i2)
    }

    fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        crate::evalcoord::eval_mesh2(self, mode, i1, i2, j1, j2)
    }

    fn get_map_fv(&mut self, target: GLenum, query: GLenum) -> Vec<f32> {
        crate::eval::get_map(self, target, query).floats()
    }

    fn get_map_iv(&mut self, target: GLenum, query: GLenum) -> Vec<i32> {
        crate::eval::get_map(self, target, query).ints()
    }

    // ---- texapi: buffer ranges, texture queries ----------------------------------------
    fn map_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: GLbitfield,
    ) -> Option<Vec<u8>> {
        crate::maprange::map_range(self, target, offset, length, access)
    }
    fn flush_mapped_buffer_range(&mut self, target: GLenum, offset: isize, length: isize, mapping: Option<&[u8]>) {
        crate::maprange::flush_range(self, target, offset, length, mapping)
    }
    fn get_tex_image(&mut self, target: GLenum, level: i32, format: GLenum, ty: GLenum, offset: usize) -> Vec<u8> {
        crate::getteximage::get_tex_image(self, target, level, format, ty, offset)
    }
    fn tex_storage_1d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32) {
        crate::texstorage::tex_storage(self, 1, target, levels, internal_format, (width, 1, 1))
    }
    fn tex_storage_2d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32, height: i32) {
        crate::texstorage::tex_storage(self, 2, target, levels, internal_format, (width, height, 1))
    }
    fn tex_storage_3d(&mut self, target: GLenum, levels: i32, internal: GLenum, width: i32, height: i32, depth: i32) {
        crate::texstorage::tex_storage(self, 3, target, levels, internal, (width, height, depth))
    }
}
