//! Ambient + clamped Lambert + Blinn-Phong at `NearMirror<Faithful>` (its `1 − cos` kernel
//! computes in `f64`), one directional light: the program that shows the soft-double check
//! can see such code.
#![no_std]
#![no_main]

use phong::precision::{Faithful, NearMirror};
use phong::{BlinnPhong, Clamped};
use phong_size as _;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, BlinnPhong<NearMirror<Faithful>>>();
    }
}
