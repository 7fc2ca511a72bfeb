#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and
# runs CTest there (two at a time); extra args go to ctest (e.g. -L 'graph|codegen'). docs/robustness.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${SHADEGRAPH_ASAN_BUILD_DIR:-build-asan}
if [ ! -f "$build_dir/build.ninja" ]; then
  # Warnings are not errors here: GCC's sanitizer instrumentation brings false -Wmaybe-uninitialized.
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADEGRAPH_SANITIZE=ON
fi
cmake --build "$build_dir" -j "${SHADEGRAPH_JOBS:-2}"

# Every report stops the test that caused it. Leak checking stays on for our code; Mesa (llvmpipe,
# its LLVM JIT), EGL, GLX/X11 and fontconfig keep allocations for the process's lifetime, which
# LeakSanitizer reports at exit: scripts/lsan_suppressions.txt names those libraries only.
supp="$PWD/scripts/lsan_suppressions.txt"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1:check_initialization_order=1:detect_odr_violation=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa_shader_cache"
ctest --test-dir "$build_dir" -j 2 --output-on-failure --timeout 900 "$@"
