// The lobes raise with the fast tier.
fn phong_pow(c: f32, alpha: f32) -> f32 {
    return phong_pow_fast(c, alpha);
}
