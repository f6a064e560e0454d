//! Every `Gl` method that takes a GL enum (a `GLenum` or `GLbitfield` argument) has a typed
//! form in `TypedGl`, or is listed in [`EXEMPT`] with the reason.
//!
//! The test reads the sources: `src/api.rs` for the enum-taking methods of `Gl`, and
//! `src/typed.rs` for the typed methods. A typed counterpart is one named in [`TYPED`]
//! for the raw method whose body calls the raw method (`self.raw(`), so a mapping to a
//! method that forwards elsewhere fails too. A new enum-taking `Gl` method fails the test
//! until it gets a typed form or an exemption.

/// Raw `Gl` method → its typed forms in `TypedGl` (several where one GL call has a typed
/// method per parameter, e.g. glTexParameteri).
const TYPED: &[(&str, &[&str])] = &[
    ("enable", &["enable_cap"]),
    ("disable", &["disable_cap"]),
    ("is_enabled", &["is_cap_enabled"]),
    ("push_attrib", &["push_attribs"]),
    ("clear", &["clear_buffers"]),
    ("accum", &["accum_op"]),
    ("begin_query", &["begin_query_of"]),
    ("end_query", &["end_query_of"]),
    ("get_query_iv", &["query_param"]),
    ("get_query_object_iv", &["query_object_i"]),
    ("get_query_object_uiv", &["query_object_u"]),
    ("depth_func", &["depth"]),
    ("cull_face", &["cull"]),
    ("front_face", &["front"]),
    ("shade_model", &["shade"]),
    ("provoking_vertex", &["provoking"]),
    ("blend_func", &["blend"]),
    ("blend_func_separate", &["blend_separate"]),
    ("blend_equation", &["blend_eq"]),
    ("blend_equation_separate", &["blend_eq_separate"]),
    ("alpha_func", &["alpha"]),
    ("polygon_mode", &["polygon"]),
    ("hint", &["set_hint"]),
    ("matrix_mode", &["set_matrix_mode"]),
    ("begin", &["begin_mode"]),
    ("multi_tex_coord4f", &["multi_tex_coord"]),
    ("enable_client_state", &["enable_array"]),
    ("disable_client_state", &["disable_array"]),
    ("client_active_texture", &["client_active_unit"]),
    ("draw_arrays", &["draw_arrays_mode"]),
    ("draw_elements_u32", &["draw_elements_u32_mode"]),
    ("draw_elements_u16", &["draw_elements_u16_mode"]),
    ("draw_elements_typed", &["draw_elements_of"]),
    ("new_list", &["new_list_mode"]),
    ("light_fv", &["light_vec", "light_spot_direction"]),
    ("light_f", &["light_scalar"]),
    ("light_model_fv", &["light_model_ambient"]),
    ("light_model_i", &["light_model_local_viewer", "light_model_two_side", "light_model_color_control"]),
    ("fog_f", &["fog_density", "fog_range"]),
    ("fog_i", &["fog_mode", "fog_coord_source"]),
    ("fog_fv", &["fog_color"]),
    ("point_parameter_f", &["point_size_clamp"]),
    ("point_parameter_fv", &["point_attenuation"]),
    ("point_parameter_iv", &["point_attenuation_i"]),
    ("point_parameter_i", &["point_sprite_origin"]),
    ("fog_iv", &["fog_color_i"]),
    ("material_fv", &["material_color"]),
    ("material_f", &["material_shininess"]),
    ("color_material", &["color_material_mode"]),
    ("bind_texture", &["bind_tex"]),
    ("active_texture", &["active_unit"]),
    ("pixel_store_i", &["pixel_store"]),
    ("tex_image_2d", &["tex_image"]),
    ("tex_sub_image_2d", &["tex_sub_image"]),
    ("copy_tex_image_2d", &["copy_tex_image"]),
    ("pixel_transfer_f", &["pixel_transfer", "pixel_transfer_index", "pixel_transfer_flag"]),
    ("pixel_map_fv", &["pixel_map"]),
    ("pixel_map_uiv", &["pixel_map_u32"]),
    ("pixel_map_usv", &["pixel_map_u16"]),
    ("get_pixel_map_fv", &["pixel_map_values"]),
    ("get_pixel_map_uiv", &["pixel_map_values_u32"]),
    ("get_pixel_map_usv", &["pixel_map_values_u16"]),
    ("copy_pixels", &["copy_pixels_of"]),
    ("convolution_filter_1d", &["convolution_filter_1d_as"]),
    ("convolution_filter_2d", &["convolution_filter_2d_as"]),
    ("separable_filter_2d", &["separable_filter_2d_as"]),
    ("copy_convolution_filter_1d", &["copy_convolution_filter_1d_as"]),
    ("copy_convolution_filter_2d", &["copy_convolution_filter_2d_as"]),
    ("convolution_parameter_f", &["convolution_border_mode"]),
    ("convolution_parameter_fv", &["convolution_vector"]),
    ("get_convolution_filter", &["convolution_filter_image"]),
    ("get_separable_filter", &["separable_filter_images"]),
    ("get_convolution_parameter_fv", &["convolution_vector_value"]),
    ("copy_tex_sub_image_2d", &["copy_tex_sub_image"]),
    ("tex_image_1d", &["tex_image_1d_as"]),
    ("tex_sub_image_1d", &["tex_sub_image_1d_as"]),
    ("compressed_tex_image_2d", &["compressed_tex_image_as"]),
    ("compressed_tex_sub_image_2d", &["compressed_tex_sub_image_as"]),
    ("copy_tex_image_1d", &["copy_tex_image_1d_as"]),
    ("copy_tex_sub_image_1d", &["copy_tex_sub_image_1d_as"]),
    ("map1_f", &["map1"]),
    ("map1_d", &["map1_doubles"]),
    ("map2_f", &["map2"]),
    ("map2_d", &["map2_doubles"]),
    ("eval_mesh1", &["eval_mesh1_mode"]),
    ("eval_mesh2", &["eval_mesh2_mode"]),
    ("get_map_fv", &["map1_values", "map2_values"]),
    ("get_map_iv", &["map1_ints", "map2_ints"]),
    ("tex_image_3d", &["tex_image_3d_as"]),
    ("tex_sub_image_3d", &["tex_sub_image_3d_as"]),
    ("copy_tex_sub_image_3d", &["copy_tex_sub_image_3d_as"]),
    (
        "tex_parameter_i",
        &["set_min_filter", "set_mag_filter", "set_wrap", "set_base_level", "set_max_level", "set_generate_mipmap"],
    ),
    ("tex_parameter_f", &["set_min_lod", "set_max_lod", "set_lod_bias"]),
    ("tex_parameter_fv", &["set_border_color"]),
    ("sampler_parameter_i", &["sampler_min_filter", "sampler_mag_filter", "sampler_wrap"]),
    ("sampler_parameter_f", &["sampler_min_lod", "sampler_max_lod", "sampler_lod_bias"]),
    ("sampler_parameter_iv", &["sampler_border_color_i"]),
    ("sampler_parameter_fv", &["sampler_border_color"]),
    ("get_sampler_parameter_iv", &["sampler_param_ints"]),
    ("get_sampler_parameter_fv", &["sampler_param_value"]),
    (
        "tex_env_i",
        &[
            "set_env_mode",
            "set_combine_rgb",
            "set_combine_alpha",
            "set_combine_rgb_arg",
            "set_combine_alpha_arg",
            "set_coord_replace",
        ],
    ),
    ("tex_env_f", &["set_unit_lod_bias", "set_combine_scale"]),
    ("get_light_fv", &["light_vec_value", "light_spot_direction_value", "light_scalar_value"]),
    ("get_light_iv", &["light_vec_ints"]),
    ("get_material_fv", &["material_color_value", "material_shininess_value"]),
    ("get_material_iv", &["material_color_ints"]),
    ("get_tex_env_fv", &["tex_env_value"]),
    ("get_tex_parameter_fv", &["tex_parameter_value"]),
    ("get_tex_parameter_iv", &["tex_parameter_ints"]),
    ("get_tex_gen_fv", &["tex_gen_value"]),
    ("get_tex_gen_iv", &["tex_gen_ints", "tex_gen_mode_value"]),
    ("get_tex_env_iv", &["tex_env_ints"]),
    ("tex_env_fv", &["set_env_color"]),
    ("tex_gen_i", &["set_tex_gen"]),
    ("tex_gen_fv", &["set_eye_plane", "set_object_plane"]),
    ("generate_mipmap", &["generate_mipmaps"]),
    ("glu_build_2d_mipmaps", &["glu_build_mipmaps"]),
    ("read_pixels", &["read_pixels_as"]),
    ("read_pixels_to_pack_buffer", &["read_pixels_to_pack_buffer_as"]),
    ("draw_pixels", &["draw_pixels_as"]),
    ("bind_framebuffer", &["bind_fbo"]),
    ("framebuffer_texture_2d", &["framebuffer_texture"]),
    ("check_framebuffer_status", &["framebuffer_status"]),
    ("blit_framebuffer", &["blit"]),
    ("bind_renderbuffer", &["bind_rbo"]),
    ("renderbuffer_storage", &["renderbuffer_storage_as"]),
    ("framebuffer_renderbuffer", &["framebuffer_rbo"]),
    ("get_tex_level_parameter_i", &["tex_level_parameter"]),
    ("get_framebuffer_attachment_parameter_i", &["framebuffer_attachment_parameter"]),
    ("stencil_func", &["stencil"]),
    ("stencil_func_separate", &["stencil_separate"]),
    ("active_stencil_face", &["active_stencil_face_of"]),
    ("stencil_func_separate_ati", &["stencil_separate_ati"]),
    ("stencil_op", &["stencil_ops"]),
    ("stencil_op_separate", &["stencil_ops_separate"]),
    ("stencil_mask_separate", &["stencil_mask_face"]),
    ("clip_plane", &["set_clip_plane"]),
    ("get_clip_plane", &["clip_plane_of"]),
    ("logic_op", &["logic"]),
    ("draw_buffer", &["draw_to"]),
    ("read_buffer", &["read_from"]),
    ("bind_buffer", &["bind_buf"]),
    ("buffer_data", &["buffer_data_as"]),
    ("buffer_sub_data", &["buffer_sub_data_as"]),
    ("get_buffer_sub_data", &["buffer_bytes"]),
    ("map_buffer", &["map_buf"]),
    ("unmap_buffer", &["unmap_buf"]),
    ("map_buffer_range", &["map_range"]),
    ("flush_mapped_buffer_range", &["flush_range"]),
    ("get_tex_image", &["tex_image_of"]),
    ("tex_storage_1d", &["storage_1d"]),
    ("tex_storage_2d", &["storage_2d"]),
    ("tex_storage_3d", &["storage_3d"]),
    ("get_buffer_parameter_i", &["buffer_parameter"]),
    ("vertex_pointer_data", &["vertex_array"]),
    ("normal_pointer_data", &["normal_array"]),
    ("color_pointer_data", &["color_array"]),
    ("secondary_color_pointer_data", &["secondary_color_array"]),
    ("fog_coord_pointer_data", &["fog_coord_array"]),
    ("tex_coord_pointer_data", &["tex_coord_array"]),
    ("interleaved_arrays", &["interleaved"]),
    ("draw_elements_data", &["draw_elements_at"]),
    ("draw_range_elements", &["draw_range_elements_at"]),
    ("multi_draw_arrays", &["multi_draw_arrays_mode"]),
    ("multi_draw_elements", &["multi_draw_elements_mode"]),
    ("multi_mode_draw_arrays", &["multi_mode_draw_arrays_of"]),
    ("multi_mode_draw_elements", &["multi_mode_draw_elements_of"]),
    ("call_lists", &["call_lists_of"]),
    ("get_string", &["string"]),
    ("get_pointer_v", &["array_pointer"]),
    ("index_pointer", &["index_array"]),
    ("draw_buffers", &["draw_to_buffers"]),
    ("push_client_attrib", &["push_client_attribs"]),
    ("render_mode", &["set_render_mode"]),
    ("feedback_buffer", &["feedback_buffer_of"]),
    ("color_table", &["color_table_of"]),
    ("color_sub_table", &["color_sub_table_of"]),
    ("copy_color_table", &["copy_color_table_of"]),
    ("copy_color_sub_table", &["copy_color_sub_table_of"]),
    ("color_table_parameter_fv", &["color_table_param"]),
    ("color_table_parameter_iv", &["color_table_param_i"]),
    ("get_color_table", &["color_table_data"]),
    ("get_color_table_parameter_fv", &["color_table_value"]),
    ("get_color_table_parameter_iv", &["color_table_ints"]),
    ("histogram", &["histogram_of"]),
    ("reset_histogram", &["reset_histogram_counts"]),
    ("get_histogram", &["histogram_data"]),
    ("get_histogram_parameter_fv", &["histogram_value"]),
    ("get_histogram_parameter_iv", &["histogram_ints"]),
    ("minmax", &["minmax_of"]),
    ("reset_minmax", &["reset_minmax_values"]),
    ("get_minmax", &["minmax_data"]),
    ("get_minmax_parameter_fv", &["minmax_value"]),
    ("get_minmax_parameter_iv", &["minmax_ints"]),
];

/// Enum-taking `Gl` methods with no typed form, and why.
const EXEMPT: &[(&str, &str)] = &[
    ("compressed_tex_image_1d", "no compressed format has a 1D form in a GL 2.1 context: every call is GL's error"),
    ("compressed_tex_sub_image_1d", "as compressed_tex_image_1d: GL's error only"),
    ("compressed_tex_image_3d", "S3TC and RGTC have no 3D form in a GL 2.1 context: every call is GL's error"),
    ("compressed_tex_sub_image_3d", "as compressed_tex_image_3d: GL's error only"),
    (
        "get_integer_v",
        "queries: hundreds of pnames with different result counts and meanings; a closed \
         enum would be a copy of the state tables, and a wrong pname only returns nothing",
    ),
    ("get_float_v", "queries: as get_integer_v"),
    ("get_boolean_v", "queries: as get_integer_v"),
    ("get_double_v", "queries: as get_integer_v"),
];

/// `(name, parameter text)` of every `fn` declared in `src`, parameters up to the
/// closing parenthesis (signatures span lines; return types are left out).
fn fns(src: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = src;
    while let Some(i) = rest.find("fn ") {
        let at_word = i == 0 || !rest.as_bytes()[i - 1].is_ascii_alphanumeric() && rest.as_bytes()[i - 1] != b'_';
        let after = &rest[i + 3..];
        rest = after;
        if !at_word {
            continue;
        }
        let name: String = after.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        let Some(open) = after.find('(') else { break };
        if open != name.len() || name.is_empty() {
            continue;
        }
        let mut depth = 0;
        let mut end = open;
        for (j, c) in after[open..].char_indices() {
            match c {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + j;
                        break;
                    }
                }
                _ => {}
            }
        }
        out.push((name, after[open + 1..end].to_string()));
    }
    out
}

/// The enum-taking methods of the `Gl` trait.
fn enum_taking_gl_methods() -> Vec<String> {
    let api = include_str!("../src/api.rs");
    let start = api.find("pub trait Gl").expect("api.rs declares the Gl trait");
    fns(&api[start..])
        .into_iter()
        .filter(|(_, params)| params.contains("GLenum") || params.contains("GLbitfield"))
        .map(|(name, _)| name)
        .collect()
}

/// The body of typed method `name` in typed.rs: from its `fn` to the next method's.
fn typed_body(name: &str) -> Option<&'static str> {
    let typed = include_str!("../src/typed.rs");
    let start = typed.find(&format!("    fn {name}("))?;
    let rest = &typed[start + 4..];
    let end = rest.find("\n    fn ").unwrap_or(rest.len());
    Some(&rest[..end])
}

#[test]
fn parser_finds_the_gl_methods_it_must() {
    let m = enum_taking_gl_methods();
    // A sample across the trait, multi-line signatures and GLbitfield included; and the
    // enum-free ones left out.
    for name in ["enable", "clear", "tex_image_2d", "framebuffer_texture_2d", "get_tex_level_parameter_i"] {
        assert!(m.iter().any(|n| n == name), "{name} not found in {m:?}");
    }
    for name in ["get_error", "vertex3f", "gen_textures", "call_list"] {
        assert!(!m.iter().any(|n| n == name), "{name} takes no enum");
    }
    assert!(m.len() > 50, "only {} enum-taking methods found", m.len());
}

#[test]
fn every_enum_taking_gl_method_has_a_typed_form_or_an_exemption() {
    let mut missing = Vec::new();
    let mut broken = Vec::new();
    for raw in enum_taking_gl_methods() {
        let exempt = EXEMPT.iter().any(|(n, why)| *n == raw && !why.is_empty());
        let typed = TYPED.iter().find(|(n, _)| *n == raw).map(|(_, t)| *t);
        match (typed, exempt) {
            (None, false) => missing.push(raw),
            (Some(_), true) => broken.push(format!("{raw}: both mapped and exempt")),
            (None, true) => {}
            (Some(typed), false) => {
                for t in typed {
                    match typed_body(t) {
                        None => broken.push(format!("{raw}: typed method `{t}` is not in typed.rs")),
                        Some(body) if !body.contains(&format!("self.{raw}(")) => {
                            broken.push(format!("{raw}: `{t}` does not call `self.{raw}(`"))
                        }
                        Some(_) => {}
                    }
                }
            }
        }
    }
    assert!(
        missing.is_empty() && broken.is_empty(),
        "Gl methods taking an enum with no typed form (add one to TypedGl and TYPED, or an EXEMPT \
         entry with the reason): {missing:?}; wrong entries: {broken:?}"
    );
}

#[test]
fn tables_name_only_current_gl_methods() {
    let m = enum_taking_gl_methods();
    for (raw, _) in TYPED.iter().map(|(r, t)| (r, t.len())).chain(EXEMPT.iter().map(|(r, _)| (r, 0))) {
        assert!(m.iter().any(|n| n == raw), "table entry {raw} is no enum-taking Gl method");
    }
}
