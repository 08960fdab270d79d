//! A seeded adversarial campaign: the crate's documented claims checked on inputs from the
//! campaign's own generators (random bit patterns over the whole range, one-ulp steps around
//! every documented threshold and special value, random rotations of the axis-aligned edge
//! configurations of `phong::edge`), against references that do not share the crate's
//! roundings (`f64` for `f32`, double-double for `f64`, or a property).
//!
//! `cargo test --test campaign` runs the quick campaign (a few seconds in a debug build);
//! `PHONG_CAMPAIGN=long cargo test --release --test campaign -- --nocapture` the long one
//! (CI: `.ci/steps/35-campaign.sh`). Both print the number of evaluations, claims checked and
//! violations, and the largest value each measured quantity reached; any violation fails the
//! test and prints the first inputs that broke a claim. `PHONG_CAMPAIGN_SEED` changes the seed.

use phong::normalized::{
    BLINN_PHONG_APPROX_MAX_RATIO, blinn_phong_normalization, blinn_phong_normalization_approx,
    phong_normalization,
};
use phong::precision::Integer;
use phong::tolerance::{Mismatch, Tolerance, check, ulps_between};
use phong::{
    BlinnPhong, Clamped, Error, Exact, Exponent, Fast, Float, Intensity, Light, Material,
    NearMirror, NoDiffuse, NoSpecular, Phong, Pow, Reflectance, SchlickPow, SphericalGaussian,
    TwoSided, Vec3, edge, halfway, reflect, reflect_incident,
};
use phong_support::dd::{length_dd, two_sum};
use phong_support::shade::shade_once;
use std::collections::BTreeMap;

// ------------------------------------------------------------------------------ harness --

/// SplitMix64: small, fixed-seed, reproducible.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform on the sphere, in `f64` (Marsaglia 1972).
    fn sphere(&mut self) -> Vec3<f64> {
        loop {
            let (a, b) = (self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let s = a * a + b * b;
            if s > 0.0 && s < 1.0 {
                let k = 2.0 * (1.0 - s).sqrt();
                return Vec3::new(a * k, b * k, 1.0 - 2.0 * s);
            }
        }
    }
    /// A random rotation, as the three columns of an orthonormal matrix (in `f64`).
    fn rotation(&mut self) -> [Vec3<f64>; 3] {
        let a = self.sphere();
        let a = a * (1.0 / a.length());
        let mut b = self.sphere();
        b = b - a * a.dot(b);
        let b = b * (1.0 / b.length());
        [a, b, a.cross(b)]
    }
}

fn rotate(r: &[Vec3<f64>; 3], u: Vec3<f64>) -> Vec3<f64> {
    // (−u) rotates to exactly −(R·u): round to nearest is symmetric.
    r[0] * u.x + r[1] * u.y + r[2] * u.z
}

/// What the campaign needs of a float type beyond `phong::Float`.
trait F: Float + core::fmt::LowerExp {
    fn from_bits_u64(b: u64) -> Self;
    /// The next float towards `+∞` (`+0` and `−0` both step to the smallest subnormal).
    fn up(self) -> Self {
        if self.is_nan() || self == Self::INFINITY {
            return self;
        }
        let b = self.to_bits_u64();
        let sign = 1u64 << (Self::BITS - 1);
        if self == Self::ZERO {
            Self::from_bits_u64(1)
        } else if b & sign == 0 {
            Self::from_bits_u64(b + 1)
        } else {
            Self::from_bits_u64(b - 1)
        }
    }
    /// The next float towards `−∞`.
    fn down(self) -> Self {
        -((-self).up())
    }
    /// `self` stepped by `k` floats (negative `k`: down).
    fn step(self, k: i64) -> Self {
        let mut x = self;
        for _ in 0..k.unsigned_abs() {
            x = if k > 0 { x.up() } else { x.down() };
        }
        x
    }
    /// The spacing of `Self` in the binade of the real number `x` (the smallest subnormal below
    /// `MIN_POSITIVE`): the unit of "ulps against the real value".
    fn ulp_real(x: f64) -> f64 {
        let x = x.abs();
        let p = Self::MANTISSA_DIGITS as i32;
        let emin = Self::MIN_POSITIVE.to_f64().log2() as i32;
        let e = if x > 0.0 {
            ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023
        } else {
            emin
        };
        libm::exp2(f64::from(e.max(emin) - (p - 1)))
    }
    /// A random finite float: uniform bit pattern over all finite values of either sign.
    fn any_finite(rng: &mut Rng) -> Self {
        loop {
            let x = Self::from_bits_u64(rng.next_u64() >> (64 - Self::BITS));
            if x.is_finite() {
                return x;
            }
        }
    }
    /// A random float in `(0, hi]` with a uniform bit pattern (every binade equally likely).
    fn bits_below(rng: &mut Rng, hi: Self) -> Self {
        Self::from_bits_u64(1 + rng.below(hi.to_bits_u64()))
    }
}

impl F for f32 {
    fn from_bits_u64(b: u64) -> Self {
        f32::from_bits(b as u32)
    }
}
impl F for f64 {
    fn from_bits_u64(b: u64) -> Self {
        f64::from_bits(b)
    }
}

fn eps<T: Float>() -> f64 {
    T::EPSILON.to_f64()
}
fn tiny<T: Float>() -> f64 {
    (T::MIN_POSITIVE * T::EPSILON).to_f64()
}
fn ex<T: Float>(a: T) -> Exponent<T> {
    Exponent::new(a).unwrap()
}

/// Counts and the first failures.
#[derive(Default)]
struct Tally {
    evaluations: u64,
    claims: u64,
    violations: u64,
    by_claim: BTreeMap<String, (u64, u64)>,
    worst: BTreeMap<String, f64>,
    first: Vec<String>,
}

impl Tally {
    fn eval(&mut self, n: u64) {
        self.evaluations += n;
    }
    /// One check of the claim `name`.
    fn claim(&mut self, name: &str, ok: bool, detail: impl FnOnce() -> String) {
        self.claims += 1;
        let e = self.by_claim.entry(name.to_string()).or_default();
        e.0 += 1;
        if !ok {
            e.1 += 1;
            self.violations += 1;
            if self.first.len() < 40 {
                self.first.push(format!("{name}: {}", detail()));
            }
        }
    }
    /// Records a measured quantity (its maximum is reported).
    fn measure(&mut self, name: &str, x: f64) {
        let w = self
            .worst
            .entry(name.to_string())
            .or_insert(f64::NEG_INFINITY);
        if x > *w {
            *w = x;
        }
    }
    fn report(&self, label: &str) {
        println!("campaign ({label}):");
        println!("  evaluations: {}", self.evaluations);
        println!("  claims checked: {}", self.claims);
        println!("  violations: {}", self.violations);
        println!("  claims (checks, violations):");
        for (k, (n, v)) in &self.by_claim {
            println!("    {k}: {n}, {v}");
        }
        println!("  measured maxima:");
        for (k, w) in &self.worst {
            println!("    {k}: {w:.4}");
        }
        for f in &self.first {
            println!("  VIOLATION {f}");
        }
    }
}

fn long() -> bool {
    std::env::var("PHONG_CAMPAIGN").is_ok_and(|v| v == "long")
}

fn seed() -> u64 {
    std::env::var("PHONG_CAMPAIGN_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x00c1_a1e5_2026)
}

// ------------------------------------------------------------------------------- tiers --

/// How far a tier's documented monotonicity lets `pow` reverse between ordered inputs: a
/// result may exceed the one it should not exceed by this (relative to it), plus `ulps`.
#[derive(Clone, Copy)]
struct Mono {
    rel: f64,
    ulps: u64,
}

fn reversal_ok<T: Float>(should_be_larger: T, smaller: T, m: Mono) -> bool {
    smaller <= should_be_larger
        || Tolerance::ulps(m.ulps)
            .or_rel(m.rel)
            .accepts(smaller, should_be_larger)
}

/// Reversal in ulps (0 if none).
fn reversal_ulps<T: Float>(should_be_larger: T, smaller: T) -> f64 {
    if smaller <= should_be_larger {
        0.0
    } else {
        ulps_between(smaller, should_be_larger) as f64
    }
}

/// The tier, by type (`NearMirror<P>` shares one `NAME` for every `P`).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Kind {
    Exact,
    Fast,
    NearExact,
    NearFast,
    Gauss,
    SchlickPow,
    Integer,
}

fn kind<P: Pow>() -> Kind {
    let n = std::any::type_name::<P>();
    if n.contains("NearMirror") {
        if n.contains("Fast") {
            Kind::NearFast
        } else {
            Kind::NearExact
        }
    } else if n.contains("Fast") {
        Kind::Fast
    } else if n.contains("Exact") {
        Kind::Exact
    } else if n.contains("SphericalGaussian") {
        Kind::Gauss
    } else if n.contains("Schlick") {
        Kind::SchlickPow
    } else {
        Kind::Integer
    }
}

/// The documented monotonicity of each tier (see `phong::precision`).
fn mono_of<P: Pow, T: Float>() -> Mono {
    let fast = if T::BITS == 32 {
        Fast::MAX_REL_ERROR_F32
    } else {
        Fast::MAX_REL_ERROR_F64
    };
    match kind::<P>() {
        Kind::Exact | Kind::NearExact => Mono { rel: 0.0, ulps: 1 },
        Kind::SchlickPow => Mono {
            rel: 4.0 * eps::<T>(),
            ulps: 0,
        },
        Kind::Integer => Mono { rel: 0.0, ulps: 0 },
        // Fast, SphericalGaussian and the near-mirror forms of Fast: twice the fast kernels'
        // relative bound.
        _ => Mono {
            rel: 2.0 * fast,
            ulps: 1,
        },
    }
}

/// A cosine from one of the campaign's generators.
fn cosine<T: F>(rng: &mut Rng) -> T {
    let one = T::ONE;
    let half = T::HALF;
    let sqrt_half = T::from_f64(core::f64::consts::FRAC_1_SQRT_2);
    let k = rng.below(64) as i64 - 32;
    match rng.below(8) {
        0 | 1 => T::bits_below(rng, one),
        2 => one.step(-(rng.below(1 << 12) as i64)),
        3 => T::MIN_POSITIVE.step(k),
        4 => half.step(k),
        5 => sqrt_half.step(k),
        6 => T::from_bits_u64(1 + rng.below(64)),
        _ => T::from_f64(rng.unit()),
    }
}

/// An exponent from one of the generators, aimed, for `c`, at the fast kernels' joins
/// (`α·log2 c` a half-integer), their flush threshold, Schlick's knee `α(1 − c) = 1`.
fn exponent_for<T: F>(rng: &mut Rng, c: T) -> T {
    let l2 = c.to_f64().log2();
    let flush_y = if T::BITS == 32 { 32.0 } else { 1022.0 };
    let aim = |y: f64| if l2 < 0.0 { -y / l2 } else { 1.0 };
    let k = rng.below(16) as i64 - 8;
    let a = match rng.below(10) {
        0 => T::bits_below(rng, T::MAX).to_f64(),
        1 => T::bits_below(rng, T::ONE).to_f64(),
        2 => T::from_f64(libm::exp2(rng.range(-20.0, 20.0))).to_f64(),
        3 => aim(rng.below(flush_y as u64) as f64 + 0.5),
        4 => aim(flush_y),
        5 => 1.0 / (1.0 - c.to_f64()).max(1e-300),
        6 => [0.0, 1.0, 10.0, 100.0, 1e4, 1e6][rng.below(6) as usize],
        7 => aim(rng.range(0.0, flush_y)),
        8 => T::MAX.to_f64(),
        _ => rng.range(0.0, 2e4),
    };
    let a = T::from_f64(a.min(T::MAX.to_f64()));
    let a = if a.is_finite() { a } else { T::MAX };
    let a = a.step(k);
    if a.is_finite() && a >= T::ZERO {
        a
    } else {
        T::ZERO
    }
}

/// The reference `c^α`: libm's `f64` `pow` (within 1 `f64` ulp; a reference for the `f32`
/// tiers and for the `f64` bounds that are far above an `f64` ulp).
fn pow_ref(c: f64, a: f64) -> f64 {
    if c <= 0.0 {
        return 0.0;
    }
    libm::pow(c, a)
}

fn tier<P: Pow, T: F>(t: &mut Tally, rng: &mut Rng, n: u64) {
    let mono = mono_of::<P, T>();
    let k = kind::<P>();
    let name = |what: &str| format!("{k:?} {}: {what}", T::BITS);
    let flush = if T::BITS == 32 {
        Fast::FLUSH_BELOW_F32
    } else {
        Fast::FLUSH_BELOW_F64
    };
    let fast_rel = if T::BITS == 32 {
        Fast::MAX_REL_ERROR_F32
    } else {
        Fast::MAX_REL_ERROR_F64
    };
    for _ in 0..n {
        let c: T = cosine(rng);
        let a = exponent_for(rng, c);
        let (c2, a2) = (c.up().min(T::ONE), a.up().min(T::MAX));
        let y = P::pow(c, ex(a));
        let yc = P::pow(c2, ex(a));
        let ya = P::pow(c, ex(a2));
        t.eval(3);
        let detail = || {
            format!(
                "c = {c:e} ({:#x}), α = {a:e} ({:#x})",
                c.to_bits_u64(),
                a.to_bits_u64()
            )
        };
        t.claim(&name("in [0, 1]"), y >= T::ZERO && y <= T::ONE, detail);
        if k != Kind::Exact && k != Kind::NearExact {
            t.claim(
                &name("never subnormal"),
                y == T::ZERO || y >= T::MIN_POSITIVE,
                detail,
            );
        }
        t.claim(
            &name("non-decreasing in c (documented tolerance)"),
            reversal_ok(yc, y, mono),
            || format!("{}: {y:e} > {yc:e}", detail()),
        );
        t.measure(&name("reversal in c, ulps"), reversal_ulps(yc, y));
        if k != Kind::Integer {
            t.claim(
                &name("non-increasing in α (documented tolerance)"),
                reversal_ok(y, ya, mono),
                || format!("{}: {ya:e} > {y:e} at α⁺", detail()),
            );
            t.measure(&name("reversal in α, ulps"), reversal_ulps(y, ya));
        }
        // Accuracy, where documented.
        let r = pow_ref(c.to_f64(), a.to_f64());
        let got = y.to_f64();
        if (k == Kind::Exact || k == Kind::NearExact) && T::BITS == 32 {
            let u = ulps_between(y, T::from_f64(r)) as f64;
            let real = (got - r).abs() / T::ulp_real(r);
            t.claim(
                &name("within 1 ulp of the correctly rounded c^α"),
                u <= 1.0,
                detail,
            );
            t.measure(&name("ulps against the real c^α"), real);
        }
        if (k == Kind::Fast || k == Kind::NearFast) && a.to_f64() <= 1e6 {
            if r >= flush * (1.0 + fast_rel) {
                let rel = (got - r).abs() / r;
                t.claim(
                    &name("relative bound above the flush band"),
                    rel <= fast_rel,
                    detail,
                );
                t.measure(&name("relative error / MAX_REL_ERROR"), rel / fast_rel);
            } else if r < flush * (1.0 - fast_rel) {
                t.claim(&name("+0 below the flush band"), got == 0.0, detail);
            } else {
                t.claim(
                    &name("in the flush band: +0 or within the bound"),
                    got == 0.0 || (got - r).abs() <= fast_rel * r,
                    detail,
                );
            }
        }
        if k == Kind::Gauss {
            let err = (got - r).abs();
            t.claim(
                &name("within max_abs_error(α) of c^α"),
                err <= SphericalGaussian::max_abs_error(a.to_f64()),
                detail,
            );
        }
        if k == Kind::SchlickPow && a.to_f64() >= 1.0 {
            t.claim(
                &name("within MAX_ABS_ERROR of c^α (α ≥ 1)"),
                (got - r).abs() <= SchlickPow::MAX_ABS_ERROR,
                detail,
            );
        }
        // The near-mirror form: (1 − x)^α, non-increasing in x and in α.
        if P::NEAR_MIRROR {
            let x: T = match rng.below(6) {
                0 => T::bits_below(rng, T::ONE),
                1 => T::from_bits_u64(1 + rng.below(1 << 20)),
                2 => T::from_f64(0.292_893_218_813_452_5).step(rng.below(32) as i64 - 16),
                3 => T::HALF.step(rng.below(32) as i64 - 16),
                4 => T::ONE.step(-(rng.below(64) as i64)),
                _ => T::from_f64(rng.unit() * 1e-3),
            };
            let a = exponent_for(rng, T::ONE - x);
            let z = P::pow_one_minus(x, ex(a));
            let zx = P::pow_one_minus(x.up(), ex(a));
            let za = P::pow_one_minus(x, ex(a.up().min(T::MAX)));
            t.eval(3);
            let mono1 = if k == Kind::NearExact {
                // exp(α·ln_1p(−x)): (3 + |α·ln(1 − x)|)·ε relative each, twice.
                let yy = (a.to_f64() * (-x.to_f64()).ln_1p()).abs();
                Mono {
                    rel: 2.0 * (3.0 + yy) * eps::<T>(),
                    ulps: 1,
                }
            } else {
                mono
            };
            let d = || {
                format!(
                    "x = {x:e} ({:#x}), α = {a:e} ({:#x})",
                    x.to_bits_u64(),
                    a.to_bits_u64()
                )
            };
            t.claim(
                &name("pow_one_minus in [0, 1]"),
                z >= T::ZERO && z <= T::ONE,
                d,
            );
            t.claim(
                &name("pow_one_minus non-increasing in x"),
                reversal_ok(z, zx, mono1),
                || format!("{}: {zx:e} > {z:e}", d()),
            );
            t.claim(
                &name("pow_one_minus non-increasing in α"),
                reversal_ok(z, za, mono1),
                || format!("{}: {za:e} > {z:e}", d()),
            );
            t.measure(
                &name("pow_one_minus reversal in x, ulps"),
                reversal_ulps(z, zx),
            );
            t.measure(
                &name("pow_one_minus reversal in α, ulps"),
                reversal_ulps(z, za),
            );
        }
    }
    // Special values, stepped: c = 0, NaN, 1 for random α.
    for _ in 0..n / 8 + 1 {
        let a = exponent_for(rng, T::HALF);
        t.eval(3);
        t.claim(
            &name("pow(0) = 0, pow(NaN) = 0, pow(1) = 1"),
            {
                P::pow(T::ZERO, ex(a)) == T::ZERO
                    && P::pow(T::NAN, ex(a)) == T::ZERO
                    && (P::pow(T::ONE, ex(a)) == T::ONE || k == Kind::Integer)
            },
            || format!("α = {a:e}"),
        );
    }
}

macro_rules! tiers {
    ($t:ident, $rng:ident, $n:expr, $ty:ty) => {
        tier::<Exact, $ty>($t, $rng, $n);
        tier::<Fast, $ty>($t, $rng, $n);
        tier::<NearMirror<Exact>, $ty>($t, $rng, $n);
        tier::<NearMirror<Fast>, $ty>($t, $rng, $n);
        tier::<SphericalGaussian, $ty>($t, $rng, $n);
        tier::<SchlickPow, $ty>($t, $rng, $n);
        tier::<Integer<8>, $ty>($t, $rng, $n);
    };
}

// ---------------------------------------------------------------------------- vectors --

/// A vector from the campaign's component generator: random exponents over the whole range
/// (subnormals included), signed zeros, stepped special values.
fn vector<T: F>(rng: &mut Rng) -> Vec3<T> {
    let comp = |rng: &mut Rng| -> T {
        let sign = if rng.below(2) == 0 { T::ONE } else { -T::ONE };
        let k = rng.below(8) as i64 - 4;
        sign * match rng.below(10) {
            0 => T::ZERO,
            1 => T::from_bits_u64(1 + rng.below(1 << 10)),
            2 => T::MIN_POSITIVE.step(k),
            3 => T::ONE.step(k),
            4 => T::MAX.step(-(rng.below(8) as i64)),
            5 => T::from_f64(rng.range(-1.0, 1.0)),
            _ => T::any_finite(rng).abs(),
        }
    };
    // Sometimes a common scale, so the components are comparable.
    let v = Vec3::new(comp(rng), comp(rng), comp(rng));
    if rng.below(3) == 0 {
        let e = rng.range(-140.0, 120.0);
        let s = T::from_f64(libm::exp2(e.round()));
        let u = rng.sphere();
        Vec3::new(T::from_f64(u.x), T::from_f64(u.y), T::from_f64(u.z)) * s
    } else {
        v
    }
}

fn to64<T: Float>(v: Vec3<T>) -> Vec3<f64> {
    Vec3::new(v.x.to_f64(), v.y.to_f64(), v.z.to_f64())
}
fn of64<T: Float>(v: Vec3<f64>) -> Vec3<T> {
    Vec3::new(T::from_f64(v.x), T::from_f64(v.y), T::from_f64(v.z))
}

fn bits<T: Float>(v: Vec3<T>) -> [u64; 3] {
    v.to_array().map(Float::to_bits_u64)
}

fn vectors<T: F>(t: &mut Tally, rng: &mut Rng, n: u64) {
    let name = |what: &str| format!("vectors {}: {what}", T::BITS);
    for _ in 0..n {
        let v: Vec3<T> = vector(rng);
        let len = v.length();
        t.eval(2);
        let d = || format!("{v:?} = {:x?}", bits(v));
        // Length against a double-double reference, in the scaled domain.
        let v64 = to64(v);
        let (s, corr, scale) = length_dd(v64);
        let real = (s + corr) / scale;
        if real <= T::MAX.to_f64() * (1.0 - eps::<T>()) {
            // Correctly rounded result and the error in ulps of the real value.
            let cr = T::from_f64(real);
            let floats = ulps_between(len, cr);
            let got = len.to_f64();
            let err = if real == 0.0 {
                got
            } else {
                // got·scale − (s + corr), exactly enough.
                ((got * scale - s) - corr) / scale
            };
            let ulps_real = if real == 0.0 {
                0.0
            } else {
                err.abs() / T::ulp_real(real)
            };
            // `2.5u` relative (`u = ε/2`), or 1.75 of the smallest subnormal below the normal
            // range (both at most 2.5 ulps of the real value).
            let rel_u = if real == 0.0 {
                0.0
            } else {
                err.abs() / real / (eps::<T>() / 2.0)
            };
            let sub = T::MIN_POSITIVE.to_f64() * eps::<T>();
            t.claim(
                &name("length within 2.5u of the real length"),
                rel_u <= 2.5 || (real < T::MIN_POSITIVE.to_f64() && err.abs() <= 1.75 * sub),
                || format!("{}: {rel_u} u", d()),
            );
            t.claim(
                &name("length within 2.5 ulps of the real length"),
                ulps_real <= 2.5,
                || format!("{}: {ulps_real}", d()),
            );
            t.measure(
                &name("length, floats from the correctly rounded"),
                floats as f64,
            );
            t.measure(&name("length, ulps against the real value"), ulps_real);
        }
        // try_normalize / normalize_or.
        match v.try_normalize() {
            Ok(u) => {
                t.eval(1);
                let lu = to64(u).length();
                t.claim(
                    &name("try_normalize unit within 2ε"),
                    (lu - 1.0).abs() <= 2.0 * eps::<T>(),
                    d,
                );
                t.claim(
                    &name("normalize_or bit-equal to try_normalize"),
                    bits(v.normalize_or(Vec3::Z)) == bits(u),
                    d,
                );
                // Components against the real direction (f32 only: f64 suffices as reference).
                if T::BITS == 32 {
                    let w = v64 * (1.0 / v64.length());
                    let mut worst = 0.0f64;
                    for (g, r) in u.to_array().into_iter().zip(w.to_array()) {
                        worst = worst.max((g.to_f64() - r).abs() / T::ulp_real(r));
                    }
                    t.claim(
                        &name("try_normalize components within 3.5 ulps"),
                        worst <= 3.5,
                        || format!("{}: {worst}", d()),
                    );
                    t.measure(
                        &name("try_normalize, ulps against the real direction"),
                        worst,
                    );
                }
                // Independent of scale: 2^k·v gives the same bits where the scaling is exact,
                // but for subnormal result components, within one subnormal step.
                let k = rng.below(40) as i32 - 20;
                let s = T::from_f64(libm::exp2(f64::from(k)));
                let sv = v * s;
                if (sv * (T::ONE / s)) == v && sv.is_finite() {
                    t.claim(
                        &name("try_normalize scale-independent"),
                        sv.try_normalize().is_ok_and(|su| {
                            let step = T::MIN_POSITIVE * T::EPSILON;
                            su.to_array().into_iter().zip(u.to_array()).all(|(a, b)| {
                                a.to_bits_u64() == b.to_bits_u64()
                                    || (a.abs() < T::MIN_POSITIVE
                                        && b.abs() < T::MIN_POSITIVE
                                        && (a - b).abs() <= step)
                            })
                        }),
                        d,
                    );
                }
            }
            Err(e) => {
                let documented = if !v.is_finite() {
                    matches!(e, Error::NonFiniteVector { .. })
                } else {
                    matches!(e, Error::ZeroVector { .. }) && v.max_abs() == T::ZERO
                };
                t.claim(
                    &name("try_normalize errors only where documented"),
                    documented,
                    d,
                );
            }
        }
        // reflect(l, n) and reflect_incident(−l, n): bit-equal for any input.
        let nn: Vec3<T> = vector(rng);
        let (r, ri) = (reflect(v, nn), reflect_incident(-v, nn));
        t.eval(2);
        let same = r
            .to_array()
            .into_iter()
            .zip(ri.to_array())
            .all(|(a, b)| a.to_bits_u64() == b.to_bits_u64() || (a.is_nan() && b.is_nan()));
        t.claim(
            &name("reflect and reflect_incident bit-equal"),
            same,
            || format!("l = {v:?}, n = {nn:?}: {r:?} vs {ri:?}"),
        );
        // Signed zeros and tiny components, the case fuzzing missed.
        let z = |rng: &mut Rng| -> T {
            [
                T::ZERO,
                -T::ZERO,
                T::ONE,
                -T::ONE,
                T::from_f64(1e-30),
                -T::from_f64(1e-30),
            ][rng.below(6) as usize]
        };
        let (l0, n0) = (
            Vec3::new(z(rng), z(rng), z(rng)),
            Vec3::new(z(rng), z(rng), z(rng)),
        );
        t.eval(2);
        t.claim(
            &name("reflect and reflect_incident bit-equal (signed zeros)"),
            bits(reflect(l0, n0)) == bits(reflect_incident(-l0, n0)),
            || format!("l = {l0:?}, n = {n0:?}"),
        );
        // Unit vectors: the reflection law within 8ε, halfway unit within 5ε and bisecting.
        let (n1, l1, v1) = (
            of64::<T>(rng.sphere()),
            of64::<T>(rng.sphere()),
            of64::<T>(rng.sphere()),
        );
        let r1 = reflect(l1, n1);
        let h1 = halfway(l1, v1);
        t.eval(2);
        let e8 = 8.0 * eps::<T>();
        let law = phong::invariants::reflection_law(n1, l1, r1, Tolerance::abs(e8));
        t.claim(&name("reflection law within 8ε"), law.is_ok(), || {
            format!("{n1:?} {l1:?}: {law:?}")
        });
        let hl = (h1.dot(l1) - h1.dot(v1)).to_f64().abs();
        let sum = to64(l1 + v1).length();
        if h1 != Vec3::ZERO {
            t.claim(
                &name("halfway unit within 5ε"),
                (to64(h1).length() - 1.0).abs() <= 5.0 * eps::<T>(),
                || format!("{l1:?} {v1:?}"),
            );
            t.measure(
                &name("halfway h·l − h·v times |l + v|, ε"),
                hl * sum / eps::<T>(),
            );
        }
        t.claim(
            &name("halfway(l, −l) is zero"),
            halfway(l1, -l1) == Vec3::ZERO,
            || format!("{l1:?}"),
        );
        // halfway's thresholds: |l + v|² stepped around MIN_POSITIVE and MAX (non-unit input).
        let k = rng.below(16) as i64 - 8;
        let edge_len = if rng.below(2) == 0 {
            T::MIN_POSITIVE
        } else {
            T::MAX
        };
        let s = edge_len.sqrt().step(k);
        let (la, va) = (l1 * s, v1 * (s * T::from_f64(rng.unit())));
        let hh = halfway(la, va);
        let len2 = (la + va).length_squared();
        t.eval(1);
        let ok = if len2 >= T::MIN_POSITIVE && len2 <= T::MAX {
            (to64(hh).length() - 1.0).abs() <= 5.0 * eps::<T>()
        } else {
            hh == Vec3::ZERO
        };
        t.claim(
            &name("halfway at its thresholds: unit within 5ε, or zero outside [MIN_POSITIVE, MAX]"),
            ok,
            || format!("{la:?} {va:?}: {hh:?}"),
        );
    }
}

// ---------------------------------------------------------------- rotated edge configs --

/// The dot product of two `f64` vectors to about `2⁻¹⁰⁰` relative (double-double).
fn dot_exact(a: Vec3<f64>, b: Vec3<f64>) -> f64 {
    let (mut hi, mut lo) = (0.0, 0.0);
    for (x, y) in a.to_array().into_iter().zip(b.to_array()) {
        let p = x * y;
        let (s, e1) = two_sum(hi, p);
        hi = s;
        lo += e1 + x.mul_add(y, -p);
    }
    hi + lo
}

fn rotated<T: F>(t: &mut Tally, rng: &mut Rng, n: u64) {
    let name = |what: &str| format!("rotated configs {}: {what}", T::BITS);
    let e = eps::<T>();
    for _ in 0..n {
        let rot = rng.rotation();
        for cfg in edge::configs::<T>() {
            let (n0, l0, v0) = (to64(cfg.n), to64(cfg.l), to64(cfg.v));
            let (n64, l64, v64) = (rotate(&rot, n0), rotate(&rot, l0), rotate(&rot, v0));
            let (n, l, v) = (of64::<T>(n64), of64::<T>(l64), of64::<T>(v64));
            let d = || format!("{} rotated: n = {n:?}, l = {l:?}, v = {v:?}", cfg.name);
            // Cosines of the intended directions.
            let nl = n0.dot(l0);
            let r0 = reflect(l0, n0);
            let vr = v0.dot(r0);
            let h0 = halfway(l0, v0);
            let nh = n0.dot(h0);
            t.eval(4);
            // The dot product itself: within γ₃ = 1.5ε of the exact dot of the given vectors.
            let dot_err = (n.dot(l).to_f64() - dot_exact(to64(n), to64(l))).abs() / e;
            t.claim(
                &name("n·l within 1.5ε of the exact dot product"),
                dot_err <= 1.5,
                || format!("{}: {dot_err}", d()),
            );
            t.measure(&name("n·l error against the exact dot, ε"), dot_err);
            t.measure(
                &name("n·l error against the intended cosine, ε"),
                (n.dot(l).to_f64() - nl).abs() / e,
            );
            let r = reflect(l, n);
            let vr_err = (v.dot(r).to_f64() - vr).abs() / e;
            t.measure(&name("v·r error (Phong cosine), ε"), vr_err);
            t.claim(
                &name("v·r within 24ε of the intended cosine"),
                vr_err <= 24.0,
                || format!("{}: {vr_err}", d()),
            );
            let h = halfway(l, v);
            if h0 != Vec3::ZERO && h != Vec3::ZERO && (l0 + v0).length() > 1e-3 {
                let nh_err = (n.dot(h).to_f64() - nh).abs() / e;
                t.measure(&name("n·h error (Blinn-Phong cosine), ε"), nh_err);
                t.claim(
                    &name("n·h within 8ε of the intended cosine"),
                    nh_err <= 8.0,
                    || format!("{}: {nh_err}", d()),
                );
            }
            if cfg.name == "l = -v" {
                t.claim(
                    &name("l = −v: zero h, Blinn-Phong lobe 0 at every α"),
                    h == Vec3::ZERO,
                    d,
                );
            }
            for a in edge::exponents::<T>() {
                let a = ex(a);
                let lobes = [
                    Phong::<Exact>::lobe(n, l, v, a),
                    Phong::<Fast>::lobe(n, l, v, a),
                    Phong::<NearMirror<Exact>>::lobe(n, l, v, a),
                    Phong::<NearMirror<Fast>>::lobe(n, l, v, a),
                    Phong::<SphericalGaussian>::lobe(n, l, v, a),
                    Phong::<SchlickPow>::lobe(n, l, v, a),
                    BlinnPhong::<Exact>::lobe(n, h, a),
                    BlinnPhong::<Fast>::lobe(n, h, a),
                    BlinnPhong::<NearMirror<Exact>>::lobe(n, h, a),
                    BlinnPhong::<NearMirror<Fast>>::lobe(n, h, a),
                    BlinnPhong::<SphericalGaussian>::lobe(n, h, a),
                    BlinnPhong::<SchlickPow>::lobe(n, h, a),
                ];
                t.eval(lobes.len() as u64);
                for (k, y) in lobes.iter().enumerate() {
                    t.claim(
                        &name("lobe finite, in [0, 1], never −0"),
                        *y >= T::ZERO && *y <= T::ONE && y.to_bits_u64() >> (T::BITS - 1) == 0,
                        || format!("{} lobe {k} α = {}", d(), a.get()),
                    );
                }
                // Exact tier: the lobe is pow of a cosine within the cosine's bound.
                let within = |y: T, c: f64, err: f64| {
                    let lo = pow_ref((c - err * e).clamp(0.0, 1.0), a.get().to_f64());
                    let hi = pow_ref((c + err * e).clamp(0.0, 1.0), a.get().to_f64());
                    let y = y.to_f64();
                    y >= lo * (1.0 - 2.0 * e) - tiny::<T>()
                        && y <= hi * (1.0 + 2.0 * e) + tiny::<T>()
                };
                let cp = vr.max(0.0);
                t.claim(
                    &name("Phong lobe = pow of a cosine within 24ε"),
                    within(lobes[0], cp, 24.0),
                    || format!("{} α = {}: {}", d(), a.get(), lobes[0]),
                );
                if h != Vec3::ZERO && (l0 + v0).length() > 1e-3 {
                    t.claim(
                        &name("Blinn-Phong lobe = pow of a cosine within 8ε"),
                        within(lobes[6], nh.max(0.0), 8.0),
                        || format!("{} α = {}: {}", d(), a.get(), lobes[6]),
                    );
                }
                if cfg.name == "l = v = n" {
                    // The restated edge row: at least (1 − 24ε)^α (1 for axis-aligned n).
                    let floor = pow_ref(1.0 - 24.0 * e, a.get().to_f64());
                    for &y in &[lobes[0], lobes[6]] {
                        t.claim(
                            &name("l = v = n: lobe ≥ (1 − 24ε)^α"),
                            y.to_f64() >= floor * (1.0 - 2.0 * e),
                            || format!("{} α = {}: {y}", d(), a.get()),
                        );
                    }
                    t.measure(
                        &name("l = v = n: 1 − Phong cosine, ε"),
                        (1.0 - v.dot(r).to_f64()) / e,
                    );
                }
                if cfg.name == "l = -v" {
                    for &y in &lobes[6..] {
                        t.claim(&name("l = −v: Blinn-Phong lobe 0"), y == T::ZERO, d);
                    }
                }
            }
            // Models: every composition, materials and lights from the generators.
            let refl = |rng: &mut Rng| -> [T; 3] {
                let mut ch = || -> T {
                    match rng.below(5) {
                        0 => -T::ZERO,
                        1 => T::ZERO,
                        2 => T::ONE,
                        3 => T::bits_below(rng, T::ONE),
                        _ => T::from_f64(rng.unit()),
                    }
                };
                [ch(), ch(), ch()]
            };
            let inten = |rng: &mut Rng| -> [T; 3] {
                let mut ch = || -> T {
                    match rng.below(5) {
                        0 => -T::ZERO,
                        1 => T::MAX.step(-(rng.below(4) as i64)),
                        2 => T::bits_below(rng, T::MAX),
                        _ => T::from_f64(rng.range(0.0, 4.0)),
                    }
                };
                [ch(), ch(), ch()]
            };
            let listed = edge::exponents::<T>();
            let k = rng.below(listed.len() as u64) as usize;
            let alpha = edge::exponents::<T>()
                .nth(k)
                .unwrap()
                .step(rng.below(3) as i64)
                .min(T::MAX);
            let m = Material::new(refl(rng), refl(rng), refl(rng), alpha).unwrap();
            let light = Light::new(inten(rng), inten(rng), inten(rng)).unwrap();
            let bound = phong::invariants::model_bound(&m, &light);
            let nl_t = n.dot(l);
            let check_one =
                |t: &mut Tally, what: &'static str, i: phong::Rgb<T>, no_spec: phong::Rgb<T>| {
                    t.eval(1);
                    let ok = i
                        .to_array()
                        .iter()
                        .all(|c| c.is_finite() && c.to_bits_u64() >> (T::BITS - 1) == 0);
                    t.claim(
                        &name("energy finite and +0 or positive (never −0)"),
                        ok,
                        || format!("{what} {}: {i:?}", d()),
                    );
                    t.claim(
                        &name("energy within Σ R·L (1 + 4ε) + 4 tiny"),
                        phong::invariants::bounded_by_f64(i, bound, 4.0 * e).is_ok(),
                        || format!("{what} {}: {i:?}", d()),
                    );
                    if nl_t.is_nan() || nl_t <= T::ZERO {
                        t.claim(&name("no specular where n·l ≤ 0"), i == no_spec, || {
                            format!("{what} {}", d())
                        });
                    }
                };
            macro_rules! one {
                ($d:ty, $s:ty) => {{
                    let sh = shade_once::<$d, $s, _>(&m, &light, n, l, v);
                    let ns = shade_once::<$d, NoSpecular, _>(&m, &light, n, l, v);
                    check_one(t, concat!(stringify!($d), " × ", stringify!($s)), sh, ns);
                }};
            }
            macro_rules! all_s {
                ($d:ty) => {
                    one!($d, NoSpecular);
                    one!($d, Phong<Exact>);
                    one!($d, Phong<Fast>);
                    one!($d, Phong<NearMirror<Exact>>);
                    one!($d, Phong<NearMirror<Fast>>);
                    one!($d, Phong<SphericalGaussian>);
                    one!($d, Phong<SchlickPow>);
                    one!($d, BlinnPhong<Exact>);
                    one!($d, BlinnPhong<Fast>);
                    one!($d, BlinnPhong<NearMirror<Exact>>);
                    one!($d, BlinnPhong<NearMirror<Fast>>);
                    one!($d, BlinnPhong<SphericalGaussian>);
                    one!($d, BlinnPhong<SchlickPow>);
                };
            }
            all_s!(Clamped);
            all_s!(TwoSided);
            all_s!(NoDiffuse);
            let amb = phong::ambient(m.ambient, light.ambient);
            t.eval(1);
            t.claim(
                &name("ambient never −0"),
                amb.to_array()
                    .iter()
                    .all(|c| c.to_bits_u64() >> (T::BITS - 1) == 0),
                d,
            );
        }
    }
}

// ------------------------------------------------------------------ values and factors --

fn values<T: F>(t: &mut Tally, rng: &mut Rng, n: u64) {
    let name = |what: &str| format!("values {}: {what}", T::BITS);
    let e = eps::<T>();
    for _ in 0..n {
        // Constructors on stepped special values and random bits.
        let x = match rng.below(6) {
            0 => T::ZERO.step(rng.below(5) as i64 - 2),
            1 => T::ONE.step(rng.below(5) as i64 - 2),
            2 => T::MAX.step(-(rng.below(3) as i64)),
            3 => [T::NAN, T::INFINITY, -T::INFINITY, -T::ZERO][rng.below(4) as usize],
            _ => {
                let b = rng.next_u64() >> (64 - T::BITS);
                T::from_bits_u64(b)
            }
        };
        t.eval(3);
        let r = Reflectance::new([x; 3]);
        t.claim(
            &name("Reflectance::new Ok iff in [0, 1]"),
            r.is_ok() == (x >= T::ZERO && x <= T::ONE),
            || format!("{x:e}"),
        );
        if let Ok(r) = r {
            t.claim(
                &name("Reflectance stores +0 for −0"),
                r.rgb().r.to_bits_u64() >> (T::BITS - 1) == 0,
                || format!("{x:e}"),
            );
        }
        let i = Intensity::new([x; 3]);
        t.claim(
            &name("Intensity::new Ok iff finite ≥ 0, +0 for −0"),
            i.is_ok() == (x.is_finite() && x >= T::ZERO)
                && i.map_or(true, |i| i.rgb().r.to_bits_u64() >> (T::BITS - 1) == 0),
            || format!("{x:e}"),
        );
        let a = Exponent::new(x);
        t.claim(
            &name("Exponent::new Ok iff finite ≥ 0, +0 for −0"),
            a.is_ok() == (x.is_finite() && x >= T::ZERO)
                && a.map_or(true, |a| a.get().to_bits_u64() >> (T::BITS - 1) == 0),
            || format!("{x:e}"),
        );
        // Normalisation factors at random exponents (every binade) and stepped near 0.
        let a = match rng.below(4) {
            0 => T::bits_below(rng, T::MAX),
            1 => T::from_bits_u64(rng.below(1 << 30)),
            2 => T::from_f64(libm::exp2(rng.range(-40.0, 10.0))),
            _ => T::from_f64(rng.range(0.0, 200.0)),
        };
        let (p, b, ap) = (
            phong_normalization(ex(a)),
            blinn_phong_normalization(ex(a)),
            blinn_phong_normalization_approx(ex(a)),
        );
        t.eval(3);
        let fin = [p, b, ap].iter().all(|f| f.is_finite() && *f > T::ZERO);
        t.claim(
            &name("normalisation factors finite and positive"),
            fin,
            || format!("α = {a:e}"),
        );
        let below = if ap < b {
            ulps_between(ap, b) as f64
        } else {
            0.0
        };
        t.measure(
            &name("approximate Blinn-Phong factor below the exact, ulps"),
            below,
        );
        t.claim(
            &name("approximate factor ≥ exact − 6 ulps, ≤ MAX_RATIO·exact"),
            below <= 6.0
                && ap.to_f64() <= BLINN_PHONG_APPROX_MAX_RATIO * b.to_f64() * (1.0 + 4.0 * e),
            || format!("α = {a:e}: {ap:e} vs {b:e}"),
        );
        if below > 0.0 {
            t.measure(
                &name("largest α with the approximate factor below the exact"),
                a.to_f64(),
            );
            // Only where the true ratio is within the two factors' rounding of 1.
            let af = a.to_f64();
            let ratio = (af + 8.0) * (af + libm::exp2(-af / 2.0)) / ((af + 2.0) * (af + 4.0));
            t.claim(
                &name("approximate factor below the exact only where the true ratio < 1 + 6.5ε"),
                ratio - 1.0 <= 6.5 * e + 4.0 * f64::EPSILON,
                || format!("α = {a:e}"),
            );
        }
        if T::BITS == 32 && a.to_f64() < 1e30 {
            let af = a.to_f64();
            let want = ((af + 2.0) * (af + 4.0)
                / (8.0 * core::f64::consts::PI * (libm::exp2(-af / 2.0) + af)))
                as f32;
            let u = ulps_between(b.to_f64() as f32, want);
            t.claim(
                &name("exact Blinn-Phong factor within 5 ulps"),
                u <= 5,
                || format!("α = {a:e}"),
            );
            t.measure(
                &name("exact Blinn-Phong factor, floats from the rounded f64"),
                u as f64,
            );
        }
        // tolerance::check's sign rule, at every magnitude.
        let m = T::bits_below(rng, T::MAX);
        let m2 = T::bits_below(rng, T::MAX);
        t.eval(1);
        let res = check(-m, m2, Tolerance::rel(2.0));
        let gap = m.to_f64() + m2.to_f64();
        t.claim(
            &name("check: strictly opposite signs fail (Sign)"),
            res == Err(Mismatch::Sign) || gap <= 0.0,
            || format!("{:e} vs {m2:e}: {res:?}", -m),
        );
        let res = check(-m, m2, Tolerance::abs(gap * 1.01));
        t.claim(
            &name("check: an absolute tolerance spanning the gap accepts"),
            res.is_ok() || !gap.is_finite(),
            || format!("{:e} vs {m2:e}: {res:?}", -m),
        );
    }
}

// ----------------------------------------------------------------------------- albedo --

fn albedo(t: &mut Tally, rng: &mut Rng, n: u64) {
    use phong::albedo::{Frame, GaussLegendre, directional_albedo};
    let gl = GaussLegendre::<48>::new();
    for _ in 0..n {
        let a = [1.0, 100.0, 1e4][rng.below(3) as usize];
        let deg: f64 = [0.0, 30.0, 60.0][rng.below(3) as usize];
        let th = deg.to_radians();
        let brdf = |nn: Vec3<f64>, ll: Vec3<f64>| {
            let e = Exponent::new(a).unwrap();
            move |v: Vec3<f64>| phong::normalized::phong_brdf(nn, ll, v, e)
        };
        let (n0, l0) = (Vec3::<f64>::Z, Vec3::new(th.sin(), 0.0, th.cos()));
        let base = directional_albedo(&gl, n0, l0, Frame::Mirror { exponent: a }, brdf(n0, l0));
        let rot = rng.rotation();
        let (n1, l1) = (rotate(&rot, n0), rotate(&rot, l0));
        let rho = directional_albedo(&gl, n1, l1, Frame::Mirror { exponent: a }, brdf(n1, l1));
        t.eval(2);
        let rel = (rho - base).abs() / base;
        // Restated: 1e-12 plus the integrand's own rounding, up to 64αε relative.
        let bound = 1e-12 + 64.0 * a * f64::EPSILON;
        t.claim(
            "albedo: rotated n within 1e-12 + 64αε of n = Z",
            rel <= bound,
            || format!("α = {a}, θ = {deg}: {rho} vs {base}"),
        );
        t.measure(
            "albedo: rotated n against n = Z, relative / (αε)",
            rel / (a * f64::EPSILON),
        );
    }
}

// ------------------------------------------------------------------------------- main --

impl Tally {
    fn merge(&mut self, o: Tally) {
        self.evaluations += o.evaluations;
        self.claims += o.claims;
        self.violations += o.violations;
        for (k, (n, v)) in o.by_claim {
            let e = self.by_claim.entry(k).or_default();
            e.0 += n;
            e.1 += v;
        }
        for (k, w) in o.worst {
            self.measure(&k, w);
        }
        self.first.extend(o.first);
    }
}

type Section = fn(&mut Tally, &mut Rng, u64);

#[test]
fn campaign() {
    let long = long();
    // The long run is 400 times the quick one.
    let k: u64 = if long { 400 } else { 1 };
    let sections: [(Section, u64); 8] = [
        (
            |t, r, n| {
                tiers!(t, r, n, f32);
            },
            1_000,
        ),
        (
            |t, r, n| {
                tiers!(t, r, n, f64);
            },
            1_000,
        ),
        (|t, r, n| vectors::<f32>(t, r, n), 1_000),
        (|t, r, n| vectors::<f64>(t, r, n), 1_000),
        (|t, r, n| rotated::<f32>(t, r, n), 5),
        (|t, r, n| rotated::<f64>(t, r, n), 5),
        (
            |t, r, n| {
                values::<f32>(t, r, n);
                values::<f64>(t, r, n);
            },
            1_000,
        ),
        (|t, r, n| albedo(t, r, n.div_ceil(1000)), 1_000),
    ];
    // Two threads (the CI machine has two cores), each section with its own stream.
    let base = seed();
    let mut total = Tally::default();
    let results: Vec<Tally> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|w| {
                s.spawn(move || {
                    let mut t = Tally::default();
                    for (i, (f, n)) in sections.iter().enumerate() {
                        if i % 2 == w {
                            let mut rng =
                                Rng(base ^ (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15));
                            f(&mut t, &mut rng, n * k);
                        }
                    }
                    t
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for t in results {
        total.merge(t);
    }
    total.report(if long { "long" } else { "quick" });
    assert_eq!(
        total.violations, 0,
        "{} violations; first: {:#?}",
        total.violations, total.first
    );
}
