//! Every error message: the field it blames, the value in the type it was given in (shortest
//! round-trip form, scientific for subnormals and huge magnitudes), and for vectors which
//! vector and its three components. Expected messages are written out by hand.

use phong::{
    DirectionalLight, Error, ErrorValue, Exponent, Intensity, Light, Material, PointLight, Vec3,
};

fn msg(e: Error) -> String {
    e.to_string()
}

#[test]
fn f32_values_print_as_f32() {
    let e = Material::<f32>::new([0.1; 3], [1.1, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
    assert_eq!(msg(e), "diffuse reflectance (r) is 1.1, outside [0, 1]");
    let e = Material::<f32>::new([0.1; 3], [0.5; 3], [0.5, 0.5, -0.3], 10.0).unwrap_err();
    assert_eq!(msg(e), "specular reflectance (b) is -0.3, outside [0, 1]");
    let e = Exponent::new(-0.1f32).unwrap_err();
    assert_eq!(msg(e), "specular exponent is -0.1, but must be at least 0");
    let e = Intensity::new([0.0f32, -2.2, 0.0]).unwrap_err();
    assert_eq!(msg(e), "intensity (g) is -2.2, but must be at least 0");
}

#[test]
fn f64_values_print_as_f64() {
    let e = Material::<f64>::new([0.1; 3], [1.1, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
    assert_eq!(msg(e), "diffuse reflectance (r) is 1.1, outside [0, 1]");
    // The f32 nearest 1.1, handed over as an f64, prints as the f64 it is.
    let widened = f64::from(1.1f32);
    let e = Material::<f64>::new([0.1; 3], [widened, 0.5, 0.5], [0.5; 3], 10.0).unwrap_err();
    assert_eq!(
        msg(e),
        "diffuse reflectance (r) is 1.100000023841858, outside [0, 1]"
    );
}

#[test]
fn subnormals_and_huge_values_print_in_scientific_form() {
    let e = Exponent::new(-f64::from_bits(1)).unwrap_err();
    assert_eq!(
        msg(e),
        "specular exponent is -5e-324, but must be at least 0"
    );
    let e = Exponent::new(-f32::from_bits(1)).unwrap_err();
    assert_eq!(
        msg(e),
        "specular exponent is -1e-45, but must be at least 0"
    );
    let e = Light::<f64>::new([0.0; 3], [-2.2250738585072014e-308, 0.0, 0.0], [0.0; 3]);
    assert_eq!(
        msg(e.unwrap_err()),
        "diffuse intensity (r) is -2.2250738585072014e-308, but must be at least 0"
    );
    let e = Intensity::new([-f32::MAX, 0.0, 0.0]).unwrap_err();
    assert_eq!(
        msg(e),
        "intensity (r) is -3.4028235e38, but must be at least 0"
    );
    let e = Material::<f64>::new([1e300, 0.0, 0.0], [0.0; 3], [0.0; 3], 1.0).unwrap_err();
    assert_eq!(msg(e), "ambient reflectance (r) is 1e300, outside [0, 1]");
    // Ordinary magnitudes stay in positional form.
    let e = Material::<f64>::new([0.0; 3], [0.0; 3], [0.0; 3], -12345.5).unwrap_err();
    assert_eq!(
        msg(e),
        "specular exponent is -12345.5, but must be at least 0"
    );
}

#[test]
fn non_finite_values_are_named() {
    let e = Light::<f32>::new([0.0, f32::INFINITY, 0.0], [0.0; 3], [0.0; 3]).unwrap_err();
    assert_eq!(msg(e), "ambient intensity (g) is inf, but must be finite");
    let e = Exponent::new(f64::NAN).unwrap_err();
    assert_eq!(msg(e), "specular exponent is NaN, but must be finite");
    let e = Exponent::new(f32::NEG_INFINITY).unwrap_err();
    assert_eq!(msg(e), "specular exponent is -inf, but must be finite");
}

#[test]
fn light_white_blames_its_own_argument() {
    let e = Light::<f32>::white(-1.0).unwrap_err();
    assert_eq!(
        e,
        Error::NegativeIntensity {
            field: "white light intensity",
            value: ErrorValue::F32(-1.0)
        }
    );
    assert_eq!(
        msg(e),
        "white light intensity is -1, but must be at least 0"
    );
    let e = Light::<f64>::white(f64::INFINITY).unwrap_err();
    assert_eq!(msg(e), "white light intensity is inf, but must be finite");
    let w = Light::<f32>::white(0.5).unwrap();
    assert_eq!(w, Light::new([0.0; 3], [0.5; 3], [0.5; 3]).unwrap());
}

#[test]
fn vector_errors_say_which_vector_and_its_components() {
    let light = Light::<f32>::white(1.0).unwrap();
    let e = DirectionalLight::new(light, [0.0, -0.0, 0.0]).unwrap_err();
    assert_eq!(
        msg(e),
        "direction towards the directional light is (0, -0, 0), the zero vector, which has no direction"
    );
    let e = DirectionalLight::new(light, [1.1, f32::NAN, 0.0]).unwrap_err();
    match e {
        Error::NonFiniteVector {
            field,
            vector: [x, y, z],
        } => {
            assert_eq!(field, "direction towards the directional light");
            assert_eq!((x, z), (ErrorValue::F32(1.1), ErrorValue::F32(0.0)));
            assert!(matches!(y, ErrorValue::F32(y) if y.is_nan()));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        msg(e),
        "direction towards the directional light is (1.1, NaN, 0), but must be finite"
    );
    let e =
        PointLight::new(Light::<f64>::white(1.0).unwrap(), [0.0, 0.0, f64::INFINITY]).unwrap_err();
    assert_eq!(
        msg(e),
        "position of the point light is (0, 0, inf), but must be finite"
    );
    let e = Vec3::new(0.0f64, 0.0, 0.0).try_normalize().unwrap_err();
    assert_eq!(
        msg(e),
        "vector is (0, 0, 0), the zero vector, which has no direction"
    );
    let e = Vec3::new(1e-40f32, f32::INFINITY, 0.0)
        .try_normalize()
        .unwrap_err();
    assert_eq!(msg(e), "vector is (1e-40, inf, 0), but must be finite");
}

/// The printed number reads back as the same value of its own type, and is short: at most 9
/// significant digits and 17 characters for an `f32`, 17 digits and 25 characters for an `f64`
/// (shortest round-trip forms never need more digits; positional form is used only from `1e-5`
/// to `1e16`), over a sweep of bit patterns through every binade, subnormals included.
#[test]
fn printed_values_round_trip_in_their_own_type() {
    let digits = |s: &str| {
        let mantissa = s.split('e').next().unwrap();
        mantissa
            .trim_start_matches('-')
            .trim_start_matches(['0', '.'])
            .trim_end_matches(['0', '.'])
            .chars()
            .filter(char::is_ascii_digit)
            .count()
    };
    let mut bits = 1u32;
    while bits < 0x7f80_0000 {
        for x in [f32::from_bits(bits), -f32::from_bits(bits)] {
            let s = ErrorValue::F32(x).to_string();
            assert_eq!(s.parse::<f32>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(digits(&s) <= 9 && s.len() <= 17, "{x:e}: {s}");
        }
        bits += 12_345;
    }
    let mut bits = 1u64;
    while bits < 0x7ff0_0000_0000_0000 {
        for x in [f64::from_bits(bits), -f64::from_bits(bits)] {
            let s = ErrorValue::F64(x).to_string();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(digits(&s) <= 17 && s.len() <= 25, "{x:e}: {s}");
        }
        bits += 0x0000_3456_789a_bcdf;
    }
}
