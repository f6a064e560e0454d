//! Prints the generated table block of `glsl/polycube.glsl` (paste it over the old one).

fn main() {
    print!("{}", ffvk_polycube::glsl::blend_tables());
}
