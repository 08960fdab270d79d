//! White-furnace tests: the directional albedo `ρ(l) = ∫ f(l, v)(n·v) dω_v` of every normalised
//! model is at most 1 (plus the quadrature's stated error), for `α` from 1 to 10⁴ and incidence
//! from 0° to 89°; the un-normalised classic lobes' albedo is measured and printed.
//!
//! Print the table: `cargo test --release --test it furnace:: -- --nocapture` (or
//! `cargo run --release --example albedo`).

use phong_support::furnace as common;

use common::{ALPHAS, INCIDENCES, Model, albedo, reference};
use phong::albedo::GaussLegendre;
use phong::normalized::BLINN_PHONG_APPROX_MAX_RATIO;

fn main_table() -> Vec<(Model, f64, f64, f64)> {
    let mut rows = Vec::new();
    for m in Model::ALL {
        for &a in &ALPHAS {
            for &d in &INCIDENCES {
                rows.push((m, a, d, albedo(m, a, d)));
            }
        }
    }
    rows
}

#[test]
fn measure_quadrature_error() {
    // The reference's own error: doubling its rule changes it by at most this.
    let r1 = GaussLegendre::<96>::new();
    let r2 = GaussLegendre::<192>::new();
    let mut ref_change = 0.0f64;
    let mut quad_error = 0.0f64;
    for m in Model::ALL {
        for &a in &ALPHAS {
            for &d in &INCIDENCES {
                let x1 = reference(&r1, m, a, d);
                let x2 = reference(&r2, m, a, d);
                let scale = x2.abs().max(1e-300);
                ref_change = ref_change.max((x1 - x2).abs() / scale);
                let q = albedo(m, a, d);
                quad_error = quad_error.max((q - x2).abs() / scale);
                if (q - x2).abs() / scale > 1e-10 {
                    println!("{m:?} {a} {d}: {q} vs {x2}");
                }
            }
        }
    }
    println!("reference: relative change on doubling its rule {ref_change:.1e}");
    println!(
        "quadrature ({} nodes): max relative error against it {quad_error:.1e}",
        common::NODES
    );
    assert!(ref_change < 1e-13, "{ref_change}");
    assert!(quad_error < 1e-12, "{quad_error}");
}

/// The furnace bound's ε: the quadrature's error, measured above at ≤ 10⁻¹² relative against a
/// reference converged to 10⁻¹³, with a factor 100 of margin. Albedos are ≤ 2.1 here, so this
/// is also an absolute bound of 2·10⁻¹⁰.
const EPS: f64 = 1e-10;

#[test]
fn measure_quadrature_error_is_within_eps() {
    // The same measurement as above, restated against EPS so the two cannot drift apart.
    let r = GaussLegendre::<192>::new();
    for m in Model::ALL {
        for &a in &ALPHAS {
            for &d in &INCIDENCES {
                let x = reference(&r, m, a, d);
                let q = albedo(m, a, d);
                assert!(
                    (q - x).abs() <= EPS / 100.0 * x.abs(),
                    "{m:?} α={a} {d}°: {q} vs {x}"
                );
            }
        }
    }
}

#[test]
fn normalised_models_conserve_energy() {
    for (m, a, d, rho) in main_table() {
        let bound = match m {
            Model::Lambert | Model::Phong | Model::BlinnPhongExact => 1.0,
            // The approximate factor exceeds the exact one by up to this ratio.
            Model::BlinnPhongApprox => BLINN_PHONG_APPROX_MAX_RATIO,
            Model::ClassicPhong | Model::ClassicBlinnPhong => continue,
        };
        assert!(rho <= bound * (1.0 + EPS), "{m:?} α={a} {d}°: albedo {rho}");
        assert!(rho > 0.0 && rho.is_finite(), "{m:?} α={a} {d}°: {rho}");
    }
}

#[test]
fn albedo_is_one_where_the_derivations_say() {
    // Lambert: exactly R = 1 at every incidence. Phong and exact Blinn-Phong: exactly 1 at
    // normal incidence (the normalisations are derived there; see `phong::normalized`).
    for (m, a, d, rho) in main_table() {
        let exact_one = match m {
            Model::Lambert => true,
            Model::Phong | Model::BlinnPhongExact => d == 0.0,
            _ => false,
        };
        if exact_one {
            assert!((rho - 1.0).abs() <= EPS, "{m:?} α={a} {d}°: {rho}");
        }
    }
}

#[test]
fn approx_form_overshoots_by_the_factor_ratio() {
    // The two Blinn-Phong forms differ only by their constant, so their albedos are in the
    // ratio of the factors, which is > 1: the approximation is not energy-conserving at normal
    // incidence for these α (1.0243 at α = 1, 1.0748 at 10, 1.018 at 100).
    for &a in &ALPHAS {
        for &d in &INCIDENCES {
            let ratio = Model::BlinnPhongApprox.factor(a) / Model::BlinnPhongExact.factor(a);
            let (x, e) = (
                albedo(Model::BlinnPhongApprox, a, d),
                albedo(Model::BlinnPhongExact, a, d),
            );
            assert!((x / e / ratio - 1.0).abs() <= EPS, "α={a} {d}°");
        }
        assert!(albedo(Model::BlinnPhongApprox, a, 0.0) > 1.0 + EPS, "α={a}");
    }
}

#[test]
fn seed_lobes_albedo_at_normal_incidence() {
    // Un-normalised: at normal incidence the albedo is the reciprocal of the normalisation,
    // 2π/(α + 2) for Phong (> 1 for α < 2π − 2 ≈ 4.28) and 8π(α + 2^(−α/2))/((α + 2)(α + 4))
    // for Blinn-Phong, both derived by hand in `phong::normalized`.
    for &a in &ALPHAS {
        let phong = 2.0 * std::f64::consts::PI / (a + 2.0);
        let blinn = 8.0 * std::f64::consts::PI * (a + (-a / 2.0).exp2()) / ((a + 2.0) * (a + 4.0));
        let (p, b) = (
            albedo(Model::ClassicPhong, a, 0.0),
            albedo(Model::ClassicBlinnPhong, a, 0.0),
        );
        assert!((p / phong - 1.0).abs() <= EPS, "α={a}: {p} vs {phong}");
        assert!((b / blinn - 1.0).abs() <= EPS, "α={a}: {b} vs {blinn}");
    }
    assert!(
        albedo(Model::ClassicPhong, 1.0, 0.0) > 2.0,
        "the α = 1 classic lobe doubles energy"
    );
}

#[test]
fn albedo_does_not_rise_with_incidence() {
    // The horizon cuts more of every lobe as the light moves down, and the n·v weight falls.
    for m in Model::ALL {
        for &a in &ALPHAS {
            let mut prev = f64::INFINITY;
            for &d in &INCIDENCES {
                let rho = albedo(m, a, d);
                assert!(
                    rho <= prev * (1.0 + EPS),
                    "{m:?} α={a} {d}°: {rho} > {prev}"
                );
                prev = rho;
            }
        }
    }
}

#[test]
fn print_table() {
    print!("{}", common::table());
}
