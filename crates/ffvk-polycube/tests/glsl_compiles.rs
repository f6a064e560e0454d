//! glsl/polycube.glsl compiles for Vulkan and agrees with the CPU look-up's tables.

use ffvk_polycube::rotation::PERMS;
use ffvk_polycube::Class;

const SOURCE: &str = include_str!("../../../glsl/polycube.glsl");

fn fragment_shader() -> String {
    format!(
        "#version 450\n{SOURCE}\n\
         layout(set = 0, binding = 0) uniform usampler2D pc_index;\n\
         layout(set = 0, binding = 1) uniform sampler2D pc_atlas;\n\
         layout(push_constant) uniform P {{ ivec4 origin; ivec4 dims; float tile; float gutter; }} pc;\n\
         layout(location = 0) in vec3 tc;\n\
         layout(location = 0) out vec4 color;\n\
         void main() {{ color = polycube_sample(pc_index, pc.origin.xyz, pc.dims.xyz, pc_atlas, tc, pc.tile, pc.gutter); }}\n"
    )
}

#[test]
fn polycube_glsl_compiles() {
    let compiler = ffvk_shaderc::Compiler::new().expect("shaderc");
    let mut opts = ffvk_shaderc::Options::new().expect("options");
    opts.set_target_vulkan(ffvk_shaderc::VulkanVersion::V1_2);
    opts.set_optimization(ffvk_shaderc::Optimization::Performance);
    let out = compiler
        .compile(&fragment_shader(), ffvk_shaderc::ShaderKind::Fragment, "polycube.frag", "main", &opts)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(out.warnings.is_empty(), "{}", out.warnings);
    // Instruction count of the optimized module, for the cost comparison.
    let words = &out.words;
    let (mut i, mut n) = (5, 0);
    while i < words.len() {
        i += (words[i] >> 16).max(1) as usize;
        n += 1;
    }
    if std::env::var_os("PC_PRINT").is_some() {
        eprintln!("polycube.frag: {n} SPIR-V instructions (optimized)");
    }
    assert!(n > 100 && n < 5000, "{n} instructions");
}

#[test]
fn glsl_permutation_table_matches_rotation_codes() {
    let line = SOURCE.lines().find(|l| l.starts_with("const int PC_PERMS[18]")).expect("PC_PERMS");
    let inner = &line[line.rfind('(').unwrap() + 1..line.rfind(')').unwrap()];
    let nums: Vec<usize> = inner.split(',').map(|s| s.trim().parse().unwrap()).collect();
    let expected: Vec<usize> = PERMS.iter().flatten().copied().collect();
    assert_eq!(nums, expected);
    // pc_perm's packed words (one per row r, 2 bits per permutation p) hold the same table.
    let line = SOURCE.lines().find(|l| l.contains("uint word = r == 0 ?")).expect("pc_perm");
    let words: Vec<u32> =
        line.split("0x").skip(1).map(|w| u32::from_str_radix(&w[..w.find('u').unwrap()], 16).unwrap()).collect();
    assert_eq!(words.len(), 3, "{line}");
    for (p, perm) in PERMS.iter().enumerate() {
        for (r, &axis) in perm.iter().enumerate() {
            assert_eq!(((words[r] >> (2 * p)) & 3) as usize, axis, "permutation {p}, row {r}");
        }
    }
}

#[test]
fn glsl_blend_tables_are_generated_from_the_cpu_look_up() {
    let expected = ffvk_polycube::glsl::blend_tables();
    let begin = SOURCE.find(ffvk_polycube::glsl::BEGIN).expect("generated block");
    let end = SOURCE.find(ffvk_polycube::glsl::END).expect("end of block") + ffvk_polycube::glsl::END.len() + 1;
    assert_eq!(
        &SOURCE[begin..end],
        expected,
        "glsl/polycube.glsl is stale: run `cargo run -p ffvk-polycube --example print_glsl_tables`"
    );
}

#[test]
fn glsl_class_codes_match() {
    for (name, class) in [
        ("PC_FLAT", Class::Flat),
        ("PC_CREASE", Class::Crease),
        ("PC_CORNER", Class::Corner),
        ("PC_SADDLE", Class::Saddle),
        ("PC_TRIPOD", Class::Tripod),
        ("PC_TWIST_RIGHT", Class::TwistRight),
        ("PC_TWIST_LEFT", Class::TwistLeft),
    ] {
        let line = format!("const uint {name} = {}u;", class as u32 + 1);
        assert!(SOURCE.contains(&line), "missing `{line}`");
    }
}
