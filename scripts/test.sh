#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (CTest, two at a time).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${SHADEGRAPH_BUILD_DIR:-build}
# Software GL everywhere (same pixels on every machine), Mesa's shader cache kept out of $HOME.
export LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa_shader_cache"
ctest --test-dir "$build_dir" -j 2 --output-on-failure "$@"
