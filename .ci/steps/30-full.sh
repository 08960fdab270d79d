#!/usr/bin/env bash
# The tests that a debug build runs on a subset, in full: the batch and G-buffer bit-equality
# tests over every registered composition and every batch form (debug builds take the spanning
# set of `registry::for_each_composition_spanning`, with every form for three of them), and the
# sweeps that debug builds thin out. Built as the README's command builds (unoptimised, every
# feature, the dependencies reused from its build) with phong's own debug assertions off: a
# release build of every composition's kernels took over 7 CPU minutes on the 2-core VM
# without finishing. The white-furnace and exponent-conversion tables are printed into the
# log from the same build.
#
# Only the test modules whose work depends on debug assertions run here (every other test ran
# in the README's command with the same inputs, and with phong's debug assertions on): the
# modules are found by their `debug_assertions`, so a test that starts thinning itself out in
# debug builds runs in full here without a list to update. With cargo-nextest (if installed)
# the unit and integration tests run side by side; without it, `cargo test` runs one binary
# after the other.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
full=(--all-features
  --config 'profile.dev.package.phong.debug-assertions=false'
  --config 'profile.test.package.phong.debug-assertions=false')

# Module paths (`shading::batch::`, `precision::`) of the files that read `debug_assertions`.
lib_mods=$(grep -rl 'debug_assertions' src --include='*.rs' |
  sed 's|^src/||; s|/mod\.rs$||; s|\.rs$||; s|/|::|g; s|$|::|' | sort -u)
it_mods=$(grep -rl 'debug_assertions' tests/it --include='*.rs' | grep -v '/main\.rs$' |
  sed 's|^tests/it/||; s|\.rs$|::|' | sort -u)
[ -n "$lib_mods" ] && [ -n "$it_mods" ] || { echo "no module reads debug_assertions: the scan is blind" >&2; exit 1; }
echo "in full here: lib $(echo $lib_mods) and it $(echo $it_mods), then furnace:: and conversion:: (tables)"

if cargo nextest --version >/dev/null 2>&1; then
  filter=""
  for m in $lib_mods; do filter+="${filter:+ | }(kind(lib) & test(/^${m}/))"; done
  for m in $it_mods; do filter+=" | (binary(it) & test(/^${m}/))"; done
  cargo nextest run "${full[@]}" --lib --test it --no-fail-fast \
    -E "($filter) & not (test(/^furnace::/) | test(/^conversion::/))"
else
  echo "cargo-nextest not installed: cargo test instead"
  # shellcheck disable=SC2086
  cargo test "${full[@]}" --lib -- $lib_mods
  # shellcheck disable=SC2086
  cargo test "${full[@]}" --test it -- $it_mods --skip furnace:: --skip conversion::
fi
cargo test "${full[@]}" --test it -- furnace:: conversion:: --nocapture --test-threads 1
