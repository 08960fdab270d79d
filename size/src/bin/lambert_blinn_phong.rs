//! Ambient + clamped Lambert + Blinn-Phong at the fast tier, one directional light.
#![no_std]
#![no_main]

use phong::{BlinnPhong, Clamped};
use phong_size as _;

/// The precision tier measured: the fast tier belongs here (`phong::Fast`); until it exists,
/// the exact tier. This line is the only one to change.
type Tier = phong::Exact;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, BlinnPhong<Tier>>();
    }
}
