#!/usr/bin/env bash
# Code size per composition: builds the no_std programs in size/ for
# thumbv7em-none-eabihf (release, LTO, opt-level "s", panic=abort), prints their .text bytes as
# the README's table, and fails if the Lambert-only program links any pow, exp or log code.
# Runs from the repository root; about 1 minute on a clean clone.
set -euo pipefail
cd "$(dirname "$0")/../.."

rustup target add thumbv7em-none-eabihf >/dev/null
rustup component add llvm-tools >/dev/null
bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin"
size="$bin/llvm-size"
nm="$bin/llvm-nm"

# The programs measured, with what each composes: the ONE list of this step.
programs=(
  "lambert|ambient + Lambert (clamped)"
  "lambert_blinn_phong|ambient + Lambert + Blinn-Phong, fast tier"
  "phong_exact|ambient + Lambert + Phong, exact tier"
)

build() {
  cargo build --quiet --manifest-path size/Cargo.toml --config size/.cargo/config.toml "$@"
}
build --release
build --profile symbols # no LTO: every libm function keeps its symbol
out=size/target/thumbv7em-none-eabihf

echo "| program | composition | .text bytes |"
echo "|---|---|---:|"
for p in "${programs[@]}"; do
  name=${p%%|*}
  text=$("$size" -A "$out/release/$name" | awk '$1 == ".text" {print $2}')
  echo "| \`$name\` | ${p#*|} | $text |"
done

# What the check looks for: any symbol naming pow, exp or log (libm's powf, expf, exp2f, logf,
# log2f, ...), in the non-LTO build where they cannot hide inside `main`.
math_symbols() { "$nm" -C "$out/symbols/$1" | grep -iE 'pow|exp|log' || true; }

# The check must be able to fail: it has to see libm's pow in the Phong program.
if [ -z "$(math_symbols phong_exact)" ]; then
  echo "size check is blind: no pow/exp/log symbol found in phong_exact" >&2
  exit 1
fi
found=$(math_symbols lambert)
if [ -n "$found" ]; then
  echo "the Lambert-only program links pow/exp/log code:" >&2
  echo "$found" >&2
  exit 1
fi
echo "ok: the Lambert-only program links no pow, exp or log code (phong_exact links: $(math_symbols phong_exact | awk '{print $3}' | paste -sd' ' -))"
