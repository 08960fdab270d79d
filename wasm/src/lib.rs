//! A thin C-ABI wrapper around `phong`'s `f32` functions, built as a `cdylib` for
//! `wasm32-unknown-unknown` and loaded by `check.mjs` under node.
//!
//! Every shading export takes and returns plain `f32` (a vector result is returned one
//! component at a time, selected by `i` = 0, 1, 2 for x, y, z; any other `i` gives NaN). Where
//! `phong` would return an error (an invalid exponent, reflectance or intensity; a vector that
//! cannot be normalised) the export returns NaN, which no evaluation function of `phong` ever
//! returns. [`hand_passed`] and [`hand_failed`] run the hand-derived cases of `phong-support`
//! inside the module and return how many held and how many did not.
//!
//! This crate is separate from `phong` because `#[no_mangle]` is not allowed under `phong`'s
//! `#![forbid(unsafe_code)]`; it uses `std` (available on `wasm32-unknown-unknown`), so it needs
//! no panic handler of its own.

use phong::tolerance::{check, Tolerance};
use phong::{Exponent, Float, Light, Material, Rgb, Vec3};
use phong_support::hand::{self, Report};

fn component(v: Vec3<f32>, i: u32) -> f32 {
    match i {
        0 => v.x,
        1 => v.y,
        2 => v.z,
        _ => f32::NAN,
    }
}

/// `phong::lambert(n, l)`: `max(0, n·l)`, limited to `[0, 1]`.
#[no_mangle]
pub extern "C" fn lambert(nx: f32, ny: f32, nz: f32, lx: f32, ly: f32, lz: f32) -> f32 {
    phong::lambert(Vec3::new(nx, ny, nz), Vec3::new(lx, ly, lz))
}

/// `phong::lambert_two_sided(n, l)`: `|n·l|`, limited to `[0, 1]`.
#[no_mangle]
pub extern "C" fn lambert_two_sided(nx: f32, ny: f32, nz: f32, lx: f32, ly: f32, lz: f32) -> f32 {
    phong::lambert_two_sided(Vec3::new(nx, ny, nz), Vec3::new(lx, ly, lz))
}

/// Component `i` of `phong::reflect(l, n) = 2(n·l)n − l`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn reflect(lx: f32, ly: f32, lz: f32, nx: f32, ny: f32, nz: f32, i: u32) -> f32 {
    component(
        phong::reflect(Vec3::new(lx, ly, lz), Vec3::new(nx, ny, nz)),
        i,
    )
}

/// Component `i` of `phong::halfway(l, v) = (l + v)/|l + v|`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn halfway(lx: f32, ly: f32, lz: f32, vx: f32, vy: f32, vz: f32, i: u32) -> f32 {
    component(
        phong::halfway(Vec3::new(lx, ly, lz), Vec3::new(vx, vy, vz)),
        i,
    )
}

/// Component `i` of `Vec3::try_normalize`, or NaN where it fails.
#[no_mangle]
pub extern "C" fn try_normalize(x: f32, y: f32, z: f32, i: u32) -> f32 {
    match Vec3::new(x, y, z).try_normalize() {
        Ok(u) => component(u, i),
        Err(_) => f32::NAN,
    }
}

/// `phong::phong_lobe(n, l, v, α)`, or NaN for an invalid `α`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn phong_lobe(
    nx: f32,
    ny: f32,
    nz: f32,
    lx: f32,
    ly: f32,
    lz: f32,
    vx: f32,
    vy: f32,
    vz: f32,
    alpha: f32,
) -> f32 {
    match Exponent::new(alpha) {
        Ok(a) => phong::phong_lobe(
            Vec3::new(nx, ny, nz),
            Vec3::new(lx, ly, lz),
            Vec3::new(vx, vy, vz),
            a,
        ),
        Err(_) => f32::NAN,
    }
}

/// `phong::blinn_phong_lobe(n, h, α)`, or NaN for an invalid `α`.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn blinn_phong_lobe(
    nx: f32,
    ny: f32,
    nz: f32,
    hx: f32,
    hy: f32,
    hz: f32,
    alpha: f32,
) -> f32 {
    match Exponent::new(alpha) {
        Ok(a) => phong::blinn_phong_lobe(Vec3::new(nx, ny, nz), Vec3::new(hx, hy, hz), a),
        Err(_) => f32::NAN,
    }
}

/// A grey material and a white light (the channels are independent, so one channel is the
/// whole model), or `None` for values `phong` rejects.
fn grey(
    ra: f32,
    rd: f32,
    rs: f32,
    alpha: f32,
    la: f32,
    ld: f32,
    ls: f32,
) -> Option<(Material<f32>, Light<f32>)> {
    let m = Material::new(Rgb::splat(ra), Rgb::splat(rd), Rgb::splat(rs), alpha).ok()?;
    let l = Light::new(Rgb::splat(la), Rgb::splat(ld), Rgb::splat(ls)).ok()?;
    Some((m, l))
}

/// The exports of one full model (`phong::phong` or `phong::blinn_phong`): one channel for a
/// grey material and a grey light, NaN for invalid material or light values.
macro_rules! full_model {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[no_mangle]
        #[allow(clippy::too_many_arguments)]
        pub extern "C" fn $name(
            nx: f32,
            ny: f32,
            nz: f32,
            lx: f32,
            ly: f32,
            lz: f32,
            vx: f32,
            vy: f32,
            vz: f32,
            ra: f32,
            rd: f32,
            rs: f32,
            alpha: f32,
            la: f32,
            ld: f32,
            ls: f32,
        ) -> f32 {
            let (n, l, v) = (Vec3::new(nx, ny, nz), Vec3::new(lx, ly, lz), Vec3::new(vx, vy, vz));
            match grey(ra, rd, rs, alpha, la, ld, ls) {
                Some((m, light)) => phong::$name(&m, &light, n, l, v).r,
                None => f32::NAN,
            }
        }
    };
}

full_model! {
    /// One channel of the full `phong::phong` model for a grey material (`ra`, `rd`, `rs`, `α`)
    /// under a grey light (`la`, `ld`, `ls`), or NaN for invalid material or light values.
    phong
}

full_model! {
    /// One channel of the full `phong::blinn_phong` model; arguments as for [`phong()`].
    blinn_phong
}

/// Counts the outcomes of the hand-derived cases.
#[derive(Default)]
struct Count {
    passed: u32,
    failed: u32,
}

impl Report for Count {
    fn close<T: Float>(&mut self, _: &str, got: T, want: T, tol: Tolerance) {
        self.holds("", check(got, want, tol).is_ok());
    }
    fn holds(&mut self, _: &str, ok: bool) {
        if ok {
            self.passed += 1;
        } else {
            self.failed += 1;
        }
    }
}

fn hand_cases() -> Count {
    let mut k = Count::default();
    hand::run::<f32>(&mut k);
    hand::run::<f64>(&mut k);
    k
}

/// How many of `phong_support::hand::run`'s cases (for `f32` and `f64`) hold when run here.
#[no_mangle]
pub extern "C" fn hand_passed() -> u32 {
    hand_cases().passed
}

/// How many of `phong_support::hand::run`'s cases (for `f32` and `f64`) fail when run here.
#[no_mangle]
pub extern "C" fn hand_failed() -> u32 {
    hand_cases().failed
}
