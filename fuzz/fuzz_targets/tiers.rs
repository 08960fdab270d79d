//! Fuzz target: every precision tier through `phong_fuzz::tier`. Add new tiers (with the
//! monotonicity tolerance their docs state) to the list below. Every tier is exactly monotone
//! (tests/edge_cases.rs checks it next to 1 for all of them), so the tolerance is exact.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong::precision::{Fast, NearMirror, Schlick, SphericalGaussian};
use phong::tolerance::Tolerance;
use phong::Exact;
use phong_fuzz::codec::{decode, is_f64};
use phong_fuzz::tier;

macro_rules! all_tiers {
    ($c:expr, $t:ty) => {
        tier::<Exact, $t>($c, Tolerance::EXACT);
        tier::<Fast, $t>($c, Tolerance::EXACT);
        tier::<NearMirror<Exact>, $t>($c, Tolerance::EXACT);
        tier::<NearMirror<Fast>, $t>($c, Tolerance::EXACT);
        tier::<SphericalGaussian, $t>($c, Tolerance::EXACT);
        tier::<Schlick, $t>($c, Tolerance::EXACT);
    };
}

fuzz_target!(|data: &[u8]| {
    if is_f64(data) {
        all_tiers!(&decode::<f64>(data), f64);
    } else {
        all_tiers!(&decode::<f32>(data), f32);
    }
});
