#!/usr/bin/env bash
# Builds the benchmarks in Release (build-release/) and runs them; figures go to docs/performance.md by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
SHADEGRAPH_BUILD_DIR=build-release bash scripts/build.sh -DCMAKE_BUILD_TYPE=Release
export LIBGL_ALWAYS_SOFTWARE=1 MESA_SHADER_CACHE_DISABLE=true
nproc; grep -m1 "model name" /proc/cpuinfo || true; uptime
build-release/tests/bench/codegen_bench "$@"
build-release/tests/bench/render_bench "$@"
build-release/tests/bench/cache_bench "$@"  # sets up its own Mesa cache folder
build-release/tests/bench/evaluator_bench "$@"  # its own Mesa cache folder too
build-release/tests/bench/batch_bench "$@"  # the command line's batches, with Mesa's cache folders of its own
build-release/tests/editor/edit_latency_bench "$@"
bash tests/bench/idle_cpu.sh build-release/editor/shadegraph-editor  # a real window under Xvfb
build-release/tests/editor/editor_bench "$@"
# The canvas drawn for real needs a window: under Xvfb when there is no display.
if [ -n "${DISPLAY:-}" ]; then build-release/tests/editor/canvas_gl_bench "$@"
else xvfb-run -a -s "-screen 0 1600x1000x24" build-release/tests/editor/canvas_gl_bench "$@"; fi
