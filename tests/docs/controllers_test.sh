#!/usr/bin/env bash
# runs every ```sh block of docs/guide/controllers.md, in order, against this build installed
# into a scratch prefix (the page is written for an installed amosclimb).
# usage: controllers_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
awk '/^```sh$/ { on = 1; next } /^```$/ { on = 0 } on' "$src/docs/guide/controllers.md" \
  > "$work/steps.sh"
[ -s "$work/steps.sh" ] || { echo "controllers_test: no sh blocks"; exit 1; }
cd "$work"
env -u AMOSCLIMB_DATA_DIR PATH="$work/prefix/bin:$PATH" bash -euo pipefail -x steps.sh
