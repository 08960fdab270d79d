//! The byte layout of a fuzz input, shared by the fuzz targets (decode) and the seed writer
//! `examples/fuzz_seeds.rs` (encode), so the seeds come from `phong::edge` and nowhere else,
//! plus the crafted inputs of [`regressions`] (documented claims that independent testing
//! found false, each now kept or restated; `tests/it/claims.rs` runs them through the targets).
//!
//! Byte 0: bit 0 selects `f64` (else `f32`); the rest is a free selector. Then [`FLOATS`]
//! little-endian floats of that width, in the field order of [`Case`]; missing bytes read as 0.

use phong::{Float, Vec3};
use std::vec;
use std::vec::Vec;

/// The number of floats after the flag byte.
pub const FLOATS: usize = 36;

/// One decoded input: raw values, not yet validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case<T> {
    /// The selector (byte 0 without its type bit).
    pub select: u8,
    /// Normal.
    pub n: Vec3<T>,
    /// Towards the light.
    pub l: Vec3<T>,
    /// Towards the viewer.
    pub v: Vec3<T>,
    /// A surface point.
    pub p: Vec3<T>,
    /// A light position.
    pub q: Vec3<T>,
    /// Ambient, diffuse, specular reflectance channels.
    pub ra: [T; 3],
    /// See `ra`.
    pub rd: [T; 3],
    /// See `ra`.
    pub rs: [T; 3],
    /// The exponent.
    pub alpha: T,
    /// Ambient, diffuse, specular intensity channels.
    pub la: [T; 3],
    /// See `la`.
    pub ld: [T; 3],
    /// See `la`.
    pub ls: [T; 3],
    /// A second exponent (monotonicity).
    pub alpha2: T,
    /// A raw cosine (precision tiers).
    pub c: T,
}

/// Floats that can be read from and written to little-endian bytes.
pub trait Bits: Float {
    /// Reads `BITS / 8` bytes.
    fn from_le(b: &[u8]) -> Self;
}

impl Bits for f32 {
    fn from_le(b: &[u8]) -> Self {
        f32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }
}

impl Bits for f64 {
    fn from_le(b: &[u8]) -> Self {
        let mut a = [0u8; 8];
        a.copy_from_slice(&b[..8]);
        f64::from_le_bytes(a)
    }
}

/// Whether the input is an `f64` case.
pub fn is_f64(data: &[u8]) -> bool {
    data.first().is_some_and(|b| b & 1 == 1)
}

/// Decodes an input (any length).
pub fn decode<T: Bits>(data: &[u8]) -> Case<T> {
    let w = (T::BITS / 8) as usize;
    let mut buf = vec![0u8; 1 + FLOATS * w];
    let k = data.len().min(buf.len());
    buf[..k].copy_from_slice(&data[..k]);
    let mut f = buf[1..].chunks_exact(w).map(T::from_le);
    let mut next = || f.next().unwrap();
    let mut v3 = || Vec3::new(next(), next(), next());
    let (n, l, v, p, q) = (v3(), v3(), v3(), v3(), v3());
    let mut a3 = || [next(), next(), next()];
    let (ra, rd, rs) = (a3(), a3(), a3());
    let alpha = next();
    let mut a3 = || [next(), next(), next()];
    let (la, ld, ls) = (a3(), a3(), a3());
    Case {
        select: buf[0] >> 1,
        n,
        l,
        v,
        p,
        q,
        ra,
        rd,
        rs,
        alpha,
        la,
        ld,
        ls,
        alpha2: next(),
        c: next(),
    }
}

/// Encodes a case; the inverse of [`decode`].
pub fn encode<T: Float>(case: &Case<T>) -> Vec<u8> {
    let w = (T::BITS / 8) as usize;
    let mut out = vec![(case.select << 1) | u8::from(T::BITS == 64)];
    let c = case;
    let mut vals: Vec<T> = Vec::with_capacity(FLOATS);
    for u in [c.n, c.l, c.v, c.p, c.q] {
        vals.extend(u.to_array());
    }
    for a in [c.ra, c.rd, c.rs] {
        vals.extend(a);
    }
    vals.push(c.alpha);
    for a in [c.la, c.ld, c.ls] {
        vals.extend(a);
    }
    vals.extend([c.alpha2, c.c]);
    assert_eq!(vals.len(), FLOATS);
    for x in vals {
        out.extend_from_slice(&x.to_bits_u64().to_le_bytes()[..w]);
    }
    out
}

/// The seed cases for one float type, all from `phong::edge`: every configuration at every
/// exponent (materials, lights, points and cosines cycling through the edge lists), then every
/// edge vector in each of the `n`, `l`, `v`, `p`, `q` slots.
pub fn seeds<T: Float>() -> Vec<Case<T>> {
    use phong::edge;
    let (r, i, a, s, vs): (Vec<T>, Vec<T>, Vec<T>, Vec<T>, Vec<_>) = (
        edge::reflectances().collect(),
        edge::intensities().collect(),
        edge::exponents().collect(),
        edge::scalars().collect(),
        edge::vectors().collect(),
    );
    let pick3 = |list: &[T], k: usize| {
        [
            list[k % list.len()],
            list[(k + 1) % list.len()],
            list[(k + 3) % list.len()],
        ]
    };
    let mut out = Vec::new();
    let mut k = 0usize;
    for cfg in edge::configs::<T>() {
        for &alpha in &a {
            out.push(Case {
                select: (k % 128) as u8,
                n: cfg.n,
                l: cfg.l,
                v: cfg.v,
                p: vs[k % vs.len()],
                q: vs[(k + 7) % vs.len()],
                ra: pick3(&r, k),
                rd: pick3(&r, k + 2),
                rs: pick3(&r, k + 4),
                alpha,
                la: pick3(&i, k),
                ld: pick3(&i, k + 1),
                ls: pick3(&i, k + 2),
                alpha2: a[(k + 1) % a.len()],
                c: s[k % s.len()],
            });
            k += 1;
        }
    }
    let base = out[0];
    for (j, &u) in vs.iter().enumerate() {
        for slot in 0..5 {
            let mut c = base;
            c.select = (j * 5 + slot) as u8 % 128;
            c.alpha = a[j % a.len()];
            c.c = s[j % s.len()];
            match slot {
                0 => c.n = u,
                1 => c.l = u,
                2 => c.v = u,
                3 => c.p = u,
                _ => c.q = u,
            }
            out.push(c);
        }
    }
    out
}

/// Crafted inputs that once broke a documented claim, encoded: every target must pass them.
/// Each is a case from [`seeds`] with the fields that mattered replaced.
pub fn regressions() -> Vec<Vec<u8>> {
    let f32b = f32::from_bits;
    let f64b = f64::from_bits;
    let mut out = Vec::new();
    // libm's powf steps down by one ulp as c steps up (c = n.x one ulp above c): the exact
    // tier is monotone only up to one ulp. 145 bytes.
    let mut c = seeds::<f32>()[0];
    c.n.x = f32b(0x0da2_4261);
    c.alpha = f32b(0x3cc8_21d7);
    c.alpha2 = f32b(0x3cc8_21d7);
    c.c = f32b(0x0da2_4260);
    out.push(encode(&c));
    // The same in f64.
    let mut c = seeds::<f64>()[0];
    c.n.x = f64b(0x000f_2e27_2c2b_5cfc);
    c.alpha = f64b(0x3f79_c4d0_75d0_0c98);
    c.alpha2 = c.alpha;
    c.c = f64b(0x000f_2e27_2c2b_5cfb);
    out.push(encode(&c));
    // Schlick's rational: a two-ulp reversal in c.
    let mut c = seeds::<f32>()[0];
    c.c = f32b(0x3d93_d393);
    c.n.x = f32b(0x3d93_d394);
    c.alpha = f32b(0x3c26_4a2c);
    c.alpha2 = c.alpha;
    out.push(encode(&c));
    // The fast tier one ulp up in α near c = 1.
    let mut c = seeds::<f32>()[0];
    c.c = f32b(0x3f7f_deff);
    c.n.x = c.c;
    c.alpha = f32b(0x43fc_c000);
    c.alpha2 = f32b(0x43fc_c001);
    out.push(encode(&c));
    // reflect and reflect_incident differed in the sign of a zero.
    let mut c = seeds::<f32>()[0];
    c.l = Vec3::new(0.0, 1.0, 0.0);
    c.n = Vec3::new(1e-30, -0.0, -1.0);
    out.push(encode(&c));
    // A −0 reflectance made the energy −0.
    let mut c = seeds::<f32>()[0];
    c.ra = [-0.0; 3];
    c.rd = [-0.0; 3];
    c.rs = [-0.0; 3];
    out.push(encode(&c));
    out
}
