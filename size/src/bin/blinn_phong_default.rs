//! Ambient + clamped Lambert + Blinn-Phong at the default tier (`Faithful`), one directional
//! light: `prepare` and `shade`.
#![no_std]
#![no_main]

use phong::{BlinnPhong, Clamped};
use phong_size as _;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, BlinnPhong>();
    }
}
