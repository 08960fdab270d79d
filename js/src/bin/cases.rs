//! Native half of the JavaScript tests: evaluates shared cases natively and writes them into a
//! directory for `test/*.test.mjs`, every `f32` as its bit pattern. The inputs come from the
//! crate's edge lists (`phong::edge`) and from `phong-support`: its `Rng` for the random
//! scenes and its hand-derived full-model cases (`hand::models`).
//!
//! - `cases.json`: `pixels` (one `shadePixel` call each: model, tier, material, lights, view,
//!   normal, position, expected colour; point lights with and without falloff), `hand` (the
//!   hand-derived cases as such calls, at every tier of their model), `buffers` (one `shade`
//!   call over a whole buffer each), `reference` (the default tier, `faithful`, against the
//!   crate's free functions `phong::phong` and `phong::blinn_phong`), `falloffReference`
//!   (point lights of one falloff each against the crate's `Shader::shade_point` over
//!   `PointLight<f32, InverseSquare>` or `PointLight<f32, Gl<f32>>`; neither goes through this
//!   crate's `match`es), `factors` (`PointLight.falloffAt` at the edge distances) and `errors`
//!   (constructor arguments over `phong::edge::scalars` with the crate's error message, or
//!   `null` where the crate accepts them);
//! - `renders.json` and `render-*.rgb`: the demo page's picture (two spheres, see
//!   `demo/scene.js`, whose numbers [`DEMO`] repeats) at several settings, as 8-bit RGB.
//!
//! ```sh
//! cargo run --release --bin cases -- target/js-cases
//! ```

use phong::precision::Faithful;
use phong::{
    edge, BlinnPhong, Clamped, DirectionalLight, Gl, InverseSquare, Light, Material, Phong, Rgb,
    Shader, Vec3,
};
use phong_js::engine::{self, Falloff, Lights, Model, PointLight, Setup, Tier};
use phong_support::hand;
use phong_support::Rng;
use std::fmt::Write as _;
use std::path::Path;

/// A colour with channels uniform in `[0, hi)`, rounded to `f32`.
fn colour(rng: &mut Rng, hi: f64) -> [f32; 3] {
    [0.0; 3].map(|_| rng.uniform(0.0, hi))
}

/// A unit vector in `f32` (`phong-support`'s, normalised by `phong` itself).
fn unit(rng: &mut Rng) -> Vec3<f32> {
    rng.unit_vector::<f32>()
}

/// A point light's falloff as the JavaScript test passes it.
#[derive(Clone, Copy)]
enum FalloffArg {
    /// No fifth argument.
    Absent,
    /// A name: `"none"` or `"inverse-square"`.
    Name(&'static str),
    /// `{ constant, linear, quadratic }`.
    Gl([f32; 3]),
}

impl FalloffArg {
    fn falloff(self) -> Falloff {
        match self {
            FalloffArg::Absent => Falloff::None,
            FalloffArg::Name(n) => Falloff::parse(n).expect("falloff name"),
            FalloffArg::Gl([c, l, q]) => Falloff::gl(c, l, q).expect("valid falloff"),
        }
    }
    fn json(self) -> String {
        match self {
            FalloffArg::Absent => "null".into(),
            FalloffArg::Name(n) => quoted(n),
            FalloffArg::Gl(c) => bits(&c),
        }
    }
}

/// Any of the falloffs, each kind equally likely; GL coefficients sometimes 0.
fn random_falloff(rng: &mut Rng) -> FalloffArg {
    match rng.below(4) {
        0 => FalloffArg::Absent,
        1 => FalloffArg::Name(if rng.below(2) == 0 {
            "none"
        } else {
            "inverse-square"
        }),
        _ => {
            let mut k = [
                rng.uniform(0.0, 1.5),
                rng.uniform(0.0, 0.5),
                rng.uniform(0.0, 0.3),
            ];
            if rng.below(3) == 0 {
                k[rng.below(3)] = 0.0;
            }
            FalloffArg::Gl(k)
        }
    }
}

/// The JSON array of the bit patterns of `xs`.
fn bits(xs: &[f32]) -> String {
    let b: Vec<String> = xs.iter().map(|x| x.to_bits().to_string()).collect();
    format!("[{}]", b.join(","))
}

fn quoted(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

/// What JavaScript builds: the constructor arguments, kept as numbers.
#[derive(Clone)]
struct Scene {
    material: [f32; 10],
    directional: Vec<[f32; 12]>,
    point: Vec<([f32; 12], FalloffArg)>,
    view: [f32; 3],
}

impl Scene {
    fn material(&self) -> Material<f32> {
        let m = &self.material;
        Material::new(
            [m[0], m[1], m[2]],
            [m[3], m[4], m[5]],
            [m[6], m[7], m[8]],
            m[9],
        )
        .expect("valid material")
    }
    fn lights(&self) -> Lights {
        let light = |a: &[f32; 12]| {
            Light::new([a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]])
                .expect("valid light")
        };
        Lights {
            directional: self
                .directional
                .iter()
                .map(|a| DirectionalLight::new(light(a), [a[9], a[10], a[11]]).expect("direction"))
                .collect(),
            point: self
                .point
                .iter()
                .map(|(a, f)| PointLight {
                    point: phong::PointLight::new(light(a), [a[9], a[10], a[11]])
                        .expect("position"),
                    falloff: f.falloff(),
                })
                .collect(),
        }
    }
    fn v(&self) -> Vec3<f32> {
        engine::view(self.view).expect("valid view")
    }
    fn json(&self) -> String {
        let list = |ls: &[[f32; 12]]| {
            let v: Vec<String> = ls.iter().map(|l| bits(l)).collect();
            format!("[{}]", v.join(","))
        };
        let points: Vec<String> = self
            .point
            .iter()
            .map(|(l, f)| format!("{{\"args\":{},\"falloff\":{}}}", bits(l), f.json()))
            .collect();
        format!(
            "\"material\":{},\"directional\":{},\"point\":[{}],\"view\":{}",
            bits(&self.material),
            list(&self.directional),
            points.join(","),
            bits(&self.view)
        )
    }
}

fn random_light(rng: &mut Rng, towards: Vec3<f32>) -> [f32; 12] {
    let (a, d, s) = (colour(rng, 0.5), colour(rng, 2.0), colour(rng, 2.0));
    let t = towards.to_array();
    [
        a[0], a[1], a[2], d[0], d[1], d[2], s[0], s[1], s[2], t[0], t[1], t[2],
    ]
}

fn random_scene(rng: &mut Rng, point_lights: bool) -> Scene {
    let (a, d, s) = (colour(rng, 1.0), colour(rng, 1.0), colour(rng, 1.0));
    let alpha = match rng.below(4) {
        0 => rng.uniform(0.0, 10.0),
        1 => rng.uniform(0.0, 200.0),
        _ => rng.uniform(0.0, 5000.0),
    };
    let dirs = rng.below(3);
    let points = if point_lights { rng.below(3) } else { 0 };
    Scene {
        material: [a[0], a[1], a[2], d[0], d[1], d[2], s[0], s[1], s[2], alpha],
        directional: (0..dirs)
            .map(|_| {
                let l = unit(rng);
                random_light(rng, l)
            })
            .collect(),
        point: (0..points)
            .map(|_| {
                let p = unit(rng) * rng.uniform(1.0, 5.0);
                (random_light(rng, p), random_falloff(rng))
            })
            .collect(),
        view: (unit(rng) * rng.uniform(0.5, 3.0)).to_array(),
    }
}

fn setups() -> impl Iterator<Item = Setup> {
    Model::ALL
        .iter()
        .flat_map(|&model| Tier::ALL.iter().map(move |&tier| Setup { model, tier }))
}

fn setup_json(s: Setup) -> String {
    format!(
        "\"model\":\"{}\",\"tier\":\"{}\"",
        s.model.name(),
        s.tier.name()
    )
}

/// One `shadePixel` call with the colour the engine gives natively.
fn pixel(s: Setup, scene: &Scene, n: Vec3<f32>, p: Option<Vec3<f32>>, extra: &str) -> String {
    let c = s
        .shade_pixel(&scene.material(), &scene.lights(), scene.v(), n, p)
        .expect("shading");
    pixel_json(setup_json(s), scene, n, p, c, extra)
}

fn pixel_json(
    setup: String,
    scene: &Scene,
    n: Vec3<f32>,
    p: Option<Vec3<f32>>,
    c: Rgb<f32>,
    extra: &str,
) -> String {
    let p = p.map_or("null".to_string(), |p| bits(&p.to_array()));
    format!(
        "{{{setup},{},\"normal\":{},\"position\":{p},\"expected\":{}{extra}}}",
        scene.json(),
        bits(&n.to_array()),
        bits(&c.to_array())
    )
}

fn pixels(rng: &mut Rng) -> Vec<String> {
    let mut out = Vec::new();
    let mut push = |s: Setup, scene: &Scene, n: Vec3<f32>, p: Option<Vec3<f32>>| {
        out.push(pixel(s, scene, n, p, ""));
    };
    for s in setups() {
        // The unit configurations at every edge exponent, one white light along `l`.
        for c in edge::configs::<f32>() {
            for alpha in edge::exponents::<f32>() {
                let mut light = [1.0; 12];
                light[..3].copy_from_slice(&[0.1; 3]);
                light[9..].copy_from_slice(&c.l.to_array());
                let scene = Scene {
                    material: [0.1, 0.1, 0.1, 0.6, 0.3, 0.2, 0.4, 0.4, 0.4, alpha],
                    directional: vec![light],
                    point: vec![],
                    view: c.v.to_array(),
                };
                if DirectionalLight::new(Light::<f32>::white(1.0).unwrap(), c.l).is_ok()
                    && c.v.try_normalize().is_ok()
                {
                    push(s, &scene, c.n, None);
                }
            }
        }
        // Every edge vector as the normal and as the position, under random scenes.
        for n in edge::vectors::<f32>() {
            let scene = random_scene(rng, true);
            push(s, &scene, n, Some(unit(rng)));
            let scene = random_scene(rng, true);
            push(s, &scene, unit(rng), Some(n));
        }
        // Random scenes: up to two directional and two point lights.
        for _ in 0..150 {
            let scene = random_scene(rng, true);
            let p = unit(rng) * rng.uniform(0.5, 1.5);
            push(s, &scene, unit(rng), Some(p));
        }
    }
    out
}

fn buffers(rng: &mut Rng) -> Vec<String> {
    let mut out = Vec::new();
    for s in setups() {
        for with_points in [false, true] {
            let scene = loop {
                let sc = random_scene(rng, with_points);
                if !sc.directional.is_empty() && (sc.point.is_empty() != with_points) {
                    break sc;
                }
            };
            // 700 pixels: more than two of the engine's 256-pixel chunks.
            let count = 700;
            let normals: Vec<f32> = (0..count).flat_map(|_| unit(rng).to_array()).collect();
            let positions: Vec<f32> = (0..count)
                .flat_map(|_| (unit(rng) * rng.uniform(0.5, 2.0)).to_array())
                .collect();
            let mut colours = vec![0.0; 3 * count];
            s.shade_buffer(
                &scene.material(),
                &scene.lights(),
                scene.v(),
                &normals,
                Some(&positions),
                &mut colours,
            )
            .expect("shading");
            out.push(format!(
                "{{{},{},\"normals\":{},\"positions\":{},\"expected\":{}}}",
                setup_json(s),
                scene.json(),
                bits(&normals),
                bits(&positions),
                bits(&colours)
            ));
        }
    }
    out
}

/// The constructor arguments of a light (`La`, `Ld`, `Ls`, then `towards`).
fn light_args(light: &Light<f32>, towards: Vec3<f32>) -> [f32; 12] {
    let mut a = [0.0; 12];
    for (k, c) in [light.ambient, light.diffuse, light.specular]
        .into_iter()
        .map(|i| i.rgb().to_array())
        .chain([towards.to_array()])
        .enumerate()
    {
        a[3 * k..3 * k + 3].copy_from_slice(&c);
    }
    a
}

/// `phong-support`'s hand-derived full-model cases as `shadePixel` calls: one directional
/// light towards `l` (unit as given, so the light's normalisation keeps it), at every tier of
/// the case's model; JavaScript must give the native bits. (At the default tier the engine's
/// unit test `hand_derived_models_hold_through_the_engine` checks them against the derived
/// values.)
fn hand_cases() -> Vec<String> {
    let mut out = Vec::new();
    for c in hand::models::<f32>() {
        let model = match c.model {
            hand::Model::Phong => Model::Phong,
            hand::Model::BlinnPhong => Model::BlinnPhong,
            hand::Model::TwoSidedPhong => continue, // not offered in JavaScript
        };
        let m = &c.material;
        let mut material = [0.0; 10];
        for (k, r) in [m.ambient, m.diffuse, m.specular].into_iter().enumerate() {
            material[3 * k..3 * k + 3].copy_from_slice(&r.rgb().to_array());
        }
        material[9] = m.lobe.get();
        let scene = Scene {
            material,
            directional: vec![light_args(&c.light, c.l)],
            point: vec![],
            view: c.v.to_array(),
        };
        assert_eq!(scene.lights().directional[0].l(), c.l, "{}", c.name);
        for &tier in Tier::ALL {
            let s = Setup { model, tier };
            let got = s
                .shade_pixel(&scene.material(), &scene.lights(), scene.v(), c.n, None)
                .expect("shading");
            out.push(pixel_json(
                setup_json(s),
                &scene,
                c.n,
                None,
                got,
                &format!(",\"name\":{}", quoted(c.name)),
            ));
        }
    }
    out
}

/// Point lights of one falloff kind (one or two of them) at the default tier, against the
/// crate's `Shader::shade_point` over its typed lights (`PointLight<f32, InverseSquare>`,
/// `PointLight<f32, Gl<f32>>`), not through the engine.
fn falloff_reference(rng: &mut Rng) -> Vec<String> {
    fn sum<S: phong::Specular>(scene: &Scene, p: Vec3<f32>, n: Vec3<f32>) -> Rgb<f32> {
        type M<S> = Shader<Clamped, S>;
        let (m, v, lights) = (scene.material().for_lobe::<S>(), scene.v(), scene.lights());
        let point = |l: &PointLight| l.point;
        match lights.point[0].falloff {
            Falloff::InverseSquare => {
                let typed: Vec<_> = lights
                    .point
                    .iter()
                    .map(|l| point(l).with_attenuation(InverseSquare))
                    .collect();
                M::<S>::shade_point(&m, &typed, v, p, n)
            }
            Falloff::Gl(_) => {
                let typed: Vec<phong::PointLight<f32, Gl<f32>>> = lights
                    .point
                    .iter()
                    .map(|l| match l.falloff {
                        Falloff::Gl(g) => point(l).with_attenuation(g),
                        _ => unreachable!("one kind per scene"),
                    })
                    .collect();
                M::<S>::shade_point(&m, &typed, v, p, n)
            }
            Falloff::None => unreachable!("a falloff per scene"),
        }
    }
    let mut out = Vec::new();
    for k in 0..400 {
        let mut scene = random_scene(rng, false);
        scene.directional.clear();
        let gl = k % 2 == 1;
        scene.point = (0..1 + rng.below(2))
            .map(|_| {
                let at = unit(rng) * rng.uniform(0.5, 4.0);
                let f = if gl {
                    FalloffArg::Gl([
                        rng.uniform(0.0, 1.5),
                        rng.uniform(0.0, 0.5),
                        rng.uniform(0.0, 0.3),
                    ])
                } else {
                    FalloffArg::Name("inverse-square")
                };
                (random_light(rng, at), f)
            })
            .collect();
        let (n, p) = (unit(rng), unit(rng) * rng.uniform(0.0, 1.0));
        for (model, c) in [
            (Model::Phong, sum::<Phong<Faithful>>(&scene, p, n)),
            (Model::BlinnPhong, sum::<BlinnPhong<Faithful>>(&scene, p, n)),
        ] {
            let s = Setup {
                model,
                tier: Tier::Faithful,
            };
            out.push(pixel_json(setup_json(s), &scene, n, Some(p), c, ""));
        }
    }
    out
}

/// `PointLight.falloffAt(d)` for each kind of falloff at every edge scalar (negative, NaN and
/// infinite ones too: the factor is total), with the crate's `Attenuation::factor`.
fn factors() -> Vec<String> {
    use phong::Attenuation;
    type Factor = fn(f32) -> f32;
    let kinds: [(FalloffArg, Factor); 5] = [
        (FalloffArg::Absent, |d| phong::NoFalloff.factor(d)),
        (FalloffArg::Name("inverse-square"), |d| {
            InverseSquare.factor(d)
        }),
        (FalloffArg::Gl([1.0, 0.09, 0.032]), |d| {
            Gl::new(1.0, 0.09, 0.032).unwrap().factor(d)
        }),
        (FalloffArg::Gl([0.0, 0.0, 0.0]), |d| {
            Gl::new(0.0, 0.0, 0.0).unwrap().factor(d)
        }),
        (FalloffArg::Gl([0.0, 2.0, 0.0]), |d| {
            Gl::new(0.0, 2.0, 0.0).unwrap().factor(d)
        }),
    ];
    let mut out = Vec::new();
    for (f, factor) in kinds {
        for d in edge::scalars::<f32>() {
            out.push(format!(
                "{{\"falloff\":{},\"distance\":{},\"expected\":{}}}",
                f.json(),
                d.to_bits(),
                factor(d).to_bits()
            ));
        }
    }
    out
}

/// The default tier (`Faithful`) against `phong::phong` and `phong::blinn_phong` directly.
fn reference(rng: &mut Rng) -> Vec<String> {
    let mut out = Vec::new();
    for _ in 0..300 {
        let mut scene = random_scene(rng, false);
        let l = unit(rng);
        scene.directional = vec![random_light(rng, l)];
        let (m, lights, v, n) = (scene.material(), scene.lights(), scene.v(), unit(rng));
        let sun = lights.directional[0];
        for (model, f) in [
            (Model::Phong, phong::phong::<f32> as fn(_, _, _, _, _) -> _),
            (Model::BlinnPhong, phong::blinn_phong::<f32>),
        ] {
            let c = f(&m, &sun.light, n, sun.l(), v);
            out.push(format!(
                "{{\"model\":\"{}\",\"tier\":\"faithful\",{},\"normal\":{},\"position\":null,\"expected\":{}}}",
                model.name(),
                scene.json(),
                bits(&n.to_array()),
                bits(&c.to_array())
            ));
        }
    }
    out
}

/// Constructor arguments over the edge scalars, with the crate's message (or `null`).
fn errors() -> Vec<String> {
    let mut out = Vec::new();
    let message =
        |r: Result<(), phong::Error>| r.err().map_or("null".into(), |e| quoted(&e.to_string()));
    let mut push =
        |class: &str, args: &[[f32; 3]], extra: Option<f32>, r: Result<(), phong::Error>| {
            let a: Vec<String> = args.iter().map(|a| bits(a)).collect();
            let extra = extra.map_or("null".into(), |x| x.to_bits().to_string());
            out.push(format!(
                "{{\"class\":\"{class}\",\"args\":[{}],\"exponent\":{extra},\"message\":{}}}",
                a.join(","),
                message(r)
            ));
        };
    let ok = [0.5f32; 3];
    for s in edge::scalars::<f32>() {
        let bad = [0.5, s, 0.5];
        for k in 0..3 {
            let mut args = [ok; 3];
            args[k] = bad;
            push(
                "Material",
                &args,
                Some(10.0),
                Material::new(args[0], args[1], args[2], 10.0).map(|_| ()),
            );
        }
        push(
            "Material",
            &[ok; 3],
            Some(s),
            Material::new(ok, ok, ok, s).map(|_| ()),
        );
        for k in 0..3 {
            let mut args = [ok, ok, ok, [0.0, 0.0, 1.0]];
            args[k] = bad;
            let light = Light::new(args[0], args[1], args[2]);
            push(
                "DirectionalLight",
                &args,
                None,
                light
                    .and_then(|l| DirectionalLight::new(l, args[3]))
                    .map(|_| ()),
            );
            push(
                "PointLight",
                &args,
                None,
                light
                    .and_then(|l| phong::PointLight::new(l, args[3]))
                    .map(|_| ()),
            );
        }
        for k in [[s, 0.0, 0.0], [1.0, s, 0.0], [1.0, 0.5, s], [s, s, s]] {
            push("Falloff", &[k], None, Gl::new(k[0], k[1], k[2]).map(|_| ()));
        }
        for place in [[s, 0.0, 0.0], [s, s, s], [0.0, 1.0, s]] {
            let args = [ok, ok, ok, place];
            let light = Light::new(ok, ok, ok).expect("valid light");
            push(
                "DirectionalLight",
                &args,
                None,
                DirectionalLight::new(light, place).map(|_| ()),
            );
            push(
                "PointLight",
                &args,
                None,
                phong::PointLight::new(light, place).map(|_| ()),
            );
        }
    }
    out
}

/// The demo page's picture, as `demo/scene.js` describes it.
struct Demo {
    px: usize,
    background: f64,
    ambient: [f32; 3],
    diffuse: [f32; 3],
    specular: [f32; 3],
    light: [[f32; 3]; 3],
    towards_sun: [f32; 3],
    bulb: [f32; 3],
    view: [f32; 3],
}

/// The numbers of `demo/scene.js`.
const DEMO: Demo = Demo {
    px: 160,
    background: 0.12,
    ambient: [0.8, 0.15, 0.1],
    diffuse: [0.8, 0.15, 0.1],
    specular: [0.6, 0.6, 0.6],
    light: [[0.25; 3], [1.0; 3], [1.0; 3]],
    towards_sun: [-1.0, 1.0, 1.0],
    bulb: [-1.5, 1.5, 2.0],
    view: [0.0, 0.0, 1.0],
};

/// The unit sphere's normal at the centre of pixel (`row`, `col`) of a `px`-wide panel, as
/// `demo/scene.js` computes it (in `f64`, then rounded to `f32`), or `None` off the sphere.
fn sphere_normal(px: usize, row: usize, col: usize) -> Option<[f32; 3]> {
    let scale = 2.0 / px as f64 / 0.92;
    let half = px as f64 / 2.0;
    let x = (col as f64 + 0.5 - half) * scale;
    let y = (half - row as f64 - 0.5) * scale;
    let r2 = x * x + y * y;
    (r2 < 1.0).then(|| [x as f32, y as f32, (1.0 - r2).sqrt() as f32])
}

fn to_u8(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The demo's two panels side by side (left: the directional light, right: the point light,
/// the sphere's surface points being its normals), 8-bit RGB, row-major.
fn render(s: Setup, alpha: f32) -> Vec<u8> {
    let d = &DEMO;
    let m = Material::new(d.ambient, d.diffuse, d.specular, alpha).expect("material");
    let light = Light::new(d.light[0], d.light[1], d.light[2]).expect("light");
    let v = engine::view(d.view).expect("view");
    let sun = Lights {
        directional: vec![DirectionalLight::new(light, d.towards_sun).expect("sun")],
        point: vec![],
    };
    let bulb = Lights {
        directional: vec![],
        point: vec![PointLight {
            point: phong::PointLight::new(light, d.bulb).expect("bulb"),
            falloff: Falloff::None,
        }],
    };
    let (w, h) = (2 * d.px, d.px);
    let mut img = vec![to_u8(d.background); 3 * w * h];
    for (panel, lights) in [sun, bulb].iter().enumerate() {
        let mut at = Vec::new();
        let mut normals = Vec::new();
        for row in 0..d.px {
            for col in 0..d.px {
                if let Some(n) = sphere_normal(d.px, row, col) {
                    at.push(row * w + panel * d.px + col);
                    normals.extend_from_slice(&n);
                }
            }
        }
        let mut rgb = vec![0.0; normals.len()];
        s.shade_buffer(&m, lights, v, &normals, Some(&normals), &mut rgb)
            .expect("shading");
        for (k, &i) in at.iter().enumerate() {
            for c in 0..3 {
                img[3 * i + c] = to_u8(f64::from(rgb[3 * k + c]));
            }
        }
    }
    img
}

fn renders(dir: &Path) -> std::io::Result<String> {
    let mut settings: Vec<(Setup, f32)> = setups().map(|s| (s, 100.0)).collect();
    for alpha in [0.0, 1.0, 10.0, 10_000.0] {
        settings.push((
            Setup {
                model: Model::BlinnPhong,
                tier: Tier::Fast,
            },
            alpha,
        ));
    }
    let mut list = Vec::new();
    for (s, alpha) in settings {
        let file = format!("render-{}-{}-{alpha}.rgb", s.model.name(), s.tier.name());
        std::fs::write(dir.join(&file), render(s, alpha))?;
        list.push(format!(
            "{{{},\"exponent\":{alpha},\"width\":{},\"height\":{},\"file\":\"{file}\"}}",
            setup_json(s),
            2 * DEMO.px,
            DEMO.px
        ));
    }
    Ok(format!("[\n{}\n]\n", list.join(",\n")))
}

fn main() -> std::io::Result<()> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/js-cases".into());
    let dir = Path::new(&dir);
    std::fs::create_dir_all(dir)?;
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    let sections = [
        ("pixels", pixels(&mut rng)),
        ("hand", hand_cases()),
        ("buffers", buffers(&mut rng)),
        ("reference", reference(&mut rng)),
        ("falloffReference", falloff_reference(&mut rng)),
        ("factors", factors()),
        ("errors", errors()),
    ];
    let mut json = String::from("{\n");
    for (k, (name, items)) in sections.iter().enumerate() {
        let sep = if k + 1 < sections.len() { "," } else { "" };
        writeln!(json, "\"{name}\":[\n{}\n]{sep}", items.join(",\n")).expect("String");
        eprintln!("{name}: {} cases", items.len());
    }
    json.push_str("}\n");
    std::fs::write(dir.join("cases.json"), json)?;
    std::fs::write(dir.join("renders.json"), renders(dir)?)?;
    eprintln!("wrote {}", dir.display());
    Ok(())
}
