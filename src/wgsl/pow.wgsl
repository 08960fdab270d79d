// phong: the precision tiers of the specular power `c^alpha` for a clamped cosine, in WGSL.
// Needs the terms chunk (`phong_clamp01`). Every tier returns a value in [0, 1] for every `c`,
// exactly 0 for `c = 0` (and NaN) whatever `alpha`, 0 included (no `pow(0, 0) = 1` artefact),
// and 1 for `alpha = 0` where `c > 0`. `alpha` is the material's validated exponent (finite,
// >= 0). A tier is chosen for the lobes by one of the `phong_pow` selector chunks.

// The hardware tier: WGSL's `pow` (in practice `exp2(alpha * log2(c))`: `log2` near 1 errs
// absolutely, which `alpha` amplifies). Measured on lavapipe against the crate's `Faithful`:
// relative error at most 4.2^-23.max(1, alpha, |alpha.log2 c|) for normal `c` (4e-2 absolute at
// alpha = 1e6 next to c = 1: prefer the fast tier at large exponents). No flush of its own.
fn phong_pow_hardware(c: f32, alpha: f32) -> f32 {
    let b = phong_clamp01(c);
    return select(0.0, phong_clamp01(pow(b, alpha)), b > 0.0);
}

// ---- Fast: the crate's branch-free exp2/log2 polynomials (`phong::Fast`), ported with the
// same coefficients (bit patterns beside) and the same flush rule: results below 2^-32 are +0.
// `log2(1 + t) = s.L(s^2)`, `s = t/(2 + t)`, `1 + t` in [sqrt(1/2), sqrt(2)) split off on the bits;
// `2^y = 2^n.(1 + f.Q(f))` with `n = round(y)`, `f` in [-1/2, 1/2].

const PHONG_L32_0: f32 = 2.885390043258667f; // 0x4038aa3b
const PHONG_L32_1: f32 = 0.9617988467216492f; // 0x3f763873
const PHONG_L32_2: f32 = 0.5767142176628113f; // 0x3f13a38b
const PHONG_L32_3: f32 = 0.43173983693122864f; // 0x3edd0d01
const PHONG_Q32_0: f32 = 0.6931241750717163f; // 0x3f317096
const PHONG_Q32_1: f32 = 0.24024099111557007f; // 0x3e7601bc
const PHONG_Q32_2: f32 = 0.05590658262372017f; // 0x3d64fe4d
const PHONG_Q32_3: f32 = 0.009582838043570518f; // 0x3c1d0156
const PHONG_SQRT_HALF_BITS: u32 = 0x3f3504f3u;
const PHONG_FAST_FLUSH_Y: f32 = 32.0;

// `log2 x` for `x` in (0, 1] (normal; `x = 0` gives a finite value the callers mask).
fn phong_fast_log2_unit(x: f32) -> f32 {
    // `x.2^23` is normal for every normal `x` <= 1 (the Rust kernel's subnormal scaling; a GPU
    // may flush a subnormal `x` to 0 before it gets here).
    let ix = bitcast<u32>(x * 8388608.0) + (0x3f800000u - PHONG_SQRT_HALF_BITS);
    let e = f32(i32(ix >> 23u) - 127) - 23.0;
    let t = bitcast<f32>((ix & 0x007fffffu) + PHONG_SQRT_HALF_BITS) - 1.0;
    let s = t / (2.0 + t);
    let z = s * s;
    let poly = ((PHONG_L32_3 * z + PHONG_L32_2) * z + PHONG_L32_1) * z + PHONG_L32_0;
    return e + s * poly;
}

// `2^y` for `y <= 0` (positive `y` is taken as 0); +0 for `y < -32`; at most 1. The rounding to
// an integer is WGSL's `round` (to nearest even), the Rust kernel's `1.5.2^23` trick.
fn phong_fast_exp2_nonpos(y_in: f32) -> f32 {
    let y = select(0.0, y_in, y_in < 0.0);
    let flush = y < -PHONG_FAST_FLUSH_Y;
    let yc = select(y, -PHONG_FAST_FLUSH_Y, flush);
    let n = round(yc);
    let f = yc - n;
    let f2 = f * f;
    let q = (PHONG_Q32_0 + PHONG_Q32_1 * f) + f2 * (PHONG_Q32_2 + PHONG_Q32_3 * f);
    let two_n = bitcast<f32>(u32(i32(n) + 127) << 23u);
    return select((1.0 + f * q) * two_n, 0.0, flush);
}

// The fast tier (`phong::Fast`): `2^(alpha.log2 c)`; relative error within the Rust tier's
// `Fast::MAX_REL_ERROR_F32` (8e-6) where `c^alpha` is at least 2^-32, +0 below (bit-equal to the
// crate's on an adapter that rounds as IEEE and does not contract: lavapipe, doc/gpu.md).
// NaN `c` gives 0, `c = 1` gives 1.
fn phong_pow_fast(c: f32, alpha: f32) -> f32 {
    let b = phong_clamp01(c);
    let r = phong_fast_exp2_nonpos(alpha * phong_fast_log2_unit(b));
    return select(0.0, r, b > 0.0);
}

// Small integer exponents by repeated squaring (`phong::Integer<N>`): `c^n`, at most
// `2.log2 n` products, relative error at most `(n - 1)u/(1 - (n - 1)u)`, `u = 2^-24`, for results
// at least the smallest normal; every intermediate below it is flushed to +0. `n = 0` gives 1 for
// `c > 0`.
fn phong_pow_integer(c_in: f32, n_in: u32) -> f32 {
    let c = phong_clamp01(c_in);
    var result = 1.0;
    var base = select(0.0, c, c >= PHONG_F32_MIN_POSITIVE);
    var n = n_in;
    loop {
        if n == 0u {
            break;
        }
        if (n & 1u) == 1u {
            result = result * base;
            result = select(0.0, result, result >= PHONG_F32_MIN_POSITIVE);
        }
        n = n >> 1u;
        if n > 0u {
            base = base * base;
            base = select(0.0, base, base >= PHONG_F32_MIN_POSITIVE);
        }
    }
    return select(0.0, result, c > 0.0);
}

// The spherical-Gaussian tier (`phong::SphericalGaussian`): `c^alpha ~ exp(-alpha(1 - c))`,
// as `2^(alpha.(c - 1).log2 e)` with the fast tier's `exp2`. Absolute error at most
// `e^-alpha` (alpha <= 1) or `e^-1/alpha` (alpha >= 1) plus 4e-6. `c = 0` and NaN give 0.
fn phong_pow_spherical_gaussian(c_in: f32, alpha: f32) -> f32 {
    let c = phong_clamp01(c_in);
    let r = phong_fast_exp2_nonpos(alpha * (c - 1.0) * 1.4426950408889634f);
    return select(0.0, r, c > 0.0);
}

// Schlick's rational tier (`phong::SchlickPow`): `c^alpha ~ c/(alpha(1 - c) + c)`; absolute
// error at most 0.2037 for `alpha >= 1`. Cosines and results below the smallest normal are +0;
// `c = 0` and NaN give 0, `c = 1` and `alpha = 0` give 1.
fn phong_pow_schlick(c_in: f32, alpha: f32) -> f32 {
    let c0 = phong_clamp01(c_in);
    let c = select(0.0, c0, c0 >= PHONG_F32_MIN_POSITIVE);
    let d = alpha * (1.0 - c) + c;
    let r = c / select(1.0, d, c > 0.0);
    return select(0.0, r, r >= PHONG_F32_MIN_POSITIVE);
}
