// phong: the Phong and Blinn-Phong lobes and specular terms, in WGSL. Needs the terms chunk,
// the tiers chunk and one `phong_pow` selector chunk (the tier the lobes raise with).

// The Phong lobe `max(0, v.r)^alpha`, `r = reflect(l, n)`: symmetric in `l` and `v`; the bare
// formula (no cut for a light below the surface: the full models cut it). In [0, 1] for every
// input; a cosine of 0 (or NaN) gives 0 for every `alpha`, 0 included.
fn phong_lobe(n: vec3f, l: vec3f, v: vec3f, alpha: f32) -> f32 {
    return phong_pow(phong_clamp01(dot(v, reflect(l, n))), alpha);
}

// The Blinn-Phong lobe `max(0, n.h)^alpha` for a halfway vector `h` (`halfway(l, v)`); the
// zero `h` of `l = -v` gives 0 for every `alpha`. In [0, 1] for every input.
fn blinn_phong_lobe(n: vec3f, h: vec3f, alpha: f32) -> f32 {
    return phong_pow(phong_clamp01(dot(n, h)), alpha);
}

// The Phong specular term `Rs.Ls.max(0, v.r)^alpha`, per channel, in [0, Rs.Ls].
fn phong_specular(rs: vec3f, ls: vec3f, alpha: f32, n: vec3f, l: vec3f, v: vec3f) -> vec3f {
    return rs * ls * phong_lobe(n, l, v, alpha);
}

// The Blinn-Phong specular term `Rs.Ls.max(0, n.h)^alpha`, per channel, in [0, Rs.Ls].
fn blinn_phong_specular(rs: vec3f, ls: vec3f, alpha: f32, n: vec3f, h: vec3f) -> vec3f {
    return rs * ls * blinn_phong_lobe(n, h, alpha);
}
