//! One trivial vertex + fragment compile at `#version ARG` (Vulkan 1.3 target): run under
//! `perf stat` to see glslang's one-time built-in symbol table cost per version.
use ffvk_shaderc::{Compiler, Options, ShaderKind, VulkanVersion};

fn main() {
    let version = std::env::args().nth(1).unwrap_or_else(|| "450".into());
    let n: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let c = Compiler::new().unwrap();
    let mut o = Options::new().unwrap();
    o.set_target_vulkan(VulkanVersion::V1_3);
    for _ in 0..n {
        let t = std::time::Instant::now();
        let src = format!("#version {version}\nlayout(location=0) in vec4 p;\nvoid main() {{ gl_Position = p; }}\n");
        c.compile(&src, ShaderKind::Vertex, "v", "main", &o).unwrap();
        let src = format!("#version {version}\nlayout(location=0) out vec4 c;\nvoid main() {{ c = vec4(1); }}\n");
        c.compile(&src, ShaderKind::Fragment, "f", "main", &o).unwrap();
        eprintln!("{version}: {:.1} ms", t.elapsed().as_secs_f64() * 1e3);
    }
}
