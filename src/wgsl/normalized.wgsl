// phong: the energy-conserving normalisations, in WGSL. Needs the terms and lobes chunks and a
// `phong_pow` selector (for the BRDFs).

const PHONG_PI: f32 = 3.14159265358979323846f;

// `1/pi`: `R/pi` is the energy-conserving Lambert BRDF.
fn lambert_normalization() -> f32 {
    return 0.31830988618379067154f;
}

// The normalised Lambert BRDF `R/pi`, per channel.
fn lambert_brdf(rd: vec3f) -> vec3f {
    return rd * lambert_normalization();
}

// `(alpha + 2)/(2 pi)` (Lafortune and Willems): the Phong BRDF's albedo is 1 at normal incidence.
fn phong_normalization(alpha: f32) -> f32 {
    return (alpha + 2.0) / (2.0 * PHONG_PI);
}

// `(alpha + 2)(alpha + 4)/(8 pi (2^(-alpha/2) + alpha))` (Giesen), as
// `(alpha + 2)/(8 pi) . (alpha + 4)/(alpha + 2^(-alpha/2))`: finite for every finite `alpha`.
fn blinn_phong_normalization(alpha: f32) -> f32 {
    let q = (alpha + 4.0) / (alpha + exp2(-(alpha * 0.5)));
    return (alpha + 2.0) / (8.0 * PHONG_PI) * q;
}

// The common approximation `(alpha + 8)/(8 pi)`: at most 1.07521 times the exact factor.
fn blinn_phong_normalization_approx(alpha: f32) -> f32 {
    return (alpha + 8.0) / (8.0 * PHONG_PI);
}

// The normalised Phong BRDF `(alpha + 2)/(2 pi) . max(0, v.r)^alpha` (times `Rs`); no horizon cut.
fn phong_brdf(n: vec3f, l: vec3f, v: vec3f, alpha: f32) -> f32 {
    return phong_normalization(alpha) * phong_lobe(n, l, v, alpha);
}

// The normalised Blinn-Phong BRDF `N(alpha) . max(0, n.h)^alpha`, `h = halfway(l, v)`.
fn blinn_phong_brdf(n: vec3f, l: vec3f, v: vec3f, alpha: f32) -> f32 {
    return blinn_phong_normalization(alpha) * blinn_phong_lobe(n, halfway(l, v), alpha);
}
