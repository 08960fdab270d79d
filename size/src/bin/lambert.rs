//! Ambient + clamped Lambert, one directional light: must link no pow, exp or log.
#![no_std]
#![no_main]

use phong::{Clamped, NoSpecular};
use phong_size as _;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        phong_size::run::<Clamped, NoSpecular>();
    }
}
