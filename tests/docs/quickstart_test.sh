#!/usr/bin/env bash
# runs every ```sh block of docs/quickstart.md, in order, in a scratch copy of the repository's
# data, with build/bin/amosclimb the binary under test. any failing command fails the test.
# usage: quickstart_test.sh SOURCE_DIR BINARY
set -euo pipefail
src=$1 bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for d in scenarios models experiments scripts; do ln -s "$src/$d" "$work/$d"; done
mkdir -p "$work/build/bin"
ln -s "$bin" "$work/build/bin/amosclimb"
awk '/^```sh$/ { on = 1; next } /^```$/ { on = 0 } on' "$src/docs/quickstart.md" > "$work/steps.sh"
[ -s "$work/steps.sh" ] || { echo "quickstart_test: no sh blocks in docs/quickstart.md"; exit 1; }
cd "$work"
bash -euo pipefail -x steps.sh
