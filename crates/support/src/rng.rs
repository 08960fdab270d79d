use phong::{Float, Vec3};

/// A small, seeded generator (SplitMix64: Steele, Lea and Flood, "Fast splittable
/// pseudorandom number generators", OOPSLA 2014), so every sampled test is reproducible.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// The generator for one seed.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }

    /// Uniform in `[0, 1)`, with 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `[lo, hi)` as [`Rng::range`], rounded to `T` (to nearest, so `hi` itself
    /// can occur).
    pub fn uniform<T: Float>(&mut self, lo: f64, hi: f64) -> T {
        T::from_f64(self.range(lo, hi))
    }

    /// Uniform in `0..n` (`n > 0`; the modulo bias is below `n/2⁶⁴`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// One item of a list, each equally likely, so a list that grows is drawn from whole.
    /// `None` for an empty list.
    pub fn pick<I: ExactSizeIterator>(&mut self, mut items: I) -> Option<I::Item> {
        match items.len() {
            0 => None,
            n => items.nth(self.below(n)),
        }
    }

    /// Uniform on the unit sphere, in `f64` (Marsaglia 1972); `|result| = 1` within a few
    /// `f64` ulps.
    pub fn sphere(&mut self) -> Vec3<f64> {
        loop {
            let (a, b) = (self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let s = a * a + b * b;
            if s > 0.0 && s < 1.0 {
                let k = 2.0 * Float::sqrt(1.0 - s);
                let w = Vec3::new(a * k, b * k, 1.0 - 2.0 * s);
                return w * (1.0 / Float::sqrt(w.length_squared()));
            }
        }
    }

    /// A unit vector of type `T`: [`Rng::sphere`] rounded to `T` and renormalised by the
    /// crate's own `try_normalize`.
    pub fn unit_vector<T: Float>(&mut self) -> Vec3<T> {
        loop {
            if let Ok(u) = crate::convert::vec_from_f64::<T>(self.sphere()).try_normalize() {
                return u;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_reference_values() {
        // The first outputs for seed 0, from the algorithm's published reference code.
        let mut r = Rng::new(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
    }

    #[test]
    fn uniform_is_range_rounded() {
        let (mut a, mut b) = (Rng::new(3), Rng::new(3));
        for _ in 0..100 {
            let x: f32 = a.uniform(-2.0, 5.0);
            assert_eq!(x, b.range(-2.0, 5.0) as f32);
            assert!((-2.0..=5.0).contains(&x));
        }
    }

    #[test]
    fn pick_covers_the_whole_list() {
        let mut r = Rng::new(7);
        let mut seen = [false; 5];
        for _ in 0..200 {
            seen[r.pick(0..5usize).unwrap()] = true;
        }
        assert!(seen.iter().all(|&s| s));
        assert_eq!(r.pick(0..0usize), None);
    }
}
