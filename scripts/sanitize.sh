#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs the tests
# there, two at a time (docs/robustness.md):
#   scripts/sanitize.sh          every test
#   scripts/sanitize.sh --quick  the graph, codegen, cli, nodes, fuzz and property suites only (CI)
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache without the clone's own path in its hash: a fresh clone elsewhere (CI) reuses earlier builds.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
bash scripts/setup.sh
build_dir=${SHADEGRAPH_ASAN_BUILD_DIR:-build-asan}
quick=false
[ "${1:-}" = "--quick" ] && quick=true
if [ ! -f "$build_dir/build.ninja" ]; then
  # No benchmarks: they are not run here, and built instrumented they would only cost CI time.
  # Warnings are not errors here: GCC's sanitizer instrumentation brings false -Wmaybe-uninitialized.
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADEGRAPH_SANITIZE=ON -DSHADEGRAPH_BENCHMARKS=OFF
fi
if $quick; then
  cmake --build "$build_dir" -j "${SHADEGRAPH_JOBS:-2}" --target graph_tests codegen_tests cli_tests node_tests \
    fuzz_tests property_tests shadegraph
else
  cmake --build "$build_dir" -j "${SHADEGRAPH_JOBS:-2}"
fi

# Every report stops the test that caused it.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa_shader_cache"
asan="halt_on_error=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
supp="suppressions=$PWD/scripts/lsan_suppressions.txt:print_suppressions=0"
# Tests that draw with Mesa: its DRI driver is unloaded before LeakSanitizer looks at the heap, so
# what llvmpipe keeps for the process's life shows up as leaks in "<unknown module>" that no
# suppression can name. Those tests run without leak checking; every other test with it.
gl_labels='render|golden|window'
gl_names='RenderWorkerTest|Cli\.Render'
status=0
ctest_run() { ctest --test-dir "$build_dir" -j 2 --output-on-failure --timeout 1500 "$@" || status=1; }
if $quick; then
  ASAN_OPTIONS="$asan:detect_leaks=1" LSAN_OPTIONS="$supp" ctest_run -L 'graph|codegen|cli|nodes|fuzz|property' -E "$gl_names"
  ASAN_OPTIONS="$asan:detect_leaks=0" ctest_run -R 'Cli\.Render'
else
  ASAN_OPTIONS="$asan:detect_leaks=1" LSAN_OPTIONS="$supp" ctest_run -LE "$gl_labels" -E "$gl_names"
  ASAN_OPTIONS="$asan:detect_leaks=0" ctest_run -L "$gl_labels"
  ASAN_OPTIONS="$asan:detect_leaks=0" ctest_run -R "$gl_names"
fi
exit $status
