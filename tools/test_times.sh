#!/usr/bin/env bash
# The figures of CONTRIBUTING.md's "How long the checks take", measured as a newcomer meets them:
# a fresh clone of the current commit in a temporary directory (dependencies already downloaded
# to ~/.cargo, an empty target/), then
#   cold:          `cargo test --all-features`, the README's command, from the empty target/;
#   edit-to-green: `touch src/geometry/vec3.rs`, then `cargo test --all-features` again;
#   CI (--ci):     `CI=true bash .ci/run` in a second fresh clone (tools already installed).
# Prints markdown: wall seconds, user+sys CPU seconds (less sensitive to other load) and the
# load average beside each, so a figure taken on a busy machine says so.
#
#   bash tools/test_times.sh          # cold and edit-to-green, a few minutes
#   bash tools/test_times.sh --ci     # and the whole CI, about ten minutes more
set -euo pipefail
cd "$(dirname "$0")/.."
ci=false
[ "${1:-}" = "--ci" ] && ci=true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD || commit="$commit (uncommitted changes not measured)"

clone() {
  git clone --quiet "$PWD" "$1"
  (cd "$1" && cargo fetch --quiet)
}

# Runs "$@" in $dir, timed; prints a table row (the load average before and after) and fails
# if the command fails, after printing the row marked "failed" (so a red CI run still shows
# where its time went).
row() {
  local what=$1
  shift
  local load status=0
  load=$(cut -d' ' -f1 /proc/loadavg)
  (cd "$dir" && /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$@" >"$tmp/log" 2>&1) || status=$?
  read -r wall user sys < <(tail -n 1 "$tmp/time")
  [ "$status" -eq 0 ] || what="$what, FAILED"
  printf '| %s | %.0f | %.0f | %s, %s |\n' "$what" "$wall" "$(echo "$user + $sys" | bc)" \
    "$load" "$(cut -d' ' -f1 /proc/loadavg)"
  if [ "$status" -ne 0 ]; then
    tail -n 40 "$tmp/log" >&2
    echo "failed: $what" >&2
    return 1
  fi
}

echo "Commit $commit, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, $(rustc --version)."
echo
echo "| what | wall s | CPU s (user+sys) | load average (1 min) before, after |"
echo "|---|---:|---:|---:|"
dir="$tmp/cold"
clone "$dir"
unset CARGO_TARGET_DIR
row 'cold `cargo test --all-features` (fresh clone, empty target/)' cargo test --all-features
touch "$dir/src/geometry/vec3.rs"
row 'edit-to-green: `touch src/geometry/vec3.rs`, `cargo test --all-features`' \
  cargo test --all-features
if $ci; then
  dir="$tmp/ci"
  clone "$dir"
  status=0
  row '`CI=true bash .ci/run` (fresh clone, tools installed)' env CI=true bash .ci/run || status=1
  echo
  echo "CI's steps, each header with the seconds since the start:"
  echo
  grep '^=== ' "$tmp/log" | sed 's/^/    /'
  [ "$status" -eq 0 ] || { cp "$tmp/log" /tmp/test_times_ci.log; echo "CI log: /tmp/test_times_ci.log" >&2; exit 1; }
fi
