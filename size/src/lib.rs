//! Shared by the size programs: a scene and a loop that shades normals read through
//! `core::hint::black_box`, so the optimiser can neither fold nor drop the shading.
#![no_std]
#![forbid(unsafe_code)]

use core::hint::black_box;
use phong::{Diffuse, DirectionalLight, Light, Material, Rgb, Shader, Specular, Vec3};

/// Builds a material and one sun from opaque values, shades 16 opaque normals with
/// `Shader<D, S>` (the geometry prepared once, as a renderer would) and hands every result to
/// `black_box`. Invalid values (never the case here) shade nothing.
pub fn run<D: Diffuse, S: Specular>() {
    let m = Material::<f32>::new(
        black_box([0.1; 3]),
        black_box([0.8, 0.3, 0.2]),
        black_box([0.5; 3]),
        black_box(40.0),
    );
    let sun = Light::new(
        black_box([0.1; 3]),
        black_box([1.0; 3]),
        black_box([1.0; 3]),
    )
    .and_then(|light| DirectionalLight::new(light, black_box([0.0f32, 0.6, 0.8])));
    let (Ok(m), Ok(sun)) = (m, sun) else { return };
    let m = m.for_lobe::<S>();
    let inc = Shader::<D, S>::prepare(sun.l(), black_box(Vec3::Z));
    for _ in 0..16 {
        let n: Vec3<f32> = black_box(Vec3::Z);
        let c: Rgb<f32> = Shader::<D, S>::shade(&m, &sun.light, &inc, n);
        black_box(c);
    }
}

/// Loops forever, for a panic.
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
