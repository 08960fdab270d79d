//! The crate's own kernels (the fast and faithful tiers' `c^α`, `(1 − x)^α` and the fast `exp2`
//! behind [`SphericalGaussian`]) give the same bits as when the digests below were recorded.
//!
//! The precision tests check bounds; this one checks that a change meant to keep the arithmetic
//! (a restructuring of `src/math/`) keeps every result to the bit, and that every target gives
//! the same bits (no FMA contraction, no target-specific math). A change of a kernel's arithmetic
//! changes a digest: rerun with `-- --nocapture` and record the printed values, saying why in the
//! commit.

use phong::precision::{Faithful, Fast, Pow, SphericalGaussian};
use phong::{Exponent, Float};
use phong_support::Rng;

/// FNV-1a over the result bits.
#[derive(Clone, Copy)]
struct Digest(u64);

impl Digest {
    const START: Self = Self(0xcbf2_9ce4_8422_2325);
    fn add(&mut self, bits: u64) {
        for b in bits.to_le_bytes() {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

fn exponents<T: Float>() -> Vec<Exponent<T>> {
    [
        0.0, 0.3, 1.0, 2.5, 7.3, 10.0, 100.0, 123.456, 1e4, 65_504.0, 1e6, 1e30,
    ]
    .iter()
    .map(|&a| T::from_f64(a))
    .chain([T::MAX])
    .map(|a| Exponent::new(a).unwrap())
    .collect()
}

/// Every 4099th `f32` in `[0, 1]`, every `f32` in `[1 − 2⁻¹², 1]`, and specials.
fn inputs_f32() -> Vec<f32> {
    let one = 1.0f32.to_bits();
    let mut v: Vec<f32> = (0..=one).step_by(4099).map(f32::from_bits).collect();
    v.extend(((1.0f32 - 1.0 / 4096.0).to_bits()..=one).map(f32::from_bits));
    v.extend([-0.0, -1.0, 1.5, f32::NAN, f32::INFINITY, f32::NEG_INFINITY]);
    v
}

/// Uniform, log-uniform and near-1 `f64` in `[0, 1]` from the shared generator, and specials
/// (`exp2`, not `powf(2, y)`: optimised builds turn the one into the other, whose last bits
/// differ, and the inputs must not depend on the build).
fn inputs_f64() -> Vec<f64> {
    let mut rng = Rng::new(0x6b65_726e_656c);
    let mut v: Vec<f64> = (0..60_000)
        .map(|k| match k % 3 {
            0 => rng.unit(),
            1 => (-1074.0 * rng.unit()).exp2(),
            _ => 1.0 - (-53.0 * rng.unit()).exp2(),
        })
        .collect();
    v.extend([
        0.0,
        -0.0,
        1.0,
        f64::MIN_POSITIVE,
        5e-324,
        -1.0,
        1.5,
        f64::NAN,
    ]);
    v.extend([f64::INFINITY, f64::NEG_INFINITY]);
    v
}

/// One digest per kernel: `P::pow`, `P::pow_one_minus` for the three tiers, in that order.
fn digests<T: Float>(inputs: &[T]) -> [u64; 6] {
    fn one<T: Float>(inputs: &[T], f: impl Fn(T, Exponent<T>) -> T) -> u64 {
        let mut d = Digest::START;
        for a in exponents::<T>() {
            for &c in inputs {
                d.add(f(c, a).to_bits_u64());
            }
        }
        d.0
    }
    [
        one(inputs, Fast::pow),
        one(inputs, Fast::pow_one_minus),
        one(inputs, SphericalGaussian::pow),
        one(inputs, SphericalGaussian::pow_one_minus),
        one(inputs, Faithful::pow),
        one(inputs, Faithful::pow_one_minus),
    ]
}

#[test]
fn f32_kernels_keep_their_bits() {
    let got = digests(&inputs_f32());
    println!("f32: {got:#018x?}");
    assert_eq!(got, F32_DIGESTS);
}

#[test]
fn f64_kernels_keep_their_bits() {
    let got = digests(&inputs_f64());
    println!("f64: {got:#018x?}");
    assert_eq!(got, F64_DIGESTS);
}

const F32_DIGESTS: [u64; 6] = [
    0x520b_4f1a_b419_c689,
    0x8aa7_99ff_18d6_3f43,
    0x4237_9a5c_2a21_52d4,
    0x7b07_462e_18d7_1023,
    0x62a6_51d4_d44c_5354,
    0xdbea_9a89_9c64_e6d8,
];
const F64_DIGESTS: [u64; 6] = [
    0x2064_892c_afb5_4616,
    0x92e1_615c_cb22_0540,
    0x555a_0850_c3ce_4e43,
    0xa83e_bddc_3785_9b69,
    0x7721_a7bf_5802_702d,
    0x83c3_bd16_a02c_dea4,
];
