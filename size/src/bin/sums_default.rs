//! The sums over lights (`shade_directional`, `shade_point`, `shade_lights`) of ambient +
//! clamped Lambert + Blinn-Phong at the default tier (`Faithful`).
#![no_std]
#![no_main]

use phong::{BlinnPhong, Clamped};
use phong_size as _;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run_sums::<Clamped, BlinnPhong>();
    }
}
