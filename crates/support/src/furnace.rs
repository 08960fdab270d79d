//! Shared by `tests/it/furnace.rs`, `tests/it/conversion.rs` and `examples/albedo.rs`: the models under
//! the white furnace, their albedo by the crate's quadrature (evaluating the crate's own BRDF
//! functions), and an independent semi-analytic reference.
#![allow(missing_docs)]

use phong::albedo::{Frame, GaussLegendre, directional_albedo};
use phong::normalized::{
    blinn_phong_brdf, blinn_phong_normalization, blinn_phong_normalization_approx,
    lambert_normalization, phong_brdf, phong_normalization,
};
use phong::{Exponent, Vec3, blinn_phong_lobe, halfway, lambert, phong_lobe};
use std::f64::consts::PI;
use std::string::String;
use std::vec::Vec;
use std::{format, vec};

/// Exponents and incidence angles (degrees) of the furnace table.
pub const ALPHAS: [f64; 5] = [1.0, 10.0, 100.0, 1000.0, 10000.0];
pub const INCIDENCES: [f64; 6] = [0.0, 30.0, 60.0, 80.0, 85.0, 89.0];

/// Nodes per dimension and piece of the quadrature under test.
pub const NODES: usize = 48;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Model {
    /// `R/π` with `R = 1` (no exponent).
    Lambert,
    /// `(α + 2)/(2π)·max(0, v·r)^α`.
    Phong,
    /// Giesen's exact factor times `max(0, n·h)^α`.
    BlinnPhongExact,
    /// `(α + 8)/(8π)·max(0, n·h)^α`.
    BlinnPhongApprox,
    /// The classic un-normalised `max(0, v·r)^α`, read as a BRDF.
    ClassicPhong,
    /// The classic un-normalised `max(0, n·h)^α`, read as a BRDF.
    ClassicBlinnPhong,
}

impl Model {
    pub const ALL: [Model; 6] = [
        Model::Lambert,
        Model::Phong,
        Model::BlinnPhongExact,
        Model::BlinnPhongApprox,
        Model::ClassicPhong,
        Model::ClassicBlinnPhong,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Model::Lambert => "Lambert R/π",
            Model::Phong => "Phong (α+2)/2π",
            Model::BlinnPhongExact => "Blinn-Phong exact",
            Model::BlinnPhongApprox => "Blinn-Phong (α+8)/8π",
            Model::ClassicPhong => "classic Phong, unnormalised",
            Model::ClassicBlinnPhong => "classic Blinn-Phong, unnorm.",
        }
    }

    pub fn normalised(self) -> bool {
        !matches!(self, Model::ClassicPhong | Model::ClassicBlinnPhong)
    }

    /// The constant factor in front of the lobe.
    pub fn factor(self, alpha: f64) -> f64 {
        let a = Exponent::new(alpha).unwrap();
        match self {
            Model::Lambert => lambert_normalization(),
            Model::Phong => phong_normalization(a),
            Model::BlinnPhongExact => blinn_phong_normalization(a),
            Model::BlinnPhongApprox => blinn_phong_normalization_approx(a),
            Model::ClassicPhong | Model::ClassicBlinnPhong => 1.0,
        }
    }

    fn halfway_lobe(self) -> bool {
        matches!(
            self,
            Model::BlinnPhongExact | Model::BlinnPhongApprox | Model::ClassicBlinnPhong
        )
    }
}

pub fn light(deg: f64) -> (Vec3<f64>, Vec3<f64>) {
    let th = deg.to_radians();
    (Vec3::new(0.0, 0.0, 1.0), Vec3::new(th.sin(), 0.0, th.cos()))
}

/// The albedo by `phong::albedo::directional_albedo` with `M` nodes, evaluating the crate's
/// BRDF functions at every node.
pub fn albedo_with<const M: usize>(gl: &GaussLegendre<M>, m: Model, alpha: f64, deg: f64) -> f64 {
    let (n, l) = light(deg);
    let a = Exponent::new(alpha).unwrap();
    match m {
        Model::Lambert => directional_albedo(gl, n, l, Frame::Mirror { exponent: 0.0 }, |v| {
            // f = R/π where v is above the surface; lambert(n, v) > 0 there.
            if lambert(n, v) > 0.0 {
                lambert_normalization()
            } else {
                0.0
            }
        }),
        Model::Phong => directional_albedo(gl, n, l, Frame::Mirror { exponent: alpha }, |v| {
            phong_brdf(n, l, v, a)
        }),
        Model::BlinnPhongExact => {
            directional_albedo(gl, n, l, Frame::Halfway { exponent: alpha }, |v| {
                blinn_phong_brdf(n, l, v, a)
            })
        }
        Model::BlinnPhongApprox => {
            directional_albedo(gl, n, l, Frame::Halfway { exponent: alpha }, |v| {
                blinn_phong_normalization_approx(a) * blinn_phong_lobe(n, halfway(l, v), a)
            })
        }
        Model::ClassicPhong => {
            directional_albedo(gl, n, l, Frame::Mirror { exponent: alpha }, |v| {
                phong_lobe(n, l, v, a)
            })
        }
        Model::ClassicBlinnPhong => {
            directional_albedo(gl, n, l, Frame::Halfway { exponent: alpha }, |v| {
                blinn_phong_lobe(n, halfway(l, v), a)
            })
        }
    }
}

/// The albedo with [`NODES`] nodes; the table's cells are computed once per process (in
/// parallel, one thread per model) and shared by every test.
pub fn albedo(m: Model, alpha: f64, deg: f64) -> f64 {
    static TABLE: std::sync::OnceLock<Vec<(Model, f64, f64, f64)>> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let threads: Vec<_> = Model::ALL
            .into_iter()
            .map(|m| {
                std::thread::spawn(move || {
                    let gl = GaussLegendre::<NODES>::new();
                    let mut rows = Vec::new();
                    for a in ALPHAS {
                        for d in INCIDENCES {
                            rows.push((m, a, d, albedo_with(&gl, m, a, d)));
                        }
                    }
                    rows
                })
            })
            .collect();
        threads
            .into_iter()
            .flat_map(|t| t.join().unwrap())
            .collect()
    });
    table
        .iter()
        .find(|row| row.0 == m && row.1 == alpha && row.2 == deg)
        .map_or_else(
            || albedo_with(&GaussLegendre::<NODES>::new(), m, alpha, deg),
            |row| row.3,
        )
}

/// `∫_{−φ0}^{φ0} (A + B cos φ + C cos² φ) dφ` over the arc where `a + b cos φ > 0`.
fn arc_poly(a: f64, b: f64, big_a: f64, big_b: f64, big_c: f64) -> f64 {
    let phi0 = if a >= b {
        PI
    } else if a <= -b {
        return 0.0;
    } else {
        (-a / b).acos()
    };
    let (s0, c0) = (phi0.sin(), phi0.cos());
    2.0 * big_a * phi0 + 2.0 * big_b * s0 + big_c * (phi0 + s0 * c0)
}

/// A one-dimensional reference for the albedo, independent of the crate's shading code and
/// of its azimuth rule: the azimuthal integral is done in closed form (the integrand is a
/// polynomial in `cos φ` on each cone), leaving a smooth integral in the cone angle `β`, taken by
/// an `R`-point Gauss-Legendre rule on pieces of geometric width (the crate's rule is used
/// only as a 1-D rule on `[−1, 1]`).
pub fn reference<const R: usize>(gl: &GaussLegendre<R>, m: Model, alpha: f64, deg: f64) -> f64 {
    let th = deg.to_radians();
    let (c, s) = (th.cos(), th.sin());
    let k = if m == Model::Lambert { 0.0 } else { alpha };
    let lobe = |cb: f64| {
        if m == Model::Lambert {
            1.0
        } else {
            cb.max(0.0).powf(k)
        }
    };
    let (kink, end) = if m.halfway_lobe() {
        (0.5 * (PI / 2.0 - th), 0.5 * (PI / 2.0 + th))
    } else if m == Model::Lambert {
        (PI / 2.0 - th, (PI / 2.0 + th).min(PI))
    } else {
        // The Phong lobe is zero beyond β = π/2.
        ((PI / 2.0 - th), PI / 2.0)
    };
    let inner = |beta: f64| {
        let (cb, sb) = (beta.cos(), beta.sin());
        let az = if m.halfway_lobe() {
            // n·v = a + b cos φ, 4 h·l = 4(a' + b' cos φ).
            let (a, b) = (c * (2.0 * cb * cb - 1.0), s * 2.0 * sb * cb);
            let (a2, b2) = (c * cb, s * sb);
            4.0 * arc_poly(a, b, a * a2, a * b2 + a2 * b, b * b2)
        } else {
            let (a, b) = (c * cb, s * sb);
            arc_poly(a, b, a, b, 0.0)
        };
        lobe(cb) * az * sb
    };
    // Pieces: 0, w, 2w, 4w, … and the kink, with a clustering map at both ends of each.
    let mut pts = vec![0.0, end];
    let mut x = 1.0 / (k + 1.0).sqrt();
    while x < end {
        pts.push(x);
        x *= 2.0;
    }
    for x in [kink, PI / 2.0] {
        if x > 0.0 && x < end {
            pts.push(x);
        }
    }
    pts.sort_by(f64::total_cmp);
    let mut total = 0.0;
    for w in pts.windows(2) {
        let (lo, d) = (w[0], w[1] - w[0]);
        // The sine map x ↦ (1 − cos πx)/2 clusters nodes at both ends (the crate uses a
        // different map, smoothstep), absorbing the square root of the arc at the kink.
        total += gl.integrate(0.0, 1.0, |x| {
            let y = 0.5 * (1.0 - (PI * x).cos());
            inner(lo + d * y) * d * 0.5 * PI * (PI * x).sin()
        });
    }
    m.factor(alpha) * total
}

/// The furnace table, model × α × incidence, as Markdown.
pub fn table() -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = write!(out, "| model | α |");
    for d in INCIDENCES {
        let _ = write!(out, " {d}° |");
    }
    let _ = writeln!(out);
    let _ = write!(out, "|---|---:|");
    for _ in INCIDENCES {
        let _ = write!(out, "---:|");
    }
    let _ = writeln!(out);
    for m in Model::ALL {
        let alphas: &[f64] = if m == Model::Lambert { &[0.0] } else { &ALPHAS };
        for &a in alphas {
            let _ = write!(
                out,
                "| {} | {} |",
                m.name(),
                if m == Model::Lambert {
                    "–".into()
                } else {
                    format!("{a}")
                }
            );
            for d in INCIDENCES {
                let rho = albedo(m, a.max(1.0), d);
                let _ = if rho >= 0.01 {
                    write!(out, " {rho:.4} |")
                } else {
                    write!(out, " {rho:.2e} |")
                };
            }
            let _ = writeln!(out);
        }
    }
    out
}

/// Exponents and incidences of the conversion table.
pub const CONVERSION_ALPHAS: [f64; 4] = [1.0, 10.0, 100.0, 1000.0];
pub const CONVERSION_INCIDENCES: [f64; 8] = [0.0, 10.0, 20.0, 30.0, 45.0, 60.0, 70.0, 80.0];

/// One cell of the conversion measurement: the Blinn-Phong lobe at `β = phong_to_blinn_phong(α)`
/// against the Phong lobe at `α`, for light at `deg` from the normal.
#[derive(Debug, Clone, Copy)]
pub struct Conversion {
    /// Half-width at half-maximum, Blinn-Phong / Phong, moving `v` from `r` in the plane of
    /// incidence (towards `n`).
    pub width_in_plane: f64,
    /// The same, moving `v` from `r` perpendicular to the plane of incidence.
    pub width_across: f64,
    /// `∫ lobe (n·v) dω`, Blinn-Phong / Phong.
    pub integral: f64,
}

/// The angle `δ ∈ (0, π/2)` at which `lobe(δ)` falls to 1/2, by bisection (the lobes are
/// decreasing in `δ` along both paths).
fn half_width(mut lobe: impl FnMut(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, PI / 2.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if lobe(mid) > 0.5 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

pub fn conversion(alpha: f64, deg: f64) -> Conversion {
    let (n, l) = light(deg);
    let a = Exponent::new(alpha).unwrap();
    let b = phong::phong_to_blinn_phong(a);
    let r = phong::reflect(l, n);
    // In the plane of incidence (xz), the unit vector perpendicular to r on the side of n.
    let perp = Vec3::new(r.z, 0.0, -r.x);
    let in_plane = if perp.dot(n) >= 0.0 { perp } else { -perp };
    let across = Vec3::new(0.0, 1.0, 0.0);
    let width = |dir: Vec3<f64>, blinn: bool| {
        half_width(|d| {
            let v = r * d.cos() + dir * d.sin();
            if blinn {
                blinn_phong_lobe(n, halfway(l, v), b)
            } else {
                phong_lobe(n, l, v, a)
            }
        })
    };
    let gl = GaussLegendre::<NODES>::new();
    let integral = |m: Model, x: f64| {
        let (n, l) = light(deg);
        let e = Exponent::new(x).unwrap();
        match m {
            Model::ClassicPhong => {
                directional_albedo(&gl, n, l, Frame::Mirror { exponent: x }, |v| {
                    phong_lobe(n, l, v, e)
                })
            }
            _ => directional_albedo(&gl, n, l, Frame::Halfway { exponent: x }, |v| {
                blinn_phong_lobe(n, halfway(l, v), e)
            }),
        }
    };
    Conversion {
        width_in_plane: width(in_plane, true) / width(in_plane, false),
        width_across: width(across, true) / width(across, false),
        integral: integral(Model::ClassicBlinnPhong, b.get())
            / integral(Model::ClassicPhong, alpha),
    }
}

/// The conversion table as Markdown: for each `α`, the three ratios at each incidence.
pub fn conversion_table() -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = write!(out, "| α (β = 4α) | ratio, Blinn-Phong / Phong |");
    for d in CONVERSION_INCIDENCES {
        let _ = write!(out, " {d}° |");
    }
    let _ = writeln!(out);
    let _ = write!(out, "|---:|---|");
    for _ in CONVERSION_INCIDENCES {
        let _ = write!(out, "---:|");
    }
    let _ = writeln!(out);
    let cells: Vec<Vec<Conversion>> = CONVERSION_ALPHAS
        .iter()
        .map(|&a| {
            CONVERSION_INCIDENCES
                .iter()
                .map(|&d| conversion(a, d))
                .collect()
        })
        .collect();
    for (a, row) in CONVERSION_ALPHAS.iter().zip(&cells) {
        for (label, get) in [
            (
                "half-width in plane",
                (|c: &Conversion| c.width_in_plane) as fn(&Conversion) -> f64,
            ),
            ("half-width across plane", |c: &Conversion| c.width_across),
            ("lobe integral ∫lobe·(n·v)dω", |c: &Conversion| {
                c.integral
            }),
        ] {
            let _ = write!(out, "| {a} | {label} |");
            for c in row {
                let _ = write!(out, " {:.3} |", get(c));
            }
            let _ = writeln!(out);
        }
    }
    let _ = write!(out, "| – | cos θ |");
    for d in CONVERSION_INCIDENCES {
        let _ = write!(out, " {:.3} |", d.to_radians().cos());
    }
    let _ = writeln!(out);
    out
}
