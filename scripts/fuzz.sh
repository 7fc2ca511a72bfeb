#!/usr/bin/env bash
# Builds graph_fuzzer (clang's libFuzzer with ASan and UBSan) into build-fuzz/ and fuzzes the
# front end (JSON load, save-load, validate, codegen, glslang) for SECONDS (default 60) in WORKERS
# processes (SHADEGRAPH_FUZZ_WORKERS, default 1) sharing one corpus, seeded from examples/,
# tests/data/bad/ and tests/data/fuzz_regressions/. Extra args go to libFuzzer. docs/robustness.md.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache without the clone's own path in its hash: a fresh clone elsewhere (CI) reuses earlier builds.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
seconds=${1:-60}
shift || true
workers=${SHADEGRAPH_FUZZ_WORKERS:-1}
build_dir=${SHADEGRAPH_FUZZ_BUILD_DIR:-build-fuzz}
bash scripts/setup.sh  # clang and libclang-rt-14-dev (libFuzzer) are on its list
if [ ! -f "$build_dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSHADEGRAPH_FUZZ=ON -DSHADEGRAPH_RENDER=OFF
fi
cmake --build "$build_dir" -j "${SHADEGRAPH_JOBS:-2}" --target graph_fuzzer

corpus="$build_dir/corpus"
artifacts="$build_dir/artifacts"
logs="$build_dir/logs"
mkdir -p "$corpus" "$artifacts" "$logs"
cp -n examples/*.json tests/data/bad/*.json "$corpus"/
find tests/data/fuzz_regressions -type f ! -name '*.md' -exec cp -n {} "$corpus"/ \;

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# -timeout: an input that takes 10 s is a hang; -max_len: graph files of the corpus's size and more.
flags=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 -dict=tests/fuzz/graph.dict
       -artifact_prefix="$artifacts/" -print_final_stats=1 -reload=1 "$@")
pids=()
for ((w = 0; w < workers; ++w)); do
  "$build_dir/tests/fuzz/graph_fuzzer" "${flags[@]}" "$corpus" > "$logs/worker-$w.log" 2>&1 &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done

total=0
for ((w = 0; w < workers; ++w)); do
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$logs/worker-$w.log" | tail -1)
  total=$((total + ${n:-0}))
done
echo "fuzz: $workers worker(s), ${seconds}s each, $total executions, corpus $(ls "$corpus" | wc -l) inputs"
if [ $status -ne 0 ]; then
  echo "fuzz: a worker found a problem; its log and reproducer:" >&2
  for ((w = 0; w < workers; ++w)); do grep -l -E "ERROR|SUMMARY|deadly|property broken" "$logs/worker-$w.log" 2>/dev/null || true; done >&2
  ls -t "$artifacts" | head -5 | sed "s|^|  $artifacts/|" >&2
  echo "fuzz: keep the reproducer in tests/data/fuzz_regressions/ once fixed" >&2
fi
exit $status
