// The lobes raise with the integer tier at the exponent `PHONG_INTEGER_N` (a `u32` constant
// the including shader declares); the material's `alpha` is ignored, as by `phong::Integer<N>`.
fn phong_pow(c: f32, alpha: f32) -> f32 {
    return phong_pow_integer(c, PHONG_INTEGER_N);
}
