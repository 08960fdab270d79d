//! The crate's terms and models as WGSL source, for renderers that shade on the GPU (feature
//! `wgsl`; no dependency).
//!
//! Each chunk is a `&'static str` of WGSL functions with the names, conventions and argument
//! order of the Rust functions: every direction points away from the surface point (`n`, `l`
//! towards the light, `v` towards the viewer), [`reflect`](crate::reflect) is the outgoing
//! mirror `2(n·l)n − l` (WGSL's built-in `reflect` is the incident one; the chunk's
//! `reflect_incident` is that), [`halfway`](crate::halfway) gives the zero vector for `l = −v`.
//! Paste them into a shader, or concatenate them in order: [`TERMS`], [`TIERS`], one tier
//! selector (`TIER_*`, which defines the `phong_pow` the lobes raise with), [`LOBES`], then
//! [`MODEL`] and [`NORMALIZED`]. [`HARDWARE`], [`FAST`], [`SPHERICAL_GAUSSIAN`] and
//! [`SCHLICK`] are the whole library at one tier; [`INTEGER`] needs the including shader to
//! declare `const PHONG_INTEGER_N: u32 = …;`. GLSL (WebGL2, three.js `ShaderMaterial`) is
//! produced from them by `naga` (its `glsl-out` back end, version 300 es), not written twice.
//!
//! Totality on the GPU: WGSL lets an implementation assume that no NaN or infinity occurs, so
//! the chunks test for them on the bits (integer comparisons) where the Rust functions compare
//! floats; a NaN or infinite direction gives what the Rust crate gives (0, never NaN).
//!
//! What each function guarantees, how far it strays from the crate's `f32` result on a real
//! adapter and where it differs (subnormals a GPU flushes, the hardware `pow`), with the
//! commands that measured it: `doc/gpu.md`. Every chunk is validated by `naga` and run through
//! `wgpu` compute shaders against the crate's own functions by the `gpu/` test crate.
//!
//! ```
//! # #[cfg(feature = "wgsl")] {
//! use phong::wgsl;
//! assert!(wgsl::TERMS.contains("fn reflect(l: vec3f, n: vec3f) -> vec3f"));
//! assert!(wgsl::FAST.contains("fn blinn_phong(m: PhongMaterial"));
//! assert!(wgsl::FAST.starts_with(wgsl::TERMS));
//! # }
//! ```

/// The chunks in order with the tier selector `$tier`, as one string literal.
macro_rules! library {
    ($tier:literal) => {
        concat!(
            include_str!("terms.wgsl"),
            include_str!("pow.wgsl"),
            include_str!($tier),
            include_str!("lobes.wgsl"),
            include_str!("model.wgsl"),
            include_str!("normalized.wgsl"),
        )
    };
}

/// `reflect(l, n)`, `reflect_incident(i, n)`, `halfway(l, v)`, `lambert(n, l)`,
/// `lambert_two_sided(n, l)`, `ambient(ra, la)`, `diffuse(rd, ld, n, l)`,
/// `diffuse_two_sided(rd, ld, n, l)`, and the helpers `phong_clamp01` (NaN → 0) and
/// `phong_is_nan`.
///
/// Formulas and degenerate input as the Rust functions: `reflect(l, n) = 2(n·l)n − l`;
/// `halfway` is `(l + v)/|l + v|`, the zero vector where `|l + v|²` is outside
/// `[MIN_POSITIVE, MAX]` (`l = −v`, NaN, infinity); the Lambert cosines are clamped to
/// `[0, 1]` with NaN → 0. Bound: within `1e−6` of the crate's `f32` results (absolute for unit
/// input), measured bit-equal on lavapipe, edge vectors included (`doc/gpu.md`).
pub const TERMS: &str = include_str!("terms.wgsl");

/// The precision tiers of `c^α`: `phong_pow_hardware` (WGSL's `pow`), `phong_pow_fast` (the
/// [`Fast`](crate::Fast) tier's polynomials, its coefficients bit for bit, flush below `2⁻³²`),
/// `phong_pow_integer(c, n: u32)` ([`Integer`](crate::Integer)), `phong_pow_spherical_gaussian`
/// ([`SphericalGaussian`](crate::SphericalGaussian)), `phong_pow_schlick`
/// ([`SchlickPow`](crate::SchlickPow)). Each gives a value in `[0, 1]`, 0 for `c = 0` or NaN
/// whatever `α` (no `pow(0, 0)` artefact), 1 for `α = 0` where `c > 0`. Needs [`TERMS`].
///
/// Bounds against the crate's same tier in `f32` (`doc/gpu.md`): the four ported tiers within
/// `1e−6` absolute, measured bit-equal on lavapipe; the hardware `pow` (against
/// [`Faithful`](crate::Faithful)) within `5e−2` absolute and `4·2⁻²³·max(1, α, |α·log2 c|)`
/// relative for normal `c` (measured 4.03e−2 at `α = 10⁶`, and 2.18 in those units).
pub const TIERS: &str = include_str!("pow.wgsl");

/// `phong_pow` = `phong_pow_hardware`: the lobes raise with WGSL's `pow`.
pub const TIER_HARDWARE: &str = include_str!("tier_hardware.wgsl");
/// `phong_pow` = `phong_pow_fast`: the lobes raise with the fast tier's polynomials.
pub const TIER_FAST: &str = include_str!("tier_fast.wgsl");
/// `phong_pow` = `phong_pow_integer(c, PHONG_INTEGER_N)`: the including shader declares the
/// `u32` constant `PHONG_INTEGER_N`; the material's exponent is ignored, as by
/// [`Integer<N>`](crate::Integer).
pub const TIER_INTEGER: &str = include_str!("tier_integer.wgsl");
/// `phong_pow` = `phong_pow_spherical_gaussian`.
pub const TIER_SPHERICAL_GAUSSIAN: &str = include_str!("tier_spherical_gaussian.wgsl");
/// `phong_pow` = `phong_pow_schlick`.
pub const TIER_SCHLICK: &str = include_str!("tier_schlick.wgsl");

/// `phong_lobe(n, l, v, alpha)`, `blinn_phong_lobe(n, h, alpha)`,
/// `phong_specular(rs, ls, alpha, n, l, v)`, `blinn_phong_specular(rs, ls, alpha, n, h)`:
/// `max(0, v·r)^α`, `max(0, n·h)^α` and `Rs·Ls` times them, at the tier `phong_pow` selects.
/// The bare formulas (no cut below the surface), in `[0, 1]` (`[0, Rs·Ls]`) for every input,
/// NaN and infinity included. Bound: the tier's against the crate's `Phong::<P>::lobe` and
/// `BlinnPhong::<P>::lobe`, `1e−6` (measured bit-equal on lavapipe) but for the hardware tier,
/// `5e−2` (measured 4.03e−2 at `α = 10⁶`, 9.0e−4 on random cases with `α ≤ 10⁴`).
pub const LOBES: &str = include_str!("lobes.wgsl");

/// The full models: `struct PhongMaterial`, `struct PhongLight`, `struct PhongIncident`;
/// `phong(m, light, n, l, v)`, `blinn_phong(m, light, n, l, v)` (one directional light),
/// `phong_two_sided`/`blinn_phong_two_sided` (`Shader<TwoSided, …>`: diffuse `|n·l|`),
/// `phong_scaled`/`blinn_phong_scaled(…, w)` (`Ia + w·Id + w·Is`,
/// [`Shader::shade_scaled`](crate::Shader::shade_scaled)); `phong_towards(position, p)`
/// ([`PointLight::incident_at`](crate::PointLight::incident_at)); the falloffs
/// `phong_falloff_inverse_square(d)` ([`InverseSquare`](crate::InverseSquare)) and
/// `phong_falloff_gl(k, d)` ([`Gl`](crate::Gl)); `phong_spot_cone(axis, cos_inner, cos_outer, l)`
/// ([`Spot::cone`](crate::Spot::cone)); and per point light `phong_point`,
/// `phong_point_inverse_square`, `phong_point_gl`, `phong_spot` and their `blinn_phong_`
/// twins (argument order of [`Shader::shade_point`](crate::Shader::shade_point): material,
/// light, the light's placement, viewer, point, normal). Clamped diffuse; no specular where
/// `n·l ≤ 0` or NaN; finite and `≥ 0` for every input, each channel saturating at `MAX`.
/// Bound against [`Shader::shade`](crate::Shader::shade), `shade_point` (each falloff) and
/// `shade_scaled` with [`Spot::factor_at`](crate::Spot::factor_at): `|gpu − cpu|/max(1, |cpu|)`
/// within `1e−6` (measured bit-equal on lavapipe) but for the hardware tier, `5e−2` (measured
/// 3.68e−2 at `α = 10⁶`).
pub const MODEL: &str = include_str!("model.wgsl");

/// The normalised forms ([`normalized`](crate::normalized)): `lambert_normalization()`,
/// `lambert_brdf(rd)`, `phong_normalization(alpha)`, `blinn_phong_normalization(alpha)`,
/// `blinn_phong_normalization_approx(alpha)`, `phong_brdf(n, l, v, alpha)`,
/// `blinn_phong_brdf(n, l, v, alpha)`. Formulas as the Rust functions; with the hardware `exp2`
/// the factors are within `1e−6` relative of the crate's (measured 1.19e−7), the BRDFs within
/// the lobe's bound times the factor.
pub const NORMALIZED: &str = include_str!("normalized.wgsl");

/// Every chunk at the hardware `pow` tier, in order, as one WGSL module.
pub const HARDWARE: &str = library!("tier_hardware.wgsl");
/// Every chunk at the fast tier, in order, as one WGSL module.
pub const FAST: &str = library!("tier_fast.wgsl");
/// Every chunk at the spherical-Gaussian tier, in order, as one WGSL module.
pub const SPHERICAL_GAUSSIAN: &str = library!("tier_spherical_gaussian.wgsl");
/// Every chunk at Schlick's tier, in order, as one WGSL module.
pub const SCHLICK: &str = library!("tier_schlick.wgsl");
/// Every chunk at the integer tier, in order: the including shader declares
/// `const PHONG_INTEGER_N: u32 = …;`.
pub const INTEGER: &str = library!("tier_integer.wgsl");

/// Every chunk by name, in the order a module concatenates them: the one list the `gpu/` test
/// crate validates.
pub const CHUNKS: &[(&str, &str)] = &[
    ("TERMS", TERMS),
    ("TIERS", TIERS),
    ("TIER_HARDWARE", TIER_HARDWARE),
    ("TIER_FAST", TIER_FAST),
    ("TIER_INTEGER", TIER_INTEGER),
    ("TIER_SPHERICAL_GAUSSIAN", TIER_SPHERICAL_GAUSSIAN),
    ("TIER_SCHLICK", TIER_SCHLICK),
    ("LOBES", LOBES),
    ("MODEL", MODEL),
    ("NORMALIZED", NORMALIZED),
];

/// Every whole-library module by tier name.
pub const LIBRARIES: &[(&str, &str)] = &[
    ("hardware", HARDWARE),
    ("fast", FAST),
    ("spherical_gaussian", SPHERICAL_GAUSSIAN),
    ("schlick", SCHLICK),
    ("integer", INTEGER),
];
