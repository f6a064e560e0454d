//! Every shader shape compiles; errors name file and line; modules are cached per key.
use ffvk_shadergen::*;

fn all_keys() -> Vec<ShaderKey> {
    let mut keys = vec![ShaderKey::default()];
    let k = ShaderKey {
        light: LightKey {
            enabled: true,
            lights: 0b11,
            two_side: true,
            local_viewer: true,
            separate_specular: true,
            color_material: 5,
            color_material_faces: 3,
            positional: 0b10,
            spot: 0b10,
            specular: true,
        },
        normalize: true,
        alpha_func: 5,
        flat: true,
        ..ShaderKey::default()
    };
    keys.push(k);
    let gens = [TexGen::ObjectLinear, TexGen::EyeLinear, TexGen::SphereMap, TexGen::ReflectionMap, TexGen::NormalMap];
    let envs = [EnvColor::Prev, EnvColor::Tex, EnvColor::Modulate, EnvColor::Decal, EnvColor::Blend, EnvColor::Add];
    let alphas = [EnvAlpha::Prev, EnvAlpha::Tex, EnvAlpha::Modulate, EnvAlpha::Blend, EnvAlpha::Add];
    for i in 0..MAX_UNITS {
        let mut k = ShaderKey::default();
        k.units[i] = UnitKey {
            target: if i % 2 == 0 { Target::Tex2D } else { Target::Cube },
            texgen: [gens[i % 5], gens[(i + 1) % 5], gens[(i + 3) % 5], TexGen::ObjectLinear],
            texmat: true,
            env_color: envs[i % 6],
            env_alpha: alphas[i % 5],
            gl_clamp: 3,
            expand: (i % 6) as u8,
        };
        k.rescale_normal = true;
        k.points = true;
        keys.push(k);
    }
    keys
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
