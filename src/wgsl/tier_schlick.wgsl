// The lobes raise with the schlick tier.
fn phong_pow(c: f32, alpha: f32) -> f32 {
    return phong_pow_schlick(c, alpha);
}
