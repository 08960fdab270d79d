//! The three-component boilerplate that [`Vec3`](crate::Vec3) and [`Rgb`](crate::Rgb) share,
//! written once: constructors, array conversions, component-wise `map`/`zip`, and the
//! component-wise operators that make sense for both: `+ - /` between two values, `+ - * /`
//! with a scalar (and `s * value` for `f32` and `f64`), their assigning forms, `Neg` and `Sum`.
//! Each is one IEEE operation per component, so correctly rounded per component.

macro_rules! triple {
    ($name:ident { $a:ident, $b:ident, $c:ident }, $what:literal) => {
        impl<T: Float> $name<T> {
            #[doc = concat!("A ", $what, " from its three components.")]
            #[inline]
            #[must_use]
            pub const fn new($a: T, $b: T, $c: T) -> Self {
                Self { $a, $b, $c }
            }

            #[doc = concat!("A ", $what, " with all three components equal to `s`.")]
            #[inline]
            #[must_use]
            pub const fn splat(s: T) -> Self {
                Self {
                    $a: s,
                    $b: s,
                    $c: s,
                }
            }

            /// Applies `f` to each component independently.
            ///
            /// Always inlined (as every per-component helper here): three calls of a small
            /// closure, which a release build otherwise left as a call of its own in large
            /// callers.
            #[inline(always)]
            #[must_use]
            pub fn map(self, mut f: impl FnMut(T) -> T) -> Self {
                Self {
                    $a: f(self.$a),
                    $b: f(self.$b),
                    $c: f(self.$c),
                }
            }

            /// Combines two values component by component.
            #[inline(always)]
            #[must_use]
            pub fn zip_map(self, other: Self, mut f: impl FnMut(T, T) -> T) -> Self {
                Self {
                    $a: f(self.$a, other.$a),
                    $b: f(self.$b, other.$b),
                    $c: f(self.$c, other.$c),
                }
            }

            /// Whether every component is finite (neither infinite nor NaN).
            #[inline(always)]
            #[must_use]
            pub fn is_finite(self) -> bool {
                self.$a.is_finite() && self.$b.is_finite() && self.$c.is_finite()
            }

            /// The components as an array, in declaration order.
            #[inline]
            #[must_use]
            pub fn to_array(self) -> [T; 3] {
                [self.$a, self.$b, self.$c]
            }
        }

        impl<T: Float> From<[T; 3]> for $name<T> {
            #[inline]
            fn from([$a, $b, $c]: [T; 3]) -> Self {
                Self { $a, $b, $c }
            }
        }

        impl<T: Float> From<$name<T>> for [T; 3] {
            #[inline]
            fn from(v: $name<T>) -> Self {
                [v.$a, v.$b, v.$c]
            }
        }

        impl<T: Float> From<(T, T, T)> for $name<T> {
            #[inline]
            fn from(($a, $b, $c): (T, T, T)) -> Self {
                Self { $a, $b, $c }
            }
        }

        impl<T: Float> core::ops::Add for $name<T> {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                self.zip_map(o, |p, q| p + q)
            }
        }

        impl<T: Float> core::ops::AddAssign for $name<T> {
            #[inline(always)]
            fn add_assign(&mut self, o: Self) {
                *self = *self + o;
            }
        }

        impl<T: Float> core::ops::Mul<T> for $name<T> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, s: T) -> Self {
                self.map(|p| p * s)
            }
        }

        $crate::geometry::triple::triple_op!($name, Sub, sub, SubAssign, sub_assign, -);
        $crate::geometry::triple::triple_op!($name, Div, div, DivAssign, div_assign, /);
        $crate::geometry::triple::triple_scalar_op!($name, Add, add, +);
        $crate::geometry::triple::triple_scalar_op!($name, Sub, sub, -);
        $crate::geometry::triple::triple_scalar_op!($name, Div, div, /);

        impl<T: Float> core::ops::MulAssign<T> for $name<T> {
            #[inline(always)]
            fn mul_assign(&mut self, s: T) {
                *self = *self * s;
            }
        }

        impl<T: Float> core::ops::DivAssign<T> for $name<T> {
            #[inline(always)]
            fn div_assign(&mut self, s: T) {
                *self = *self / s;
            }
        }

        impl<T: Float> core::ops::Neg for $name<T> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                self.map(|p| -p)
            }
        }

        /// The component-wise sum, added left to right from zero (so an empty sum is zero).
        impl<T: Float> core::iter::Sum for $name<T> {
            #[inline]
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                iter.fold(Self::splat(T::ZERO), |a, b| a + b)
            }
        }

        impl<'a, T: Float> core::iter::Sum<&'a $name<T>> for $name<T> {
            #[inline]
            fn sum<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
                iter.fold(Self::splat(T::ZERO), |a, b| a + *b)
            }
        }

        /// `s · value`, the same as `value · s` (IEEE multiplication commutes).
        impl core::ops::Mul<$name<f32>> for f32 {
            type Output = $name<f32>;
            #[inline(always)]
            fn mul(self, v: $name<f32>) -> $name<f32> {
                v * self
            }
        }

        /// `s · value`, the same as `value · s` (IEEE multiplication commutes).
        impl core::ops::Mul<$name<f64>> for f64 {
            type Output = $name<f64>;
            #[inline(always)]
            fn mul(self, v: $name<f64>) -> $name<f64> {
                v * self
            }
        }
    };
}

/// A component-wise binary operator between two values of the type, and its assigning form.
macro_rules! triple_op {
    ($name:ident, $tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        /// Component by component, each an IEEE operation (correctly rounded).
        impl<T: Float> core::ops::$tr for $name<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                self.zip_map(o, |p, q| p $op q)
            }
        }

        impl<T: Float> core::ops::$tra for $name<T> {
            #[inline(always)]
            fn $fa(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}

/// A binary operator between a value of the type and a scalar, applied to each component.
macro_rules! triple_scalar_op {
    ($name:ident, $tr:ident, $f:ident, $op:tt) => {
        /// Applied to each component with the scalar, each an IEEE operation.
        impl<T: Float> core::ops::$tr<T> for $name<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, s: T) -> Self {
                self.map(|p| p $op s)
            }
        }
    };
}

pub(crate) use {triple, triple_op, triple_scalar_op};

#[cfg(test)]
mod tests {
    use crate::{Rgb, Vec3};

    /// A few `f32` triples with mixed signs, magnitudes and a subnormal.
    fn samples() -> impl Iterator<Item = [f32; 3]> {
        [
            [1.0, -2.5, 3.25],
            [0.1, 0.2, 0.3],
            [-7e-39, 1e30, -3.0],
            [0.0, -0.0, 1.0 / 3.0],
        ]
        .into_iter()
    }

    /// Reference: each operation done in `f64` and rounded once to `f32`; for `+ - * /` of
    /// `f32` operands that is the correctly rounded `f32` result (`f64` carries more than
    /// `2·24 + 2` bits), so a component-wise IEEE `f32` operation must match it bit for bit.
    fn reference(a: [f32; 3], b: [f32; 3], op: fn(f64, f64) -> f64) -> [u32; 3] {
        [0, 1, 2].map(|i| (op(f64::from(a[i]), f64::from(b[i])) as f32).to_bits())
    }

    #[test]
    #[cfg_attr(
        miri,
        ignore = "Miri picks NaN payloads at random; the native run compares the NaN bits"
    )]
    fn operators_are_correctly_rounded_per_component() {
        let bits = |v: [f32; 3]| v.map(f32::to_bits);
        for a in samples() {
            for b in samples() {
                let (va, vb) = (Vec3::from(a), Vec3::from(b));
                let (ca, cb) = (Rgb::from(a), Rgb::from(b));
                assert_eq!(bits((va + vb).to_array()), reference(a, b, |p, q| p + q));
                assert_eq!(bits((va - vb).to_array()), reference(a, b, |p, q| p - q));
                assert_eq!(bits((ca - cb).to_array()), reference(a, b, |p, q| p - q));
                if b.iter().all(|&c| c != 0.0) {
                    assert_eq!(bits((va / vb).to_array()), reference(a, b, |p, q| p / q));
                    assert_eq!(bits((ca / cb).to_array()), reference(a, b, |p, q| p / q));
                }
                let s = b[0];
                let sb = [s; 3];
                assert_eq!(bits((va * s).to_array()), reference(a, sb, |p, q| p * q));
                assert_eq!(bits((s * va).to_array()), reference(a, sb, |p, q| p * q));
                assert_eq!(bits((s * ca).to_array()), reference(a, sb, |p, q| p * q));
                assert_eq!(bits((va + s).to_array()), reference(a, sb, |p, q| p + q));
                assert_eq!(bits((ca - s).to_array()), reference(a, sb, |p, q| p - q));
                assert_eq!(bits((va / s).to_array()), reference(a, sb, |p, q| p / q));
                let mut m = va;
                m -= vb;
                m *= s;
                m /= s;
                m += vb;
                let mut w = va - vb;
                w = w * s / s + vb;
                assert_eq!(bits(m.to_array()), bits(w.to_array()));
                assert_eq!(bits((-va).to_array()), a.map(|c| (-c).to_bits()));
            }
        }
    }

    #[test]
    fn sum_adds_left_to_right_from_zero() {
        let cs: [Rgb<f64>; 3] = [
            Rgb::new(0.1, 1.0, -0.0),
            Rgb::new(0.2, 2.0, -0.0),
            Rgb::new(0.3, 3.0, -0.0),
        ];
        let s: Rgb<f64> = cs.iter().sum();
        assert_eq!(s, Rgb::new((0.1 + 0.2) + 0.3, 6.0, 0.0));
        assert!(s.b.is_sign_positive(), "starts from +0");
        let owned: Vec3<f32> = core::iter::empty::<Vec3<f32>>().sum();
        assert_eq!(owned, Vec3::ZERO);
        let v: Vec3<f32> = [Vec3::X, Vec3::NEG_Y, Vec3::ONE].into_iter().sum();
        assert_eq!(v, Vec3::new(2.0, 0.0, 1.0));
    }
}
