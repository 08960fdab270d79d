//! Directional albedo by deterministic quadrature: the white-furnace integral
//! `ρ(l) = ∫_{n·v > 0} f(l, v) (n·v) dω_v` of a BRDF `f`, in `f64`.
//!
//! A uniform grid over the hemisphere cannot integrate a lobe `cos^10000` (its width is about
//! 0.01 rad), so the integral is taken in coordinates centred on the lobe ([`Frame`]): on cones
//! of half-angle `β` around an axis (the mirror direction `r`, or the normal `n` for a lobe in
//! `n·h`), with the range of `β` cut into pieces of geometric width `[0, w], [w, 2w], …`
//! matched to the lobe's width `w = 1/√(α + 1)`, and Gauss-Legendre rules in `β` and in the
//! azimuth `φ` on each piece. The horizon `n·v = 0` is handled exactly: on every cone
//! `n·v = a + b cos φ`, so the azimuth rule runs only over the arc where `n·v > 0`, and `β` is
//! split where that arc starts to shrink. Each piece is then smooth and the rule converges
//! fast: with 48 nodes the albedo of every model in `tests/it/furnace.rs` agrees with an
//! independent semi-analytic integral within 10⁻¹² (relative), for `α` from 1 to 10⁴ and
//! incidence up to 89°, with `n = z`. For another `n`, whose `f64` components are not exactly
//! unit, the integrand's own rounding (a cosine off by a few `ε`, raised to `α`) adds up to
//! `64αε` relative (`tests/campaign.rs`: 26`αε` measured, 5.8·10⁻¹¹ at `α = 10⁴`).
//!
//! No allocation: the rule's nodes live in a `[f64; N]` built once by [`GaussLegendre::new`].

use crate::math::Float;
use crate::{Vec3, reflect};

/// An `N`-point Gauss-Legendre rule on `[−1, 1]`: exact for polynomials of degree `2N − 1`.
///
/// Nodes by Newton's method on the Legendre recurrence, to within a few ulps; weights
/// `2/((1 − x²)P_N'(x)²)`.
///
/// ```
/// use phong::albedo::GaussLegendre;
/// let gl = GaussLegendre::<8>::new();
/// // ∫₀² x^15 dx = 2^16/16, exact for degree 2·8 − 1 = 15.
/// let i = gl.integrate(0.0, 2.0, |x| x.powi(15));
/// assert!((i / 4096.0 - 1.0).abs() < 1e-13);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussLegendre<const N: usize> {
    nodes: [f64; N],
    weights: [f64; N],
}

impl<const N: usize> Default for GaussLegendre<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> GaussLegendre<N> {
    /// Builds the rule (`O(N²)` work, once). `N = 0` gives the empty rule (every integral 0).
    #[must_use]
    pub fn new() -> Self {
        let mut nodes = [0.0; N];
        let mut weights = [0.0; N];
        let n = N as f64;
        for i in 0..N {
            // Tricomi's initial guess, then Newton.
            let mut x = (core::f64::consts::PI * (i as f64 + 0.75) / (n + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre(N, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() <= 4.0 * f64::EPSILON {
                    break;
                }
            }
            let (_, d) = legendre(N, x);
            if d != 0.0 {
                dp = d;
            }
            nodes[i] = x;
            weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
        }
        Self { nodes, weights }
    }

    /// The nodes on `[−1, 1]`, in decreasing order.
    #[must_use]
    pub fn nodes(&self) -> &[f64; N] {
        &self.nodes
    }

    /// The weights, summing to 2.
    #[must_use]
    pub fn weights(&self) -> &[f64; N] {
        &self.weights
    }

    /// `∫_a^b f(x) dx` by the rule mapped to `[a, b]`.
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = 0.0;
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            sum += w * f(mid + half * x);
        }
        sum * half
    }
}

/// `(P_n(x), P_n'(x))` by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// Where the quadrature puts its nodes: on cones of half-angle `β` around the lobe's axis, with
/// the range of `β` cut into pieces `[0, w], [w, 2w], [2w, 4w], …` that follow a `cos^k β`
/// falloff of width `w = 1/√(k + 1)`. Choose the frame and exponent of the lobe being
/// integrated; a wrong choice gives a correct but slower-converging integral.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Frame {
    /// `v` on cones around the mirror direction `r = reflect(l, n)`, `β` from 0 to π; for
    /// Lambert (exponent 0) and Phong lobes `max(0, v·r)^α` (exponent `α`).
    Mirror {
        /// The lobe's exponent `k ≥ 0` (negative or NaN is taken as 0).
        exponent: f64,
    },
    /// The halfway vector `h` on cones around `n`, `β` from 0 to π/2, with `v = reflect(l, h)`
    /// and the Jacobian `dω_v = 4(h·v) dω_h`; for Blinn-Phong lobes `max(0, n·h)^α` (exponent
    /// `α`). Covers the whole hemisphere of `v`, since `n·l > 0`.
    Halfway {
        /// The lobe's exponent `k ≥ 0` (negative or NaN is taken as 0).
        exponent: f64,
    },
}

/// At most this many pieces in `β` (the geometric series stops at `π`, or after 60 doublings).
const MAX_PIECES: usize = 64;

/// The directional albedo `ρ(l) = ∫_{n·v > 0} brdf(v) (n·v) dω_v` for unit `n` and `l`, where
/// `brdf(v)` is `f(l, v)` (the closure knows `l`), using the `N`-point rule `gl` in `β` and in
/// `φ` on each piece (`N²` calls of `brdf` per piece; about `(log₂(π√(k+1)) + 3)·N²` in all).
///
/// A white furnace: a BRDF conserves energy at `l` if this is `≤ 1`. For `n·l ≤ 0` (light
/// below the surface) or NaN it returns 0. The horizon is exact: on every cone
/// `n·v = a + b cos φ`, so the `φ` rule runs only over the arc where `n·v > 0`, and the `β`
/// range is split where that arc starts to shrink (nodes cluster at every split, absorbing the
/// square-root behaviour of the arc there) and, in the mirror frame, at `v·r = 0`, where a
/// clamped Phong lobe has its kink. Accuracy: for the crate's normalised models in
/// their own [`Frame`] with `N = 48`, within 10⁻¹² (relative; measured 6·10⁻¹³) of an independent
/// semi-analytic integral (`tests/it/furnace.rs`), for `α` from 1 to 10⁴ and incidence up to 89°,
/// with `n = z`; for a rotated `n` plus up to `64αε` from the integrand's rounding; for other BRDFs it
/// depends on how smooth `brdf` is in the frame's coordinates.
///
/// ```
/// use phong::albedo::{directional_albedo, Frame, GaussLegendre};
/// use phong::Vec3;
/// let gl = GaussLegendre::<32>::new();
/// let n = Vec3::new(0.0, 0.0, 1.0);
/// let l = Vec3::new(0.6, 0.0, 0.8);
/// // Lambert with R = 1: f = 1/π, albedo exactly 1 at every incidence.
/// let rho = directional_albedo(&gl, n, l, Frame::Mirror { exponent: 0.0 }, |_| {
///     core::f64::consts::FRAC_1_PI
/// });
/// assert!((rho - 1.0).abs() < 1e-12);
/// ```
pub fn directional_albedo<const N: usize>(
    gl: &GaussLegendre<N>,
    n: Vec3<f64>,
    l: Vec3<f64>,
    frame: Frame,
    mut brdf: impl FnMut(Vec3<f64>) -> f64,
) -> f64 {
    use core::f64::consts::{FRAC_PI_2, PI};
    let c = n.dot(l).min(1.0);
    if c.is_nan() || c <= 0.0 {
        return 0.0;
    }
    let s = (1.0 - c * c).max(0.0).sqrt();
    let theta = c.acos();
    let mut total = 0.0;
    match frame {
        Frame::Mirror { exponent } => {
            // On the cone v·r = cos β: n·v = c cos β + s sin β cos φ. The arc shrinks below
            // the full circle at β = π/2 − θ and vanishes at β = π/2 + θ.
            let r = reflect(l, n);
            let (e1, e2) = basis(r, n);
            let end = (FRAC_PI_2 + theta).min(PI);
            // Split also at β = π/2, where a clamped lobe max(0, v·r)^α has its kink.
            for (lo, hi) in pieces(exponent, [FRAC_PI_2 - theta, FRAC_PI_2], end) {
                total += clustered(gl, lo, hi, |beta| {
                    let (cb, sb) = (beta.cos(), beta.sin());
                    sb * arc(gl, c * cb, s * sb, |cphi, sphi| {
                        let v = r * cb + (e1 * cphi + e2 * sphi) * sb;
                        brdf(v) * n.dot(v).max(0.0)
                    })
                });
            }
        }
        Frame::Halfway { exponent } => {
            // On the cone n·h = cos β: n·v = 2(l·h)(n·h) − n·l = c cos 2β + s sin 2β cos φ.
            // The arc shrinks at β = (π/2 − θ)/2 and vanishes at β = (π/2 + θ)/2.
            let (e1, e2) = basis(n, l);
            let end = 0.5 * (FRAC_PI_2 + theta);
            // (The lobe's clamp at β = π/2 lies beyond `end`.)
            for (lo, hi) in pieces(exponent, [0.5 * (FRAC_PI_2 - theta), FRAC_PI_2], end) {
                total += clustered(gl, lo, hi, |beta| {
                    let (cb, sb) = (beta.cos(), beta.sin());
                    let (c2, s2) = (2.0 * cb * cb - 1.0, 2.0 * sb * cb);
                    sb * arc(gl, c * c2, s * s2, |cphi, sphi| {
                        let h = n * cb + (e1 * cphi + e2 * sphi) * sb;
                        let v = reflect(l, h);
                        brdf(v) * n.dot(v).max(0.0) * 4.0 * h.dot(l).max(0.0)
                    })
                });
            }
        }
    }
    total
}

/// The pieces `[lo, hi]` of `[0, end]`: `0, w, 2w, 4w, …` with `w = 1/√(k + 1)`, and the split
/// points `kinks` (where the horizon starts to cut the cones, or a clamped lobe has its kink),
/// in increasing order.
fn pieces(k: f64, kinks: [f64; 2], end: f64) -> impl Iterator<Item = (f64, f64)> {
    let k = if k >= 0.0 { k } else { 0.0 };
    let mut w = 1.0 / (k + 1.0).sqrt();
    let floor = end / (1u64 << 60) as f64;
    if w < floor || w.is_nan() {
        w = floor;
    }
    let mut points = [0.0f64; MAX_PIECES + 3];
    let mut len = 1; // points[0] = 0
    let mut x = w;
    while x < end && len < MAX_PIECES {
        points[len] = x;
        len += 1;
        x *= 2.0;
    }
    for kink in kinks {
        if kink > 0.0 && kink < end {
            points[len] = kink;
            len += 1;
        }
    }
    points[len] = end;
    len += 1;
    points[..len].sort_unstable_by(f64::total_cmp);
    (0..len - 1).filter_map(move |i| {
        let (lo, hi) = (points[i], points[i + 1]);
        (hi > lo).then_some((lo, hi))
    })
}

/// `∫_lo^hi f(u) du` with `u = lo + (hi − lo)(3w² − 2w³)`, `w ∈ [0, 1]`: nodes cluster at both
/// ends, so the square-root behaviour of the arc length at a split point, `(u − lo)^(1/2)`,
/// becomes `w²` and the rule converges as for a smooth function.
fn clustered<const N: usize>(
    gl: &GaussLegendre<N>,
    lo: f64,
    hi: f64,
    mut f: impl FnMut(f64) -> f64,
) -> f64 {
    let d = hi - lo;
    gl.integrate(0.0, 1.0, |w| {
        let u = lo + d * (w * w * (3.0 - 2.0 * w));
        f(u) * d * 6.0 * w * (1.0 - w)
    })
}

/// `∫ g(cos φ, sin φ) dφ` over the arc of `[−π, π]` where `a + b cos φ > 0` (`b ≥ 0`).
fn arc<const N: usize>(
    gl: &GaussLegendre<N>,
    a: f64,
    b: f64,
    mut g: impl FnMut(f64, f64) -> f64,
) -> f64 {
    let phi0 = if a >= b {
        core::f64::consts::PI
    } else if a <= -b {
        return 0.0;
    } else {
        (-a / b).acos()
    };
    gl.integrate(-phi0, phi0, |phi| g(Float::cos(phi), Float::sin(phi)))
}

/// An orthonormal pair `(e1, e2)` perpendicular to unit `axis`, with `e1` in the plane of
/// `axis` and `toward` (pointing towards `toward`), so `toward·e2 = 0`. Any pair if `toward` is
/// parallel to `axis`.
///
/// The projection runs twice ("twice is enough", Kahan): for `toward` within a few ulps of
/// `axis` one projection leaves only rounding noise, of the size of the error itself and not
/// perpendicular to `axis`; the second makes it perpendicular to within a few ε. (Its
/// direction in the plane is then arbitrary, but the angle `θ` between the two is as small,
/// so the arc `n·v = a + b cos φ` does not depend on it to within `sin θ`.)
fn basis(axis: Vec3<f64>, toward: Vec3<f64>) -> (Vec3<f64>, Vec3<f64>) {
    let perp = |u: Vec3<f64>| u - axis * axis.dot(u);
    let p = perp(perp(toward));
    let e1 = p.try_normalize().unwrap_or_else(|_| {
        let other = if axis.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
        (other - axis * axis.dot(other)).normalize_or(Vec3::Z)
    });
    (e1, axis.cross(e1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn rule_is_exact_to_degree_2n_minus_1() {
        let gl = GaussLegendre::<16>::new();
        let sum: f64 = gl.weights().iter().sum();
        assert!((sum - 2.0).abs() < 1e-14);
        // ∫₋₁¹ x^30 dx = 2/31; x^32 is beyond the rule and must not be exact.
        assert!((gl.integrate(-1.0, 1.0, |x| x.powi(30)) * 31.0 / 2.0 - 1.0).abs() < 1e-13);
        assert!((gl.integrate(-1.0, 1.0, |x| x.powi(32)) * 33.0 / 2.0 - 1.0).abs() > 1e-9);
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn light_an_ulp_from_the_normal_is_normal_incidence() {
        // n·l rounds to 1 but l ≠ n: the frame's basis must still be orthonormal. Lambert with
        // R = 1 (f = 1/π) has albedo exactly 1 at every incidence.
        let gl = GaussLegendre::<24>::new();
        let n = Vec3::new(-0.7143937788764373, 0.11883200220338384, 0.6895799329700503);
        let l = Vec3::new(-0.7143937788764372, 0.11883200220338383, 0.6895799329700502);
        for frame in [
            Frame::Mirror { exponent: 1.0 },
            Frame::Halfway { exponent: 1.0 },
        ] {
            let rho = directional_albedo(&gl, n, l, frame, |_| core::f64::consts::FRAC_1_PI);
            assert!((rho - 1.0).abs() < 1e-10, "{frame:?}: {rho}");
        }
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "a sweep: interpreted it takes minutes; the native run covers it"
    )]
    fn cosine_integrates_to_pi_in_both_frames() {
        let gl = GaussLegendre::<24>::new();
        let n = Vec3::<f64>::Z;
        for deg in [0.0f64, 30.0, 60.0, 89.0] {
            let th = deg.to_radians();
            let l = Vec3::new(th.sin(), 0.0, th.cos());
            for frame in [
                Frame::Mirror { exponent: 0.0 },
                Frame::Halfway { exponent: 0.0 },
                Frame::Mirror { exponent: 1.0 },
            ] {
                let rho = directional_albedo(&gl, n, l, frame, |_| 1.0);
                // 24 nodes: measured within 3e-11 (tests/it/furnace.rs measures the convergence).
                assert!(
                    (rho / core::f64::consts::PI - 1.0).abs() < 1e-10,
                    "{deg} {frame:?}: {rho}"
                );
            }
        }
        assert_eq!(
            directional_albedo(&gl, n, -n, Frame::Mirror { exponent: 0.0 }, |_| 1.0),
            0.0
        );
    }
}
