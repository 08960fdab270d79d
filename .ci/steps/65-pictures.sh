#!/usr/bin/env bash
# The README's pictures (doc/img/) must be exactly what the spheres program renders: regenerate
# them and fail if any file changed (after changing the model or the tiers, rerun the command
# below and commit the images). Then the speed against accuracy plot: built and drawn in its
# quick form (its timings are the load's, so it is checked for its contents, not compared): a
# valid PNG, and its data (the CSV beside it) has a point in f32 and in f64 for every tier the
# registry lists. Both programs are in the pictures/ crate, so `cargo test` never builds plotters.
set -euo pipefail
cd "$(dirname "$0")/../.."

# The dev profile: it renders the same bytes as --release (no fast-math, no FMA contraction).
cargo run --locked -p phong-pictures --bin spheres -- doc/img 128
if ! git diff --exit-code --stat -- doc/img; then
  echo "doc/img is stale: run 'cargo run --release -p phong-pictures --bin spheres -- doc/img 128' and commit" >&2
  exit 1
fi

out=target/pictures-check
mkdir -p "$out"
rm -f "$out/tradeoff.png" "$out/tradeoff.csv"
cargo run --locked -p phong-pictures --bin tradeoff -- --quick --plot "$out/tradeoff.png"
python3 pictures/check_png.py doc/img/*.png "$out/tradeoff.png"

tiers=$(cargo run --quiet --locked -p phong-pictures --bin tradeoff -- --list-tiers)
[ -n "$tiers" ] || { echo "the registry listed no tier" >&2; exit 1; }
missing=0
while IFS= read -r tier; do
  for ty in f32 f64; do
    if ! awk -F, -v t="$tier" -v ty="$ty" \
      '$1 == "tier" && $2 == t && $3 == ty && $4 > 0 && $5 != "" { found = 1 } END { exit !found }' \
      "$out/tradeoff.csv"; then
      echo "the plot has no $ty point for the tier $tier" >&2
      missing=1
    fi
  done
done <<< "$tiers"
[ "$missing" = 0 ]
echo "tradeoff plot: a point in f32 and f64 for each of the $(wc -l <<< "$tiers") registered tiers"
