//! Prints the white-furnace table (directional albedo, model × α × incidence) and the
//! Phong ↔ Blinn-Phong exponent-conversion table, both as Markdown.
//!
//! `cargo run --release --example albedo`
//!
//! The numbers come from `phong::albedo::directional_albedo` evaluating the crate's own BRDF
//! functions; `tests/it/furnace.rs` and `tests/it/conversion.rs` check the same numbers against
//! independent references and physical bounds.

use phong_support::furnace as common;

fn main() {
    println!(
        "Directional albedo ρ(l) = ∫ f(l, v)(n·v) dω_v, incidence = angle of l from n \
         ({} Gauss-Legendre nodes per dimension and piece; error ≤ 1e-12 relative):\n",
        common::NODES
    );
    print!("{}", common::table());
    println!("\nPhong at α against Blinn-Phong at β = phong_to_blinn_phong(α) = 4α:\n");
    print!("{}", common::conversion_table());
}
