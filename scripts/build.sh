#!/usr/bin/env bash
# Configures (once) and builds shadegraph into build/ with Ninja and ccache; extra args go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache without the clone's own path in its hash: a fresh clone elsewhere (CI) reuses earlier builds.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
build_dir=${SHADEGRAPH_BUILD_DIR:-build}
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADEGRAPH_WERROR=$werror "$@"
fi
cmake --build "$build_dir" -j "$(nproc)"
