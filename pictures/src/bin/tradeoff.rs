//! The speed-against-accuracy table of the README, measured in one run, and the same trade as a
//! plot:
//!
//! ```sh
//! cargo run --release -p phong-pictures --bin tradeoff                    # the tables
//! cargo run --release -p phong-pictures --bin tradeoff -- \
//!     --instructions doc/img/tradeoff.png --plot doc/img/tradeoff_ns.png    # and the plots
//! cargo run -p phong-pictures --bin tradeoff -- --quick --plot out.png    # CI: fewer rounds
//! cargo run -p phong-pictures --bin tradeoff -- --list-tiers              # the registry's tiers
//! ```
//!
//! Rows: every tier of `phong::registry` (named by type; the near-mirror tiers in their
//! `(1 − x)^α` form, the default tier also as one non-inlined call per evaluation), then
//! `f32::powf`, `libm::powf` and micromath's `powf`; then every tier again in `f64`, beside
//! `f64::powf` and `libm::pow`.
//!
//! Errors (`f32`): every 257th `f32` in `[0, 1]` and every `f32` in `[1 − 2⁻¹⁰, 1]`, for
//! α ∈ {1, 10, 100, 1000, 10⁴}, against `f64` at the tier's effective exponent
//! (`Pow::effective_exponent`: `Integer<N>` raises to its own `N` whatever `α`, so its row is
//! `c^N`, timed as such). The maximum
//! relative error is taken where the exact `c^α ≥ 2⁻³²` (the fast tier's flush threshold; below
//! it every candidate's absolute error is under `2⁻³²`), the maximum absolute error everywhere.
//! Errors (`f64`): every 65537th `f32` in `[0, 1]` and 4096 `f64` in `[1 − 2⁻¹⁰, 1]`, the same
//! exponents, against double-double `c^α` and `(1 − x)^α`
//! (`phong_support::dd`), the same measures.
//!
//! Timings: ns per evaluation over 4096 cosines with `c^α` uniform in `(0, 1]` at α = 100, and
//! ns per pixel of whole-buffer Blinn-Phong on 1024² sphere normals (α = 100) beside the glam
//! `Vec3` + `f32::powf` loop, the crate's struct-of-arrays batch at the default tier
//! (`Shader<Clamped, BlinnPhong>::shade_directional_soa`) and a plain copy of the buffer. The machine is shared and loaded,
//! so every figure is the best of many rounds, and the candidates are interleaved within each
//! round (a burst of load hits all of them alike). A last pair of rows times the glam loop and
//! the default-tier batch on normals that all lie in the highlight, where the batch finds no
//! chunk of pixels whose lobes are all `+0` to leave out: its worst case.
//!
//! `--quick` (for CI, which checks the plot's contents, not its figures): 5 timing rounds,
//! about a sixteenth of the error sweeps' inputs, no whole-buffer tables.
//!
//! The plots: the maximum relative error (log scale) against ns per evaluation (`--plot PATH`)
//! or against instructions per evaluation (`--instructions PATH`: this program under callgrind,
//! once per row with `--workload ROW` and once with `--workload none`, so `valgrind` must be
//! installed; load-independent), log scale, for every registered tier, one point per tier and
//! float type, and the contenders as grey crosses; the points are also written as CSV beside
//! each (`PATH` with extension `csv`).

#[path = "../../../bench/benches/tier_kernels/mod.rs"]
mod common;

use common::*;
use micromath::F32Ext;
use phong::precision::Pow;
use phong::registry::{self, TierVisitor};
use phong::{Exponent, Rgb, Vec3};
use phong_pictures::FONT;
use phong_support::dd;
use phong_support::tiers::{is_default, label};
use phong_support::ulps::f32_ulp_at;
use plotters::prelude::*;
use std::error::Error;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::Instant;

const ALPHAS: [f32; 5] = [1.0, 10.0, 100.0, 1000.0, 10000.0];
const REL_FROM: f64 = 1.0 / 4_294_967_296.0; // 2^-32

/// Every `step`-th `f32` in `[0, 1]` and every `near`-th in `[1 − 2⁻¹⁰, 1]`.
fn bases(step: usize, near: usize) -> Vec<f32> {
    let mut v: Vec<f32> = (0..=1.0f32.to_bits())
        .step_by(step)
        .map(f32::from_bits)
        .collect();
    let lo = (1.0f32 - 1.0 / 1024.0).to_bits();
    v.extend((lo..=1.0f32.to_bits()).step_by(near).map(f32::from_bits));
    v
}

/// The `f64` cosines of the error sweep: every `step`-th `f32` in `[0, 1]`, widened, and `near`
/// `f64` spread over `[1 − 2⁻¹⁰, 1]` (each a few ulps off the grid, so not all are short).
fn bases64(step: usize, near: u32) -> Vec<f64> {
    let mut v: Vec<f64> = (0..=1.0f32.to_bits())
        .step_by(step)
        .map(|b| f64::from(f32::from_bits(b)))
        .collect();
    for k in 0..near {
        let c = 1.0 - f64::from(k) / f64::from(near) / 1024.0;
        v.push(f64::from_bits(c.to_bits() - u64::from(k % 7)));
    }
    v
}

/// The errors of one row: max absolute, and max relative and in ulps of the row's type, both
/// where the exact value is at least 2^-32.
#[derive(Clone, Copy, Default)]
struct Errors {
    abs: f64,
    rel: f64,
    ulps: f64,
}

impl Errors {
    fn add(&mut self, err: f64, exact: f64, ulp: f64) {
        self.abs = self.abs.max(err);
        if exact >= REL_FROM {
            self.ulps = self.ulps.max(err / ulp);
            self.rel = self.rel.max(err / exact);
        }
    }
}

type Scalar = fn(f32, f32) -> f32;
type Scalar64 = fn(f64, f64) -> f64;

/// `c^α` (or `(1 − x)^α` on `x = 1 − c` rounded to `f32`, against its own exact reference),
/// with the reference taken at `power(α)`.
fn errors(f: Scalar, one_minus: bool, power: fn(f64) -> f64, bases: &[f32]) -> Errors {
    let mut e = Errors::default();
    for &a in &ALPHAS {
        let a64 = power(f64::from(a));
        for &c in bases {
            let (got, exact) = if one_minus {
                let x = (1.0 - f64::from(c)) as f32;
                let exact = if x < 1.0 {
                    (a64 * (-f64::from(x)).ln_1p()).exp()
                } else {
                    0.0
                };
                (f(x, a), exact)
            } else {
                let exact = if c > 0.0 { f64::from(c).powf(a64) } else { 0.0 };
                (f(c, a), exact)
            };
            let got = f64::from(got);
            let err = if got.is_finite() {
                (got - exact).abs()
            } else {
                f64::INFINITY
            };
            e.add(err, exact, f32_ulp_at(exact));
        }
    }
    e
}

/// The spacing of `f64` at `v ≥ 0` (`2⁻¹⁰⁷⁴` below the normal range).
fn f64_ulp_at(v: f64) -> f64 {
    if v < f64::MIN_POSITIVE {
        f64::from_bits(1)
    } else {
        f64::from(v.log2().floor() as i32 - 52).exp2()
    }
}

/// As [`errors`] in `f64`, against double-double: `x = 1 − c` in `f64` for the near-mirror
/// form.
fn errors64(f: Scalar64, one_minus: bool, power: fn(f64) -> f64, bases: &[f64]) -> Errors {
    let mut e = Errors::default();
    for &a in &ALPHAS {
        let a64 = power(f64::from(a));
        for &c in bases {
            let (got, exact) = if one_minus {
                let x = 1.0 - c;
                (f(x, f64::from(a)), dd::pow_1m(x, a64))
            } else {
                (f(c, f64::from(a)), dd::pow(c, a64))
            };
            let err = if got.is_finite() {
                ((got - exact.0) - exact.1).abs()
            } else {
                f64::INFINITY
            };
            e.add(err, exact.0, f64_ulp_at(exact.0));
        }
    }
    e
}

fn tier_fn<P: Pow>(c: f32, a: f32) -> f32 {
    P::pow(c, Exponent::new(a).unwrap())
}
fn one_minus_fn<P: Pow>(x: f32, a: f32) -> f32 {
    P::pow_one_minus(x, Exponent::new(a).unwrap())
}
fn tier_fn64<P: Pow>(c: f64, a: f64) -> f64 {
    P::pow(c, Exponent::new(a).unwrap())
}
fn one_minus_fn64<P: Pow>(x: f64, a: f64) -> f64 {
    P::pow_one_minus(x, Exponent::new(a).unwrap())
}
fn same(a: f64) -> f64 {
    a
}
fn std_fn(c: f32, a: f32) -> f32 {
    c.powf(a)
}
fn libm_fn(c: f32, a: f32) -> f32 {
    libm::powf(c, a)
}
fn micromath_fn(c: f32, a: f32) -> f32 {
    F32Ext::powf(c, a)
}
fn std_fn64(c: f64, a: f64) -> f64 {
    c.powf(a)
}
fn libm_fn64(c: f64, a: f64) -> f64 {
    libm::pow(c, a)
}

/// One call at a time (not inlined, so not vectorised): the scalar cost of a tier.
#[inline(never)]
fn scalar_call<P: Pow>(c: f32, a: Exponent<f32>) -> f32 {
    P::pow(c, a)
}

#[inline(never)]
fn scalar<P: Pow>(c: &[f32], a: Exponent<f32>, out: &mut [f32]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = scalar_call::<P>(c, a);
    }
}

#[inline(never)]
fn tier64<P: Pow>(c: &[f64], a: Exponent<f64>, out: &mut [f64]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = P::pow(c, a);
    }
}

#[inline(never)]
fn one_minus64<P: Pow>(x: &[f64], a: Exponent<f64>, out: &mut [f64]) {
    for (o, &x) in out.iter_mut().zip(x) {
        *o = P::pow_one_minus(x, a);
    }
}

#[inline(never)]
fn std_pow64(c: &[f64], a: f64, out: &mut [f64]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = c.powf(a);
    }
}

#[inline(never)]
fn libm_pow64(c: &[f64], a: f64, out: &mut [f64]) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = libm::pow(c, a);
    }
}

type Shade = fn(&Scene, &[Vec3<f32>], &mut [Rgb<f32>]);

/// The float type of a row.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Ty {
    F32,
    F64,
}

impl Ty {
    fn name(self) -> &'static str {
        match self {
            Ty::F32 => "f32",
            Ty::F64 => "f64",
        }
    }
}

/// What a row is in the plot.
#[derive(Clone, PartialEq, Eq)]
enum Kind {
    /// A registered tier (its label): one point.
    Tier(String),
    /// A contender a user would pick instead: a grey cross.
    Contender,
    /// Another form of a tier (the default tier's non-inlined calls): only in the table.
    TableOnly,
}

/// One row of the `pow` tables: its name, what it is, its type, its error sweep and its timed
/// kernel at α = 100 (over the shared cosines, into its own buffer).
struct Row {
    name: String,
    kind: Kind,
    ty: Ty,
    errors: Box<dyn Fn() -> Errors>,
    kernel: Box<dyn FnMut()>,
}

/// The inputs every row shares: the cosines and their complements in both types, and the
/// error sweeps' bases.
struct Inputs {
    a: Exponent<f32>,
    a64: Exponent<f64>,
    cos: Rc<Vec<f32>>,
    x: Rc<Vec<f32>>,
    cos64: Rc<Vec<f64>>,
    x64: Rc<Vec<f64>>,
    bases: Rc<Vec<f32>>,
    bases64: Rc<Vec<f64>>,
}

/// The table's rows for every registered tier, in the registry's order: the near-mirror tiers
/// in their `(1 − x)^α` form on `x = 1 − c`, the default tier also as scalar calls; `f32` rows
/// in `rows`, `f64` rows in `rows64`.
struct TierRows<'a> {
    inputs: &'a Inputs,
    rows: Vec<Row>,
    rows64: Vec<Row>,
}

impl TierVisitor for TierRows<'_> {
    fn visit<P: Pow>(&mut self) {
        let i = self.inputs;
        let (a, a64, name) = (i.a, i.a64, label::<P>().to_string());
        let power = P::effective_exponent;
        let nm = P::NEAR_MIRROR;
        let default = if is_default::<P>() { " (default)" } else { "" };
        let shown = if nm {
            format!("{name} ((1-x)^a)")
        } else {
            format!("{name}{default}")
        };
        let (bases, bases64) = (i.bases.clone(), i.bases64.clone());
        let (f, f64_): (Scalar, Scalar64) = if nm {
            (one_minus_fn::<P>, one_minus_fn64::<P>)
        } else {
            (tier_fn::<P>, tier_fn64::<P>)
        };
        let input = if nm { i.x.clone() } else { i.cos.clone() };
        let mut out = vec![0.0f32; LEN];
        self.rows.push(Row {
            name: shown.clone(),
            kind: Kind::Tier(name.clone()),
            ty: Ty::F32,
            errors: Box::new(move || errors(f, nm, power, &bases)),
            kernel: Box::new(move || {
                if nm {
                    one_minus::<P>(black_box(&input), a, &mut out);
                } else {
                    tier::<P>(black_box(&input), a, &mut out);
                }
                black_box(&out);
            }),
        });
        if is_default::<P>() {
            let (bases, cos) = (i.bases.clone(), i.cos.clone());
            let mut out = vec![0.0f32; LEN];
            self.rows.push(Row {
                name: format!("{name}, scalar calls (not inlined)"),
                kind: Kind::TableOnly,
                ty: Ty::F32,
                errors: Box::new(move || errors(f, false, power, &bases)),
                kernel: Box::new(move || {
                    scalar::<P>(black_box(&cos), a, &mut out);
                    black_box(&out);
                }),
            });
        }
        let input = if nm { i.x64.clone() } else { i.cos64.clone() };
        let mut out = vec![0.0f64; LEN];
        self.rows64.push(Row {
            name: shown,
            kind: Kind::Tier(name),
            ty: Ty::F64,
            errors: Box::new(move || errors64(f64_, nm, power, &bases64)),
            kernel: Box::new(move || {
                if nm {
                    one_minus64::<P>(black_box(&input), a64, &mut out);
                } else {
                    tier64::<P>(black_box(&input), a64, &mut out);
                }
                black_box(&out);
            }),
        });
    }
}

/// Whole-buffer Blinn-Phong for every registered tier.
struct BufferLoops(Vec<(String, Shade)>);

impl TierVisitor for BufferLoops {
    fn visit<P: Pow>(&mut self) {
        let default = if is_default::<P>() { " (default)" } else { "" };
        self.0.push((
            format!("BlinnPhong<{}>{default}", label::<P>()),
            shade_crate::<P>,
        ));
    }
}

/// Every registered tier's label, in the registry's order.
struct Labels(Vec<String>);

impl TierVisitor for Labels {
    fn visit<P: Pow>(&mut self) {
        self.0.push(label::<P>().to_string());
    }
}

/// The machine's load averages (`/proc/loadavg`), for the record beside the timings.
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(", "))
        .unwrap_or_else(|_| "unknown".into())
}

/// One point of the plot.
struct Point {
    label: String,
    kind: Kind,
    ty: Ty,
    /// ns per evaluation, or instructions per evaluation (`--instructions`).
    x: f64,
    rel: f64,
}

/// The plot: max relative error against ns per evaluation, both log scale; registered tiers as
/// filled circles (`f32`) and triangles (`f64`) named beside them, contenders as grey crosses.
fn plot(path: &Path, points: &[Point], x_desc: &str, note: &str) -> Result<(), Box<dyn Error>> {
    phong_pictures::register_font();
    let (w, h) = (1100u32, 720u32);
    let mut rgb = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        root.fill(&WHITE)?;
        let (body, foot) = root.split_vertically(h - 30);
        foot.draw_text(
            note,
            &(FONT, 14).into_font().color(&BLACK.mix(0.7)),
            (14, 6),
        )?;
        let fold = |f: fn(f64, f64) -> f64, init: f64, g: fn(&Point) -> f64| {
            points.iter().map(g).fold(init, f)
        };
        let (x0, x1) = (
            fold(f64::min, f64::INFINITY, |p| p.x) / 1.5,
            fold(f64::max, 0.0, |p| p.x) * 2.5,
        );
        let (y0, y1) = (
            fold(f64::min, f64::INFINITY, |p| p.rel.max(1e-18)) / 10.0,
            fold(f64::max, 0.0, |p| p.rel) * 1e4, // room for the legend above the points
        );
        let mut chart = ChartBuilder::on(&body)
            .caption(
                "c^α: accuracy against speed, every registered tier",
                (FONT, 22),
            )
            .margin(14)
            .x_label_area_size(48)
            .y_label_area_size(80)
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc("max relative error (α from 1 to 10⁴, where c^α ≥ 2⁻³²)")
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 15))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .x_label_formatter(&|v| format!("{v}"))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        let f32_colour = RGBColor(31, 119, 180);
        let f64_colour = RGBColor(214, 39, 40);
        let grey = RGBColor(120, 120, 120);
        let of = |ty: Ty, contender: bool| {
            points
                .iter()
                .filter(move |p| p.ty == ty && (p.kind == Kind::Contender) == contender)
        };
        chart
            .draw_series(
                of(Ty::F32, false).map(|p| Circle::new((p.x, p.rel), 6, f32_colour.filled())),
            )?
            .label("tier, f32")
            .legend(move |(x, y)| Circle::new((x + 10, y), 6, f32_colour.filled()));
        chart
            .draw_series(
                of(Ty::F64, false)
                    .map(|p| TriangleMarker::new((p.x, p.rel), 7, f64_colour.filled())),
            )?
            .label("tier, f64")
            .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 7, f64_colour.filled()));
        chart
            .draw_series(
                of(Ty::F32, true)
                    .chain(of(Ty::F64, true))
                    .map(|p| Cross::new((p.x, p.rel), 6, grey.stroke_width(2))),
            )?
            .label("f32::powf, libm, micromath; f64::powf, libm::pow")
            .legend(move |(x, y)| Cross::new((x + 10, y), 6, grey.stroke_width(2)));
        // Labels: beside each point, at the first of a few offsets that overlaps neither a
        // marker nor a label already placed (points that coincide get their labels stacked).
        let font = (FONT, 13).into_font();
        let centres: Vec<(i32, i32)> = points
            .iter()
            .map(|p| chart.backend_coord(&(p.x, p.rel)))
            .collect();
        let mut taken: Vec<[i32; 4]> = centres
            .iter()
            .map(|&(x, y)| [x - 7, y - 7, x + 7, y + 7])
            .collect();
        let overlaps =
            |a: [i32; 4], b: &[i32; 4]| a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
        for (p, &(x, y)) in points.iter().zip(&centres) {
            let colour = match (&p.kind, p.ty) {
                (Kind::Contender, _) => grey,
                (_, Ty::F32) => f32_colour,
                (_, Ty::F64) => f64_colour,
            };
            let (tw, th) = font.box_size(&p.label)?;
            let (tw, th) = (tw as i32, th as i32);
            let mut spots = Vec::new();
            for k in 0..6 {
                let dy = k * (th + 1);
                spots.extend([
                    (x + 9, y - th / 2 - dy),
                    (x + 9, y - th / 2 + dy),
                    (x - 9 - tw, y - th / 2 - dy),
                    (x - 9 - tw, y - th / 2 + dy),
                ]);
            }
            let spot = spots
                .iter()
                .copied()
                .find(|&(sx, sy)| {
                    let r = [sx, sy, sx + tw, sy + th];
                    !taken.iter().any(|t| overlaps(r, t))
                })
                .unwrap_or(spots[0]);
            taken.push([spot.0, spot.1, spot.0 + tw, spot.1 + th]);
            root.draw_text(&p.label, &font.clone().color(&colour), spot)?;
        }
        chart
            .configure_series_labels()
            .label_font((FONT, 14))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.4))
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
        root.present()?;
    }
    phong_pictures::write_png(path, w as usize, h as usize, &rgb)?;
    let mut csv = format!(
        "kind,name,type,{},max_rel_error\n",
        if x_desc.starts_with("ns") {
            "ns_per_eval"
        } else {
            "instructions_per_eval"
        }
    );
    for p in points {
        let kind = if p.kind == Kind::Contender {
            "contender"
        } else {
            "tier"
        };
        csv += &format!(
            "{kind},{},{},{:.4},{:.4e}\n",
            p.label,
            p.ty.name(),
            p.x,
            p.rel
        );
    }
    std::fs::write(path.with_extension("csv"), csv)?;
    Ok(())
}

/// How many times `--workload` runs its kernel (over the 4096 cosines).
const WORKLOAD_ROUNDS: usize = 16;

/// Instructions per evaluation of every row, from callgrind: this program under
/// `valgrind --tool=callgrind` once per row with `--workload <row>` (its kernel
/// [`WORKLOAD_ROUNDS`] times) and once with `--workload none` (the same inputs, no kernel), the
/// difference over the evaluations. Load-independent, unlike the timings.
fn instructions(rows: usize) -> Result<Vec<f64>, Box<dyn Error>> {
    let exe = std::env::current_exe()?;
    let run = |w: &str| -> Result<f64, Box<dyn Error>> {
        let out = std::process::Command::new("valgrind")
            .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
            .arg(&exe)
            .args(["--workload", w])
            .output()?;
        let err = String::from_utf8_lossy(&out.stderr);
        let n = err
            .lines()
            .find_map(|l| l.split("Collected :").nth(1))
            .ok_or_else(|| format!("no instruction count from callgrind: {err}"))?;
        Ok(n.trim().parse::<f64>()?)
    };
    let none = run("none")?;
    (0..rows)
        .map(|k| Ok((run(&k.to_string())? - none) / (WORKLOAD_ROUNDS * LEN) as f64))
        .collect()
}

/// `--plot PATH`, `--quick`, `--list-tiers`, `--instructions`, `--workload ROW`.
struct Args {
    plot: Option<PathBuf>,
    quick: bool,
    list_tiers: bool,
    instructions: Option<PathBuf>,
    workload: Option<String>,
}

fn args() -> Result<Args, Box<dyn Error>> {
    let mut a = Args {
        plot: None,
        quick: false,
        list_tiers: false,
        instructions: None,
        workload: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(s) = it.next() {
        match s.as_str() {
            "--plot" => a.plot = Some(it.next().ok_or("--plot needs a path")?.into()),
            "--quick" => a.quick = true,
            "--list-tiers" => a.list_tiers = true,
            "--instructions" => {
                a.instructions = Some(it.next().ok_or("--instructions needs a path")?.into());
            }
            "--workload" => a.workload = Some(it.next().ok_or("--workload needs a row")?),
            other => return Err(format!("unknown argument {other}").into()),
        }
    }
    Ok(a)
}

fn main() -> Result<(), Box<dyn Error>> {
    let args = args()?;
    if args.list_tiers {
        let mut labels = Labels(Vec::new());
        registry::for_each_tier(&mut labels);
        for l in labels.0 {
            println!("{l}");
        }
        return Ok(());
    }
    let alpha = 100.0f32;
    let cos = cosines(alpha);
    let inputs = Inputs {
        a: Exponent::new(alpha)?,
        a64: Exponent::new(f64::from(alpha))?,
        x: Rc::new(cos.iter().map(|&c| 1.0 - c).collect()),
        cos64: Rc::new(cos.iter().map(|&c| f64::from(c)).collect()),
        x64: Rc::new(cos.iter().map(|&c| 1.0 - f64::from(c)).collect()),
        cos: Rc::new(cos),
        bases: Rc::new(if args.workload.is_some() {
            Vec::new()
        } else if args.quick {
            bases(4099, 16)
        } else {
            bases(257, 1)
        }),
        bases64: Rc::new(if args.workload.is_some() {
            Vec::new()
        } else if args.quick {
            bases64(262_147, 1024)
        } else {
            bases64(65_537, 4096)
        }),
    };
    let mut tiers = TierRows {
        inputs: &inputs,
        rows: Vec::new(),
        rows64: Vec::new(),
    };
    registry::for_each_tier(&mut tiers);
    let (mut rows, mut rows64) = (tiers.rows, tiers.rows64);
    let contender = |name: &str, f: Scalar, k: fn(&[f32], f32, &mut [f32])| {
        let (bases, cos) = (inputs.bases.clone(), inputs.cos.clone());
        let mut out = vec![0.0f32; LEN];
        Row {
            name: name.to_string(),
            kind: Kind::Contender,
            ty: Ty::F32,
            errors: Box::new(move || errors(f, false, same, &bases)),
            kernel: Box::new(move || {
                k(black_box(&cos), alpha, &mut out);
                black_box(&out);
            }),
        }
    };
    let first_other = rows.len();
    rows.push(contender("f32::powf (std)", std_fn, std_powf));
    rows.push(contender("libm::powf", libm_fn, libm_powf));
    rows.push(contender(
        "micromath F32Ext::powf",
        micromath_fn,
        micromath_powf,
    ));
    let contender64 = |name: &str, f: Scalar64, k: fn(&[f64], f64, &mut [f64])| {
        let (bases, cos) = (inputs.bases64.clone(), inputs.cos64.clone());
        let mut out = vec![0.0f64; LEN];
        Row {
            name: name.to_string(),
            kind: Kind::Contender,
            ty: Ty::F64,
            errors: Box::new(move || errors64(f, false, same, &bases)),
            kernel: Box::new(move || {
                k(black_box(&cos), f64::from(alpha), &mut out);
                black_box(&out);
            }),
        }
    };
    let first_other64 = rows64.len();
    rows64.push(contender64("f64::powf (std)", std_fn64, std_pow64));
    rows64.push(contender64("libm::pow", libm_fn64, libm_pow64));
    let n32 = rows.len();
    rows.append(&mut rows64);

    if let Some(w) = &args.workload {
        if w != "none" {
            let k: usize = w.parse()?;
            let kernel = &mut rows.get_mut(k).ok_or("no such row")?.kernel;
            for _ in 0..WORKLOAD_ROUNDS {
                kernel();
            }
        }
        return Ok(());
    }

    // Timings first (interleaved over every row of both types, best of ROUNDS), then the error
    // sweeps.
    let rounds: usize = if args.quick { 5 } else { 400 };
    let mut best = vec![f64::INFINITY; rows.len()];
    for round in 0..rounds {
        for k in 0..rows.len() {
            let i = (k + round) % rows.len();
            let t = Instant::now();
            (rows[i].kernel)();
            best[i] = best[i].min(t.elapsed().as_secs_f64() * 1e9 / LEN as f64);
        }
    }
    let load = load();
    let errs: Vec<Errors> = rows.iter().map(|r| (r.errors)()).collect();
    let instr = if args.instructions.is_some() {
        Some(instructions(rows.len())?)
    } else {
        None
    };

    for (ty, range, first) in [
        (Ty::F32, 0..n32, first_other),
        (Ty::F64, n32..rows.len(), n32 + first_other64),
    ] {
        let (std_ns, libm_ns) = (best[first], best[first + 1]);
        let (t, libm, ulps) = match ty {
            Ty::F32 => ("f32", "libm::powf", "max ulps (f32)"),
            Ty::F64 => ("f64", "libm::pow", "max ulps (f64)"),
        };
        println!(
            "pow: c^a for c in [0, 1], {t}; errors over a in {{1, 10, 100, 1000, 1e4}}, timing at a = 100"
        );
        println!(
            "(max rel error and ulps where the exact value >= 2^-32; best of {rounds} interleaved rounds; load average {load})"
        );
        println!();
        let (ih, il) = if instr.is_some() {
            (" instructions/eval |", "---|")
        } else {
            ("", "")
        };
        println!(
            "| tier | max abs error | max rel error | {ulps} | ns/eval | vs {libm} | vs {t}::powf |{ih}"
        );
        println!("|---|---|---|---|---|---|---|{il}");
        for i in range {
            let e = errs[i];
            let ulps = if e.ulps < 1e4 {
                format!("{:.3}", e.ulps)
            } else {
                format!("{:.2e}", e.ulps)
            };
            let ir = instr
                .as_ref()
                .map_or(String::new(), |v| format!(" {:.1} |", v[i]));
            println!(
                "| {} | {:.2e} | {:.2e} | {ulps} | {:.2} | {} | {} |{ir}",
                rows[i].name,
                e.abs,
                e.rel,
                best[i],
                versus(libm_ns, best[i]),
                versus(std_ns, best[i])
            );
        }
        println!();
    }

    // The plots: time per evaluation (`--plot`), instructions per evaluation (`--instructions`).
    let points = |x: &dyn Fn(usize) -> f64| -> Vec<Point> {
        rows.iter()
            .enumerate()
            .zip(&errs)
            .filter_map(|((i, r), e)| {
                let label = match &r.kind {
                    Kind::Tier(l) => l.clone(),
                    Kind::Contender => r.name.replace(" (std)", ""),
                    Kind::TableOnly => return None,
                };
                Some(Point {
                    label,
                    kind: r.kind.clone(),
                    ty: r.ty,
                    x: x(i),
                    rel: e.rel,
                })
            })
            .collect()
    };
    let arch = std::env::consts::ARCH;
    let command = "cargo run --release -p phong-pictures --bin tradeoff --";
    if let Some(path) = &args.plot {
        let note = format!(
            "{arch}, one run, best of {rounds} interleaved rounds, load average {load}; `{command} --plot PATH`"
        );
        let x_desc = "ns per evaluation (α = 100, 4096 cosines, best of the interleaved rounds)";
        plot(path, &points(&|i| best[i]), x_desc, &note)?;
        println!("wrote {} and its csv", path.display());
    }
    if let (Some(path), Some(v)) = (&args.instructions, &instr) {
        let note = format!(
            "{arch}, instructions counted by callgrind (load-independent); `{command} --instructions PATH`"
        );
        let x_desc = "instructions per evaluation (callgrind; α = 100, 4096 cosines)";
        plot(path, &points(&|i| v[i]), x_desc, &note)?;
        println!("wrote {} and its csv", path.display());
    }
    if args.quick {
        return Ok(());
    }

    // Whole-buffer Blinn-Phong.
    let raw = sphere_normals();
    let normals: Vec<Vec3<f32>> = raw.iter().map(|&a| Vec3::from(a)).collect();
    let gnormals: Vec<glam::Vec3> = raw.iter().map(|&a| glam::Vec3::from(a)).collect();
    let mut rgb = vec![Rgb::<f32>::BLACK; SIDE * SIDE];
    let mut gout = vec![glam::Vec3::ZERO; SIDE * SIDE];
    let s = scene();
    let mut loops = BufferLoops(Vec::new());
    registry::for_each_tier(&mut loops);
    let loops = loops.0;
    // The batch API at the default tier, struct of arrays.
    let (m, dl) = soa_scene(&s);
    let nx: Vec<f32> = raw.iter().map(|a| a[0]).collect();
    let ny: Vec<f32> = raw.iter().map(|a| a[1]).collect();
    let nz: Vec<f32> = raw.iter().map(|a| a[2]).collect();
    let (mut or, mut og, mut ob) = (
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
        vec![0.0f32; nx.len()],
    );
    const BUF_ROUNDS: usize = 9;
    let n = loops.len() + 3;
    let mut bbest = vec![f64::INFINITY; n];
    let px = (SIDE * SIDE) as f64;
    for round in 0..BUF_ROUNDS {
        for k in 0..n {
            let i = (k + round) % n;
            let t = Instant::now();
            if i < loops.len() {
                (loops[i].1)(&s, black_box(&normals), &mut rgb);
                black_box(&rgb);
            } else if i == loops.len() {
                shade_glam(&s, black_box(&gnormals), &mut gout);
                black_box(&gout);
            } else if i == loops.len() + 2 {
                shade_soa_default(
                    &m,
                    &dl,
                    [black_box(&nx), &ny, &nz],
                    [&mut or, &mut og, &mut ob],
                );
                black_box(&or);
            } else {
                copy_roof(black_box(&gnormals), &mut gout);
                black_box(&gout);
            }
            bbest[i] = bbest[i].min(t.elapsed().as_secs_f64() * 1e9 / px);
        }
    }
    let (glam_ns, copy_ns) = (bbest[loops.len()], bbest[loops.len() + 1]);
    println!();
    println!(
        "Whole-buffer Blinn-Phong, 1024^2 sphere normals, a = 100, f32 RGB out (best of {BUF_ROUNDS} interleaved rounds)"
    );
    println!();
    println!("| loop | ns/pixel | vs copy roof | vs glam + f32::powf |");
    println!("|---|---|---|---|");
    let names = loops.iter().map(|l| l.0.as_str()).chain([
        "glam Vec3 + f32::powf",
        "copy of the buffer (roof)",
        "Shader<Clamped, BlinnPhong> (default) shade_directional_soa",
    ]);
    for (i, name) in names.enumerate() {
        println!(
            "| {name} | {:.2} | {} | {} |",
            bbest[i],
            versus(copy_ns, bbest[i]),
            versus(glam_ns, bbest[i])
        );
    }

    // The worst case for the batch: every pixel in the highlight, so no chunk of pixels is
    // dark (the sphere's normals pulled to within 19.5° of h: n' = (n + 3h)/|n + 3h|, where
    // (n'·h)^100 ≥ 0.0029, far above the default tier's cut) and every pixel raises its `pow`.
    let h = glam::Vec3::from(s.h);
    let lit: Vec<glam::Vec3> = gnormals
        .iter()
        .map(|&n| (n + 3.0 * h).normalize())
        .collect();
    let (lx, ly, lz): (Vec<f32>, Vec<f32>, Vec<f32>) = (
        lit.iter().map(|n| n.x).collect(),
        lit.iter().map(|n| n.y).collect(),
        lit.iter().map(|n| n.z).collect(),
    );
    let mut wbest = [f64::INFINITY; 2];
    for round in 0..BUF_ROUNDS {
        for k in 0..2 {
            let i = (k + round) % 2;
            let t = Instant::now();
            if i == 0 {
                shade_glam(&s, black_box(&lit), &mut gout);
                black_box(&gout);
            } else {
                shade_soa_default(
                    &m,
                    &dl,
                    [black_box(&lx), &ly, &lz],
                    [&mut or, &mut og, &mut ob],
                );
                black_box(&or);
            }
            wbest[i] = wbest[i].min(t.elapsed().as_secs_f64() * 1e9 / px);
        }
    }
    println!();
    println!(
        "The same, every pixel in the highlight (normals within 19.5 degrees of h: no dark chunk)"
    );
    println!();
    println!("| loop | ns/pixel | vs glam + f32::powf |");
    println!("|---|---|---|");
    println!(
        "| glam Vec3 + f32::powf | {:.2} | {} |",
        wbest[0],
        versus(wbest[0], wbest[0])
    );
    println!(
        "| Shader<Clamped, BlinnPhong> (default) shade_directional_soa | {:.2} | {} |",
        wbest[1],
        versus(wbest[0], wbest[1])
    );
    Ok(())
}

/// A loop that takes `ns` per pixel against one that takes `other_ns`, as a ratio of at least
/// one: "1.59x faster", "4.76x slower", or "1.00x" (the same to two digits).
fn versus(other_ns: f64, ns: f64) -> String {
    let r = other_ns / ns;
    if format!("{r:.2}") == "1.00" {
        "1.00x".to_string()
    } else if r > 1.0 {
        format!("{r:.2}x faster")
    } else {
        format!("{:.2}x slower", 1.0 / r)
    }
}
