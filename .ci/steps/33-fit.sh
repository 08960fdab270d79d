#!/usr/bin/env bash
# The fast tier's f32 polynomial constants are what tools/fit.py fits (Lawson minimax in mpmath,
# deterministic): refit them and fail on any difference from src/math/fast.rs. About 1.5 min on
# the 2-core VM (three fits in parallel); `--check --all` adds the f64 fits (several minutes).
set -euo pipefail
cd "$(dirname "$0")/../.."
python3 -c 'import mpmath' 2>/dev/null || pip install --quiet --break-system-packages mpmath==1.3.0 ||
  pip install --quiet mpmath==1.3.0
python3 tools/fit.py --check
