//! The interop features' conversions and trait impls (`src/features/`), each module behind its
//! feature. They are integration tests, not unit tests of the library, so that the library's
//! own unit tests hold no feature-gated code: `cargo test --features F` differs from the
//! featureless run only in this binary and the doctests (what CI's .ci/steps/51-features.sh
//! runs for each feature alone).

/// `IntoVec3` (src/geometry/into.rs) for every type it is implemented for.
mod into {
    use phong::{IntoVec3, Vec3};

    /// Every conversion keeps the bits of each component (`−0`, NaN payloads, infinities).
    #[test]
    fn conversions_keep_the_bits() {
        let odd = [-0.0f32, f32::from_bits(0x7fc0_1234), f32::NEG_INFINITY];
        let bits = |v: Vec3<f32>| v.to_array().map(f32::to_bits);
        let want = odd.map(f32::to_bits);
        assert_eq!(bits(odd.into_vec3()), want);
        assert_eq!(bits((odd[0], odd[1], odd[2]).into_vec3()), want);
        assert_eq!(bits(Vec3::from(odd).into_vec3()), want);
        #[cfg(feature = "glam")]
        {
            assert_eq!(bits(glam::Vec3::from_array(odd).into_vec3()), want);
            assert_eq!(bits(glam::Vec3A::from_array(odd).into_vec3()), want);
        }
        #[cfg(feature = "nalgebra")]
        {
            let v = nalgebra::Vector3::new(odd[0], odd[1], odd[2]);
            assert_eq!(bits(v.into_vec3()), want);
            assert_eq!(bits(nalgebra::Point3::from(v).into_vec3()), want);
        }
        #[cfg(feature = "mint")]
        {
            let v = mint::Vector3::from(odd);
            assert_eq!(bits(v.into_vec3()), want);
        }
    }
}

#[cfg(feature = "approx")]
mod approx {
    use approx::{abs_diff_eq, relative_eq, ulps_eq};
    use phong::{Exponent, Intensity, Light, Material, Reflectance, Rgb, Vec3};

    /// One ulp up from `x` (for positive finite `x`), built from the bits, not the crate's ops.
    fn next_up(x: f32) -> f32 {
        f32::from_bits(x.to_bits() + 1)
    }

    #[test]
    fn each_component_counts() {
        let a = Vec3::new(1.0f32, 2.0, 4.0);
        for i in 0..3 {
            let mut c = a.to_array();
            c[i] = next_up(c[i]);
            let b = Vec3::from(c);
            assert!(ulps_eq!(a, b, max_ulps = 1));
            assert!(!ulps_eq!(a, b, epsilon = 0.0, max_ulps = 0));
            c[i] += 0.5;
            let far = Vec3::from(c);
            assert!(!abs_diff_eq!(a, far, epsilon = 0.25));
            assert!(abs_diff_eq!(a, far, epsilon = 0.75));
            assert!(!relative_eq!(a, far));
            assert!(relative_eq!(a, far, max_relative = 0.5));
            let (ca, cf) = (Rgb::from(a.to_array()), Rgb::from(far.to_array()));
            assert!(!abs_diff_eq!(ca, cf, epsilon = 0.25) && abs_diff_eq!(ca, cf, epsilon = 0.75));
        }
        // NaN equals nothing, as for the floats themselves.
        let n = Vec3::new(f32::NAN, 0.0, 0.0);
        assert!(!abs_diff_eq!(n, n, epsilon = 1.0));
    }

    #[test]
    fn value_types_compare_every_field() {
        let m = Material::<f64>::new([0.1; 3], [0.5; 3], [0.4; 3], 10.0).unwrap();
        let mut other = m;
        other.lobe = Exponent::new(10.0 + 1e-3).unwrap();
        assert!(!relative_eq!(m, other) && relative_eq!(m, other, epsilon = 1e-2));
        let mut other = m;
        other.ambient = Reflectance::new([0.1, 0.1, 0.1 + 1e-3]).unwrap();
        assert!(!abs_diff_eq!(m, other) && abs_diff_eq!(m, other, epsilon = 1e-2));
        let l = Light::<f32>::white(1.0).unwrap();
        let mut k = l;
        k.specular = Intensity::new([1.0f32, 1.0, 1.5]).unwrap();
        assert!(!ulps_eq!(l, k) && ulps_eq!(l, l));
    }
}

#[cfg(feature = "bytemuck")]
mod bytemuck {
    use phong::{Rgb, Vec3};

    #[test]
    fn zeroed_is_zero() {
        assert_eq!(<Vec3<f64> as bytemuck::Zeroable>::zeroed(), Vec3::ZERO);
        assert_eq!(<Rgb<f32> as bytemuck::Zeroable>::zeroed(), Rgb::BLACK);
    }

    #[test]
    fn casts_from_floats_keep_component_order() {
        let floats = [1.0f32, 2.0, 3.0, -0.0, f32::NAN, f32::INFINITY];
        let vs: &[Vec3<f32>] = bytemuck::cast_slice(&floats);
        assert_eq!(vs.len(), 2);
        assert_eq!(vs[0], Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(vs[1].x.to_bits(), (-0.0f32).to_bits());
        assert!(vs[1].y.is_nan() && vs[1].z == f32::INFINITY);
        let cs: &[Rgb<f64>] = bytemuck::cast_slice(&[0.5f64, 0.25, 0.125]);
        assert_eq!(cs, &[Rgb::new(0.5, 0.25, 0.125)]);
        // A length that is not a multiple of the element size is an error, not a panic.
        let bytes = [0u8; 13];
        assert!(bytemuck::try_cast_slice::<u8, Vec3<f32>>(&bytes).is_err());
    }
}

#[cfg(any(feature = "glam", feature = "glam034"))]
mod glam {
    use phong::{Rgb, Vec3, edge};

    fn bits32(a: [f32; 3]) -> [u32; 3] {
        a.map(f32::to_bits)
    }
    fn bits64(a: [f64; 3]) -> [u64; 3] {
        a.map(f64::to_bits)
    }

    /// Each conversion, both ways, on every edge-case vector (−0, NaN, infinities, subnormals):
    /// the components must arrive unchanged and in order.
    macro_rules! round_trips {
        ($name:ident, $glam:ident) => {
            #[test]
            fn $name() {
                for v in edge::vectors::<f32>() {
                    let a: $glam::Vec3 = v.into();
                    assert_eq!(bits32(a.to_array()), bits32(v.to_array()));
                    assert_eq!(bits32(Vec3::from(a).to_array()), bits32(v.to_array()));
                    let b: $glam::Vec3A = v.into();
                    assert_eq!(bits32(b.to_array()), bits32(v.to_array()));
                    assert_eq!(bits32(Vec3::from(b).to_array()), bits32(v.to_array()));
                    let c = Rgb::new(v.x, v.y, v.z);
                    let g: $glam::Vec3 = c.into();
                    assert_eq!(bits32(g.to_array()), bits32(c.to_array()));
                    assert_eq!(bits32(Rgb::from(g).to_array()), bits32(c.to_array()));
                    let ga: $glam::Vec3A = c.into();
                    assert_eq!(bits32(Rgb::from(ga).to_array()), bits32(c.to_array()));
                }
                for v in edge::vectors::<f64>() {
                    let d: $glam::DVec3 = v.into();
                    assert_eq!(bits64(d.to_array()), bits64(v.to_array()));
                    assert_eq!(bits64(Vec3::from(d).to_array()), bits64(v.to_array()));
                    let c = Rgb::new(v.x, v.y, v.z);
                    let g: $glam::DVec3 = c.into();
                    assert_eq!(bits64(Rgb::from(g).to_array()), bits64(c.to_array()));
                }
                // Order, on distinct values: x, y, z and r, g, b.
                let g = $glam::Vec3::new(1.0, 2.0, 3.0);
                assert_eq!(Vec3::from(g), Vec3::new(1.0, 2.0, 3.0));
                assert_eq!(Rgb::from(g), Rgb::new(1.0, 2.0, 3.0));
                assert_eq!(
                    $glam::DVec3::from(Vec3::new(1.0, 2.0, 3.0)),
                    $glam::DVec3::new(1.0, 2.0, 3.0)
                );
            }
        };
    }

    #[cfg(feature = "glam")]
    round_trips!(glam_030_round_trips_bit_for_bit, glam);
    #[cfg(feature = "glam034")]
    round_trips!(glam_034_round_trips_bit_for_bit, glam034);
}

#[cfg(feature = "mint")]
mod mint {
    use phong::{Rgb, Vec3, edge};

    #[test]
    fn vec3_round_trips_bit_for_bit() {
        // Includes -0, NaN and infinities: the conversion must copy, not compute.
        for v in edge::vectors::<f32>() {
            let m: mint::Vector3<f32> = v.into();
            assert_eq!(
                [m.x, m.y, m.z].map(f32::to_bits),
                v.to_array().map(f32::to_bits)
            );
            let back: Vec3<f32> = m.into();
            assert_eq!(
                back.to_array().map(f32::to_bits),
                v.to_array().map(f32::to_bits)
            );
        }
        let p = mint::Point3 {
            x: 1.0f64,
            y: -2.0,
            z: 3.0,
        };
        assert_eq!(Vec3::from(p), Vec3::new(1.0, -2.0, 3.0));
    }

    #[test]
    fn rgb_maps_r_g_b_to_x_y_z() {
        let c = Rgb::new(0.25f64, 0.5, 1.0);
        let m: mint::Vector3<f64> = c.into();
        assert_eq!((m.x, m.y, m.z), (0.25, 0.5, 1.0));
        assert_eq!(Rgb::from(m), c);
    }
}

#[cfg(feature = "nalgebra")]
mod nalgebra {
    use nalgebra::{Point3, Scalar, Unit, Vector3};
    use phong::{Float, Rgb, Vec3, edge};

    fn each<T: Float + Scalar>() {
        let bits = |a: [T; 3]| a.map(Float::to_bits_u64);
        for v in edge::vectors::<T>() {
            let n: Vector3<T> = v.into();
            assert_eq!(bits([n.x, n.y, n.z]), bits(v.to_array()));
            assert_eq!(bits(Vec3::from(n).to_array()), bits(v.to_array()));
            let p: Point3<T> = v.into();
            assert_eq!(bits([p.x, p.y, p.z]), bits(v.to_array()));
            assert_eq!(bits(Vec3::from(p).to_array()), bits(v.to_array()));
            let c = Rgb::new(v.x, v.y, v.z);
            let g: Vector3<T> = c.into();
            assert_eq!(bits(Rgb::from(g).to_array()), bits(c.to_array()));
            // Unit: the same result as try_normalize, bit for bit, and back unchanged.
            match (Unit::<Vector3<T>>::try_from(v), v.try_normalize()) {
                (Ok(u), Ok(w)) => {
                    assert_eq!(bits(Vec3::from(u).to_array()), bits(w.to_array()));
                    // Unit length against an f64 reference norm (7 ulps per component).
                    let len2: f64 = [u.x, u.y, u.z]
                        .iter()
                        .map(|c| c.to_f64() * c.to_f64())
                        .sum();
                    assert!(
                        (len2.sqrt() - 1.0).abs() < 16.0 * T::EPSILON.to_f64(),
                        "{v:?}"
                    );
                }
                // NaN components make the errors unequal under `==`: compare their messages.
                (Err(a), Err(b)) => assert_eq!(std::format!("{a}"), std::format!("{b}")),
                (a, b) => panic!("{v:?}: {a:?} vs {b:?}"),
            }
        }
        let v = Vector3::new(T::ONE, T::TWO, T::HALF);
        assert_eq!(Vec3::from(v), Vec3::new(T::ONE, T::TWO, T::HALF));
        assert_eq!(Rgb::from(v), Rgb::new(T::ONE, T::TWO, T::HALF));
        let y = Unit::new_unchecked(Vector3::new(T::ZERO, T::ONE, T::ZERO));
        assert_eq!(Vec3::from(y), Vec3::Y);
    }

    #[test]
    fn round_trips_bit_for_bit() {
        each::<f32>();
        each::<f64>();
    }
}
