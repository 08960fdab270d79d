//! Shared by the size programs: a scene and a loop that shades normals read through
//! `core::hint::black_box`, so the optimiser can neither fold nor drop the shading.
#![no_std]
#![forbid(unsafe_code)]

use core::hint::black_box;
use phong::{
    Diffuse, DirectionalLight, Hit, InverseSquare, Light, Material, PointLight, Rgb, SceneLight,
    Shader, Specular, Vec3,
};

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

/// The sums over lights: [`Shader::shade_directional`] over two suns, [`Shader::shade_point`]
/// over two `1/d²` lamps and [`Shader::shade_lights`] over a mix of kinds (ambient, sun, lamp),
/// each for 16 opaque normals, from opaque values as in [`run`].
pub fn run_sums<D: Diffuse, S: Specular>() {
    let m = Material::<f32>::new(
        black_box([0.1; 3]),
        black_box([0.8, 0.3, 0.2]),
        black_box([0.5; 3]),
        black_box(40.0),
    );
    let light = Light::new(
        black_box([0.1; 3]),
        black_box([1.0; 3]),
        black_box([1.0; 3]),
    );
    let (Ok(m), Ok(light)) = (m, light) else {
        return;
    };
    let sun = |l: [f32; 3]| DirectionalLight::new(light, black_box(l));
    let lamp = |p: [f32; 3]| PointLight::new(light, black_box(p));
    let (Ok(s0), Ok(s1), Ok(p0), Ok(p1)) = (
        sun([0.0, 0.6, 0.8]),
        sun([0.6, 0.0, 0.8]),
        lamp([0.0, 2.0, 3.0]),
        lamp([1.0, -1.0, 2.0]),
    ) else {
        return;
    };
    let m = m.for_lobe::<S>();
    let suns = [s0, s1];
    let lamps = [
        p0.with_attenuation(InverseSquare),
        p1.with_attenuation(InverseSquare),
    ];
    let mix: [SceneLight<f32>; 3] = [light.ambient.into(), s0.into(), lamps[0].into()];
    let v = black_box(Vec3::Z);
    let p = black_box(Vec3::ZERO);
    for _ in 0..16 {
        let n: Vec3<f32> = black_box(Vec3::Z);
        black_box(Shader::<D, S>::shade_directional(&m, &suns, v, n));
        black_box(Shader::<D, S>::shade_point(&m, &lamps, v, p, n));
        let hit = Hit {
            point: p,
            normal: n,
            view: v,
        };
        black_box(Shader::<D, S>::shade_lights(&m, &mix, &hit));
    }
}

/// Loops forever, for a panic.
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
