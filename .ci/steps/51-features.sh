#!/usr/bin/env bash
# Every feature set passes its tests. With every feature the suite ran as the README's command
# in .ci/run and in full in 30-full.sh; here, with no feature (the default `cargo test`) the
# whole suite runs, and `cargo test --features F` for each feature F alone, cheaply: what
# differs from the featureless run is built and run, the rest is type-checked.
#   - run: the integration tests (tests/it, where each feature's tests are: tests/it/features.rs
#     for the interop impls, the kit and properties modules for `proptest`) and the doctests
#     (where a feature's absence shows at run time: the README's examples need `glam` and
#     `proptest`, and each feature's docs their own);
#   - checked: the library's unit tests and the examples (`cargo check --tests --examples`: a
#     missing `cfg` fails here). The unit tests are not run again per feature: they hold no
#     feature-gated code (the features are files of their own under src/features/, whose tests
#     are in tests/it/features.rs), so each feature alone runs the same unit tests on the same
#     code as the featureless run above, one whole test build of the crate less per feature;
#   - built: the library for a no_std target (thumbv7em-none-eabihf; not `proptest`, which
#     needs std).
# The step prints what each feature took. The default build's dependency rule (libm only) is
# checked by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
rustup target add thumbv7em-none-eabihf >/dev/null
# The scan behind "no feature-gated code in the unit tests": a `feature = "…"` in a file with
# unit tests outside src/features/ fails here (bytemuck's derive attributes are not tests').
gated=$(grep -rl '#\[cfg(test)\]' src --include='*.rs' | grep -v '^src/features/' |
  xargs grep -nE '(^|[^_a-z])feature = "' | grep -v 'cfg_attr(feature = "bytemuck", derive' || true)
if [ -n "$gated" ]; then
  echo "feature-gated code in a file with unit tests (move its tests to tests/it/features.rs):" >&2
  echo "$gated" >&2
  exit 1
fi
start=$SECONDS
cargo test --quiet --no-default-features
echo "ok: no features, the whole suite ($((SECONDS - start)) s)"
# Every feature in Cargo.toml's [features] table but `default`, read from the manifest, so a new
# feature is covered without editing this list.
features=$(python3 -c 'import tomllib; print(" ".join(f for f in tomllib.load(open("Cargo.toml", "rb"))["features"] if f != "default"))')
echo "features: $features"
for feature in $features; do
  start=$SECONDS
  only=(--no-default-features --features "$feature")
  cargo check --quiet --tests --examples "${only[@]}"
  cargo test --quiet --test it "${only[@]}"
  cargo test --quiet --doc "${only[@]}"
  if [ "$feature" = proptest ]; then
    # The strategies and the kit are for test suites, which run with std (proptest needs it).
    echo "ok: feature $feature alone (integration tests and doctests run, unit tests and examples checked; no no_std build: proptest needs std; $((SECONDS - start)) s)"
    continue
  fi
  cargo build --quiet --release "${only[@]}" --target thumbv7em-none-eabihf
  echo "ok: feature $feature alone (integration tests and doctests run, unit tests and examples checked, thumbv7em-none-eabihf build; $((SECONDS - start)) s)"
done
