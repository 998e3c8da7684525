#!/usr/bin/env bash
# relocatable install: install into a prefix, move the prefix, hide nothing but compile in no
# build or source path; then run a sweep (with its plot) and a render from the moved prefix.
# usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d /tmp/amosclimb_install.XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
mv "$work/prefix" "$work/moved"
bin=$work/moved/bin/amosclimb
# debug information names the sources by design: look at the stripped program only
for f in "$bin" "$work/moved/lib/amosclimb/libamosclimb_render.so"; do
  strip -o "$work/stripped" "$f"
  if grep -a -q -F -e "$build" -e "$src/scripts" "$work/stripped"; then
    echo "install_test: $f names a build or source path" >&2
    exit 1
  fi
done
test -x "$work/moved/share/amosclimb/scripts/plot_sweep.py"

cat >"$work/e.yaml" <<YAML
scenario: $src/scenarios/step_13cm.yaml
heights: [0.09]
trials: 1
set: ["duration=0.3"]
YAML
cd "$work"
env -u AMOSCLIMB_SCRIPTS_DIR -u AMOSCLIMB_RENDER_MODULE "$bin" sweep e.yaml --out sweep --quiet >sweep.log
test -s sweep/summary.json
test -s sweep/success_rate.png || { echo "install_test: no plot"; cat sweep.log; exit 1; }
env -u AMOSCLIMB_RENDER_MODULE "$bin" render "$src/scenarios/stand.yaml" --out frames --fps 10 \
  --size 160x120 --set duration=0.3 >render.log
n=$(ls frames/*.png | wc -l)
((n == 3)) || { echo "install_test: $n frames, expected 3"; cat render.log; exit 1; }
echo "install_test: ok (sweep, plot and $n frames from a moved prefix)"
