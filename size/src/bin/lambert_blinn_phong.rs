//! Ambient + clamped Lambert + Blinn-Phong at the fast tier, one directional light.
#![no_std]
#![no_main]

use phong::{BlinnPhong, Clamped};
use phong_size as _;

/// The precision tier measured: the fast tier (`exp2`/`log2` polynomials, no libm `pow`).
type Tier = phong::precision::Fast;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, BlinnPhong<Tier>>();
    }
}
