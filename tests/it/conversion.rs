//! Phong ↔ Blinn-Phong exponent conversion (`β = 4α`): how well the two lobes match, against
//! incidence angle. Print the table: `cargo test --release --test it conversion:: -- --nocapture`.

use phong_support::furnace as common;

use common::{CONVERSION_ALPHAS, CONVERSION_INCIDENCES, conversion};

#[test]
fn print_table() {
    print!("{}", common::conversion_table());
}

/// Half-width at half-maximum ratio at normal incidence, from the closed forms
/// `δ_P = acos(2^(−1/α))` and `δ_B = 2·acos(2^(−1/(4α)))` (θ_h = δ/2 there).
fn normal_width_ratio(a: f64) -> f64 {
    2.0 * (-1.0 / (4.0 * a)).exp2().acos() / (-1.0 / a).exp2().acos()
}

#[test]
fn exact_at_normal_incidence_in_width_and_close_in_integral() {
    for a in CONVERSION_ALPHAS {
        let c = conversion(a, 0.0);
        let w = normal_width_ratio(a);
        // Bisection to 2^-200 and lobes within a few ulps: far below 1e-9.
        assert!(
            (c.width_in_plane / w - 1.0).abs() < 1e-9,
            "α={a}: {c:?} vs {w}"
        );
        assert!(
            (c.width_across / w - 1.0).abs() < 1e-9,
            "α={a}: {c:?} vs {w}"
        );
        // Integrals at normal incidence: 8π(β + 2^(−β/2))/((β + 2)(β + 4)) over 2π/(α + 2)
        // (derived in `phong::normalized`), within the furnace quadrature's 1e-10.
        let b = 4.0 * a;
        let expected = 4.0 * (a + 2.0) * (b + (-b / 2.0).exp2()) / ((b + 2.0) * (b + 4.0));
        assert!(
            (c.integral / expected - 1.0).abs() < 1e-10,
            "α={a}: {c:?} vs {expected}"
        );
        // … which is 1 + 1/(2α) + O(α⁻²): the conversion improves as α grows.
        assert!(
            (expected - 1.0 - 0.5 / a).abs() < 1.5 / (a * a),
            "α={a}: {expected}"
        );
    }
    // The width match is within 10 % even at α = 1 and within 0.1 % from α = 100 (the
    // closed forms above; the ratio falls towards 1 as α grows).
    assert!(normal_width_ratio(1.0) < 1.1 && normal_width_ratio(100.0) < 1.001);
}

#[test]
fn holds_in_the_plane_of_incidence_at_every_angle() {
    // In the plane of incidence θ_h = δ/2 exactly, whatever the light's angle.
    for a in CONVERSION_ALPHAS {
        let w = normal_width_ratio(a);
        for d in CONVERSION_INCIDENCES {
            let c = conversion(a, d);
            assert!(
                (c.width_in_plane / w - 1.0).abs() < 1e-9,
                "α={a} {d}°: {c:?}"
            );
        }
    }
}

#[test]
fn breaks_down_across_the_plane_at_oblique_light() {
    // Across the plane h moves by δ/(2 cos θ), so the Blinn-Phong lobe's width and integral
    // tend to cos θ times Phong's as α → ∞, with an O(1/α) correction: the relative gap to
    // cos θ must shrink at least 5-fold for each 10-fold increase in α (O(1/α) gives 10-fold).
    for d in CONVERSION_INCIDENCES.into_iter().filter(|&d| d >= 30.0) {
        let cos = d.to_radians().cos();
        let gaps: Vec<(f64, f64)> = CONVERSION_ALPHAS[1..]
            .iter()
            .map(|&a| {
                let c = conversion(a, d);
                (
                    (c.width_across / cos - 1.0).abs(),
                    (c.integral / cos - 1.0).abs(),
                )
            })
            .collect();
        for pair in gaps.windows(2) {
            assert!(pair[1].0 <= pair[0].0 / 5.0, "{d}°: width gaps {gaps:?}");
            assert!(pair[1].1 <= pair[0].1 / 5.0, "{d}°: integral gaps {gaps:?}");
        }
        // So at 80° the converted lobe is less than half as wide, and carries less than
        // half the energy, for every α ≥ 10: the rule no longer holds there.
        if d >= 80.0 {
            for a in &CONVERSION_ALPHAS[1..] {
                let c = conversion(*a, d);
                assert!(
                    c.width_across < 0.5 && c.integral < 0.5,
                    "α={a} {d}°: {c:?}"
                );
            }
        }
    }
}
