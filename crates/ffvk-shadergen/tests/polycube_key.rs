//! A polycube unit's fragment shader holds only the cell classes its index uses (the key's
//! class bits): each class alone compiles, and fewer classes give a smaller shader.
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::texture::TexTarget;
use ffvk_shadergen::*;

fn instructions(words: &[u32]) -> usize {
    let (mut i, mut n) = (5, 0);
    while i < words.len() {
        i += (words[i] >> 16).max(1) as usize;
        n += 1;
    }
    n
}

fn key(polycube: u8) -> FragmentKey {
    let mut k = FragmentKey::default();
    k.units[0] = FragmentUnitKey {
        target: Some(TexTarget::Tex2D),
        env_color: EnvColor::Modulate,
        env_alpha: EnvAlpha::Modulate,
        gl_clamp: [false; 3],
        expand: BaseFormat::Rgba,
        polycube,
        ..FragmentUnitKey::default()
    };
    k
}

#[test]
fn only_the_used_classes_enter_the_shader() {
    let mut c = ShaderCompiler::new().expect("shaderc");
    let mut size = |mask: u8| instructions(&c.fragment_spirv(&key(mask)).unwrap_or_else(|e| panic!("{mask:#x}: {e}")));
    let plain = size(0);
    let all = size(127);
    let singles: Vec<usize> = (0..7).map(|b| size(1 << b)).collect();
    let closed = size(0b111);
    if std::env::var_os("PC_PRINT").is_some() {
        eprintln!("SPIR-V instructions: 2D {plain}, polycube classes 1..7 alone {singles:?}, flat+crease+corner {closed}, all {all}");
    }
    for (b, &n) in singles.iter().enumerate() {
        assert!(plain < n && n < all, "class {b}: {n} instructions (2D {plain}, all {all})");
    }
    assert!(closed < all);
}
