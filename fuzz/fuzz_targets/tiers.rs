//! Fuzz target: every precision tier through `phong_fuzz::tier`. Add new tiers (with the
//! monotonicity tolerance their docs state) to the list below. Every tier is exactly monotone
//! next to `c = 1` (tests/edge_cases.rs); elsewhere the approximate tiers are monotone up to
//! rounding (the fuzzer found Schlick's rational one ulp off near the smallest normal cosine,
//! tests/regressions.rs), so they are checked within two ulps and the exact tier exactly.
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
        tier::<Fast, $t>($c, Tolerance::ulps(2));
        tier::<NearMirror<Exact>, $t>($c, Tolerance::EXACT);
        tier::<NearMirror<Fast>, $t>($c, Tolerance::ulps(2));
        tier::<SphericalGaussian, $t>($c, Tolerance::ulps(2));
        tier::<Schlick, $t>($c, Tolerance::ulps(2));
    };
}

fuzz_target!(|data: &[u8]| {
    if is_f64(data) {
        all_tiers!(&decode::<f64>(data), f64);
    } else {
        all_tiers!(&decode::<f32>(data), f32);
    }
});
