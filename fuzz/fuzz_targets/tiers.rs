//! Fuzz target: every registered precision tier (`phong::registry`), each monotone within the
//! reversal its `Pow::FACTS.monotone.anywhere` states (none is exactly monotone everywhere:
//! libm's `pow` reverses by up to one ulp, the fast kernels by up to twice their relative bound,
//! Schlick's rational by up to `4ε` relative). A new tier is fuzzed as soon as it is registered.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    phong_fuzz::tiers(data);
});
