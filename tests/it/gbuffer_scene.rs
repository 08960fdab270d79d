//! The G-buffer pass of a whole scene (`Shader::shade_lights_gbuffer`): bit for bit the
//! per-kind passes of each light summed in order, and the per-hit call per pixel where that is
//! bit-equal to them; the per-pixel ambient, the coverage mask, the add mode and the lengths.
//! Small frames (a few chunks), so that the debug build stays quick.

#![allow(clippy::needless_range_loop)] // pixel `i` indexes several buffers at once

use phong::batch::{Channels, Colours, Components, GBuffer, Mode, Orthographic, Perspective};
use phong::batch::{Shadowed, View};
use phong::precision::Fast;
use phong::{
    BlinnPhong, Clamped, DirectionalLight, Float, Gl, Hit, Intensity, InverseSquare, Light,
    Material, Phong, PointLight, Reflectance, Rgb, SceneLight, Shader, Spot, TwoSided, Vec3,
    invariants,
};

/// Pixels: not a multiple of any lane width, so the padded tail runs.
const LEN: usize = 75;

struct Frame<T> {
    p: [Vec<T>; 3],
    n: [Vec<T>; 3],
    texel: Vec<T>,
    vis: Vec<T>,
}

/// Positions on a plane in front of the lights, with one at a lamp, one NaN and one huge;
/// normals over the sphere (some facing away from every light); texels and shadow factors
/// from a ramp with out-of-range values among them.
fn frame<T: Float>() -> Frame<T> {
    let f = T::from_f64;
    let mut p: Vec<Vec3<T>> = (0..LEN)
        .map(|i| {
            let (x, y) = ((i % 9) as f64 * 0.25 - 1.0, (i / 9) as f64 * 0.25 - 1.0);
            Vec3::new(f(x), f(y), f(0.1 * x * y))
        })
        .collect();
    p[3] = Vec3::new(f(0.0), f(0.0), f(2.0)); // at the inverse-square lamp
    p[10] = Vec3::new(T::NAN, f(0.0), f(0.0));
    p[20] = Vec3::new(f(1e30), f(-1e30), f(0.0));
    let n: Vec<Vec3<T>> = (0..LEN)
        .map(|i| {
            let (t, q) = (i as f64 * 0.7, i as f64 * 0.11);
            Vec3::new(
                f(t.cos() * q.sin()),
                f(t.sin() * q.sin()),
                f(q.cos().abs().max(0.2) * if i % 7 == 6 { -1.0 } else { 1.0 }),
            )
            .normalize_or_zero()
        })
        .collect();
    let split = |a: &[Vec3<T>]| {
        [
            a.iter().map(|u| u.x).collect(),
            a.iter().map(|u| u.y).collect(),
            a.iter().map(|u| u.z).collect(),
        ]
    };
    let ramp = |k: usize, i: usize| f(((i * k) % 23) as f64 / 20.0 - 0.05);
    Frame {
        p: split(&p),
        n: split(&n),
        texel: (0..LEN + 8).map(|i| ramp(7, i)).collect(),
        vis: (0..LEN).map(|i| ramp(5, i)).collect(),
    }
}

fn scene<T: Float>() -> Vec<SceneLight<T>> {
    let f = T::from_f64;
    let light = |a: f64, d: f64| Light::new([f(a); 3], [f(d), f(0.8 * d), f(0.5 * d)], [f(d); 3]);
    let point = |d: f64, at: [f64; 3]| PointLight::new(light(0.05, d).unwrap(), at.map(f)).unwrap();
    vec![
        Intensity::new([f(0.1), f(0.2), f(0.3)]).unwrap().into(),
        DirectionalLight::new(light(0.1, 1.0).unwrap(), [0.3, 0.5, 1.0].map(f))
            .unwrap()
            .into(),
        point(4.0, [0.0, 0.0, 2.0])
            .with_attenuation(InverseSquare)
            .into(),
        point(0.5, [-2.0, 1.0, 0.5]).into(),
        point(2.0, [1.0, -1.0, 1.5])
            .with_attenuation(Gl::new(f(1.0), f(0.2), f(0.1)).unwrap())
            .into(),
        Spot::new(
            point(3.0, [0.0, 0.0, 2.5]).with_attenuation(InverseSquare),
            [0.0, 0.0, -1.0].map(f),
            f(0.3),
            f(0.6),
        )
        .unwrap()
        .into(),
        DirectionalLight::new(light(0.0, 0.7).unwrap(), [-1.0, 0.2, 0.4].map(f))
            .unwrap()
            .into(),
    ]
}

fn sat<T: Float>(x: T) -> T {
    if x <= T::MAX { x } else { T::MAX }
}

fn bits<T: Float>(r: &[Vec<T>; 3], i: usize) -> [u64; 3] {
    [r[0][i], r[1][i], r[2][i]].map(Float::to_bits_u64)
}

/// One light's part per pixel through its kind's own G-buffer pass, or (ambient, spot) the
/// per-hit call of it alone per pixel.
#[allow(clippy::too_many_arguments)]
fn part<D, S, T, V, Ra>(
    m: &Material<T>,
    light: &SceneLight<T>,
    view: V,
    g: &GBuffer<'_, T, Colours<'_, T>, Colours<'_, T>>,
    plane: Option<&[T]>,
    ra: Ra,
    hit: impl Fn(usize) -> Hit<T>,
) -> [Vec<T>; 3]
where
    D: phong::Diffuse,
    S: phong::Specular<Params<T> = phong::Exponent<T>>,
    T: Float,
    V: View<T>,
    Ra: Fn(usize) -> Material<T>,
{
    let mut o = [vec![T::NAN; LEN], vec![T::NAN; LEN], vec![T::NAN; LEN]];
    let [r, gr, b] = &mut o;
    let out = Channels::new(r, gr, b);
    let planes = [plane.unwrap_or(&[])];
    let gs = g.with_visibility(Shadowed::new(&planes));
    match (light, plane) {
        (SceneLight::Directional(d), None) => {
            Shader::<D, S>::shade_directional_gbuffer(m, &[*d], view, g, out);
        }
        (SceneLight::Directional(d), Some(_)) => {
            Shader::<D, S>::shade_directional_gbuffer(m, &[*d], view, &gs, out);
        }
        (SceneLight::Point(l), None) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, g, out);
        }
        (SceneLight::Point(l), Some(_)) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, &gs, out);
        }
        (SceneLight::PointInverseSquare(l), None) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, g, out);
        }
        (SceneLight::PointInverseSquare(l), Some(_)) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, &gs, out);
        }
        (SceneLight::PointGl(l), None) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, g, out);
        }
        (SceneLight::PointGl(l), Some(_)) => {
            Shader::<D, S>::shade_point_gbuffer(m, &[*l], view, &gs, out);
        }
        _ => {
            for i in 0..LEN {
                let c = match plane {
                    // A factor in {0, 1} is the per-hit call's hidden or visible light.
                    Some(pl) => {
                        Shader::<D, S>::shade_lights_visible(&ra(i), &[*light], &hit(i), |_, _| {
                            pl[i] >= T::HALF
                        })
                    }
                    None => Shader::<D, S>::shade_lights(&ra(i), &[*light], &hit(i)),
                };
                (o[0][i], o[1][i], o[2][i]) = (c.r, c.g, c.b);
            }
        }
    }
    o
}

/// The one call against each light's part summed in order (`Add` from a prefilled output as
/// well), with and without shadow factors, both views, and against the per-hit call.
fn one_call<D, S, T>()
where
    D: phong::Diffuse,
    S: phong::Specular<Params<T> = phong::Exponent<T>>,
    T: Float,
{
    let f = T::from_f64;
    let fr = frame::<T>();
    let lights = scene::<T>();
    let m = Material::new([f(0.3); 3], [0.7, 0.4, 0.2].map(f), [f(0.5); 3], f(40.0)).unwrap();
    let t = &fr.texel;
    let rd = Colours::new(&t[..], &t[1..], &t[2..]);
    let rs = Colours::new(&t[3..], &t[4..], &t[5..]);
    let pos = Components::new(&fr.p[0], &fr.p[1], &fr.p[2]);
    let nor = Components::new(&fr.n[0], &fr.n[1], &fr.n[2]);
    let g = GBuffer::new(pos, nor).with_diffuse(rd).with_specular(rs);
    // Shadow factors 0 or 1 (so the per-hit call's test can stand for them), one plane per
    // light; the ambient light's plane is not read.
    let vis01: Vec<T> = fr
        .vis
        .iter()
        .map(|&v| if v >= T::HALF { T::ONE } else { T::ZERO })
        .collect();
    let planes: Vec<&[T]> = lights.iter().map(|_| &vis01[..]).collect();
    let pixel = |i: usize| Material {
        ambient: m.ambient,
        diffuse: Reflectance::saturating(Rgb::new(t[i], t[i + 1], t[i + 2])),
        specular: Reflectance::saturating(Rgb::new(t[i + 3], t[i + 4], t[i + 5])),
        lobe: m.lobe,
    };
    let eye = Perspective::new([f(0.0), f(0.5), f(4.0)]);
    let ortho = Orthographic::new(Vec3::new(T::ZERO, f(0.6), f(0.8)));
    let prefill = |i: usize| f(0.01 * (i % 5) as f64);
    for persp in [false, true] {
        for shadowed in [false, true] {
            for mode in [Mode::Overwrite, Mode::Add] {
                let mut o = [0, 1, 2].map(|c| (0..LEN).map(|i| prefill(i + c)).collect::<Vec<T>>());
                let [r, gr, b] = &mut o;
                let out = Channels::new(r, gr, b);
                let gs = g.with_visibility(Shadowed::new(&planes));
                let got = match (persp, shadowed) {
                    (true, true) => {
                        Shader::<D, S>::shade_lights_gbuffer(&m, &lights, eye, &gs, out, mode)
                    }
                    (true, false) => {
                        Shader::<D, S>::shade_lights_gbuffer(&m, &lights, eye, &g, out, mode)
                    }
                    (false, true) => {
                        Shader::<D, S>::shade_lights_gbuffer(&m, &lights, ortho, &gs, out, mode)
                    }
                    (false, false) => {
                        Shader::<D, S>::shade_lights_gbuffer(&m, &lights, ortho, &g, out, mode)
                    }
                };
                assert_eq!(got, LEN);
                let v = |i: usize| {
                    let p = Vec3::new(fr.p[0][i], fr.p[1][i], fr.p[2][i]);
                    if persp { eye.v_at(p) } else { ortho.v }
                };
                let hit = |i: usize| Hit {
                    point: Vec3::new(fr.p[0][i], fr.p[1][i], fr.p[2][i]),
                    normal: Vec3::new(fr.n[0][i], fr.n[1][i], fr.n[2][i]),
                    view: v(i),
                };
                // Each light's part, summed in order.
                let mut want = [0, 1, 2].map(|c| {
                    (0..LEN)
                        .map(|i| {
                            if mode == Mode::Add {
                                prefill(i + c)
                            } else {
                                T::ZERO
                            }
                        })
                        .collect::<Vec<T>>()
                });
                for light in &lights {
                    let plane = shadowed.then_some(&vis01[..]);
                    let p = if persp {
                        part::<D, S, T, _, _>(&m, light, eye, &g, plane, pixel, hit)
                    } else {
                        part::<D, S, T, _, _>(&m, light, ortho, &g, plane, pixel, hit)
                    };
                    for c in 0..3 {
                        for i in 0..LEN {
                            want[c][i] = sat(want[c][i] + p[c][i]);
                        }
                    }
                }
                for i in 0..LEN {
                    assert_eq!(
                        bits(&o, i),
                        bits(&want, i),
                        "pixel {i}, perspective {persp}, shadowed {shadowed}, {mode:?}"
                    );
                    invariants::energy_is_valid(Rgb::new(o[0][i], o[1][i], o[2][i])).unwrap();
                }
                // The per-hit call per pixel, where the point passes are its bits.
                if mode == Mode::Overwrite && !S::FAST_GEOMETRY {
                    for i in 0..LEN {
                        let c = if shadowed {
                            Shader::<D, S>::shade_lights_visible(
                                &pixel(i),
                                &lights,
                                &hit(i),
                                |_, _| vis01[i] == T::ONE,
                            )
                        } else {
                            Shader::<D, S>::shade_lights(&pixel(i), &lights, &hit(i))
                        };
                        assert_eq!(
                            bits(&o, i),
                            [c.r, c.g, c.b].map(Float::to_bits_u64),
                            "pixel {i} against shade_lights, perspective {persp}, shadowed {shadowed}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_one_call_is_the_per_kind_passes_summed_f32() {
    one_call::<Clamped, BlinnPhong, f32>();
    one_call::<Clamped, BlinnPhong<Fast>, f32>();
    one_call::<TwoSided, Phong, f32>();
}

#[test]
fn the_one_call_is_the_per_kind_passes_summed_f64() {
    one_call::<Clamped, BlinnPhong, f64>();
    one_call::<TwoSided, Phong<Fast>, f64>();
}

/// The per-pixel ambient: `Ra` per pixel in every light's ambient part (the per-hit call with
/// that `Ra`, bit for bit), and `Ra = Rd` with the albedo form.
#[test]
fn a_per_pixel_ambient_is_each_lights_ambient_reflectance() {
    let fr = frame::<f32>();
    let lights = scene::<f32>();
    let m = Material::new([0.3; 3], [0.7, 0.4, 0.2], [0.5; 3], 40.0).unwrap();
    let t = &fr.texel;
    let rd = Colours::new(&t[..], &t[1..], &t[2..]);
    let ra = Colours::new(&t[6..], &t[7..], &t[8..]);
    let pos = Components::new(&fr.p[0], &fr.p[1], &fr.p[2]);
    let nor = Components::new(&fr.n[0], &fr.n[1], &fr.n[2]);
    let g = GBuffer::new(pos, nor).with_diffuse(rd);
    let eye = Perspective::new([0.0, 0.5, 4.0]);
    for albedo in [false, true] {
        let mut o = [vec![0.0f32; LEN], vec![0.0; LEN], vec![0.0; LEN]];
        let [r, gr, b] = &mut o;
        let out = Channels::new(r, gr, b);
        if albedo {
            let ga = g.with_albedo_ambient();
            Shader::<Clamped, BlinnPhong>::shade_lights_gbuffer(
                &m,
                &lights,
                eye,
                &ga,
                out,
                Mode::Overwrite,
            );
        } else {
            let ga = g.with_ambient(ra);
            Shader::<Clamped, BlinnPhong>::shade_lights_gbuffer(
                &m,
                &lights,
                eye,
                &ga,
                out,
                Mode::Overwrite,
            );
        }
        for i in 0..LEN {
            let diffuse = Reflectance::saturating(Rgb::new(t[i], t[i + 1], t[i + 2]));
            let ambient = if albedo {
                diffuse
            } else {
                Reflectance::saturating(Rgb::new(t[i + 6], t[i + 7], t[i + 8]))
            };
            let mi = Material {
                ambient,
                diffuse,
                ..m
            };
            let p = Vec3::new(fr.p[0][i], fr.p[1][i], fr.p[2][i]);
            let hit = Hit {
                point: p,
                normal: Vec3::new(fr.n[0][i], fr.n[1][i], fr.n[2][i]),
                view: eye.v_at(p),
            };
            let c = Shader::<Clamped, BlinnPhong>::shade_lights(&mi, &lights, &hit);
            assert_eq!(
                bits(&o, i),
                [c.r, c.g, c.b].map(Float::to_bits_u64),
                "pixel {i}, albedo {albedo}"
            );
        }
    }
}

/// Coverage: background pixels keep their output in both modes, covered ones are what the
/// unmasked pass gives them (chunks all background, all covered and mixed); with no lights the
/// covered pixels are black when overwritten and unchanged when added to.
#[test]
fn the_background_keeps_its_output() {
    let fr = frame::<f32>();
    let lights = scene::<f32>();
    let m = Material::new([0.3; 3], [0.7, 0.4, 0.2], [0.5; 3], 40.0).unwrap();
    let pos = Components::new(&fr.p[0], &fr.p[1], &fr.p[2]);
    let nor = Components::new(&fr.n[0], &fr.n[1], &fr.n[2]);
    let g = GBuffer::new(pos, nor);
    // The first 40 pixels background (whole chunks at every lane width), then a pattern.
    let covered: Vec<bool> = (0..LEN).map(|i| i >= 40 && i % 3 != 0).collect();
    let gm = g.with_coverage(&covered);
    let eye = Perspective::new([0.0, 0.5, 4.0]);
    let sky = |i: usize| 0.25 + i as f32 / 1000.0;
    type M = Shader;
    for mode in [Mode::Overwrite, Mode::Add] {
        for k in [0, 1, lights.len()] {
            let mut full = [0, 1, 2].map(|_| (0..LEN).map(sky).collect::<Vec<f32>>());
            let [r, gr, b] = &mut full;
            M::shade_lights_gbuffer(&m, &lights[..k], eye, &g, Channels::new(r, gr, b), mode);
            let mut o = [0, 1, 2].map(|_| (0..LEN).map(sky).collect::<Vec<f32>>());
            let [r, gr, b] = &mut o;
            M::shade_lights_gbuffer(&m, &lights[..k], eye, &gm, Channels::new(r, gr, b), mode);
            for i in 0..LEN {
                let want = if covered[i] {
                    bits(&full, i)
                } else {
                    [sky(i); 3].map(|x| x.to_bits_u64())
                };
                assert_eq!(bits(&o, i), want, "pixel {i}, {k} lights, {mode:?}");
            }
            if k == 0 {
                let want = if mode == Mode::Add { sky(41) } else { 0.0 };
                assert_eq!(o[0][41], want, "no lights, {mode:?}");
            }
        }
    }
}

/// Degenerate pixels (a NaN position, a huge one, one at a lamp) shade finite and
/// non-negative, and the shortest slice decides the length, the mask included, the rest of
/// the output untouched.
#[test]
fn degenerate_pixels_and_lengths() {
    let fr = frame::<f32>();
    let lights = scene::<f32>();
    let m = Material::new([0.3; 3], [0.7, 0.4, 0.2], [0.5; 3], 40.0).unwrap();
    let pos = Components::new(&fr.p[0], &fr.p[1], &fr.p[2]);
    let nor = Components::new(&fr.n[0], &fr.n[1], &fr.n[2]);
    let covered = vec![true; 33];
    let g = GBuffer::new(pos, nor).with_coverage(&covered);
    let mut o = [vec![-1.0f32; LEN], vec![-1.0; LEN], vec![-1.0; LEN]];
    let [r, gr, b] = &mut o;
    let eye = Perspective::new([0.0, 0.5, 4.0]);
    let n = Shader::<Clamped, BlinnPhong>::shade_lights_gbuffer(
        &m,
        &lights,
        eye,
        &g,
        Channels::new(r, gr, b),
        Mode::Overwrite,
    );
    assert_eq!(n, 33);
    for i in 0..LEN {
        let c = Rgb::new(o[0][i], o[1][i], o[2][i]);
        if i < 33 {
            invariants::energy_is_valid(c).unwrap();
        } else {
            assert_eq!(c, Rgb::new(-1.0, -1.0, -1.0), "pixel {i} past the mask");
        }
    }
    // The NaN position: every point and spot light's ambient part only, plus the suns' parts.
    assert!(o[0][10].is_finite() && o[0][10] >= 0.0);
}
