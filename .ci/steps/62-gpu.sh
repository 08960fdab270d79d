#!/usr/bin/env bash
# The WGSL chunks (`phong::wgsl`, feature `wgsl`) on a GPU: the gpu/ crate validates every chunk
# with naga (and translates it to GLSL ES 300), then runs each through wgpu compute shaders on
# lavapipe (Mesa's CPU Vulkan driver, Debian's mesa-vulkan-drivers, installed if missing) over
# the crate's edge lists and 1e5 random cases per chunk, against the crate's own f32 results:
# within the bounds doc/gpu.md states, and bit-equal but for the hardware pow (PHONG_GPU_EXACT);
# then renders the README's spheres through wgpu and compares them with the CPU's.
# gpu/ has its own target dir (gpu/target), cacheable apart from the root's. Cold: see
# doc/gpu.md (most of it is building wgpu once).
set -euo pipefail
cd "$(dirname "$0")/../.."

icd() { ls /usr/share/vulkan/icd.d/lvp_icd.*.json 2>/dev/null | head -1; }
if [ -z "$(icd)" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends mesa-vulkan-drivers >/dev/null
fi
# lavapipe only, even where the machine has a real GPU: the bit-equality is lavapipe's.
export VK_ICD_FILENAMES
VK_ICD_FILENAMES=$(icd)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}

cd gpu
cargo fmt --check
cargo clippy --locked --all-targets -- -D warnings
PHONG_GPU_EXACT=1 PHONG_GPU_REPORT=1 cargo test --locked -- --nocapture --test-threads 1
# The README's sphere pictures through wgpu: fails if a channel differs from the CPU's (or the
# README's doc/img/ file) by more than 1/255 after sRGB encoding. The debug build shares the
# test build's dependencies.
cargo run --locked --example spheres -- target/phong-out 128
