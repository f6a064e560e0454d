//! Every shader shape compiles; errors name file and line; modules are cached per key.
use ffvk_gl::enums::{ColorMaterialMode, CompareFunc, Face, Swizzle, TexGenMode};
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::texture::TexTarget;
use ffvk_shadergen::*;

fn all_keys() -> Vec<ShaderKey> {
    let mut keys = vec![ShaderKey::default()];
    let mut k = ShaderKey::default();
    k.vs.light = LightKey {
        enabled: true,
        lights: 0b11,
        two_side: true,
        local_viewer: true,
        separate_specular: true,
        color_material: Some((Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse)),
        positional: 0b10,
        spot: 0b10,
        specular: true,
    };
    k.vs.normalize = true;
    k.vs.flat = true;
    k.fs.flat = true;
    k.fs.two_side_color = true;
    k.fs.separate_specular_color = true;
    k.fs.alpha_func = Some(CompareFunc::Greater);
    keys.push(k);
    let gens = TexGenMode::ALL;
    let bases = [
        BaseFormat::Rgba,
        BaseFormat::Rgb,
        BaseFormat::Luminance,
        BaseFormat::LuminanceAlpha,
        BaseFormat::Intensity,
        BaseFormat::Alpha,
        BaseFormat::Red,
        BaseFormat::Rg,
    ];
    for i in 0..MAX_UNITS {
        let mut k = ShaderKey::default();
        k.vs.units[i] = VertexUnitKey {
            enabled: true,
            texgen: [
                Some(gens[i % 5]),
                Some(gens[(i + 1) % 5]),
                Some(gens[(i + 3) % 5]),
                Some(TexGenMode::ObjectLinear),
            ],
            texmat: true,
        };
        k.fs.units[i] = FragmentUnitKey {
            target: Some(
                [TexTarget::Tex2D, TexTarget::CubeMap, TexTarget::Tex1D, TexTarget::Tex3D, TexTarget::Rect][i % 5],
            ),
            env_color: EnvColor::ALL[i % 6],
            env_alpha: EnvAlpha::ALL[i % 5],
            gl_clamp: [true, true, i % 4 == 3],
            mirror: [i % 3 == 0, true, i % 8 == 7],
            expand: bases[i % 8],
            // Every other unit combines, with crossbar sources and scales.
            combine: (i % 2 == 1).then(|| {
                use ffvk_gl::enums::{CombineFunc as F, CombineOperand as O, CombineSource as S};
                CombineKey {
                    rgb: F::ALL[i % F::ALL.len()],
                    alpha: [F::Interpolate, F::AddSigned, F::ModulateSubtractAti, F::Replace][i % 4],
                    src_rgb: [S::Texture, S::ALL[(i + 6) % S::ALL.len()], S::Constant, S::ALL[i % S::ALL.len()]],
                    op_rgb: [O::OneMinusSrcColor, O::SrcAlpha, O::OneMinusSrcAlpha, O::SrcColor],
                    src_alpha: [S::PrimaryColor, S::Previous, S::Texture0, S::Zero],
                    op_alpha: [O::SrcAlpha, O::OneMinusSrcAlpha, O::SrcAlpha, O::OneMinusSrcAlpha],
                    rgb_shift: (i % 3) as u8,
                    alpha_shift: 2,
                    // COMBINE4_NV's sums of products on every other unit.
                    four: i % 2 == 1,
                }
            }),
            // Units 2 and 5 sample a polycube (one class, then all seven).
            polycube: [0, 0, 1, 0, 0, 127, 0, 0][i],
            // Every third unit swizzles, with zero and one.
            swizzle: (i % 3 == 2).then_some([Swizzle::Alpha, Swizzle::One, Swizzle::Red, Swizzle::Zero]),
            // ARB_shadow: every func, nearest (units 0, 2, …) and bilinear (1, 3, …).
            shadow: if i % 4 == 3 { 0 } else { (1 + i % 8) as u8 | if i % 2 == 1 { 16 } else { 0 } },
        };
        k.vs.rescale_normal = true;
        k.vs.points = true;
        keys.push(k);
    }
    keys
}

/// Mesa keeps one key per stage too: texgen is vertex-only, so changing it compiles a new
/// vertex shader and reuses the fragment shader; an env-mode change does the opposite.
#[test]
fn a_texgen_change_recompiles_only_the_vertex_shader() {
    let mut c = ShaderCompiler::new().expect("shaderc");
    let mut k = ShaderKey::default();
    k.vs.units[0].enabled = true;
    k.fs.units[0].target = Some(TexTarget::Tex2D);
    k.fs.units[0].env_color = EnvColor::Modulate;
    k.fs.units[0].env_alpha = EnvAlpha::Modulate;
    for stage in [Stage::Vertex, Stage::Fragment] {
        c.spirv(stage, &k).unwrap_or_else(|e| panic!("{e}"));
    }
    assert_eq!((c.compiled(Stage::Vertex), c.compiled(Stage::Fragment)), (1, 1));
    k.vs.units[0].texgen[0] = Some(TexGenMode::SphereMap);
    k.vs.units[0].texgen[1] = Some(TexGenMode::SphereMap);
    for stage in [Stage::Vertex, Stage::Fragment] {
        c.spirv(stage, &k).unwrap_or_else(|e| panic!("{e}"));
    }
    assert_eq!((c.compiled(Stage::Vertex), c.compiled(Stage::Fragment)), (2, 1), "texgen is vertex-only");
    k.fs.units[0].env_color = EnvColor::Tex;
    for stage in [Stage::Vertex, Stage::Fragment] {
        c.spirv(stage, &k).unwrap_or_else(|e| panic!("{e}"));
    }
    assert_eq!((c.compiled(Stage::Vertex), c.compiled(Stage::Fragment)), (2, 2), "the env mode is fragment-only");
}

/// Every named code the templates use is one ffvk-shadergen generates from the Rust enums
/// (an unknown name would silently read as 0 in `#if`).
#[test]
fn glsl_codes_come_from_the_rust_enums() {
    let generated: Vec<&str> = codes().into_iter().map(|(n, _)| n).collect();
    let fields: Vec<String> = ShaderKey::default().defines().into_iter().map(|(n, _)| n).collect();
    let prefixes = ["TARGET_", "GEN_", "ENV_RGB_", "ENV_A_", "EXPAND_", "ALPHA_", "CM_", "PARABOLOID_", "CMB_"];
    for file in [
        "ff.vert",
        "ff.frag",
        "common.glsl",
        "texgen_unit.glsl",
        "texsample_unit.glsl",
        "texenv_unit.glsl",
        "combine.glsl",
        "lighting.glsl",
        "light_one.glsl",
    ] {
        let text = source(file).expect("source");
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            let words: Vec<&str> = code.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).collect();
            for word in &words {
                if prefixes.iter().any(|p| word.starts_with(p)) && !fields.iter().any(|f| f == word) {
                    assert!(generated.contains(word), "{file}: {word} is not generated from an enum");
                }
            }
            if let Some(name) = code.trim_start().strip_prefix("#define ") {
                let name = name.split_whitespace().next().unwrap_or("");
                assert!(!generated.contains(&name), "{file} defines the code {name} by hand");
            }
        }
    }
}

#[test]
fn every_shape_compiles_and_is_cached() {
    let mut c = ShaderCompiler::new().expect("shaderc");
    let keys = all_keys();
    for k in &keys {
        for stage in [Stage::Vertex, Stage::Fragment] {
            let a = c.spirv(stage, k).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(a[0], 0x0723_0203, "SPIR-V magic");
            let b = c.spirv(stage, k).unwrap();
            assert!(std::sync::Arc::ptr_eq(&a, &b), "second lookup is served from the cache");
        }
    }
    assert_eq!(c.cached(), keys.len() * 2);
}

#[test]
fn compile_error_names_file_and_line() {
    let c = ShaderCompiler::new().expect("shaderc");
    let defs =
        vec![("U0_TARGET".to_string(), "1".to_string()), ("U0_ENV_RGB".to_string(), "syntax error here".to_string())];
    let err = c.compile("ff.frag", Stage::Fragment, &defs).unwrap_err();
    match &err {
        ShaderError::Compile { file, line, defines, .. } => {
            assert!(file.ends_with(".glsl") || file.ends_with(".frag"), "{err}");
            assert!(*line > 0, "{err}");
            assert!(defines.contains("U0_ENV_RGB syntax error here"));
        }
        e => panic!("unexpected {e}"),
    }
    assert!(c.compile("missing.frag", Stage::Fragment, &[]).is_err());
}

/// The general variant of every covered shape compiles, and its structure forgets exactly
/// the covered fields: two keys that differ only in covered fields share a structure.
#[test]
fn general_variant_of_every_shape_compiles() {
    let c = ShaderCompiler::new().expect("shaderc");
    let mut keys = all_keys();
    // Structural facts from points, sprites and user clip planes.
    let mut k = keys[2];
    k.vs.point_legacy = true;
    k.vs.point_atten = true;
    k.vs.clip_planes = 0b100101;
    k.fs.sprite_units = 0b1;
    k.fs.sprite_lower_left = true;
    keys.push(k);
    for mut k in keys {
        // GL_COMBINE, polycube targets and shadow comparisons are not covered: those draws compile their
        // specialised pipeline synchronously. The rest of such a key is.
        // ARB_shadow comparisons are not covered either.
        if k.fs.units.iter().any(|u| u.combine.is_some() || u.polycube != 0 || u.shadow != 0) {
            assert_eq!(uber_structure(&k), None, "combine/polycube/shadow are not covered");
            for u in &mut k.fs.units {
                u.combine = None;
                u.polycube = 0;
                u.shadow = 0;
            }
        }
        let s = uber_structure(&k).expect("these keys are covered");
        for (file, stage, d) in [
            ("ff.vert", Stage::Vertex, uber_vertex_defines(&s)),
            ("ff.frag", Stage::Fragment, uber_fragment_defines(&s)),
        ] {
            let words = c.compile(file, stage, &d).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(words[0], 0x0723_0203, "SPIR-V magic");
        }
    }
    let mut a = ShaderKey::default();
    a.vs.units[0].enabled = true;
    a.fs.units[0].target = Some(TexTarget::Tex2D);
    let mut b = a;
    b.vs.units[0].texgen = [Some(TexGenMode::SphereMap), Some(TexGenMode::SphereMap), None, None];
    b.vs.light.enabled = true;
    b.vs.light.lights = 0b101;
    b.fs.units[0].env_color = EnvColor::Decal;
    b.fs.alpha_func = Some(CompareFunc::Less);
    b.fs.fog = Some(ffvk_gl::enums::FogMode::Exp);
    b.vs.fog = true;
    assert_eq!(uber_structure(&a), uber_structure(&b));
    assert_ne!(uber_words(&a), uber_words(&b));
    let mut layered = a;
    layered.vs.layered = true;
    assert!(!uber_covers(&layered), "layered capture is not covered");
}

/// `source(file)` with its `#version` line replaced by `#version {version}`.
fn source_at(file: &str, version: u32) -> String {
    let text = source(file).expect("template");
    let line = format!("#version {GLSL_VERSION}\n");
    assert_eq!(text.matches("#version").count(), 1, "{file}: one #version");
    assert!(text.contains(&line), "{file}: at GLSL_VERSION");
    text.replace(&line, &format!("#version {version}\n"))
}

/// Compiles `file` as ShaderCompiler::compile does, the sources at `#version {version}`.
fn compile_at(file: &str, stage: Stage, defines: &[(String, String)], version: u32) -> Vec<u32> {
    compile_text(file, &source_at(file, version), stage, defines, ffvk_shaderc::Optimization::Zero)
}

/// Compiles `text` (template `file`, its includes from the embedded sources) with `defines`
/// at `level`.
fn compile_text(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    level: ffvk_shaderc::Optimization,
) -> Vec<u32> {
    let mut o = ffvk_shaderc::Options::new().expect("shaderc");
    o.set_target_vulkan(ffvk_shaderc::VulkanVersion::V1_3);
    o.set_optimization(level);
    o.set_include_resolver(|name| source(name).map(|t| (name.to_string(), t)).ok_or_else(|| name.to_string()));
    for (k, v) in defines {
        o.add_macro(k, Some(v));
    }
    let kind = match stage {
        Stage::Vertex => ffvk_shaderc::ShaderKind::Vertex,
        Stage::Fragment => ffvk_shaderc::ShaderKind::Fragment,
    };
    let c = ffvk_shaderc::Compiler::new().expect("shaderc");
    c.compile(text, kind, file, "main", &o).unwrap_or_else(|e| panic!("{file}: {e}")).words
}

/// SPIR-V of `#version 450` as the templates' version gives it: OpSource's version operand
/// GLSL_VERSION, and `gl_PerVertex` without its fourth member, `gl_CullDistance` (450
/// declares it in every vertex shader's output block; nothing writes it), nor the array type
/// only that member used (then also the id of that type: every later id is one less below
/// 450). Nothing else is touched.
fn as_at_ours(words: &[u32]) -> (Vec<u32>, Option<u32>) {
    const OP_SOURCE: u32 = 3;
    const OP_NAME: u32 = 5;
    const OP_MEMBER_NAME: u32 = 6;
    const OP_TYPE_ARRAY: u32 = 28;
    const OP_TYPE_STRUCT: u32 = 30;
    const OP_MEMBER_DECORATE: u32 = 72;
    let instructions = || {
        let mut i = 5; // past the header
        std::iter::from_fn(move || {
            let count = (*words.get(i)? >> 16) as usize;
            let ins = &words[i..i + count.max(1)];
            i += count.max(1);
            Some(ins)
        })
    };
    let name = |ins: &[u32]| ins[2..].iter().flat_map(|w| w.to_le_bytes()).take_while(|&b| b != 0).collect::<Vec<u8>>();
    let per_vertex =
        instructions().find(|ins| ins[0] & 0xffff == OP_NAME && name(ins) == b"gl_PerVertex").map(|ins| ins[1]);
    let struct_of = |ins: &&[u32]| ins[0] & 0xffff == OP_TYPE_STRUCT && Some(ins[1]) == per_vertex && ins.len() == 6;
    // The cull distance's array type, when nothing but that member refers to it.
    let cull_type = instructions().find(struct_of).map(|ins| ins[5]);
    let dead_type = cull_type.filter(|&t| {
        let uses =
            instructions().filter(|ins| ins[0] & 0xffff != OP_NAME).flat_map(|ins| &ins[1..]).filter(|&&w| w == t);
        uses.count() == 2 // its definition and the member
    });
    let mut out = words[..5].to_vec();
    for ins in instructions() {
        let (opcode, mut ins) = (ins[0] & 0xffff, ins.to_vec());
        let cull_member = Some(ins.get(1).copied()) == Some(per_vertex) && ins.get(2) == Some(&3);
        match opcode {
            OP_SOURCE => ins[2] = GLSL_VERSION,
            OP_MEMBER_NAME | OP_MEMBER_DECORATE if cull_member => continue,
            OP_TYPE_ARRAY if Some(ins[1]) == dead_type => continue,
            OP_TYPE_STRUCT if Some(ins[1]) == per_vertex && ins.len() == 6 => {
                ins.pop();
                ins[0] -= 1 << 16;
            }
            _ => {}
        }
        out.extend(ins);
    }
    if dead_type.is_some() {
        out[3] -= 1; // the id bound
    }
    (out, dead_type)
}

/// Whether `ours` is `expected` word for word, but for ids above `dropped` (an id the
/// templates' version does not define), each one less. (Only a literal that differed by
/// exactly one could pass for a shifted id; literals do not depend on the version.)
fn same_but_ids_after(expected: &[u32], ours: &[u32], dropped: Option<u32>) -> bool {
    expected.len() == ours.len()
        && expected.iter().zip(ours).all(|(&e, &o)| e == o || dropped.is_some_and(|d| e > d && o == e - 1))
}

/// The templates' `#version` (GLSL_VERSION, 410 for glslang's cheaper start) changes nothing
/// that executes: every shape and its general variant give word for word the SPIR-V of
/// `#version 450` but for OpSource's version and the unwritten `gl_CullDistance` member of
/// the vertex output block, which versions below 450 do not declare.
#[test]
fn templates_give_the_spirv_of_450() {
    let c = ShaderCompiler::new().expect("shaderc");
    let mut cases = Vec::new();
    let mut keys = all_keys();
    // Paths all_keys leaves out: layered and paraboloid capture (an extension of their
    // own), smooth and attenuated points with sprites, user clip planes, fog coordinates,
    // colour sum, stipple and smooth-point fragments.
    let base = keys[1];
    for layered in [false, true] {
        for paraboloid in [None, Some(ffvk_gl::cmd::Paraboloid::Front), Some(ffvk_gl::cmd::Paraboloid::Back)] {
            let mut k = base;
            k.vs.layered = layered;
            k.vs.paraboloid = paraboloid;
            keys.push(k);
        }
    }
    let mut k = base;
    (k.vs.points, k.vs.point_legacy, k.vs.point_atten, k.vs.point_smooth) = (true, true, true, true);
    (k.vs.clip_planes, k.vs.fog, k.vs.color_sum, k.vs.fog_coord) = (0b10_0101, true, true, true);
    (k.fs.sprite_units, k.fs.sprite_lower_left, k.fs.point_smooth) = (0b1, true, true);
    k.fs.polygon_stipple = true;
    keys.push(k);
    for k in keys {
        cases.push(("ff.vert", Stage::Vertex, vertex_defines(&k.vs)));
        cases.push(("ff.frag", Stage::Fragment, fragment_defines(&k.fs)));
        if let Some(s) = uber_structure(&k) {
            cases.push(("ff.vert", Stage::Vertex, uber_vertex_defines(&s)));
            cases.push(("ff.frag", Stage::Fragment, uber_fragment_defines(&s)));
        }
    }
    cases.push(("accum.vert", Stage::Vertex, vec![]));
    cases.push(("accum.frag", Stage::Fragment, vec![]));
    for (file, stage, d) in &cases {
        let now = c.compile(file, *stage, d).unwrap_or_else(|e| panic!("{e}"));
        let at_450 = compile_at(file, *stage, d, 450);
        let (expected, dropped) = as_at_ours(&at_450);
        assert!(same_but_ids_after(&expected, &now, dropped), "{file} with {d:?}");
    }
    assert!(cases.len() > 20, "{} cases", cases.len());
}

/// Compiles `file` at the templates' version with spirv-opt's performance recipe.
fn compile_optimised(file: &str, stage: Stage, defines: &[(String, String)]) -> Vec<u32> {
    compile_text(file, &source(file).expect("template"), stage, defines, ffvk_shaderc::Optimization::Performance)
}

/// Whether two modules are the same but for the numbering of their ids: the same header but
/// the id bound, the same instructions (opcode and length words equal), and every operand
/// that differs is one id of `a` consistently renumbered to one id of `b` (a bijection).
/// (The dead code the optimiser removes from `b` used ids, so `b`'s later ids are higher.)
fn same_up_to_ids(a: &[u32], b: &[u32]) -> bool {
    use std::collections::HashMap;
    if a.len() != b.len() || a.len() < 5 || a[..3] != b[..3] || a[4] != b[4] {
        return false;
    }
    let (mut ab, mut ba) = (HashMap::new(), HashMap::new());
    let mut i = 5;
    while i < a.len() {
        let n = (a[i] >> 16) as usize;
        if a[i] != b[i] || n == 0 || i + n > a.len() {
            return false;
        }
        for j in i + 1..i + n {
            if a[j] != b[j] && (*ab.entry(a[j]).or_insert(b[j]) != b[j] || *ba.entry(b[j]).or_insert(a[j]) != a[j]) {
                return false;
            }
        }
        i += n;
    }
    true
}

/// The specialised vertex shader leaves a disabled light's block out in the preprocessor
/// (light_one.glsl; a cold and warm first frame's cost, docs/PERFORMANCE.md). That can change
/// no pixel: with the optimiser removing the literal-false branches, the SPIR-V equals the
/// SPIR-V of the same key with every block kept (`UBER` defined turns the pruning off; the
/// vertex template reads it nowhere else), word for word but for the numbering of ids, over
/// light masks, positional and
/// spot lights, two-sided, local-viewer and colour-material keys. And the pruning is real:
/// unoptimised, one light of eight gives at most half the words.
#[test]
fn disabled_lights_are_left_out_of_the_specialised_vertex_shader() {
    let c = ShaderCompiler::new().expect("shaderc");
    let mut keys = Vec::new();
    for (lights, positional, spot) in [(0b1, 0, 0), (0b101, 0b100, 0), (0b1000_0010, 0b10, 0b10), (0xff, 0x0f, 0x81)] {
        for two_side in [false, true] {
            let light = LightKey {
                enabled: true,
                lights,
                positional,
                spot,
                two_side,
                specular: true,
                local_viewer: two_side,
                separate_specular: two_side,
                color_material: two_side.then_some((Face::Front, ColorMaterialMode::Diffuse)),
            };
            keys.push(VertexKey { light, ..VertexKey::default() });
        }
    }
    for k in &keys {
        let d = vertex_defines(k);
        let mut all = d.clone();
        all.push(("UBER".into(), "1".into()));
        let (pruned, kept) =
            (compile_optimised("ff.vert", Stage::Vertex, &d), compile_optimised("ff.vert", Stage::Vertex, &all));
        assert!(
            same_up_to_ids(&pruned, &kept),
            "lights {:#b}: the pruned shader is the unpruned one once optimised",
            k.light.lights
        );
    }
    let one = c.compile("ff.vert", Stage::Vertex, &vertex_defines(&keys[0])).expect("compiles");
    let mut all = vertex_defines(&keys[0]);
    all.push(("UBER".into(), "1".into()));
    let kept = c.compile("ff.vert", Stage::Vertex, &all).expect("compiles");
    assert!(one.len() * 2 <= kept.len(), "one light: {} words, all blocks kept: {}", one.len(), kept.len());
}
