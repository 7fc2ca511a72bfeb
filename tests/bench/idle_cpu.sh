#!/usr/bin/env bash
# The editor's CPU use while nothing happens: opens a graph in a real window under Xvfb, lets it
# settle, then reads its user+system time from /proc over 10 s. Reports; never fails.
# usage: tests/bench/idle_cpu.sh EDITOR [GRAPH]
set -euo pipefail
editor=$1
graph=${2:-$(dirname "$0")/../../examples/bumpy_orange.json}
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$0" "$@"
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
LIBGL_ALWAYS_SOFTWARE=1 MESA_SHADER_CACHE_DIR="$scratch/cache" XDG_CONFIG_HOME="$scratch/config" \
  "$editor" "$graph" > "$scratch/log" 2>&1 &
pid=$!
sleep 12  # compile, first picture, thumbnails
ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
before=$(ticks)
sleep 10
after=$(ticks)
kill "$pid"
hz=$(getconf CLK_TCK)
awk -v t=$((after - before)) -v hz="$hz" -v g="$(basename "$graph")" \
  'BEGIN { printf "idle editor on %s: %.2f CPU s over 10 s = %.1f%% of a core\n", g, t / hz, 100 * t / hz / 10 }'
