#!/usr/bin/env bash
# Packaging, as crates.io and docs.rs see the crate: every file the README and the doc/ pages
# link to is in the package (`cargo package --list`), and `cargo package` (which builds the
# packaged sources on their own) passes without a warning. Needs a clean git tree, as on a fresh
# clone; set ALLOW_DIRTY=1 to try it on a tree with uncommitted changes.
set -euo pipefail
shopt -s globstar nullglob
cd "$(dirname "$0")/../.."
export CARGO_TERM_COLOR=never
dirty=${ALLOW_DIRTY:+--allow-dirty}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# $dirty is empty or one word: unquoted on purpose.
# shellcheck disable=SC2086
cargo package --list $dirty >"$tmp/list"

# Relative link targets of markdown links and images (`](target)`, `src="target"`), resolved
# from the linking file's folder; web addresses and in-page anchors are skipped.
missing=0
for page in README.md doc/**/*.md; do
  [ -f "$page" ] || continue
  dir=$(dirname "$page")
  { grep -oE '\]\([^) ]+' "$page" | sed 's/^](//' || true
    grep -oE 'src="[^"]+"' "$page" | sed 's/^src="//; s/"$//' || true
  } | while read -r target; do
    case "$target" in http://* | https://* | mailto:* | '#'*) continue ;; esac
    path=${target%%#*}
    [ "$dir" = . ] || path="$dir/$path"
    path=$(realpath -m --relative-to=. "$path")
    if ! grep -qxF "$path" "$tmp/list" && ! grep -q "^$path/" "$tmp/list"; then
      echo "$page links $target, which is not in the package" >&2
      echo x >>"$tmp/missing"
    fi
  done
done
[ ! -s "$tmp/missing" ] || missing=$(wc -l <"$tmp/missing")
if [ "$missing" -ne 0 ]; then
  echo "$missing linked file(s) missing from the package (see exclude/include in Cargo.toml)" >&2
  exit 1
fi
echo "ok: every file the README and doc/ link to is packaged ($(wc -l <"$tmp/list") files)"

# shellcheck disable=SC2086
if ! cargo package $dirty 2>"$tmp/stderr"; then
  cat "$tmp/stderr" >&2
  exit 1
fi
if grep -i 'warning' "$tmp/stderr" >&2; then
  echo "cargo package warned (above)" >&2
  exit 1
fi
echo "ok: cargo package builds the packaged crate without warnings"

# docs.rs's build (Cargo.toml's [package.metadata.docs.rs]: all features, `--cfg docsrs` for the
# feature badges) needs nightly rustdoc; skipped where no nightly toolchain is installed.
if rustup toolchain list | grep -q '^nightly'; then
  RUSTDOCFLAGS="--cfg docsrs -D warnings" CARGO_TARGET_DIR=target/docsrs \
    cargo +nightly doc --quiet --no-deps --all-features
  grep -q 'Available on <strong>crate feature <code>proptest</code></strong> only' \
    target/docsrs/doc/phong/kit/index.html ||
    { echo "docs.rs build: no feature badge on phong::kit" >&2; exit 1; }
  echo "ok: the docs.rs build (nightly, --cfg docsrs, all features) shows feature badges"
else
  echo "skipped: the docs.rs build (no nightly toolchain)"
fi
