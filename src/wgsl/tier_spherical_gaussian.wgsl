// The lobes raise with the spherical_gaussian tier.
fn phong_pow(c: f32, alpha: f32) -> f32 {
    return phong_pow_spherical_gaussian(c, alpha);
}
