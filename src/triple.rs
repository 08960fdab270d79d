//! The three-component boilerplate that [`Vec3`](crate::Vec3) and [`Rgb`](crate::Rgb) share,
//! written once: constructors, array conversions, component-wise `map`/`zip`, and the
//! component-wise operators that make sense for both.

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
            #[inline]
            #[must_use]
            pub fn map(self, mut f: impl FnMut(T) -> T) -> Self {
                Self {
                    $a: f(self.$a),
                    $b: f(self.$b),
                    $c: f(self.$c),
                }
            }

            /// Combines two values component by component.
            #[inline]
            #[must_use]
            pub fn zip_map(self, other: Self, mut f: impl FnMut(T, T) -> T) -> Self {
                Self {
                    $a: f(self.$a, other.$a),
                    $b: f(self.$b, other.$b),
                    $c: f(self.$c, other.$c),
                }
            }

            /// Whether every component is finite (neither infinite nor NaN).
            #[inline]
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
            #[inline]
            fn add(self, o: Self) -> Self {
                self.zip_map(o, |p, q| p + q)
            }
        }

        impl<T: Float> core::ops::AddAssign for $name<T> {
            #[inline]
            fn add_assign(&mut self, o: Self) {
                *self = *self + o;
            }
        }

        impl<T: Float> core::ops::Mul<T> for $name<T> {
            type Output = Self;
            #[inline]
            fn mul(self, s: T) -> Self {
                self.map(|p| p * s)
            }
        }
    };
}

pub(crate) use triple;
