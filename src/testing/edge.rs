//! The one list of edge-case inputs, reused by the crate's unit tests, its property-test
//! strategies, its fuzz seed corpus (`examples/fuzz_seeds.rs` writes it) and the test kit; and
//! the table of what every public function gives on every class.
//!
//! Every list is a function of the float type, so `f32` and `f64` get the same classes at their
//! own limits. `ε` is `T::EPSILON`, "tiny" the smallest subnormal. Each row below is checked by
//! `tests/it/edge_cases.rs` for `f32` and `f64`, and by the fuzz targets under `fuzz/`.
//!
//! **NaN and infinity policy.** Every cosine is clamped to `[0, 1]` with NaN → 0 (and `+∞` → 1,
//! `−∞` → 0, see [`Float::clamp01`]), so every energy term is finite and in `[0, R·L]` even for
//! NaN or infinite *directions*; NaN or infinite *values* (reflectances, intensities, exponents)
//! cannot reach evaluation, the constructors reject them. Direction functions give the IEEE
//! result except where a row says otherwise: [`halfway`](crate::halfway) gives the zero vector,
//! [`Vec3::try_normalize`] an `Err`, [`PointLight::l_at`](crate::PointLight::l_at) the zero vector.
//!
//! ## Directions ([`vectors`], [`configs`])
//!
//! | function | finite input: unit, subnormal, `1e±30`, `±MAX` | zero vector | `±∞` component | NaN component |
//! |---|---|---|---|---|
//! | [`Vec3::length`] | within `2.5u` relative of the real length (2.5 ulps of its binade; 1.75 of the smallest subnormal in the subnormal range); `+∞` only if the true length exceeds `MAX` | 0 | `+∞` | NaN |
//! | [`Vec3::try_normalize`], [`Vec3::normalize_or`] | `Ok`: unit (length within `2ε` of 1), each component within `3.5u` relative of the true direction (3.5 ulps; 2.9u measured), independent of scale (`2^k·u` gives the same bits where it is exact, subnormal result components within one subnormal step) | `Err(ZeroVector)` / fallback | `Err(NonFiniteVector)` / fallback | `Err(NonFiniteVector)` / fallback |
//! | [`Vec3::dot`], [`Vec3::length_squared`] | IEEE: `∞` beyond `√MAX`, 0 below `√MIN_POSITIVE` | 0 | IEEE | NaN |
//! | [`reflect`](crate::reflect)`(l, n)`, [`reflect_incident`](crate::reflect_incident)`(−l, n)` (equal bit for bit) | reflection law within 8ε for unit `n`, `l`; `l = n` → `n`, `l = −n` → `−n`; finite for unit `n` and `\|l\| ≤ MAX/4` | zero `l` → zero | IEEE | NaN |
//! | [`halfway`](crate::halfway)`(l, v)` | unit within 5ε, bisects `l` and `v`; `l = −v` (also `l = −n, v = n`) → zero vector; `\|l + v\|²` outside `[MIN_POSITIVE, MAX]` → zero vector | zero vector | zero vector | zero vector |
//! | [`PointLight::l_at`](crate::PointLight::l_at)`(p)` | unit, also where `position − p` overflows; `p = position` → zero vector | — | zero vector | zero vector |
//!
//! ## Terms and models ([`configs`], [`vectors`], [`reflectances`], [`intensities`])
//!
//! | function | unit configurations | grazing, `n·l = ±1e-7`, 0 | `l = −v` | any direction incl. zero, subnormal, huge, `±∞`, NaN |
//! |---|---|---|---|---|
//! | [`lambert`](crate::lambert) | `max(0, n·l)` within 4ε | continuous: a jump of at most `\|Δc\| + 8ε` between cosines `c` | — | in `[0, 1]`; NaN → 0, `+∞` → 1 |
//! | [`lambert_two_sided`](crate::lambert_two_sided) | `\|n·l\|` within 4ε; `l = −n` → 1 | as `lambert` | — | in `[0, 1]`; NaN → 0, `±∞` → 1 |
//! | [`ambient`](crate::ambient) | `fl(Ra·La)`, finite, `≤ La` | — | — | independent of directions |
//! | [`diffuse`](crate::diffuse), [`diffuse_two_sided`](crate::diffuse_two_sided) | `Rd·Ld·cosine` | continuous: jump `≤ Rd·Ld·(\|Δc\| + 8ε)(1 + 2ε) + 2ε·Rd·Ld` | — | in `[0, fl(Rd·Ld)]` |
//! | [`phong_lobe`](crate::phong_lobe), [`Phong::lobe`](crate::Phong::lobe) | `max(0, v·r)^α`; `l = v = n` → 1 for every `α` where `n` is axis-aligned, else at least `(1 − 24ε)^α` (see rotated forms) | bare formula: no cut at `n·l = 0` | 0 where `v·r < 0` | in `[0, 1]`; NaN → 0 |
//! | [`blinn_phong_lobe`](crate::blinn_phong_lobe), [`BlinnPhong::lobe`](crate::BlinnPhong::lobe) | `max(0, n·h)^α`; `l = v = n` → 1 for axis-aligned `n`, else at least `(1 − 24ε)^α` | bare formula | zero `h` → 0 for every `α`, 0 included | in `[0, 1]`; NaN → 0 |
//! | [`phong_specular`](crate::phong_specular), [`blinn_phong_specular`](crate::blinn_phong_specular) | `Rs·Ls·lobe` | as the lobe | as the lobe | in `[0, fl(Rs·Ls)]` |
//! | [`phong()`](crate::phong()), [`blinn_phong()`](crate::blinn_phong()), [`Shader::shade`](crate::Shader::shade) for all nine `D × S` | `Ia + Id + Is` | diffuse continuous; the specular cut at `n·l = 0` is a step of `Rs·Ls·lobe` there (≈ `Rs·Ls` at the grazing mirror, `≤ Rs·Ls·(\|c\| + 4ε)^α` with the viewer on `n`) | no Blinn-Phong specular | finite, `≥ 0` (zero is `+0`, never `−0`), `≤ Σ R·L·(1 + 4ε) + 4·tiny`; no specular where `n·l ≤ 0` or NaN; a sum beyond `MAX` saturates at `MAX` |
//! | [`Shader::shade_directional`](crate::Shader::shade_directional), [`Shader::shade_point`](crate::Shader::shade_point) | the sum over lights | as `shade` | as `shade` | as `shade`, bounded by the sum of the lights' bounds; saturates at `MAX` |
//!
//! **Rotated forms.** The configurations above are axis-aligned (`n = z`), where many dot
//! products are exact. Under a random rotation (computed in `f64`, rounded to `T`;
//! `tests/campaign.rs`) every row still holds, with the cosine's rounding:
//!
//! | rotated configuration | what holds |
//! |---|---|
//! | every one | `n·l` within `1.5ε` (γ₃) of the exact dot product of the given vectors; `v·r` (Phong) within `24ε` and `n·h` (Blinn-Phong) within `8ε` of the intended cosine (the rotation's own rounding included); each lobe is its tier's power of such a cosine, in `[0, 1]`; every `Shader<D, S>` finite, `+0` (never `−0`) or positive, within its bound, no specular where `n·l ≤ 0` |
//! | `l = v = n`, mirror configuration | lobe at least `(1 − 24ε)^α`: 1 only to within about `24αε`, any value in `[0, 1]` at `α = MAX` |
//! | `l = −v` | zero `h` (negation is exact), Blinn-Phong lobe 0 for every `α` |
//!
//! **Continuity ε.** For unit vectors the computed `n·l` is within `4ε` of the true cosine `c`
//! of the intended directions: `1.5ε` for a three-term dot product (γ₃), `ε` for rounding the
//! inputs to `T`, `1.5ε` for constructing them (in `f64`). Clamping is 1-Lipschitz, so two
//! samples across `n·l = 0` differ by at most `|Δc| + 8ε`: `8ε` at the crossing itself
//! (`f32`: 9.5e-7, `f64`: 1.8e-15).
//!
//! ## Exponents ([`exponents`]), for every [`Pow`](crate::Pow) tier of a clamped cosine `c`
//!
//! | `α` | `c = 0` or NaN | `0 < c < 1` | `c = 1` |
//! |---|---|---|---|
//! | 0 | 0 (no `pow(0, 0)` artefact) | 1, down to the smallest subnormal `c` | 1 |
//! | `1e-6`, `0.5` | 0 | `c^α` in `(0, 1]` (`f32` tiny`^1e-6` ≈ 0.9999) | 1 |
//! | 1, 10, `1e4` | 0 | `c^α` | 1 |
//! | `1e6` | 0 | `c^α` (`f32`: `(1 − 2^-24)^1e6` ≈ 0.94) | 1 |
//! | `1e30`, `MAX` | 0 | 0: the mirror limit, no NaN (Schlick: `≤ 1/(α(1 − c))`, approaching it; the [`NearMirror`](crate::NearMirror) *lobes* give `(1 − x)^α` of their `x`, within `10⁻¹⁶` absolute of the exact `1 − cos` in `f32`: in `[0, 1]`, the exact lobe only where `α·10⁻¹⁶` is small) | 1 |
//!
//! The `c^α` column holds to each tier's bound (see [`precision`](crate::precision)); the fast
//! tiers give `+0` below their flush threshold (by a relative margin of their bound), and
//! [`SchlickPow`](crate::SchlickPow) flushes subnormal cosines to 0, so its `α = 0` row starts at the
//! smallest normal. Non-increasing in `α` and non-decreasing in `c` up to each tier's rounding,
//! as its [`Pow::FACTS`](crate::Pow::FACTS)`.monotone` states (libm's `pow`: one ulp; the fast
//! kernels: twice their relative bound; Schlick: `4ε` relative); reversals of one ulp (two for
//! Schlick) occur between adjacent inputs, also next to 1. Within `monotone.near_one` next to 1
//! on a grid: every `f32` cosine in `[1 − 2^-10, 1]` against 363 exponents from 0 to `MAX` (10
//! per decade), and an `f64` subset. The `tiers` fuzz target and `tests/campaign.rs` check every
//! registered tier with its stated `monotone.anywhere`.
//!
//! ## Validated values ([`scalars`])
//!
//! | constructor | `±0` | subnormal, `MIN_POSITIVE` … 1 | `1 + ulp`, `1e30`, `MAX` | negative | `±∞` | NaN |
//! |---|---|---|---|---|---|---|
//! | [`Reflectance::new`](crate::Reflectance::new) | `Ok` (`−0` → `+0`) | `Ok` | `Err(ReflectanceOutOfRange)` | `Err(ReflectanceOutOfRange)` | `Err(ReflectanceOutOfRange)` | `Err(ReflectanceOutOfRange)` |
//! | [`Intensity::new`](crate::Intensity::new) | `Ok` (`−0` → `+0`) | `Ok` | `Ok` | `Err(NegativeIntensity)` | `Err(NonFiniteIntensity)` | `Err(NonFiniteIntensity)` |
//! | [`Exponent::new`](crate::Exponent::new) | `Ok` (`−0` → `+0`) | `Ok` | `Ok` | `Err(NegativeExponent)` | `Err(NonFiniteExponent)` | `Err(NonFiniteExponent)` |
//! | [`DirectionalLight::new`](crate::DirectionalLight::new) (vectors) | `Err(ZeroVector)` | `Ok(unit)` | `Ok(unit)` | `Ok(unit)` | `Err(NonFiniteVector)` | `Err(NonFiniteVector)` |
//! | [`PointLight::new`](crate::PointLight::new) (vectors) | `Ok` | `Ok` | `Ok` | `Ok` | `Err(NonFiniteVector)` | `Err(NonFiniteVector)` |

use crate::Vec3;
use crate::math::Float;

/// Scalar edge values: `±0`, the smallest and largest subnormals, the smallest normal,
/// `1 − ulp`, `1`, `1 + ulp`, `0.5`, `±1e-30`, `±1e30`, `±MAX`, `±∞` and NaN, with `−1`.
///
/// ```
/// let mut s = phong::edge::scalars::<f32>();
/// assert!(s.clone().any(|x| x.is_nan()));
/// assert!(s.any(|x| x > 0.0 && x < f32::MIN_POSITIVE));
/// ```
#[must_use]
pub fn scalars<T: Float>() -> impl ExactSizeIterator<Item = T> + Clone {
    let tiny = T::MIN_POSITIVE * T::EPSILON; // smallest subnormal
    let one_below = T::ONE - T::EPSILON * T::HALF;
    [
        T::ZERO,
        -T::ZERO,
        tiny,
        T::MIN_POSITIVE - tiny, // largest subnormal
        T::MIN_POSITIVE,
        one_below,
        T::ONE,
        T::ONE + T::EPSILON,
        T::HALF,
        -T::ONE,
        T::from_f64(1e-30),
        T::from_f64(-1e-30),
        T::from_f64(1e30),
        T::from_f64(-1e30),
        T::MAX,
        -T::MAX,
        T::INFINITY,
        -T::INFINITY,
        T::NAN,
        -tiny,
    ]
    .into_iter()
}

/// Specular exponents at the edges of the domain: `0`, `1e-6`, `0.5`, `1`, `10`, `1e4`, `1e6`,
/// `1e30` and `MAX` (all valid: finite and `≥ 0`).
#[must_use]
pub fn exponents<T: Float>() -> impl ExactSizeIterator<Item = T> + Clone {
    [
        T::ZERO,
        T::from_f64(1e-6),
        T::HALF,
        T::ONE,
        T::from_f64(10.0),
        T::from_f64(1e4),
        T::from_f64(1e6),
        T::from_f64(1e30),
        T::MAX,
    ]
    .into_iter()
}

/// Valid reflectance channels at the edges of `[0, 1]`: `0`, the smallest subnormal, the
/// smallest normal, `1e-30`, `0.5`, `1 − ulp` and `1`.
#[must_use]
pub fn reflectances<T: Float>() -> impl ExactSizeIterator<Item = T> + Clone {
    [
        T::ZERO,
        T::MIN_POSITIVE * T::EPSILON,
        T::MIN_POSITIVE,
        T::from_f64(1e-30),
        T::HALF,
        T::ONE - T::EPSILON * T::HALF,
        T::ONE,
    ]
    .into_iter()
}

/// Valid light-intensity channels at the edges of "finite and `≥ 0`": `0`, the smallest
/// subnormal, `1`, `1e30`, `MAX / 4` and `MAX` (where a full model's sum `Ia + Id + Is` would
/// overflow).
#[must_use]
pub fn intensities<T: Float>() -> impl ExactSizeIterator<Item = T> + Clone {
    [
        T::ZERO,
        T::MIN_POSITIVE * T::EPSILON,
        T::ONE,
        T::from_f64(1e30),
        T::MAX * T::HALF * T::HALF,
        T::MAX,
    ]
    .into_iter()
}

/// Vectors of extreme magnitude and with special components: zero, subnormal, tiny, huge,
/// `MAX`, mixed subnormal and mixed huge-and-tiny components, one just short of unit length,
/// infinite and NaN components, next to the three unit axes.
#[must_use]
pub fn vectors<T: Float>() -> impl ExactSizeIterator<Item = Vec3<T>> + Clone {
    let tiny = T::MIN_POSITIVE * T::EPSILON;
    [
        Vec3::ZERO,
        Vec3::new(-T::ZERO, T::ZERO, -T::ZERO),
        Vec3::X,
        -Vec3::Y,
        Vec3::Z,
        Vec3::new(tiny, T::ZERO, T::ZERO),
        Vec3::splat(T::MIN_POSITIVE),
        Vec3::new(T::from_f64(1e-30), T::from_f64(-1e-30), T::ZERO),
        Vec3::new(T::from_f64(1e30), T::ZERO, T::from_f64(1e30)),
        Vec3::splat(T::MAX),
        Vec3::new(-T::MAX, T::MAX, T::ONE),
        Vec3::new(tiny, -tiny, tiny * T::from_f64(3.0)),
        Vec3::new(T::MIN_POSITIVE - tiny, T::ZERO, -(T::MIN_POSITIVE - tiny)),
        Vec3::new(T::from_f64(1e30), T::from_f64(1e-30), tiny),
        Vec3::new(T::ONE - T::EPSILON * T::HALF, T::ZERO, T::ZERO),
        Vec3::new(T::INFINITY, T::ZERO, T::ZERO),
        Vec3::new(T::ONE, T::NAN, T::ZERO),
        Vec3::new(T::INFINITY, -T::INFINITY, T::NAN),
    ]
    .into_iter()
}

/// A shading configuration: unit normal `n`, unit `l` towards the light, unit `v` towards the
/// viewer, and what it exercises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config<T> {
    /// The surface normal.
    pub n: Vec3<T>,
    /// Towards the light.
    pub l: Vec3<T>,
    /// Towards the viewer.
    pub v: Vec3<T>,
    /// What the configuration exercises.
    pub name: &'static str,
}

/// Unit-vector configurations at the edges of the model: `l = v = n`, `l = −v`, `l = −n`,
/// grazing light with `n·l = ±1e-7` and `n·l = 0`, the exact mirror configuration, near-mirror
/// configurations one angle-ulp off, viewer below the surface, the grazing mirror
/// configuration (light and viewer both at `n·l = n·v = 1e-7`, on opposite sides: the bare lobes
/// are 1 there, so the full models' cut at `n·l = 0` is a step), `l = v` at grazing, and
/// `v = −n`.
#[must_use]
pub fn configs<T: Float>() -> impl ExactSizeIterator<Item = Config<T>> + Clone {
    let n = Vec3::Z;
    let graze = |c: f64| Vec3::new(T::from_f64((1.0 - c * c).sqrt()), T::ZERO, T::from_f64(c));
    let (s, c) = (T::from_f64(0.6), T::from_f64(0.8));
    let l = Vec3::new(s, T::ZERO, c);
    let mirror = Vec3::new(-s, T::ZERO, c);
    // One step of the cosine below 1: the smallest angle the type can tell from zero.
    let near = |sign: f64| {
        let z = T::ONE - T::EPSILON * T::HALF;
        let x = (T::ONE - z * z).sqrt();
        Vec3::new(x * T::from_f64(sign), T::ZERO, z)
    };
    let mirror_of = |u: Vec3<T>| Vec3::new(-u.x, -u.y, u.z);
    let cfg = |n, l, v, name| Config { n, l, v, name };
    [
        cfg(n, n, n, "l = v = n"),
        cfg(n, l, -l, "l = -v"),
        cfg(n, -n, n, "l = -n"),
        cfg(n, graze(1e-7), n, "grazing light, n.l = +1e-7"),
        cfg(n, graze(-1e-7), n, "grazing light, n.l = -1e-7"),
        cfg(n, graze(0.0), mirror, "grazing light, n.l = 0"),
        cfg(n, l, mirror, "mirror configuration"),
        cfg(
            n,
            near(1.0),
            near(-1.0),
            "near mirror, one angle-ulp from n",
        ),
        cfg(n, near(1.0), n, "light one angle-ulp from n, viewer on n"),
        cfg(n, l, Vec3::new(T::ZERO, s, -c), "viewer below the surface"),
        cfg(
            n,
            graze(1e-7),
            mirror_of(graze(1e-7)),
            "grazing mirror, n.l = n.v = 1e-7",
        ),
        cfg(n, graze(1e-7), graze(1e-7), "l = v at grazing"),
        cfg(n, n, -n, "v = -n"),
    ]
    .into_iter()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_are_what_they_say() {
        let bits: std::vec::Vec<u32> = scalars::<f32>().map(f32::to_bits).collect();
        assert!(bits.contains(&1), "smallest subnormal");
        assert!(bits.contains(&0x007f_ffff), "largest subnormal");
        assert!(bits.contains(&(1.0f32.to_bits() - 1)), "1 - ulp");
        assert!(bits.contains(&(1.0f32.to_bits() + 1)), "1 + ulp");
        let bits: std::vec::Vec<u64> = scalars::<f64>().map(f64::to_bits).collect();
        assert!(bits.contains(&1) && bits.contains(&(1.0f64.to_bits() - 1)));
    }

    fn config<T: Float>(name: &str) -> Config<T> {
        configs::<T>().find(|c| c.name == name).unwrap()
    }

    #[test]
    fn configs_are_unit_and_grazing_as_named() {
        for c in configs::<f64>() {
            for u in [c.n, c.l, c.v] {
                assert!(
                    (u.length_squared() - 1.0).abs() < 4.0 * f64::EPSILON,
                    "{}",
                    c.name
                );
            }
        }
        let g = config::<f32>("grazing light, n.l = +1e-7");
        assert!((g.n.dot(g.l) - 1e-7).abs() < 1e-12);
        let g = config::<f32>("grazing light, n.l = -1e-7");
        assert!((g.n.dot(g.l) + 1e-7).abs() < 1e-12);
        let g = config::<f64>("grazing mirror, n.l = n.v = 1e-7");
        assert!((g.n.dot(g.v) - 1e-7).abs() < 1e-15 && (g.l.dot(g.v) + 1.0).abs() < 1e-13);
    }

    #[test]
    fn value_lists_are_valid() {
        for r in reflectances::<f32>() {
            assert!(crate::Reflectance::new([r; 3]).is_ok(), "{r}");
        }
        for i in intensities::<f64>() {
            assert!(crate::Intensity::new([i; 3]).is_ok(), "{i}");
        }
        for a in exponents::<f32>() {
            assert!(crate::Exponent::new(a).is_ok(), "{a}");
        }
        assert!(reflectances::<f32>().any(|r| r.to_bits() == 1.0f32.to_bits() - 1));
    }
}
