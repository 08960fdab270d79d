//! Fuzz target: every precision tier through `phong_fuzz::tier`. Add new tiers (with the
//! monotonicity tolerance their docs state) to the list below.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong::tolerance::Tolerance;
use phong::Exact;
use phong_fuzz::codec::{decode, is_f64};
use phong_fuzz::tier;

fuzz_target!(|data: &[u8]| {
    if is_f64(data) {
        let c = decode::<f64>(data);
        tier::<Exact, f64>(&c, Tolerance::EXACT);
    } else {
        let c = decode::<f32>(data);
        tier::<Exact, f32>(&c, Tolerance::EXACT);
    }
});
