// phong: the terms, in WGSL. Every direction points away from the surface point and is unit
// length unless a function says otherwise: `n` the normal, `l` towards the light, `v` towards
// the viewer. Names and argument order are those of the Rust crate `phong`.
//
// WGSL lets an implementation assume that no NaN or infinity occurs; the functions below test
// for them on the bits (integer comparisons), not with float comparisons, so that a NaN or an
// infinite direction still gives what the Rust crate gives (0, never NaN) on the GPU.

const PHONG_F32_MAX: f32 = 3.40282346638528859812e+38f;
const PHONG_F32_MIN_POSITIVE: f32 = 1.17549435082228750797e-38f;

// Whether `x` is NaN, on its bits (a float comparison may be optimised away).
fn phong_is_nan(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u;
}

// `x` limited to [0, 1]: NaN gives 0, +inf gives 1, -inf gives 0.
fn phong_clamp01(x: f32) -> f32 {
    return select(clamp(x, 0.0, 1.0), 0.0, phong_is_nan(x));
}

// `r = 2(n.l)n - l`: the mirror direction of `l` about `n` (the outgoing convention; WGSL's
// built-in `reflect(e1, e2) = e1 - 2(e2.e1)e2` is the incident one: `reflect(l, n)` here is the
// built-in's `reflect(-l, n)`). `l = n` gives `n`, `l = -n` gives `-n`, the zero `l` the zero
// vector; non-finite input gives the IEEE result. Error: within 8 eps of the reflection law
// for unit `n` and `l` where the hardware rounds as IEEE (see doc/gpu.md for the measured
// bound against the Rust function).
fn reflect(l: vec3f, n: vec3f) -> vec3f {
    return n * (2.0 * dot(n, l)) - l;
}

// `reflect` in the incident convention: `i` points into the surface, `reflect_incident(i, n) =
// reflect(-i, n)` (WGSL's and GLSL's built-in `reflect`).
fn reflect_incident(i: vec3f, n: vec3f) -> vec3f {
    return reflect(-i, n);
}

// The halfway vector `h = (l + v)/|l + v|`. Where `|l + v|^2` is outside [MIN_POSITIVE, MAX]
// (`l = -v`, zero or non-unit input, any NaN or infinite component) the result is the zero
// vector, so `n.h = 0` and the Blinn-Phong lobe is 0 for every exponent. The test is on the
// bits of `|l + v|^2` (one unsigned comparison, NaN included).
fn halfway(l: vec3f, v: vec3f) -> vec3f {
    let s = l + v;
    let len2 = dot(s, s);
    let lo = bitcast<u32>(PHONG_F32_MIN_POSITIVE);
    let hi = bitcast<u32>(PHONG_F32_MAX);
    let ordinary = bitcast<u32>(len2) - lo <= hi - lo;
    return select(vec3f(0.0), s / sqrt(len2), ordinary);
}

// The clamped Lambert cosine `max(0, n.l)`, limited to [0, 1]: NaN gives 0, +inf gives 1.
fn lambert(n: vec3f, l: vec3f) -> f32 {
    return phong_clamp01(dot(n, l));
}

// The two-sided Lambert cosine `|n.l|`, limited to [0, 1]: NaN gives 0, +-inf gives 1.
fn lambert_two_sided(n: vec3f, l: vec3f) -> f32 {
    return phong_clamp01(abs(dot(n, l)));
}

// The ambient term `Ra.La`, per channel.
fn ambient(ra: vec3f, la: vec3f) -> vec3f {
    return ra * la;
}

// The diffuse term `Rd.Ld.max(0, n.l)`, per channel: in [0, Rd.Ld] for every direction.
fn diffuse(rd: vec3f, ld: vec3f, n: vec3f, l: vec3f) -> vec3f {
    return rd * ld * lambert(n, l);
}

// The two-sided diffuse term `Rd.Ld.|n.l|`, per channel.
fn diffuse_two_sided(rd: vec3f, ld: vec3f, n: vec3f, l: vec3f) -> vec3f {
    return rd * ld * lambert_two_sided(n, l);
}
