//! Fuzz target: see `phong_fuzz::directions`.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong_fuzz::codec::{decode, is_f64};

fuzz_target!(|data: &[u8]| {
    if is_f64(data) {
        phong_fuzz::directions::<f64>(&decode(data));
    } else {
        phong_fuzz::directions::<f32>(&decode(data));
    }
});
