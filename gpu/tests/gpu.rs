//! `phong::wgsl` run through `wgpu` compute shaders on the adapter present (lavapipe in CI),
//! against the crate's own `f32` functions, over the crate's edge lists (`phong::edge`) and
//! random cases (`CASES` per chunk): each result within the bound stated in doc/gpu.md (the
//! `BOUND_*` constants below), and every energy finite and `>= 0` (never NaN), zero where the
//! crate gives zero on degenerate input. `PHONG_GPU_REPORT=1` prints the measured errors.

use phong::precision::{Faithful, Fast, Integer, Pow, SchlickPow, SphericalGaussian};
use phong::{
    BlinnPhong, Clamped, Exponent, Gl, InverseSquare, Light, Material, Phong, PointLight, Shader,
    Specular, Spot, TwoSided, Vec3, edge, wgsl,
};
use phong_gpu::gpu;

/// Random cases per chunk (edge cases come on top).
const CASES: usize = 100_000;

// ---- The stated bounds (doc/gpu.md), each on `|gpu − cpu|/max(1, |cpu|)` (absolute below 1,
// relative above: lit colours under `1/d²` exceed 1). Measured on lavapipe (Mesa 22.3.6, LLVM
// 15.0.6) by `PHONG_GPU_REPORT=1 cargo test --test gpu -- --nocapture`: every chunk but the
// hardware `pow` and `exp2` gives the crate's bits (PHONG_GPU_EXACT=1 asserts it); the bounds
// below leave other adapters a few ulps of fused multiply-adds. ----

/// `reflect`, `halfway` components, for unit-range input (measured 0).
const BOUND_GEOMETRY: f64 = 1.0e-6;
/// `lambert`, `lambert_two_sided` (measured 0).
const BOUND_LAMBERT: f64 = 1.0e-6;
/// The `c^α` tiers against the crate's same tier (hardware against `Faithful`): hardware
/// measured 4.03e-2 (at `c = 1 − 2⁻²⁴`, `α = 10⁶`), the others 0.
const BOUND_POW: [(&str, f64); 5] = [
    ("hardware", 5.0e-2),
    ("fast", 1.0e-6),
    ("integer", 1.0e-6),
    ("spherical_gaussian", 1.0e-6),
    ("schlick", 1.0e-6),
];
/// Lobes and models per tier: hardware measured 4.03e-2 (lobes) and 3.68e-2 (models), at the
/// edge exponent `α = 10⁶`; 9.0e-4 where `α ≤ 10⁴` (random cases); the others 0.
const BOUND_SHADE: [(&str, f64); 5] = [
    ("hardware", 5.0e-2),
    ("fast", 1.0e-6),
    ("integer", 1.0e-6),
    ("spherical_gaussian", 1.0e-6),
    ("schlick", 1.0e-6),
];
/// The hardware `pow`'s relative error in units of `2⁻²³·max(1, α, |α·log2 c|)`, for normal
/// `c` in `(0, 1)` and results at least the smallest normal (measured 2.18).
const BOUND_HARDWARE_POW_PER_Y: f64 = 4.0;
/// The normalisation factors for `α ≤ 10⁶` (hardware `exp2` in Blinn-Phong's; measured 1.19e-7).
const BOUND_NORMALIZATION: f64 = 1.0e-6;
/// The normalised BRDFs at the hardware tier (measured 4.27e-2, at `α = 10⁶`).
const BOUND_BRDF: f64 = 5.0e-2;
/// `phong_towards` (direction, distance), the falloffs and the spot cone (measured 0).
const BOUND_LIGHTS: f64 = 1.0e-6;

fn bound(table: &[(&str, f64)], tier: &str) -> f64 {
    table.iter().find(|(t, _)| *t == tier).unwrap().1
}

fn report() -> bool {
    std::env::var_os("PHONG_GPU_REPORT").is_some()
}

/// xorshift64*.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let w = [
                self.next() * 2.0 - 1.0,
                self.next() * 2.0 - 1.0,
                self.next() * 2.0 - 1.0,
            ];
            let r = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
            if r > 0.1 && r <= 1.0 {
                return [w[0] / r, w[1] / r, w[2] / r];
            }
        }
    }
    fn v(&mut self) -> Vec3<f32> {
        let u = self.unit();
        Vec3::new(u[0] as f32, u[1] as f32, u[2] as f32)
    }
    /// A normal, a light in its hemisphere (mostly), and a viewer near the mirror direction
    /// (an angle log-uniform in [1e-4, 2] rad) half the time, uniform otherwise.
    fn config(&mut self) -> (Vec3<f32>, Vec3<f32>, Vec3<f32>) {
        let n = self.unit();
        let l = self.unit();
        let dot = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
        let r = [
            2.0 * dot * n[0] - l[0],
            2.0 * dot * n[1] - l[1],
            2.0 * dot * n[2] - l[2],
        ];
        let v = if self.next() < 0.5 {
            let t = 1e-4 * (2e4f64).powf(self.next());
            let w = self.unit();
            let p = [r[0] + t * w[0], r[1] + t * w[1], r[2] + t * w[2]];
            let q = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            [p[0] / q, p[1] / q, p[2] / q]
        } else {
            self.unit()
        };
        let f = |a: [f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
        (f(n), f(l), f(v))
    }
    /// An exponent log-uniform in [0.01, 1e4].
    fn alpha(&mut self) -> f32 {
        (0.01 * 1e6f64.powf(self.next())) as f32
    }
}

/// `x` and its neighbours one ulp down and up (NaN and the infinities as they are).
fn stepped(x: f32) -> [f32; 3] {
    [x.next_down(), x, x.next_up()]
}

impl Rng {
    /// A random rotation as a unit quaternion `(w, x, y, z)`.
    fn rotation(&mut self) -> [f64; 4] {
        loop {
            let q = [0; 4].map(|_| self.next() * 2.0 - 1.0);
            let r = (q.iter().map(|c| c * c).sum::<f64>()).sqrt();
            if r > 0.1 && r <= 1.0 {
                return q.map(|c| c / r);
            }
        }
    }
}

/// `u` rotated by `q`, in `f64`, rounded to `f32` (non-finite components as they come).
fn rotate(q: [f64; 4], u: Vec3<f32>) -> Vec3<f32> {
    let [w, x, y, z] = q;
    let m = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    let v = [f64::from(u.x), f64::from(u.y), f64::from(u.z)];
    let r = m.map(|row| (row[0] * v[0] + row[1] * v[1] + row[2] * v[2]) as f32);
    Vec3::new(r[0], r[1], r[2])
}

fn push3(out: &mut Vec<f32>, v: Vec3<f32>) {
    out.extend([v.x, v.y, v.z]);
}

/// The worst absolute error of a run and where it was, and the energy checks.
struct Measure {
    name: String,
    worst: f64,
    at: usize,
    rel_worst: f64,
    non_finite: usize,
    negative: usize,
    zero_mismatch: usize,
    worst_input: Vec<f32>,
    worst_pair: (f32, f32),
    /// Outputs whose bits differ from the crate's (NaN and NaN count as equal).
    differ: usize,
}

impl Measure {
    fn new(name: String) -> Self {
        Measure {
            name,
            worst: 0.0,
            at: 0,
            rel_worst: 0.0,
            non_finite: 0,
            negative: 0,
            zero_mismatch: 0,
            worst_input: Vec::new(),
            worst_pair: (0.0, 0.0),
            differ: 0,
        }
    }
    /// One output: `energy` outputs must be finite and `>= 0`, and 0 where the crate's is 0 on
    /// degenerate input (`degenerate`).
    fn add(&mut self, k: usize, x: &[f32], gpu: f32, cpu: f32, energy: bool, degenerate: bool) {
        if gpu.to_bits() != cpu.to_bits() && !(gpu.is_nan() && cpu.is_nan()) && !cpu.is_nan() {
            self.differ += 1;
        }
        if energy {
            if !gpu.is_finite() {
                self.non_finite += 1;
                return;
            }
            if gpu < 0.0 {
                self.negative += 1;
            }
            if degenerate && !cpu.is_nan() && (cpu == 0.0) != (gpu == 0.0) {
                self.zero_mismatch += 1;
            }
        }
        if !cpu.is_finite() || !gpu.is_finite() {
            return;
        }
        let e = (f64::from(gpu) - f64::from(cpu)).abs() / f64::from(cpu).abs().max(1.0);
        if e > self.worst {
            self.worst = e;
            self.at = k;
            self.worst_input = x.to_vec();
            self.worst_pair = (gpu, cpu);
        }
        if cpu.abs() >= 1e-3 {
            self.rel_worst = self.rel_worst.max(e / f64::from(cpu).abs());
        }
    }
    fn check(&self, bound: f64) {
        if report() {
            println!(
                "{:<44} max err {:.3e} (case {}), max rel (|ref| >= 1e-3) {:.3e}; non-finite {}, negative {}, zero mismatches {}, bits differ {}",
                self.name,
                self.worst,
                self.at,
                self.rel_worst,
                self.non_finite,
                self.negative,
                self.zero_mismatch,
                self.differ
            );
            if std::env::var_os("PHONG_GPU_WORST").is_some() {
                println!(
                    "    gpu {:?} cpu {:?} at {:?}",
                    self.worst_pair, self.worst_pair.1, self.worst_input
                );
            }
        }
        if std::env::var_os("PHONG_GPU_MEASURE").is_some() {
            return;
        }
        assert_eq!(self.non_finite, 0, "{}: NaN or infinite energy", self.name);
        // On an adapter that rounds as IEEE without contracting (lavapipe; the CI step sets
        // PHONG_GPU_EXACT=1), every chunk but the hardware `pow`/`exp2` gives the crate's bits.
        let hardware = self.name.contains("hardware") || self.name.starts_with("normalized");
        if std::env::var_os("PHONG_GPU_EXACT").is_some() && !hardware {
            assert_eq!(
                self.differ, 0,
                "{}: bits differ from the crate's",
                self.name
            );
        }
        assert_eq!(self.negative, 0, "{}: negative energy", self.name);
        assert!(
            self.worst <= bound,
            "{}: {:.3e} > bound {:.3e} at case {}",
            self.name,
            self.worst,
            bound,
            self.at
        );
    }
}

/// Runs `body` over `cases` (flat inputs, `inputs` per case) and compares each output with
/// `reference`; returns one measure per output group (`groups` names and widths).
#[allow(clippy::too_many_arguments)]
fn compare(
    library: &str,
    body: &str,
    input: &[f32],
    inputs: usize,
    groups: &[(&str, usize, bool)],
    degenerate: &dyn Fn(&[f32]) -> bool,
    reference: &dyn Fn(&[f32]) -> Vec<f32>,
    label: &str,
) -> Vec<Measure> {
    let outputs: usize = groups.iter().map(|g| g.1).sum();
    let got = gpu().run(library, body, input, inputs, outputs);
    let mut measures: Vec<Measure> = groups
        .iter()
        .map(|g| Measure::new(format!("{label} {}", g.0)))
        .collect();
    for (k, (x, g)) in input
        .chunks_exact(inputs)
        .zip(got.chunks_exact(outputs))
        .enumerate()
    {
        let want = reference(x);
        assert_eq!(want.len(), outputs);
        let deg = degenerate(x);
        let mut o = 0;
        for (m, group) in measures.iter_mut().zip(groups) {
            for _ in 0..group.1 {
                m.add(k, x, g[o], want[o], group.2, deg);
                o += 1;
            }
        }
    }
    measures
}

fn finite_unitish(v: &[f32]) -> bool {
    v.iter().all(|x| x.is_finite() && x.abs() <= 1.0)
}

fn any_non_finite(x: &[f32]) -> bool {
    x.iter().any(|v| !v.is_finite())
}

#[test]
fn adapter() {
    println!("adapter: {}", gpu().name);
}

#[test]
fn terms() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut input = Vec::new();
    // Edge lists: every pair of edge vectors, and every configuration.
    for a in edge::vectors::<f32>() {
        for b in edge::vectors::<f32>() {
            push3(&mut input, a);
            push3(&mut input, b);
        }
    }
    for c in edge::configs::<f32>() {
        push3(&mut input, c.l);
        push3(&mut input, c.v);
        push3(&mut input, c.n);
        push3(&mut input, c.l);
    }
    for _ in 0..CASES {
        push3(&mut input, rng.v());
        push3(&mut input, rng.v());
    }
    let body = "fn body(k: u32) {
        let a = v3(k * 6u); let b = v3(k * 6u + 3u);
        put3(k * 8u, reflect(a, b)); put3(k * 8u + 3u, halfway(a, b));
        put(k * 8u + 6u, lambert(a, b)); put(k * 8u + 7u, lambert_two_sided(a, b)); }";
    let v = |x: &[f32], i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    let ms = compare(
        wgsl::HARDWARE,
        body,
        &input,
        6,
        &[
            ("reflect", 3, false),
            ("halfway", 3, false),
            ("lambert", 2, true),
        ],
        &any_non_finite,
        &|x| {
            let (a, b) = (v(x, 0), v(x, 3));
            let r = phong::reflect(a, b);
            let h = phong::halfway(a, b);
            // reflect: the IEEE result, compared only for unit-range input (doc/gpu.md).
            let r = if finite_unitish(x) {
                [r.x, r.y, r.z]
            } else {
                [f32::NAN; 3]
            };
            vec![
                r[0],
                r[1],
                r[2],
                h.x,
                h.y,
                h.z,
                phong::lambert(a, b),
                phong::lambert_two_sided(a, b),
            ]
        },
        "terms",
    );
    ms[0].check(BOUND_GEOMETRY);
    ms[1].check(BOUND_GEOMETRY);
    ms[2].check(BOUND_LAMBERT);
    // halfway: the zero vector exactly where the crate's is (l = -v, non-finite, tiny sums).
    let got = gpu().run(wgsl::HARDWARE, body, &input, 6, 8);
    let mut mismatch = 0;
    for (x, g) in input.chunks_exact(6).zip(got.chunks_exact(8)) {
        let h = phong::halfway(v(x, 0), v(x, 3));
        let zero = h == Vec3::ZERO;
        let gzero = g[3] == 0.0 && g[4] == 0.0 && g[5] == 0.0;
        if zero != gzero {
            mismatch += 1;
        }
    }
    if report() {
        println!("halfway zero-vector mismatches: {mismatch}");
    }
    assert_eq!(mismatch, 0, "halfway's zero vector differs");
}

fn pow_reference(tier: &str, c: f32, alpha: f32) -> f32 {
    let a = Exponent::new(alpha).unwrap();
    match tier {
        "hardware" => Faithful::pow(c, a),
        "fast" => Fast::pow(c, a),
        "integer" => Integer::<8>::pow(c, a),
        "spherical_gaussian" => SphericalGaussian::pow(c, a),
        "schlick" => SchlickPow::pow(c, a),
        _ => unreachable!(),
    }
}

#[test]
fn tiers() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut input = Vec::new();
    // The edge scalars and exponents, each also one ulp up and down.
    for c in edge::scalars::<f32>().flat_map(stepped) {
        for a in edge::exponents::<f32>().flat_map(stepped) {
            if a >= 0.0 && a.is_finite() {
                input.extend([c, a]);
            }
        }
    }
    for _ in 0..CASES {
        // Cosines near 1 (1 - 10^-u) and uniform, exponents log-uniform.
        let c = if rng.next() < 0.5 {
            1.0 - 10f64.powf(-7.0 * rng.next())
        } else {
            rng.next()
        };
        input.extend([c as f32, rng.alpha()]);
    }
    let body = "fn body(k: u32) {
        let c = f(k * 2u); let a = f(k * 2u + 1u);
        put(k * 5u, phong_pow_hardware(c, a)); put(k * 5u + 1u, phong_pow_fast(c, a));
        put(k * 5u + 2u, phong_pow_integer(c, 8u)); put(k * 5u + 3u, phong_pow_spherical_gaussian(c, a));
        put(k * 5u + 4u, phong_pow_schlick(c, a)); }";
    let names = [
        "hardware",
        "fast",
        "integer",
        "spherical_gaussian",
        "schlick",
    ];
    let groups: Vec<(&str, usize, bool)> = names.iter().map(|n| (*n, 1, true)).collect();
    let ms = compare(
        wgsl::HARDWARE,
        body,
        &input,
        2,
        &groups,
        &|x| !x[0].is_finite() || x[0] <= 0.0 || x[0] >= 1.0,
        &|x| names.iter().map(|t| pow_reference(t, x[0], x[1])).collect(),
        "c^a",
    );
    for (m, t) in ms.iter().zip(names) {
        m.check(bound(&BOUND_POW, t));
    }
    // The hardware `pow`: its relative error against the crate's `Faithful` result, in units
    // of `2^-23·max(1, α, |y|)`, `y = α·log2 c` (`log2` near 1 errs absolutely, which `α`
    // amplifies; `exp2` relatively, growing with `|y|`),
    // where the result is at least the smallest normal.
    let got = gpu().run(wgsl::HARDWARE, body, &input, 2, 5);
    let mut worst = (0.0f64, 0.0f32, 0.0f32);
    for (x, g) in input.chunks_exact(2).zip(got.chunks_exact(5)) {
        let want = pow_reference("hardware", x[0], x[1]);
        if !(x[0] >= f32::MIN_POSITIVE && x[0] < 1.0)
            || want < f32::MIN_POSITIVE
            || !x[1].is_finite()
        {
            continue;
        }
        let y = f64::from(x[1]) * f64::from(x[0]).log2();
        let e = (f64::from(g[0]) - f64::from(want)).abs()
            / f64::from(want)
            / (f64::from(f32::EPSILON) * y.abs().max(f64::from(x[1])).max(1.0));
        if e > worst.0 {
            worst = (e, x[0], x[1]);
        }
    }
    if report() {
        println!(
            "c^a hardware: relative error {:.3} x 2^-23 x max(1, a, |a.log2 c|) at c = {:e}, a = {:e}",
            worst.0, worst.1, worst.2
        );
    }
    assert!(
        worst.0 <= BOUND_HARDWARE_POW_PER_Y,
        "hardware pow: {worst:?}"
    );
}

type Lib = (&'static str, String);

fn libraries() -> Vec<Lib> {
    wgsl::LIBRARIES
        .iter()
        .map(|&(t, s)| {
            let s = if t == "integer" {
                format!("const PHONG_INTEGER_N: u32 = 8u;\n{s}")
            } else {
                s.to_string()
            };
            (t, s)
        })
        .collect()
}

fn lobes_ref<P: Pow>(n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>, a: Exponent<f32>) -> [f32; 2] {
    [
        Phong::<P>::lobe(n, l, v, a),
        BlinnPhong::<P>::lobe(n, phong::halfway(l, v), a),
    ]
}

fn lobes_for(tier: &str, n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>, alpha: f32) -> [f32; 2] {
    let a = Exponent::new(alpha).unwrap();
    match tier {
        "hardware" => lobes_ref::<Faithful>(n, l, v, a),
        "fast" => lobes_ref::<Fast>(n, l, v, a),
        "integer" => lobes_ref::<Integer<8>>(n, l, v, a),
        "spherical_gaussian" => lobes_ref::<SphericalGaussian>(n, l, v, a),
        "schlick" => lobes_ref::<SchlickPow>(n, l, v, a),
        _ => unreachable!(),
    }
}

#[test]
fn lobes() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut input = Vec::new();
    for c in edge::configs::<f32>() {
        for a in edge::exponents::<f32>() {
            push3(&mut input, c.n);
            push3(&mut input, c.l);
            push3(&mut input, c.v);
            input.push(a);
            // The same configuration under 20 random rotations (computed in f64, rounded).
            for _ in 0..20 {
                let q = rng.rotation();
                push3(&mut input, rotate(q, c.n));
                push3(&mut input, rotate(q, c.l));
                push3(&mut input, rotate(q, c.v));
                input.push(a);
            }
        }
    }
    for n in edge::vectors::<f32>() {
        for l in edge::vectors::<f32>() {
            push3(&mut input, n);
            push3(&mut input, l);
            push3(&mut input, n);
            input.push(10.0);
        }
    }
    for _ in 0..CASES {
        let (n, l, v) = rng.config();
        push3(&mut input, n);
        push3(&mut input, l);
        push3(&mut input, v);
        input.push(rng.alpha());
    }
    let body = "fn body(k: u32) {
        let n = v3(k * 10u); let l = v3(k * 10u + 3u); let v = v3(k * 10u + 6u); let a = f(k * 10u + 9u);
        put(k * 2u, phong_lobe(n, l, v, a)); put(k * 2u + 1u, blinn_phong_lobe(n, halfway(l, v), a)); }";
    let v = |x: &[f32], i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    for (tier, lib) in libraries() {
        let ms = compare(
            &lib,
            body,
            &input,
            10,
            &[("phong_lobe", 1, true), ("blinn_phong_lobe", 1, true)],
            &any_non_finite,
            &|x| lobes_for(tier, v(x, 0), v(x, 3), v(x, 6), x[9]).to_vec(),
            &format!("lobes {tier}"),
        );
        for m in &ms {
            m.check(bound(&BOUND_SHADE, tier));
        }
    }
}

/// Material (10), light (9), light position (3), Gl coefficients (3), spot axis (3), cone
/// angles (2), v, p, n (9), the cone angles' cosines as `Spot::new` stores them (2): 41 inputs.
const MODEL_INPUTS: usize = 41;

fn model_case(
    rng: &mut Rng,
    input: &mut Vec<f32>,
    n: Vec3<f32>,
    l: Vec3<f32>,
    v: Vec3<f32>,
    alpha: f32,
) {
    for _ in 0..9 {
        input.push(rng.next() as f32);
    }
    input.push(alpha);
    for _ in 0..9 {
        input.push((2.0 * rng.next()) as f32);
    }
    // The light at distance 10^[-1, 2] along l from p.
    let p = Vec3::new(
        (rng.next() * 4.0 - 2.0) as f32,
        (rng.next() * 4.0 - 2.0) as f32,
        (rng.next() * 4.0 - 2.0) as f32,
    );
    let d = 10f64.powf(rng.next() * 3.0 - 1.0) as f32;
    push3(input, p + l * d);
    input.extend([1.0, (rng.next() * 0.2) as f32, (rng.next() * 0.05) as f32]);
    // The spot axis near -l, inner and outer angles.
    let axis = (-l + rng.v() * 0.3).try_normalize().unwrap_or(Vec3::Z);
    let inner = (rng.next() * 0.5) as f32;
    let outer = inner + (rng.next() * 0.5) as f32;
    push3(input, near_stable_axis(rng, axis));
    input.extend([inner, outer]);
    push3(input, v);
    push3(input, p);
    push3(input, n);
    input.extend([
        <f32 as phong::Float>::cos(inner),
        <f32 as phong::Float>::cos(input[input.len() - 10]),
    ]);
}

/// `axis` as `Spot::new` stores it, if normalising that again leaves it as it is (normalising a
/// rounded unit vector may move it by an ulp, and the shader takes the stored axis).
fn stable_axis(axis: Vec3<f32>) -> Option<Vec3<f32>> {
    let pl = PointLight::new(Light::white(1.0).unwrap(), Vec3::ZERO).unwrap();
    let a = Spot::new(pl, axis, 0.0, 0.0).ok()?.axis();
    let b = Spot::new(pl, a, 0.0, 0.0).ok()?.axis();
    (a == b).then_some(a)
}

/// A stable axis near `axis` (perturbed until [`stable_axis`] accepts it).
fn near_stable_axis(rng: &mut Rng, axis: Vec3<f32>) -> Vec3<f32> {
    let mut a = axis;
    loop {
        if let Some(b) = stable_axis(a) {
            return b;
        }
        a = axis + rng.v() * 1e-3;
    }
}

fn model_ref<S: Specular<Params<f32> = Exponent<f32>>>(x: &[f32]) -> Vec<f32> {
    type Sh<S> = Shader<Clamped, S>;
    let v3 = |i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    let c3 = |i: usize| [x[i], x[i + 1], x[i + 2]];
    let m = Material::new(c3(0), c3(3), c3(6), x[9]).unwrap();
    let light = Light::new(c3(10), c3(13), c3(16)).unwrap();
    let (pos, k, axis) = (v3(19), v3(22), v3(25));
    let (v, p, n) = (v3(30), v3(33), v3(36));
    let mut out = Vec::new();
    // Directional: l is the direction towards the light position from the origin's offset.
    let (l, _) = PointLight::new(light, pos).unwrap().incident_at(p);
    let dir = Sh::<S>::shade(&m, &light, &Sh::<S>::prepare(l, v), n);
    out.extend([dir.r, dir.g, dir.b]);
    let pl = PointLight::new(light, pos).unwrap();
    let c = Sh::<S>::shade_point(&m, &[pl], v, p, n);
    out.extend([c.r, c.g, c.b]);
    let c = Sh::<S>::shade_point(&m, &[pl.with_attenuation(InverseSquare)], v, p, n);
    out.extend([c.r, c.g, c.b]);
    let c = Sh::<S>::shade_point(
        &m,
        &[pl.with_attenuation(Gl::new(k.x, k.y, k.z).unwrap())],
        v,
        p,
        n,
    );
    out.extend([c.r, c.g, c.b]);
    let spot = Spot::new(pl, axis, x[28], x[29]).unwrap();
    let (l, _) = spot.incident_at(p);
    let c = Sh::<S>::shade_scaled(&m, &light, &Sh::<S>::prepare(l, v), n, spot.factor_at(p));
    out.extend([c.r, c.g, c.b]);
    out
}

fn model_for(tier: &str, lobe: &str, x: &[f32]) -> Vec<f32> {
    match (tier, lobe) {
        ("hardware", "phong") => model_ref::<Phong<Faithful>>(x),
        ("hardware", _) => model_ref::<BlinnPhong<Faithful>>(x),
        ("fast", "phong") => model_ref::<Phong<Fast>>(x),
        ("fast", _) => model_ref::<BlinnPhong<Fast>>(x),
        ("integer", "phong") => model_ref::<Phong<Integer<8>>>(x),
        ("integer", _) => model_ref::<BlinnPhong<Integer<8>>>(x),
        ("spherical_gaussian", "phong") => model_ref::<Phong<SphericalGaussian>>(x),
        ("spherical_gaussian", _) => model_ref::<BlinnPhong<SphericalGaussian>>(x),
        ("schlick", "phong") => model_ref::<Phong<SchlickPow>>(x),
        ("schlick", _) => model_ref::<BlinnPhong<SchlickPow>>(x),
        _ => unreachable!(),
    }
}

#[test]
fn models() {
    let mut rng = Rng(0x0bad_cafe_f00d_d00d);
    let mut input = Vec::new();
    for c in edge::configs::<f32>() {
        for a in edge::exponents::<f32>() {
            model_case(&mut rng, &mut input, c.n, c.l, c.v, a);
            // Rotated (in f64, rounded to f32).
            for _ in 0..5 {
                let q = rng.rotation();
                let (n, l, v) = (rotate(q, c.n), rotate(q, c.l), rotate(q, c.v));
                model_case(&mut rng, &mut input, n, l, v, a);
            }
        }
    }
    for n in edge::vectors::<f32>() {
        for v in edge::vectors::<f32>() {
            let (_, l, _) = rng.config();
            model_case(&mut rng, &mut input, n, l, v, 10.0);
        }
    }
    for _ in 0..CASES {
        let (n, l, v) = rng.config();
        let a = rng.alpha();
        model_case(&mut rng, &mut input, n, l, v, a);
    }
    // The model functions by lobe: directional, point (no falloff, 1/d², Gl), spot.
    const MODELS: [(&str, [&str; 5]); 2] = [
        (
            "phong",
            [
                "phong",
                "phong_point",
                "phong_point_inverse_square",
                "phong_point_gl",
                "phong_spot",
            ],
        ),
        (
            "blinn_phong",
            [
                "blinn_phong",
                "blinn_phong_point",
                "blinn_phong_point_inverse_square",
                "blinn_phong_point_gl",
                "blinn_phong_spot",
            ],
        ),
    ];
    for (lobe, [direct, point, inverse_square, gl, spot]) in MODELS {
        let body = format!(
            "fn body(k: u32) {{
            let b = k * 41u;
            let m = PhongMaterial(v3(b), v3(b + 3u), v3(b + 6u), f(b + 9u));
            let light = PhongLight(v3(b + 10u), v3(b + 13u), v3(b + 16u));
            let pos = v3(b + 19u); let kk = v3(b + 22u); let axis = v3(b + 25u);
            let ci = f(b + 39u); let co = f(b + 40u);
            let v = v3(b + 30u); let p = v3(b + 33u); let n = v3(b + 36u);
            let o = k * 15u;
            put3(o, {direct}(m, light, n, phong_towards(pos, p).l, v));
            put3(o + 3u, {point}(m, light, pos, v, p, n));
            put3(o + 6u, {inverse_square}(m, light, pos, v, p, n));
            put3(o + 9u, {gl}(m, light, pos, kk, v, p, n));
            put3(o + 12u, {spot}(m, light, pos, axis, ci, co, v, p, n)); }}"
        );
        for (tier, lib) in libraries() {
            let ms = compare(
                &lib,
                &body,
                &input,
                MODEL_INPUTS,
                &[
                    ("directional", 3, true),
                    ("point", 3, true),
                    ("point 1/d^2", 3, true),
                    ("point gl", 3, true),
                    ("spot", 3, true),
                ],
                &|x| any_non_finite(&x[30..39]),
                &|x| model_for(tier, lobe, x),
                &format!("{lobe} {tier}"),
            );
            for m in &ms {
                m.check(bound(&BOUND_SHADE, tier));
            }
        }
    }
}

#[test]
fn normalized() {
    use phong::normalized as nz;
    let mut rng = Rng(0x5555_aaaa_3333_cccc);
    let mut input = Vec::new();
    for c in edge::configs::<f32>() {
        for a in edge::exponents::<f32>() {
            push3(&mut input, c.n);
            push3(&mut input, c.l);
            push3(&mut input, c.v);
            input.push(a);
        }
    }
    for _ in 0..CASES {
        let (n, l, v) = rng.config();
        push3(&mut input, n);
        push3(&mut input, l);
        push3(&mut input, v);
        input.push(rng.alpha());
    }
    let body = "fn body(k: u32) {
        let n = v3(k * 10u); let l = v3(k * 10u + 3u); let v = v3(k * 10u + 6u); let a = f(k * 10u + 9u);
        let o = k * 6u;
        put(o, lambert_normalization()); put(o + 1u, phong_normalization(a));
        put(o + 2u, blinn_phong_normalization(a)); put(o + 3u, blinn_phong_normalization_approx(a));
        put(o + 4u, phong_brdf(n, l, v, a)); put(o + 5u, blinn_phong_brdf(n, l, v, a)); }";
    let v = |x: &[f32], i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    let ms = compare(
        wgsl::HARDWARE,
        body,
        &input,
        10,
        &[("factors", 4, true), ("brdfs", 2, true)],
        &any_non_finite,
        &|x| {
            let a = Exponent::new(x[9]).unwrap();
            let (n, l, vv) = (v(x, 0), v(x, 3), v(x, 6));
            let big = |f: f32| if x[9] <= 1e6 { f } else { f32::NAN };
            vec![
                nz::lambert_normalization::<f32>(),
                big(nz::phong_normalization(a)),
                big(nz::blinn_phong_normalization(a)),
                big(nz::blinn_phong_normalization_approx(a)),
                big(nz::phong_brdf(n, l, vv, a)),
                big(nz::blinn_phong_brdf(n, l, vv, a)),
            ]
        },
        "normalized",
    );
    ms[0].check(BOUND_NORMALIZATION);
    ms[1].check(BOUND_BRDF);
}

#[test]
fn lights() {
    use phong::Attenuation;
    let mut rng = Rng(0x7777_1111_9999_3333);
    let mut input = Vec::new();
    let case = |input: &mut Vec<f32>,
                rng: &mut Rng,
                pos: Vec3<f32>,
                p: Vec3<f32>,
                axis: Vec3<f32>,
                inner: f32,
                outer: f32,
                k: [f32; 3],
                d: f32| {
        let axis = near_stable_axis(rng, axis);
        push3(input, pos);
        push3(input, p);
        push3(input, axis);
        input.extend([
            inner,
            outer,
            <f32 as phong::Float>::cos(inner),
            <f32 as phong::Float>::cos(outer),
        ]);
        input.extend(k);
        input.push(d);
    };
    // Edge points (huge, tiny, non-finite offsets; the light at the point), edge distances.
    for a in edge::vectors::<f32>() {
        for b in edge::vectors::<f32>() {
            case(
                &mut input,
                &mut rng,
                a,
                b,
                -Vec3::Z,
                0.2,
                0.4,
                [1.0, 0.09, 0.032],
                1.0,
            );
        }
    }
    for d in edge::scalars::<f32>() {
        if d >= 0.0 || d.is_nan() {
            for k in [
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [1.0, 0.09, 0.032],
                [0.0, 0.0, 1.0],
                [3e38, 3e38, 3e38],
            ] {
                case(
                    &mut input,
                    &mut rng,
                    Vec3::Z,
                    Vec3::ZERO,
                    -Vec3::Z,
                    0.0,
                    0.0,
                    k,
                    d,
                );
            }
        }
    }
    for _ in 0..CASES {
        let p = rng.v() * 4.0;
        let pos = p + rng.v() * (10f64.powf(rng.next() * 6.0 - 3.0) as f32);
        let inner = (rng.next() * 0.5) as f32;
        let outer = inner + (rng.next() * 0.5) as f32;
        let k = [
            (rng.next() * 2.0) as f32,
            (rng.next() * 0.5) as f32,
            (rng.next() * 0.1) as f32,
        ];
        let d = 10f64.powf(rng.next() * 12.0 - 6.0) as f32;
        let axis = rng.v();
        case(&mut input, &mut rng, pos, p, axis, inner, outer, k, d);
    }
    let body = "fn body(k: u32) {
        let b = k * 17u; let o = k * 7u;
        let inc = phong_towards(v3(b), v3(b + 3u));
        put3(o, inc.l); put(o + 3u, inc.distance);
        put(o + 4u, phong_falloff_inverse_square(f(b + 16u)));
        put(o + 5u, phong_falloff_gl(v3(b + 13u), f(b + 16u)));
        put(o + 6u, phong_spot_cone(v3(b + 6u), f(b + 11u), f(b + 12u), inc.l)); }";
    let v = |x: &[f32], i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    let ms = compare(
        wgsl::HARDWARE,
        body,
        &input,
        17,
        &[
            ("incident l", 3, false),
            ("distance", 1, false),
            ("falloffs", 2, true),
            ("cone", 1, true),
        ],
        &any_non_finite,
        &|x| {
            let pl = PointLight::new(Light::white(1.0).unwrap(), v(x, 0));
            let (l, d) = match pl {
                Ok(pl) => pl.incident_at(v(x, 3)),
                Err(_) => (Vec3::new(f32::NAN, f32::NAN, f32::NAN), f32::NAN),
            };
            let gl = Gl::new(x[13], x[14], x[15]).unwrap();
            let cone = match (
                pl,
                Spot::new(
                    PointLight::new(Light::white(1.0).unwrap(), Vec3::ZERO).unwrap(),
                    v(x, 6),
                    x[9],
                    x[10],
                ),
            ) {
                (Ok(_), Ok(s)) => s.cone(l),
                _ => f32::NAN,
            };
            vec![
                l.x,
                l.y,
                l.z,
                d,
                InverseSquare.factor(x[16]),
                gl.factor(x[16]),
                cone,
            ]
        },
        "lights",
    );
    for m in &ms {
        m.check(BOUND_LIGHTS);
    }
}

/// The colour terms: `ambient`, `diffuse`, `diffuse_two_sided`, `phong_specular`,
/// `blinn_phong_specular` (hardware tier, against the crate's, whose lobe is `Faithful`),
/// `lambert_brdf`, and `reflect_incident`.
#[test]
fn colour_terms() {
    use phong::{Intensity, Reflectance};
    let mut rng = Rng(0x3141_5926_5358_9793);
    let mut input = Vec::new();
    let case =
        |input: &mut Vec<f32>, rng: &mut Rng, n: Vec3<f32>, l: Vec3<f32>, v: Vec3<f32>, a: f32| {
            for _ in 0..3 {
                input.push(rng.next() as f32);
            }
            for _ in 0..3 {
                input.push((2.0 * rng.next()) as f32);
            }
            push3(input, n);
            push3(input, l);
            push3(input, v);
            input.push(a);
        };
    for c in edge::configs::<f32>() {
        for a in edge::exponents::<f32>() {
            case(&mut input, &mut rng, c.n, c.l, c.v, a);
        }
    }
    for n in edge::vectors::<f32>() {
        for l in edge::vectors::<f32>() {
            case(&mut input, &mut rng, n, l, n, 10.0);
        }
    }
    for _ in 0..CASES {
        let (n, l, v) = rng.config();
        let a = rng.alpha();
        case(&mut input, &mut rng, n, l, v, a);
    }
    let body = "fn body(k: u32) {
        let b = k * 16u; let o = k * 21u;
        let r = v3(b); let li = v3(b + 3u); let n = v3(b + 6u); let l = v3(b + 9u); let v = v3(b + 12u); let a = f(b + 15u);
        put3(o, ambient(r, li)); put3(o + 3u, diffuse(r, li, n, l)); put3(o + 6u, diffuse_two_sided(r, li, n, l));
        put3(o + 9u, phong_specular(r, li, a, n, l, v)); put3(o + 12u, blinn_phong_specular(r, li, a, n, halfway(l, v)));
        put3(o + 15u, lambert_brdf(r)); put3(o + 18u, reflect_incident(-l, n)); }";
    let v = |x: &[f32], i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
    let rgb = |c: phong::Rgb<f32>| [c.r, c.g, c.b];
    let ms = compare(
        wgsl::HARDWARE,
        body,
        &input,
        16,
        &[
            ("ambient, diffuse", 9, true),
            ("specular terms (hardware)", 6, true),
            ("lambert_brdf", 3, true),
            ("reflect_incident", 3, false),
        ],
        &any_non_finite,
        &|x| {
            let r = Reflectance::new([x[0], x[1], x[2]]).unwrap();
            let li = Intensity::new([x[3], x[4], x[5]]).unwrap();
            let (n, l, vv) = (v(x, 6), v(x, 9), v(x, 12));
            let a = Exponent::new(x[15]).unwrap();
            let ri = phong::reflect_incident(-l, n);
            let ri = if finite_unitish(&x[6..12]) {
                [ri.x, ri.y, ri.z]
            } else {
                [f32::NAN; 3]
            };
            [
                rgb(phong::ambient(r, li)),
                rgb(phong::diffuse(r, li, n, l)),
                rgb(phong::diffuse_two_sided(r, li, n, l)),
                rgb(phong::phong_specular(r, li, a, n, l, vv)),
                rgb(phong::blinn_phong_specular(
                    r,
                    li,
                    a,
                    n,
                    phong::halfway(l, vv),
                )),
                rgb(phong::normalized::lambert_brdf(r)),
                ri,
            ]
            .concat()
        },
        "colour terms",
    );
    ms[0].check(BOUND_LAMBERT);
    ms[1].check(bound(&BOUND_SHADE, "hardware"));
    ms[2].check(BOUND_LAMBERT);
    ms[3].check(BOUND_GEOMETRY);
}

/// `phong_two_sided` and `blinn_phong_two_sided` (fast tier) against `Shader<TwoSided, …>`
/// (with light from any side: the random `l` is uniform), and `phong_scaled` and
/// `blinn_phong_scaled` (fast tier) with weights from the edge scalars
/// (negative, NaN, infinite, huge: limited to `[0, MAX]`, NaN to 0) and random ones in `[0, 2]`,
/// against `Shader::shade_scaled`.
#[test]
fn scaled() {
    let mut rng = Rng(0x2718_2818_2845_9045);
    let mut input = Vec::new();
    let case = |input: &mut Vec<f32>, rng: &mut Rng, w: f32| {
        let (n, l, v) = rng.config();
        for _ in 0..9 {
            input.push(rng.next() as f32);
        }
        input.push(rng.alpha());
        for _ in 0..9 {
            input.push((2.0 * rng.next()) as f32);
        }
        push3(input, n);
        push3(input, l);
        push3(input, v);
        input.push(w);
    };
    for w in edge::scalars::<f32>() {
        for _ in 0..100 {
            case(&mut input, &mut rng, w);
        }
    }
    for _ in 0..CASES {
        let w = (2.0 * rng.next()) as f32;
        case(&mut input, &mut rng, w);
    }
    let body = "fn body(k: u32) {
        let b = k * 29u;
        let m = PhongMaterial(v3(b), v3(b + 3u), v3(b + 6u), f(b + 9u));
        let light = PhongLight(v3(b + 10u), v3(b + 13u), v3(b + 16u));
        let n = v3(b + 19u); let l = v3(b + 22u); let v = v3(b + 25u); let w = f(b + 28u);
        put3(k * 12u, phong_scaled(m, light, n, l, v, w)); put3(k * 12u + 3u, blinn_phong_scaled(m, light, n, l, v, w));
        put3(k * 12u + 6u, phong_two_sided(m, light, n, l, v)); put3(k * 12u + 9u, blinn_phong_two_sided(m, light, n, l, v)); }";
    fn one<S: Specular<Params<f32> = Exponent<f32>>>(x: &[f32]) -> [f32; 3] {
        let v3 = |i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
        let c3 = |i: usize| [x[i], x[i + 1], x[i + 2]];
        let m = Material::new(c3(0), c3(3), c3(6), x[9]).unwrap();
        let light = Light::new(c3(10), c3(13), c3(16)).unwrap();
        let inc = Shader::<Clamped, S>::prepare(v3(22), v3(25));
        let c = Shader::<Clamped, S>::shade_scaled(&m, &light, &inc, v3(19), x[28]);
        [c.r, c.g, c.b]
    }
    fn two_sided<S: Specular<Params<f32> = Exponent<f32>>>(x: &[f32]) -> [f32; 3] {
        let v3 = |i: usize| Vec3::new(x[i], x[i + 1], x[i + 2]);
        let c3 = |i: usize| [x[i], x[i + 1], x[i + 2]];
        let m = Material::new(c3(0), c3(3), c3(6), x[9]).unwrap();
        let light = Light::new(c3(10), c3(13), c3(16)).unwrap();
        let inc = Shader::<TwoSided, S>::prepare(v3(22), v3(25));
        let c = Shader::<TwoSided, S>::shade(&m, &light, &inc, v3(19));
        [c.r, c.g, c.b]
    }
    let ms = compare(
        wgsl::FAST,
        body,
        &input,
        29,
        &[
            ("phong_scaled", 3, true),
            ("blinn_phong_scaled", 3, true),
            ("phong_two_sided", 3, true),
            ("blinn_phong_two_sided", 3, true),
        ],
        &|x| !x[28].is_finite(),
        &|x| {
            [
                one::<Phong<Fast>>(x),
                one::<BlinnPhong<Fast>>(x),
                two_sided::<Phong<Fast>>(x),
                two_sided::<BlinnPhong<Fast>>(x),
            ]
            .concat()
        },
        "scaled fast",
    );
    for m in &ms {
        m.check(bound(&BOUND_SHADE, "fast"));
    }
}
