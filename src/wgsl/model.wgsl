// phong: the full models `I = Ia + Id + Is` for directional, point and spot lights, in WGSL.
// Needs the terms, tiers and lobes chunks and a `phong_pow` selector. Clamped diffuse; no
// specular where the light is below the surface (`n.l <= 0` or NaN). Every result is finite and
// >= 0 for finite input; a channel beyond MAX saturates at MAX. Point and spot lights follow
// three.js's pattern: one incident value per light (`PhongIncident`), one shading function.

// A material: reflectances in [0, 1] and the exponent `alpha >= 0`, as `phong::Material`
// checks them (the shader does not check).
struct PhongMaterial {
    ambient: vec3f,
    diffuse: vec3f,
    specular: vec3f,
    exponent: f32,
}

// A light's three intensities (finite, >= 0), as `phong::Light`.
struct PhongLight {
    ambient: vec3f,
    diffuse: vec3f,
    specular: vec3f,
}

// What a point light gives at a surface point (`phong::PointLight::incident_at`): the unit
// direction `l` towards it and the distance.
struct PhongIncident {
    l: vec3f,
    distance: f32,
}

// Whether `x` is finite, on its bits.
fn phong_is_finite(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

// Each channel limited to MAX (a sum of finite terms may overflow).
fn phong_saturate(c: vec3f) -> vec3f {
    return min(c, vec3f(PHONG_F32_MAX));
}

// `Ia + w.Id + w.Is` from the cosine `n.l` and the lobe: the one body every model shares.
// `w` (visibility times falloff) is limited to [0, MAX], NaN to 0.
fn phong_model_parts(m: PhongMaterial, light: PhongLight, n_dot_l: f32, lobe: f32, w: f32) -> vec3f {
    return phong_model_parts_with(m, light, n_dot_l, phong_clamp01(n_dot_l), lobe, w);
}

// `phong_model_parts` with the diffuse cosine `dc` given (clamped or two-sided); the specular
// cut reads `n_dot_l` either way.
fn phong_model_parts_with(m: PhongMaterial, light: PhongLight, n_dot_l: f32, dc: f32, lobe: f32, w: f32) -> vec3f {
    let wc = select(clamp(w, 0.0, PHONG_F32_MAX), 0.0, phong_is_nan(w));
    let c = phong_clamp01(n_dot_l);
    let ia = m.ambient * light.ambient;
    let id = m.diffuse * light.diffuse * dc * wc;
    let sp = m.specular * light.specular * select(0.0, lobe, c > 0.0) * wc;
    return phong_saturate(ia + id + sp);
}

// The full Phong model for one light: `Ra.La + Rd.Ld.max(0, n.l) + Rs.Ls.max(0, v.r)^alpha`,
// no specular where `n.l <= 0` (`phong::phong`). A directional light is this with its fixed `l`.
fn phong(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f) -> vec3f {
    return phong_scaled(m, light, n, l, v, 1.0);
}

// The full Blinn-Phong model for one light, `Is = Rs.Ls.max(0, n.h)^alpha` (`phong::blinn_phong`);
// `l = -v` gives no specular.
fn blinn_phong(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f) -> vec3f {
    return blinn_phong_scaled(m, light, n, l, v, 1.0);
}

// `phong` with two-sided diffuse `Rd.Ld.|n.l|` (`phong::Shader<TwoSided, Phong>`): a light behind
// the surface lights it diffusely as its mirror image in front would; still no specular there.
fn phong_two_sided(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f) -> vec3f {
    let c = dot(n, l);
    return phong_model_parts_with(m, light, c, phong_clamp01(abs(c)), phong_lobe(n, l, v, m.exponent), 1.0);
}

// `blinn_phong` with two-sided diffuse (`phong::Shader<TwoSided, BlinnPhong>`).
fn blinn_phong_two_sided(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f) -> vec3f {
    let c = dot(n, l);
    return phong_model_parts_with(m, light, c, phong_clamp01(abs(c)), blinn_phong_lobe(n, halfway(l, v), m.exponent), 1.0);
}

// `phong` with the light's direct part scaled by `w`: `Ia + w.Id + w.Is`
// (`phong::Shader::shade_scaled`): `w = 1` is `phong`, `w = 0` is `Ia`.
fn phong_scaled(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f, w: f32) -> vec3f {
    return phong_model_parts(m, light, dot(n, l), phong_lobe(n, l, v, m.exponent), w);
}

// `blinn_phong` with the light's direct part scaled by `w`.
fn blinn_phong_scaled(m: PhongMaterial, light: PhongLight, n: vec3f, l: vec3f, v: vec3f, w: f32) -> vec3f {
    return phong_model_parts(m, light, dot(n, l), blinn_phong_lobe(n, halfway(l, v), m.exponent), w);
}

// `(l, d)` towards a point light at `position` from the surface point `p`
// (`phong::PointLight::incident_at`): `l = (position - p)/d`, `d = |position - p|`. Where the
// squared distance is outside [2^-72, MAX] the offset is first scaled by a power of two (exact),
// so huge and tiny offsets keep a unit `l`. `p = position` gives the zero `l` and `d = 0` (the
// light then shades as its ambient part only); a non-finite offset gives the zero `l` and an
// infinite `d` (a NaN one, NaN).
fn phong_towards(position: vec3f, p: vec3f) -> PhongIncident {
    let d = position - p;
    let len2 = dot(d, d);
    let lo = 0x1b800000u; // 2^-72 = 2^8.MIN_POSITIVE/eps^2
    if bitcast<u32>(len2) - lo <= bitcast<u32>(PHONG_F32_MAX) - lo {
        let len = sqrt(len2);
        return PhongIncident(d / len, len);
    }
    let fits = phong_is_finite(d.x) && phong_is_finite(d.y) && phong_is_finite(d.z);
    let dd = select(position * 0.5 - p * 0.5, d, fits);
    let ok = phong_is_finite(dd.x) && phong_is_finite(dd.y) && phong_is_finite(dd.z);
    let bits = vec3u(bitcast<u32>(dd.x), bitcast<u32>(dd.y), bitcast<u32>(dd.z)) & vec3u(0x7fffffffu);
    let same = all(bits == vec3u(0u));
    if !ok || same {
        // The largest magnitude's bits: NaN's are above infinity's.
        let bad = bitcast<f32>(max(bits.x, max(bits.y, bits.z)));
        return PhongIncident(vec3f(0.0), select(bad, 0.0, same));
    }
    // A subnormal largest component: scale by 2^64 first.
    let top = max(bits.x, max(bits.y, bits.z));
    let tiny = top < 0x00800000u;
    let d1 = select(dd, dd * 18446744073709551616.0, tiny);
    let top1 = max(abs(d1.x), max(abs(d1.y), abs(d1.z)));
    let e = bitcast<u32>(top1) >> 23u;
    let s = bitcast<f32>((255u - e) << 23u); // 2^(128 - E): the largest component into [2, 4)
    let u = d1 * s;
    let len = sqrt(dot(u, u));
    var dist = len / s;
    dist = select(dist * 2.0, dist, fits);
    dist = select(dist, dist * 5.421010862427522e-20, tiny);
    return PhongIncident(u / len, dist);
}

// The physical falloff `1/d^2` (`phong::InverseSquare`): `d = 0` (or `1/d^2 > MAX`) gives MAX,
// `d = +inf`, `d >= 2^64` and NaN give 0; `d` below 2^-63 is scaled by 2^40 (and the result by
// 2^80), exactly. A GPU may flush the subnormal results of `d` in [2^63, 2^64) to 0.
fn phong_falloff_inverse_square(d: f32) -> f32 {
    if phong_is_nan(d) || d >= 18446744073709551616.0 {
        return 0.0;
    }
    if d < 5.421010862427522e-20 {
        return PHONG_F32_MAX;
    }
    let small = d < 8.673617379884035e-19;
    let ds = select(d, d * 1099511627776.0, small);
    let f = 1.0 / (ds * ds);
    let big = f > PHONG_F32_MAX / 1.2089258196146292e24;
    return select(f, select(f * 1.2089258196146292e24, PHONG_F32_MAX, big), small);
}

// OpenGL's falloff `1/(k.x + k.y.d + k.z.d^2)` for coefficients `k` = (constant, linear,
// quadratic), each finite and >= 0 (`phong::Gl`), evaluated as `1/(k_c + d(k_l + k_q.d))`. A
// zero (or below MIN_POSITIVE) denominator gives MAX, an infinite one 0; `d = +inf` gives 0 with
// a distance term, else `1/k_c`; NaN gives 0.
fn phong_falloff_gl(k: vec3f, d: f32) -> f32 {
    if phong_is_nan(d) {
        return 0.0;
    }
    if !phong_is_finite(d) {
        if k.y != 0.0 || k.z != 0.0 {
            return 0.0;
        }
        return select(1.0 / k.x, PHONG_F32_MAX, k.x < PHONG_F32_MIN_POSITIVE);
    }
    let qd = select(k.z * d, 0.0, k.z == 0.0);
    let inner = k.y + qd;
    var lin: f32;
    if phong_is_finite(inner) {
        lin = select(inner * d, 0.0, inner == 0.0);
    } else {
        let down = 5.421010862427522e-20; // 2^-64
        let scaled = k.y * down + select(k.z * down * d, 0.0, k.z == 0.0);
        lin = (d * scaled) * 18446744073709551616.0;
    }
    let den = k.x + lin;
    if !phong_is_finite(den) {
        return 0.0;
    }
    return select(1.0 / den, PHONG_F32_MAX, den < PHONG_F32_MIN_POSITIVE);
}

// A spot light's cone at `l` (`phong::Spot::cone`): the smoothstep `t^2(3 - 2t)` of
// `t = clamp01((c - cos_outer)/(cos_inner - cos_outer))`, `c = -l.axis` (axis unit, pointing
// from the light into the scene; `cos_inner >= cos_outer`); a zero-width cone is a step at
// `cos_inner`; the zero `l` gives 0.
fn phong_spot_cone(axis: vec3f, cos_inner: f32, cos_outer: f32, l: vec3f) -> f32 {
    let some = any(l != vec3f(0.0));
    let c = -dot(l, axis);
    let width = cos_inner - cos_outer;
    var t: f32;
    if width > 0.0 {
        t = phong_clamp01((c - cos_outer) / width);
    } else {
        t = select(0.0, 1.0, c >= cos_inner);
    }
    let f = t * t * (3.0 - 2.0 * t);
    return select(0.0, f, some);
}

// One point light without falloff at surface point `p` with unit normal `n`, viewer `v`
// (`phong::Shader::shade_point`'s argument order: material, light, viewer, point, normal).
fn phong_point(m: PhongMaterial, light: PhongLight, position: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return phong_scaled(m, light, n, inc.l, v, 1.0);
}

fn blinn_phong_point(m: PhongMaterial, light: PhongLight, position: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return blinn_phong_scaled(m, light, n, inc.l, v, 1.0);
}

// One point light with the `1/d^2` falloff.
fn phong_point_inverse_square(m: PhongMaterial, light: PhongLight, position: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return phong_scaled(m, light, n, inc.l, v, phong_falloff_inverse_square(inc.distance));
}

fn blinn_phong_point_inverse_square(m: PhongMaterial, light: PhongLight, position: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return blinn_phong_scaled(m, light, n, inc.l, v, phong_falloff_inverse_square(inc.distance));
}

// One point light with OpenGL's falloff of coefficients `k`.
fn phong_point_gl(m: PhongMaterial, light: PhongLight, position: vec3f, k: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return phong_scaled(m, light, n, inc.l, v, phong_falloff_gl(k, inc.distance));
}

fn blinn_phong_point_gl(m: PhongMaterial, light: PhongLight, position: vec3f, k: vec3f, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return blinn_phong_scaled(m, light, n, inc.l, v, phong_falloff_gl(k, inc.distance));
}

// One spot light: the point light's direct part scaled by the cone times the falloff `f`
// (the caller's `phong_falloff_*` of `phong_towards(position, p).distance`, or 1).
fn phong_spot(m: PhongMaterial, light: PhongLight, position: vec3f, axis: vec3f, cos_inner: f32, cos_outer: f32, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return phong_scaled(m, light, n, inc.l, v, phong_spot_cone(axis, cos_inner, cos_outer, inc.l));
}

fn blinn_phong_spot(m: PhongMaterial, light: PhongLight, position: vec3f, axis: vec3f, cos_inner: f32, cos_outer: f32, v: vec3f, p: vec3f, n: vec3f) -> vec3f {
    let inc = phong_towards(position, p);
    return blinn_phong_scaled(m, light, n, inc.l, v, phong_spot_cone(axis, cos_inner, cos_outer, inc.l));
}
