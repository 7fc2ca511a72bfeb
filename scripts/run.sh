#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the editor on an example. With no display
# it says so and instead checks and compiles every example headlessly into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${SHADEGRAPH_BUILD_DIR:-build}
example=${1:-examples/blinn_phong_sphere.json}

if [ -x "$build_dir/editor/shadegraph-editor" ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build_dir/editor/shadegraph-editor" "$example"
fi

if [ -x "$build_dir/editor/shadegraph-editor" ]; then
  echo "run: no display (DISPLAY is unset), so the editor cannot open; working headlessly instead."
fi
export LIBGL_ALWAYS_SOFTWARE=1
mkdir -p out
"$build_dir/cli/shadegraph" validate examples/*.json
for graph in examples/*.json; do
  name=$(basename "$graph" .json)
  "$build_dir/cli/shadegraph" compile "$graph" -o "out/$name.frag"
done
echo "run: compiled every example to out/*.frag"
if "$build_dir/cli/shadegraph" render --help >/dev/null 2>&1; then
  "$build_dir/cli/shadegraph" render examples/*.json -o out/
  echo "run: rendered every example to out/*.png"
fi
