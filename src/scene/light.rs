//! Validated light values: intensities, a light's three colours, and where the light is.

use crate::geometry::vec3::{ordinary, unit_and_length};
use crate::math::Float;
use crate::scene::attenuation::{Attenuation, NoFalloff};
#[allow(unused_imports)] // for the docs
use crate::scene::attenuation::{Gl, InverseSquare};
use crate::{Error, ErrorValue, IntoVec3, Rgb, Vec3};

use crate::scene::channels::{channel_names, validated_rgb};

const AMBIENT: [&str; 3] = channel_names!("ambient intensity");
const DIFFUSE: [&str; 3] = channel_names!("diffuse intensity");
const SPECULAR: [&str; 3] = channel_names!("specular intensity");
const INTENSITY: [&str; 3] = channel_names!("intensity");

/// A light intensity: an [`Rgb`] with every channel finite and `≥ 0` (it may exceed 1),
/// checked at construction.
///
/// ```
/// use phong::Intensity;
/// assert!(Intensity::new([2.0f32, 1.0, 0.0]).is_ok());
/// assert!(Intensity::new([f32::INFINITY, 1.0, 0.0]).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Intensity<T>(Rgb<T>);

impl<T: Float> Intensity<T> {
    /// No light.
    pub const ZERO: Self = Self(Rgb::BLACK);

    /// Checks that every channel is finite and `≥ 0`. `-0.0` is stored as `+0.0`.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] naming the first bad channel.
    #[inline]
    pub fn new(rgb: impl Into<Rgb<T>>) -> Result<Self, Error> {
        Self::named(rgb.into(), &INTENSITY)
    }
}

validated_rgb!(Intensity, intensity_check, "intensity");

/// `Ok` for a finite intensity channel `≥ 0`.
pub(crate) fn intensity_check<T: Float>(value: T, field: &'static str) -> Result<(), Error> {
    if !value.is_finite() {
        Err(Error::NonFiniteIntensity {
            field,
            value: ErrorValue::of(value),
        })
    } else if value < T::ZERO {
        Err(Error::NegativeIntensity {
            field,
            value: ErrorValue::of(value),
        })
    } else {
        Ok(())
    }
}

/// A light's three colours: ambient `La`, diffuse `Ld` and specular `Ls` intensities.
///
/// Where it is comes separately: [`DirectionalLight`] or [`PointLight`], or an explicit `l` given to
/// the evaluation functions.
///
/// ```
/// use phong::Light;
/// let sun = Light::<f32>::new([0.1; 3], [1.0, 0.95, 0.9], [1.0; 3]).unwrap();
/// let white = Light::<f32>::white(1.0).unwrap();
/// assert_eq!(white.ambient.rgb().r, 0.0);
/// # let _ = sun;
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Light<T> {
    /// `La`.
    pub ambient: Intensity<T>,
    /// `Ld`.
    pub diffuse: Intensity<T>,
    /// `Ls`.
    pub specular: Intensity<T>,
}

impl<T: Float> Light<T> {
    /// Checks and builds a light from `La`, `Ld` and `Ls`.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] naming the field and channel.
    pub fn new(
        ambient: impl Into<Rgb<T>>,
        diffuse: impl Into<Rgb<T>>,
        specular: impl Into<Rgb<T>>,
    ) -> Result<Self, Error> {
        Ok(Self {
            ambient: Intensity::named(ambient.into(), &AMBIENT)?,
            diffuse: Intensity::named(diffuse.into(), &DIFFUSE)?,
            specular: Intensity::named(specular.into(), &SPECULAR)?,
        })
    }

    /// A white light of diffuse and specular intensity `i` and no ambient part.
    ///
    /// # Errors
    /// [`Error::NonFiniteIntensity`] or [`Error::NegativeIntensity`] for the field
    /// `"white light intensity"`.
    pub fn white(i: T) -> Result<Self, Error> {
        let i = Intensity::named(Rgb::splat(i), &["white light intensity"; 3])?;
        Ok(Self {
            ambient: Intensity::ZERO,
            diffuse: i,
            specular: i,
        })
    }
}

/// A directional light: its colours and the unit direction `l` towards it, the same at every
/// surface point.
///
/// With a fixed viewer, everything that depends only on `l` and `v` (the halfway vector `h`) is
/// computed once per light, not per pixel: see [`Shader::prepare`](crate::Shader::prepare).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DirectionalLight<T> {
    /// The light's colours.
    pub light: Light<T>,
    l: Vec3<T>,
}

impl<T: Float> DirectionalLight<T> {
    /// A directional light shining from `towards_light` (any finite non-zero vector; it is
    /// normalised with [`Vec3::try_normalize`]).
    ///
    /// For a `static` or `const`, checked at compile time: [`directional!`](crate::directional!).
    ///
    /// # Errors
    /// [`Error::ZeroVector`] or [`Error::NonFiniteVector`] for a direction that has none, with
    /// the field `"direction towards the directional light"` and the vector.
    pub fn new(light: Light<T>, towards_light: impl IntoVec3<T>) -> Result<Self, Error> {
        let l = towards_light.into_vec3().try_normalize();
        Ok(Self {
            light,
            l: l.map_err(|e| e.for_field("direction towards the directional light"))?,
        })
    }

    /// The unit direction `l` from any surface point towards the light.
    #[inline]
    #[must_use]
    pub const fn l(&self) -> Vec3<T> {
        self.l
    }
}

impl<T> DirectionalLight<T> {
    /// For [`directional!`](crate::directional!), which has checked and normalised the
    /// direction at compile time. Not part of the API.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    pub const fn __checked_at_compile_time(light: Light<T>, l: Vec3<T>) -> Self {
        Self { light, l }
    }
}

/// A point light: its colours, its position and its distance falloff `A` (an
/// [`Attenuation`]: [`NoFalloff`] by default, [`InverseSquare`] or [`Gl`]'s
/// constant/linear/quadratic). The direction `l` is computed per surface point,
/// `l = normalize(position − p)`.
///
/// The falloff is a type choice: with [`NoFalloff`] no distance is computed and nothing is
/// multiplied, so a scene without attenuation pays nothing for it.
///
/// ```
/// use phong::{InverseSquare, Light, PointLight, Vec3};
/// let lamp = PointLight::new(Light::<f32>::white(4.0)?, [0.0, 0.0, 2.0])?.with_attenuation(InverseSquare);
/// let (l, d) = lamp.incident_at(Vec3::ZERO);
/// assert_eq!((l, d), (Vec3::Z, 2.0));
/// assert_eq!(lamp.attenuation_at(d), 0.25); // 1/d²
/// # Ok::<(), phong::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointLight<T, A = NoFalloff> {
    /// The light's colours.
    pub light: Light<T>,
    position: Vec3<T>,
    attenuation: A,
}

impl<T: Float> PointLight<T> {
    /// A point light at `position` (finite), with no falloff; see [`PointLight::with_attenuation`].
    /// For a `static` or `const`, checked at compile time: [`point_light!`](crate::point_light!).
    ///
    /// # Errors
    /// [`Error::NonFiniteVector`] for a position with an infinite or NaN component, with the
    /// field `"position of the point light"` and the vector.
    pub fn new(light: Light<T>, position: impl IntoVec3<T>) -> Result<Self, Error> {
        let position = position.into_vec3();
        if position.is_finite() {
            Ok(Self {
                light,
                position,
                attenuation: NoFalloff,
            })
        } else {
            Err(Error::NonFiniteVector {
                field: "position of the point light",
                vector: ErrorValue::of3(position),
            })
        }
    }
}

impl<T, A> PointLight<T, A> {
    /// For [`point_light!`](crate::point_light!), which has checked the position at compile
    /// time. Not part of the API.
    #[doc(hidden)]
    #[inline]
    #[must_use]
    pub const fn __checked_at_compile_time(
        light: Light<T>,
        position: Vec3<T>,
        attenuation: A,
    ) -> Self {
        Self {
            light,
            position,
            attenuation,
        }
    }
}

impl<T: Float, A: Attenuation<T>> PointLight<T, A> {
    /// The same light with falloff `attenuation` instead.
    #[inline]
    #[must_use]
    pub fn with_attenuation<B: Attenuation<T>>(self, attenuation: B) -> PointLight<T, B> {
        PointLight {
            light: self.light,
            position: self.position,
            attenuation,
        }
    }

    /// The light's falloff.
    #[inline]
    #[must_use]
    pub const fn attenuation(&self) -> A {
        self.attenuation
    }

    /// The falloff factor at distance `d` ([`Attenuation::factor`]).
    #[inline]
    #[must_use]
    pub fn attenuation_at(&self, d: T) -> T {
        self.attenuation.factor(d)
    }

    /// The light's position.
    #[inline]
    #[must_use]
    pub const fn position(&self) -> Vec3<T> {
        self.position
    }

    /// The unit direction from surface point `p` towards the light, robustly normalised.
    /// At the light's own position (or for a non-finite `p`) there is no direction: the result
    /// is the zero vector, which makes every cosine, and so every diffuse and specular term, 0.
    /// For any other finite `p` the result is unit length, also where `position − p` overflows
    /// (both near `±T::MAX`): the difference is then taken of the halved points.
    ///
    /// Error: each component within `3.5u` relative (`u = ε/2`) of the exact direction of the
    /// rounded offset `fl(position − p)` (as [`Vec3::try_normalize`]; a component below
    /// `T::MIN_POSITIVE` within half the smallest subnormal more), and within `5.5u` of the
    /// exact direction from `p` to the light: the subtraction rounds each component of the
    /// offset by up to `u` relative, which turns the direction by up to `2u` relative per
    /// component (glam's `(position − p).normalize()`: `6.5u`). Measured (`tests/it/geometry.rs`):
    /// 3.0u and 4.0u in `f32`, glam's 4.0u on the same points. An axis-aligned offset gives the axis exactly.
    ///
    /// Method: glam's arithmetic where the squared length `|d|²` of `d = position − p` is an
    /// ordinary number (in `[2⁸·T::MIN_POSITIVE/ε², T::MAX]`, one comparison): `d/√|d|²`, the
    /// correctly rounded root (`sqrtss` on x86-64) and one division per component; elsewhere
    /// (huge, tiny, zero or non-finite offsets) the same on the offset scaled by the power of
    /// two that brings its largest component into `[1, 4)` (exact), which gives the same bits
    /// wherever both apply (but for a component in the subnormal range, which it may move by
    /// one subnormal step). The same at every precision tier; the batch forms compute the same
    /// bits.
    #[inline(always)]
    #[must_use]
    pub fn l_at(&self, p: impl Into<Vec3<T>>) -> Vec3<T> {
        towards_unit(self.position, p.into())
    }

    /// What a shadow ray and a falloff need at surface point `p`: `(l, d)`, the unit direction
    /// towards the light (bit-equal to [`PointLight::l_at`]) and the distance `d = |position − p|`.
    ///
    /// `d` is the root of the offset's squared length (of the exactly scaled offset, scaled
    /// back exactly, where the squares would overflow or underflow), as [`Vec3::length`]: within
    /// `2.5u` relative of `|fl(position − p)|` (`u = ε/2`) and within `3.5u` relative (3.5
    /// ulps) of the real distance between `p` and the light; where the offset itself overflows the true
    /// distance exceeds `T::MAX` and `d` is `+∞` (where every
    /// falloff is its limit at infinite distance: 0 for [`InverseSquare`] and for a [`Gl`] with
    /// a distance term, `1/k_c` for a [`Gl`] without: [`Attenuation::factor`]). At the light's own position `(0, 0)`: the zero `l` shades as no light. A
    /// non-finite `p` gives the zero `l` and a NaN or infinite `d`.
    #[inline(always)]
    #[must_use]
    pub fn incident_at(&self, p: impl Into<Vec3<T>>) -> (Vec3<T>, T) {
        towards(self.position, p.into())
    }
}

/// `(u, d)`: the unit direction `u` from `p` towards `target` and the distance `d`, for finite
/// points; the kernel of [`PointLight::incident_at`] (and of a camera's per-pixel viewer).
///
/// Where the squared length of `target − p` is [`ordinary`], [`towards_plain`] of it (glam's
/// arithmetic: a root and three divisions); elsewhere [`towards_scaled`], which gives the same
/// bits wherever both apply but for subnormal components (see [`ordinary`]). A branch: loops over it (the batches' chunks that are not plain)
/// run it per lane.
#[inline(always)]
pub(crate) fn towards<T: Float>(target: Vec3<T>, p: Vec3<T>) -> (Vec3<T>, T) {
    let d = target - p;
    let len2 = d.length_squared();
    if ordinary(len2) {
        unit_and_length(d, len2)
    } else {
        // The components as arguments: they travel in registers, so the hot path keeps no
        // copy of the points for the call.
        towards_scaled(target.x, target.y, target.z, p.x, p.y, p.z)
    }
}

/// [`towards`]'s direction alone (the same bits; the distance is not returned through the
/// scaled route's call, which saves the hot path a copy).
#[inline(always)]
pub(crate) fn towards_unit<T: Float>(target: Vec3<T>, p: Vec3<T>) -> Vec3<T> {
    let d = target - p;
    let len2 = d.length_squared();
    if ordinary(len2) {
        unit_and_length(d, len2).0
    } else {
        towards_scaled_unit(target.x, target.y, target.z, p.x, p.y, p.z)
    }
}

/// [`towards_scaled`]'s direction.
#[inline(never)]
#[cold]
fn towards_scaled_unit<T: Float>(tx: T, ty: T, tz: T, px: T, py: T, pz: T) -> Vec3<T> {
    towards_scaled(tx, ty, tz, px, py, pz).0
}

/// [`towards`]; `fast` (a tier's [`Pow::FAST_GEOMETRY`](crate::precision::Pow::FAST_GEOMETRY))
/// is not read: the root and divisions of [`towards`] cost fewer instructions than the fast
/// tier's Newton steps did and are more accurate, so every tier takes the same direction
/// (and the `l` a shadow test gets from [`PointLight::incident_at`] is the one the shading uses).
#[inline(always)]
pub(crate) fn towards_with<T: Float>(target: Vec3<T>, p: Vec3<T>, fast: bool) -> (Vec3<T>, T) {
    let _ = fast;
    towards(target, p)
}

/// [`towards`] by the scaled route, for any points (`target` and `p` by components): the offset `target − p` is taken of the
/// halved points where it overflows (exact for the huge components that overflowed; `d` is
/// doubled back), multiplied by the power of two [`Float::pow2_scale`] of its largest magnitude
/// (exact), so the squared length `s²` lies in `[1, 48)` and neither overflows nor underflows;
/// `u` is the scaled offset over `√s²`, `d` is `√s²` times the inverse scale (exact). Where
/// there is no direction (`target = p`, or a non-finite `p`) `u` is the zero vector and `d` is
/// 0 (same point), NaN (a NaN component) or `+∞`. Out of line: only extreme offsets come here.
#[inline(never)]
#[cold]
pub(crate) fn towards_scaled<T: Float>(tx: T, ty: T, tz: T, px: T, py: T, pz: T) -> (Vec3<T>, T) {
    let (target, p) = (Vec3::new(tx, ty, tz), Vec3::new(px, py, pz));
    let full = target - p;
    let fits = full.x.is_finite() & full.y.is_finite() & full.z.is_finite();
    // Halving is exact for the huge components that overflowed.
    let half = target * T::HALF - p * T::HALF;
    let d = full.zip_map(half, |a, b| if fits { a } else { b });
    let m = d.max_abs();
    let ok = d.x.is_finite() & d.y.is_finite() & d.z.is_finite() & (m > T::ZERO);
    let (s, inv_s) = m.pow2_scale();
    let u = d * s;
    let (unit, len) = unit_and_length(u, u.length_squared());
    let unit = unit.map(|c| if ok { c } else { T::ZERO });
    let len = len * inv_s;
    let len = if fits { len } else { len * T::TWO };
    // No direction: 0 at the point itself, else the NaN or `+∞` of the non-finite offset.
    // (Not `m == 0`: the largest magnitude skips a NaN component, so `(NaN, 0, 0)` would
    // pass for the same point.)
    let same = (d.x == T::ZERO) & (d.y == T::ZERO) & (d.z == T::ZERO);
    let bad = if same {
        T::ZERO
    } else {
        d.x.abs() + d.y.abs() + d.z.abs()
    };
    (unit, if ok { len } else { bad })
}

/// Whether an offset `d = target − p` is *plain*: each component `0` or of magnitude in
/// `[2⁻⁶⁰, 2²⁰]`, not all `0`. Then [`towards_plain`] of it is bit-equal to [`towards_with`]:
/// the offset is finite, its squares are normal numbers (`≥ 2⁻¹²⁰`) and its squared length is
/// at most `3·2⁴⁰`, so [`towards`] takes its unscaled branch, or (below `2⁻⁷²`) the scaled one,
/// which gives the same bits where no square underflows (a power-of-two scaling `s` changes
/// neither the roundings of the squares and sums, nor the root, `√(s²x) = s·√x`, nor the
/// quotients). A batch tests it once per chunk to skip the range check and the scaled route
/// where the whole chunk is plain (points within a million units of the light, not closer
/// than `2⁻⁶⁰` in any axis they differ in: any scene in metres or pixels).
#[cfg(test)]
pub(crate) fn plain_offset<T: Float>(d: Vec3<T>) -> bool {
    plain_score(d) == T::ZERO
}

/// `0` where `d` is a [`plain_offset`], else a positive number (so a chunk's offsets are all
/// plain where the sum of their scores is 0): the sum `s` of the magnitudes lies in
/// `[2⁻⁶⁰, 2²⁰]` (finite, not NaN, not all zero; each magnitude at most `2²⁰`) and no
/// magnitude lies in `(0, 2⁻⁶⁰)`. In selects of floats, not `bool`s: the batches' lanes
/// vectorise it (a `bool` per lane was packed into bytes).
#[inline(always)]
pub(crate) fn plain_score<T: Float>(d: Vec3<T>) -> T {
    let (lo, hi) = (T::from_f64(PLAIN_LO), T::from_f64(PLAIN_HI));
    let (ax, ay, az) = (d.x.abs(), d.y.abs(), d.z.abs());
    // A NaN sum fails both comparisons.
    let s = ax + ay + az;
    let below = if s >= lo { T::ZERO } else { T::ONE };
    let above = if s <= hi { T::ZERO } else { T::ONE };
    let tiny = |a: T| if a < lo { a } else { T::ZERO };
    tiny(ax) + tiny(ay) + tiny(az) + below + above
}

/// A bound of the sign of `n·l` for the direction `l = towards_plain(d, fast).0` (either
/// `fast`) of a [`plain_offset`] `d`: negative only where the rounded `n·l` is `≤ 0` or NaN,
/// so that a clamped diffuse term and every specular part are `+0` (a batch chunk of pixels
/// that all face away from a light shades without its geometry). NaN where an input is.
///
/// Method: `n·d + A·16ε + T::MIN_POSITIVE` with `A = |nₓdₓ| + |n_y d_y| + |n_z d_z|`. Why:
/// each `lᵢ` is `dᵢ·ρ` (`ρ > 0`) within `4.5u` relative (2.25 ulps; `u = ε/2`), never
/// subnormal (`|dᵢ| ≥ 2⁻⁶⁰` or 0, `|d| ≤ 2²⁰`); the rounded `n·l` is within `γ₃ ≈
/// 3u·Σ|nᵢlᵢ|` of its exact sum, plus `3u·T::MIN_POSITIVE` where its products underflow. So a
/// positive `n·l` gives `n·d + 7.6u·Σ|nᵢdᵢ| + 3u·T::MIN_POSITIVE/ρ > 0`, with `1/ρ = √|d|² ≤
/// 2²¹`; the bound is larger by more than the roundings of `n·d` and `A` (`3u` of `Σ|nᵢdᵢ|`,
/// and `3u·T::MIN_POSITIVE` of underflow) and its own, so it is not negative. Selects only:
/// loops over it vectorise.
#[inline(always)]
pub(crate) fn facing_bound<T: Float>(d: Vec3<T>, n: Vec3<T>) -> T {
    let (a, b, c) = (n.x * d.x, n.y * d.y, n.z * d.z);
    let margin = (a.abs() + b.abs() + c.abs()) * (T::EPSILON * T::from_f64(16.0)) + T::MIN_POSITIVE;
    (a + b + c) + margin
}

/// Whether every offset `d = target − p` with `p` in the box `[lo, hi]` (componentwise;
/// `lo` and `hi` finite) is a [`plain_offset`]: a sufficient test, once per tile of a batch,
/// in place of [`plain_score`] per chunk. Each computed `d_c = fl(target_c − p_c)` lies in
/// `[a_c, b_c] = [fl(target_c − hi_c), fl(target_c − lo_c)]` (the rounding is monotone), so
/// with `M_c = max(|a_c|, |b_c|)` the sum of the magnitudes is at most `(M_x + M_y) + M_z`
/// (rounded as [`plain_score`] rounds it), which must be at most `2²⁰`. No component's magnitude
/// lies in `(0, 2⁻⁶⁰)` where `a_c ≥ 2⁻⁶⁰`, or `b_c ≤ −2⁻⁶⁰`, or `|target_c| ≥ t = 2⁻⁵⁹/ε`
/// (`2⁻³⁶` in `f32`, `2⁻⁷` in `f64`): a `p_c` with `|p_c| ≥ t/2` and `target_c` are then
/// both multiples of `2⁻⁶⁰` (their ulps are at least that), so their difference is `0` or at
/// least `2⁻⁶⁰`, and a smaller `p_c` is at most half of `target_c`. Where moreover some `a_c >
/// 0` or `b_c < 0` no offset is zero, so the largest magnitude, and with it the sum, is at
/// least `2⁻⁶⁰`.
#[inline(always)]
pub(crate) fn plain_box<T: Float>(target: Vec3<T>, lo: Vec3<T>, hi: Vec3<T>) -> bool {
    let (small, big) = (T::from_f64(PLAIN_LO), T::from_f64(PLAIN_HI));
    let t = small * T::TWO / T::EPSILON;
    // (The largest magnitude, whether no magnitude is tiny, whether no offset is 0 there.)
    let axis = |l: T, lo: T, hi: T| {
        let (a, b) = (l - hi, l - lo);
        let m = if a.abs() > b.abs() { a.abs() } else { b.abs() };
        (
            m,
            (l.abs() >= t) | (a >= small) | (b <= -small),
            (a > T::ZERO) | (b < T::ZERO),
        )
    };
    let (x, y, z) = (
        axis(target.x, lo.x, hi.x),
        axis(target.y, lo.y, hi.y),
        axis(target.z, lo.z, hi.z),
    );
    // A NaN fails the comparison.
    x.0 + y.0 + z.0 <= big && x.1 && y.1 && z.1 && (x.2 | y.2 | z.2)
}

/// The bounds of [`plain_offset`]: `2⁻⁶⁰` and `2²⁰`.
const PLAIN_LO: f64 = 8.673_617_379_884_035e-19;
const PLAIN_HI: f64 = 1_048_576.0;

/// [`towards`] for a [`plain_offset`] `d` (as the batches' plain chunks take it), without the
/// range check: the same bits there (a plain offset's squared length lies in `[2⁻¹²⁰, 3·2⁴⁰]`
/// with every square normal, so either branch of [`towards`] gives these bits; unspecified
/// elsewhere). `fast` is not read (see [`towards_with`]).
#[inline(always)]
pub(crate) fn towards_plain<T: Float>(d: Vec3<T>, fast: bool) -> (Vec3<T>, T) {
    let _ = fast;
    unit_and_length(d, d.length_squared())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec;
    use std::vec::Vec;

    /// [`towards_plain`] is bit-equal to [`towards_with`] on plain offsets: random ones over
    /// the whole plain range (components of mixed magnitudes, signs and zeros), the bounds
    /// themselves, and points beside them; and the bounds are what the docs say.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn plain_offsets_take_the_same_bits_without_scaling() {
        assert_eq!(PLAIN_LO, libm::exp2(-60.0));
        assert_eq!(PLAIN_HI, libm::exp2(20.0));
        fn check<T: Float + core::fmt::Debug>(target: Vec3<T>, p: Vec3<T>) -> bool {
            let d = target - p;
            if !plain_offset(d) {
                return false;
            }
            for fast in [false, true] {
                let (a, b) = (towards_with(target, p, fast), towards_plain(d, fast));
                let same = |x: T, y: T| x.to_f64().to_bits() == y.to_f64().to_bits();
                assert!(
                    same(a.0.x, b.0.x)
                        && same(a.0.y, b.0.y)
                        && same(a.0.z, b.0.z)
                        && same(a.1, b.1),
                    "{target:?} {p:?} {fast}: {a:?} {b:?}"
                );
            }
            true
        }
        let mut next = crate::math::xorshift(0x9e37_79b9_7f4a_7c15);
        let mut plain = 0;
        for _ in 0..200_000 {
            let r = next();
            // A component: zero, a bound, or a magnitude of 2^[-64, 24) with a random mantissa.
            let comp = |k: u64| -> f64 {
                let sign = if k & 1 == 0 { 1.0 } else { -1.0 };
                match (k >> 1) % 8 {
                    0 => 0.0,
                    1 => sign * PLAIN_LO,
                    2 => sign * PLAIN_HI,
                    _ => {
                        let e = ((k >> 4) % 88) as f64 - 64.0;
                        sign * libm::exp2(e) * (1.0 + ((k >> 12) % 4096) as f64 / 4096.0)
                    }
                }
            };
            let d = [comp(r), comp(r >> 20), comp(r >> 40)];
            let base = [comp(next()), comp(next()), comp(next())].map(|c| c * 0.001);
            let t = [base[0] + d[0], base[1] + d[1], base[2] + d[2]];
            let v32 = |a: [f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
            let v64 = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]);
            plain += usize::from(check(v32(t), v32(base)));
            plain += usize::from(check(v64(t), v64(base)));
            plain += usize::from(check(v64(d), Vec3::ZERO));
        }
        assert!(plain > 100_000, "{plain}");
        // Not plain: zero, NaN, infinite, beyond the bounds.
        for d in [
            [0.0f32, 0.0, 0.0],
            [f32::NAN, 1.0, 1.0],
            [f32::INFINITY, 1.0, 1.0],
            [2.0e6, 1.0, 1.0],
            [1.0e-19, 1.0, 1.0],
        ] {
            assert!(!plain_offset(Vec3::new(d[0], d[1], d[2])), "{d:?}");
        }
        assert!(plain_offset(Vec3::new(0.0f32, -1.0e-18, 1.0e6)));
    }

    /// Every offset from a point of a box that [`plain_box`] accepts is a [`plain_offset`]:
    /// random boxes and lights whose coordinates are zero, at the thresholds (`2⁻⁶⁰`, `2²⁰`,
    /// `t` and `t/2`) or of random magnitude from `2⁻⁷⁰` to `2²⁵`, each box sampled at its
    /// corners, inside, and wherever it holds one of those coordinates or the light's; and it
    /// accepts the tiles of a frame lit from beside it, not only boxes that are trivially plain.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn plain_boxes_hold_only_plain_offsets() {
        // A quarter of the boxes in debug builds (`cargo test`), all where debug assertions are
        // off (`cargo test --release`, CI's .ci/steps/30-full.sh).
        const BOXES: usize = if cfg!(debug_assertions) {
            10_000
        } else {
            40_000
        };
        fn sweep<T: Float + core::fmt::Debug>(bits: u32) -> usize {
            let mut next = crate::math::xorshift(0x2545_f491_4f6c_dd1d ^ u64::from(bits));
            let t = libm::exp2(-59.0) / T::EPSILON.to_f64();
            let special = [0.0, PLAIN_LO, PLAIN_HI, t, t / 2.0, 1.0];
            let coord = |k: u64| -> T {
                let sign = if k & 1 == 0 { 1.0 } else { -1.0 };
                let x = match (k >> 1) % 10 {
                    i @ 0..=5 => special[i as usize],
                    _ => {
                        let e = ((k >> 5) % 96) as f64 - 70.0;
                        libm::exp2(e) * (1.0 + ((k >> 12) % 4096) as f64 / 4096.0)
                    }
                };
                T::from_f64(sign * x)
            };
            let mut accepted = 0;
            for _ in 0..BOXES {
                let target = Vec3::new(coord(next()), coord(next()), coord(next()));
                let mut ends = [[T::ZERO; 2]; 3];
                for e in &mut ends {
                    let (a, b) = (coord(next()), coord(next()));
                    *e = if a <= b { [a, b] } else { [b, a] };
                }
                let (lo, hi) = (
                    Vec3::new(ends[0][0], ends[1][0], ends[2][0]),
                    Vec3::new(ends[0][1], ends[1][1], ends[2][1]),
                );
                if !plain_box(target, lo, hi) {
                    continue;
                }
                accepted += 1;
                // Per axis: the ends, points inside, and the special coordinates, their
                // neighbours and the light's coordinate where the box holds them.
                let axis = |c: usize, r: u64| -> Vec<T> {
                    let [a, b] = ends[c];
                    let l = [target.x, target.y, target.z][c];
                    let mut v = vec![a, b];
                    for k in 0..4 {
                        let u = T::from_f64(((r >> (8 * k)) & 0xff) as f64 / 255.0);
                        v.push(a + (b - a) * u);
                    }
                    let tiny = [T::MIN_POSITIVE, T::MIN_POSITIVE * T::EPSILON];
                    let near = special
                        .iter()
                        .map(|&x| T::from_f64(x))
                        .chain([l])
                        .chain(tiny);
                    for x in near.flat_map(|x| [x, -x]) {
                        // Beside `x` (its neighbours where it is a power of two).
                        let eps = T::EPSILON;
                        v.extend([x, x * (T::ONE + eps), x * (T::ONE - eps * T::HALF)]);
                    }
                    v.retain(|&y| a <= y && y <= b);
                    v
                };
                let r = next();
                let (xs, ys, zs) = (axis(0, r), axis(1, r >> 16), axis(2, r >> 32));
                for &x in &xs {
                    for &y in &ys {
                        for &z in &zs {
                            let d = target - Vec3::new(x, y, z);
                            assert!(
                                plain_offset(d),
                                "{target:?} {lo:?} {hi:?}: {x:?} {y:?} {z:?}"
                            );
                        }
                    }
                }
            }
            accepted
        }
        let (a32, a64) = (sweep::<f32>(32), sweep::<f64>(64));
        assert!(a32 > BOXES / 80 && a64 > BOXES / 80, "{a32} {a64}");
        // A tile of the unit sphere's positions, the light up-left in front of it: plain.
        let lo = Vec3::new(-1.0f32, -0.25, 0.0);
        let hi = Vec3::new(-0.5f32, 0.0, 0.9);
        assert!(plain_box(Vec3::new(-2.0, 2.5, 3.84), lo, hi));
        // Not: the light inside the box, beside it by more than 2²⁰, or exactly above an
        // axis the box straddles (an offset there could be tiny).
        for target in [
            Vec3::new(-0.75f32, -0.1, 0.5),
            Vec3::new(2.0e6, 0.0, 3.0),
            Vec3::new(0.0, 0.0, 3.0),
            Vec3::new(-0.75, f32::NAN, 3.0),
        ] {
            let lo = Vec3::new(-1.0f32, -0.25, 0.0);
            let hi = Vec3::new(0.5f32, 0.0, 0.9);
            assert!(!plain_box(target, lo, hi), "{target:?}");
        }
    }

    #[test]
    fn intensity_validation() {
        assert_eq!(
            Light::<f32>::new([0.0; 3], [1.0, -1.0, 0.0], [0.0; 3]),
            Err(Error::NegativeIntensity {
                field: "diffuse intensity (g)",
                value: ErrorValue::F32(-1.0)
            })
        );
        let e = Light::<f64>::new([0.0; 3], [0.0; 3], [0.0, 0.0, f64::NAN]).unwrap_err();
        assert!(matches!(
            e,
            Error::NonFiniteIntensity {
                field: "specular intensity (b)",
                ..
            }
        ));
        assert!(Intensity::new([f32::MAX, 0.0, 1e-45]).is_ok());
        assert!(
            Intensity::new([-0.0f32, 0.0, 0.0])
                .unwrap()
                .rgb()
                .r
                .is_sign_positive()
        );
    }

    #[test]
    fn directional_normalises_and_rejects_zero() {
        let d = DirectionalLight::new(Light::<f32>::default(), [0.0, 0.0, 5.0]).unwrap();
        assert_eq!(d.l(), Vec3::Z);
        assert!(matches!(
            DirectionalLight::new(Light::<f32>::default(), [0.0; 3]),
            Err(Error::ZeroVector { .. })
        ));
    }

    #[test]
    fn point_light_direction() {
        let p = PointLight::new(Light::<f64>::default(), [0.0, 0.0, 10.0]).unwrap();
        assert_eq!(p.l_at(Vec3::ZERO), Vec3::Z);
        assert_eq!(p.l_at(Vec3::new(0.0, 0.0, 10.0)), Vec3::ZERO);
        assert!(PointLight::new(Light::<f64>::default(), [f64::NAN, 0.0, 0.0]).is_err());
    }

    /// Regression: a point whose only non-finite coordinate is NaN and whose other
    /// coordinates equal the light's gave the distance 0 (the same point) instead of NaN.
    #[test]
    fn a_nan_point_level_with_the_light_has_a_nan_distance() {
        let p = PointLight::new(Light::<f32>::default(), [1.0, 2.0, 3.0]).unwrap();
        let (l, d) = p.incident_at([f32::NAN, 2.0, 3.0]);
        assert_eq!(l, Vec3::ZERO);
        assert!(d.is_nan(), "{d}");
        let (l, d) = p.incident_at([1.0, f32::INFINITY, 3.0]);
        assert_eq!((l, d), (Vec3::ZERO, f32::INFINITY));
    }

    /// [`towards_with`] against the exact direction and distance (from `f64`, whose offset of
    /// two `f32` points is exact and whose root and quotients are within `2⁻⁵²`): random
    /// offsets over the whole `f32` range (components of mixed binades and signs, some zero),
    /// each component within `3.5u` relative, the distance within `2.5u` (2.5 ulps), with
    /// either `fast` (which is not read: the same bits).
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn towards_within_its_bounds() {
        let u = f64::from(f32::EPSILON) / 2.0;
        let mut next = crate::math::xorshift(0xd1b5_4a32_d192_ed03);
        let mut worst = [0.0f64; 4];
        for _ in 0..300_000 {
            let r = next();
            let e0 = (r % 60) as i32 - 30 + [0, 0, 90, -90][(r >> 8) as usize % 4];
            let comp = |k: u64| -> f32 {
                if k % 7 == 0 {
                    return 0.0;
                }
                let sign = if k & 8 == 0 { 1.0 } else { -1.0 };
                let e = e0 - ((k >> 4) % 24) as i32;
                (sign * libm::exp2(f64::from(e)) * (1.0 + ((k >> 12) % 65_536) as f64 / 65_536.0))
                    as f32
            };
            let p = Vec3::new(comp(next()), comp(next()), comp(next()));
            let d = [f64::from(p.x), f64::from(p.y), f64::from(p.z)];
            let len = libm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if !(len > 0.0 && len < f64::from(f32::MAX)) {
                continue;
            }
            for (k, fast) in [false, true].into_iter().enumerate() {
                let (l, dist) = towards_with(p, Vec3::ZERO, fast);
                for (c, e) in [l.x, l.y, l.z].into_iter().zip(d) {
                    let want = e / len;
                    let err = if want == 0.0 {
                        assert_eq!(c, 0.0);
                        0.0
                    } else {
                        (f64::from(c) / want - 1.0).abs() / u
                    };
                    worst[k] = worst[k].max(err);
                }
                let ulp = crate::math::f32_ulp_at(len);
                worst[2 + k] = worst[2 + k].max((f64::from(dist) - len).abs() / ulp);
            }
        }
        assert!(worst[0] <= 3.5 && worst[1] <= 3.5, "{worst:?}");
        assert!(worst[2] <= 2.5 && worst[3] <= 2.5, "{worst:?}");
    }

    #[test]
    fn incident_at_gives_l_and_distance() {
        let p = PointLight::new(Light::<f64>::default(), [1.0, 2.0, 2.0]).unwrap();
        let (l, d) = p.incident_at(Vec3::ZERO);
        assert_eq!(l, p.l_at(Vec3::ZERO));
        assert_eq!(d, 3.0); // 1-2-2-3 is exact
        assert_eq!(p.incident_at([1.0, 2.0, 2.0]), (Vec3::ZERO, 0.0));
        // Overflowing offset: the light at +MAX, the point at −MAX: d = 2·MAX = ∞ in f32.
        let far = PointLight::new(Light::<f32>::default(), [f32::MAX, 0.0, 0.0]).unwrap();
        let (l, d) = far.incident_at([-f32::MAX, 0.0, 0.0]);
        assert_eq!((l, d), (Vec3::X, f32::INFINITY));
        // Huge but finite: the squares would overflow, the length does not.
        let big = PointLight::new(Light::<f32>::default(), [f32::MAX / 2.0, 0.0, 0.0]).unwrap();
        let (l, d) = big.incident_at([0.0, -f32::MAX / 4.0, 0.0]);
        let r = libm::hypot(f64::from(f32::MAX) / 2.0, f64::from(f32::MAX) / 4.0);
        assert!(
            (f64::from(d) / r - 1.0).abs() < 2.0 * f64::from(f32::EPSILON),
            "{d}"
        );
        assert!((l.length() - 1.0).abs() < 4.0 * f32::EPSILON);
    }

    /// [`facing_bound`] is never negative where the `n·l` of [`towards_plain`] (either root)
    /// is positive: random plain offsets against normals of every magnitude (subnormal to
    /// huge), and normals nearly perpendicular to the offset (`n·l` near 0, either sign); and
    /// it is negative wherever a normal of ordinary
    /// length faces away by more than `10⁻³` of it, so the test can fail both ways.
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn facing_bound_never_misses_a_facing_pixel() {
        use crate::geometry::vec3::{narrow, wide};
        fn check<T: Float + core::fmt::Debug>(seed: u64) -> (usize, usize, usize) {
            let mut next = crate::math::xorshift(seed);
            let mut unit = move || (next() >> 11) as f64 / 9_007_199_254_740_992.0 * 2.0 - 1.0;
            let (mut facing, mut away, mut close) = (0, 0, 0);
            for k in 0..200_000u32 {
                // A plain offset: each component 0 or of magnitude 2^[-60, 18).
                let comp = |u: f64, w: f64| {
                    if w < -0.8 {
                        0.0
                    } else {
                        u.signum() * libm::exp2(-60.0 + 78.0 * (w * 0.5 + 0.5))
                    }
                };
                let d = Vec3::new(
                    T::from_f64(comp(unit(), unit())),
                    T::from_f64(comp(unit(), unit())),
                    T::from_f64(comp(unit(), unit())),
                );
                if !plain_offset(d) {
                    continue;
                }
                // A normal: random, or perpendicular to d plus a small part along it.
                let r = Vec3::new(
                    T::from_f64(unit()),
                    T::from_f64(unit()),
                    T::from_f64(unit()),
                );
                let n = if k % 2 == 0 {
                    r
                } else {
                    let (df, rf) = (wide(d), wide(r));
                    let perp = rf - df * (rf.dot(df) / df.dot(df));
                    let tilt = unit() * libm::exp2(-20.0 * (unit() * 0.5 + 0.5) - 4.0);
                    let m = perp + df * (tilt / libm::sqrt(df.dot(df)));
                    narrow(m)
                };
                // Scaled by 2^[-140, 100] (f32: subnormal to huge; the products may
                // underflow or overflow).
                let scale = T::from_f64(libm::exp2(libm::floor(
                    -140.0 + 240.0 * (unit() * 0.5 + 0.5),
                )));
                let n = if k % 3 == 0 { n } else { n * scale };
                let bound = facing_bound(d, n);
                for fast in [false, true] {
                    let l = towards_plain(d, fast).0;
                    let nl = n.dot(l);
                    let unit_n = wide(n);
                    let len = libm::sqrt(unit_n.dot(unit_n));
                    if nl > T::ZERO {
                        facing += 1;
                        close += usize::from(nl.to_f64() < 1e-5 * len);
                        assert!(
                            bound >= T::ZERO || bound.is_nan(),
                            "{d:?} {n:?} {fast}: n·l = {nl:?}, bound {bound:?}"
                        );
                    }
                    // Unit-ish normals only (the margin's absolute part is below 2⁻¹²⁰ there).
                    if len > 1e-10 && len < 1e30 && nl.to_f64() / len < -1e-3 {
                        away += 1;
                        assert!(
                            bound < T::ZERO,
                            "{d:?} {n:?}: n·l = {nl:?}, bound {bound:?}"
                        );
                    }
                }
            }
            (facing, away, close)
        }
        for counts in [
            check::<f32>(0x2545_f491_4f6c_dd1d),
            check::<f64>(0x9e37_79b9_7f4a_7c15),
        ] {
            // Facing pixels, pixels facing away, and facing pixels within 10⁻⁵ of the edge.
            assert!(
                counts.0 > 100_000 && counts.1 > 50_000 && counts.2 > 1_000,
                "{counts:?}"
            );
        }
        // A NaN normal may face.
        let d = Vec3::new(1.0f32, 0.0, 0.0);
        assert!(facing_bound(d, Vec3::new(f32::NAN, 0.0, 0.0)).is_nan());
        // A huge normal along a subnormal direction component (the root's absolute error in
        // the subnormal range, times |n|): covered by the N·MIN_POSITIVE term.
        let d = Vec3::new(1.0f32, 0.0, 0.0);
        for e in 0..40 {
            let n =
                Vec3::new(-1e-20f32, 0.0, 0.0) + Vec3::new(0.0, 1.0, 0.0) * libm::exp2f(e as f32);
            let l = towards_plain(d, false).0;
            if n.dot(l) > 0.0 {
                assert!(facing_bound(d, n) >= 0.0);
            }
        }
    }

    /// [`facing_bound`] at the edge, where its margin is what decides: integer offsets `d`
    /// and normals `n = d × w − j·e_z` (`w` integer, so `d × w ⊥ d` exactly and `n·d = −j·d_z`
    /// exactly, slightly negative: `j·d_z` within the rounding noise of `n·l`), for which the
    /// rounding of `l` often makes `n·l` positive. Every positive one must have a bound that
    /// is not negative (with a margin of `ε·A/4` instead of `16ε·A` this fails).
    #[test]
    #[cfg_attr(miri, ignore = "a sweep: interpreted it takes minutes")]
    fn facing_bound_holds_at_the_edge() {
        use crate::geometry::vec3::narrow;
        fn check<T: Float + core::fmt::Debug>(seed: u64, max: f64) -> usize {
            let mut next = crate::math::xorshift(seed);
            let mut int = move || {
                libm::floor(((next() >> 11) as f64 / 9_007_199_254_740_992.0 - 0.5) * 2.0 * max)
            };
            let mut positive = 0;
            for _ in 0..200_000 {
                let (d, w) = (
                    // `d_z` small, so that `j·d_z` can be below the noise.
                    Vec3::new(int(), int(), int().abs() % 4.0 + 1.0),
                    Vec3::new(int(), int(), int()),
                );
                let perp = d.cross(w);
                // The rounding noise of `n·l` is about `u·Σ|nᵢdᵢ|·ρ`: `j·d_z·ρ` up to about it.
                let sum = (perp.x * d.x).abs() + (perp.y * d.y).abs() + (perp.z * d.z).abs();
                let noise = T::EPSILON.to_f64() * 0.5 * sum;
                let j = libm::floor((int().abs() / max) * noise / d.z) + 1.0;
                let n = perp - Vec3::new(0.0, 0.0, j);
                let (d, n): (Vec3<T>, Vec3<T>) = (narrow(d), narrow(n));
                if !plain_offset(d) {
                    continue;
                }
                let bound = facing_bound(d, n);
                for fast in [false, true] {
                    let nl = n.dot(towards_plain(d, fast).0);
                    if nl > T::ZERO {
                        positive += 1;
                        assert!(
                            bound >= T::ZERO || bound.is_nan(),
                            "{d:?} {n:?} {fast}: n·l = {nl:?}, bound {bound:?}"
                        );
                    }
                }
            }
            positive
        }
        // Integers up to 2¹⁰ in f32 (`d × w` below 2²¹, exact), 2¹⁸ in f64 (below 2³⁷; `d`
        // plain).
        let (a, b) = (
            check::<f32>(0x2545_f491_4f6c_dd1d, 1024.0),
            check::<f64>(0x9e37_79b9_7f4a_7c15, 262_144.0),
        );
        assert!(a > 20_000 && b > 500, "{a} {b}");
    }
}
