#!/usr/bin/env bash
# Code size per composition: builds the no_std programs in size/ for
# thumbv7em-none-eabihf (release, LTO, opt-level "s", panic=abort), prints their .text bytes as
# doc/performance.md's table, and fails if the Lambert-only program links any pow, exp or log
# code, or if a program of the fast or the default tier (prepare, shade, and the sums over
# lights) links any software-double routine.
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
  "blinn_phong_default|ambient + Lambert + Blinn-Phong, default tier"
  "sums_fast|the sums over lights (directional, point, mixed), fast tier"
  "sums_default|the sums over lights (directional, point, mixed), default tier"
  "near_mirror_faithful|ambient + Lambert + Blinn-Phong, NearMirror<Faithful>"
)

# The programs that must link no software-double code: the fast and the default tier.
f32_only=(lambert lambert_blinn_phong blinn_phong_default sums_fast sums_default)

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

# Software-double routines (compiler-builtins on the single-precision FPU): the EABI names
# (__aeabi_dadd, __aeabi_dmul, __aeabi_f2d, __aeabi_d2f, __aeabi_dcmp*, __aeabi_i2d, ...) and
# the generic ones (__adddf3, __muldf3, __divdf3, __extendsfdf2, __truncdfsf2, __fixdfsi, ...).
# Prints "size name" for each, in hex bytes, demangled (compiler_builtins::float::add::__adddf3).
soft_double() {
  "$nm" -C -S "$out/symbols/$1" | awk 'NF == 4 { print $2, $4 }' |
    grep -E ' (.*::)?(__aeabi_(d[a-z0-9]+|[a-z]*2d)|__[a-z]*(df[0-9]|dfsf|sfdf|dfsi|dfdi|sidf|didf|unorddf)[0-9]*)$' || true
}
soft_bytes() {
  local total=0 size _
  while read -r size _; do total=$((total + 16#$size)); done < <(soft_double "$1")
  echo "$total"
}

# Blind check: NearMirror<Faithful>'s kernel computes in f64, so its program must show them.
if [ "$(soft_bytes near_mirror_faithful)" -eq 0 ]; then
  echo "soft-double check is blind: nothing found in near_mirror_faithful" >&2
  exit 1
fi
for p in "${f32_only[@]}"; do
  found=$(soft_double "$p")
  if [ -n "$found" ]; then
    echo "$p links software-double code ($(soft_bytes "$p") bytes):" >&2
    echo "$found" >&2
    exit 1
  fi
done
echo "ok: ${f32_only[*]} link 0 bytes of software-double code (near_mirror_faithful links $(soft_bytes near_mirror_faithful) bytes: $(soft_double near_mirror_faithful | awk '{print $2}' | sed 's/.*:://' | paste -sd' ' -))"
