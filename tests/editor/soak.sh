#!/usr/bin/env bash
# Editor soak: the real editor in a real window under Xvfb, fed a seeded random stream of real X
# input (xdotool: moves, clicks and drags with every button, the wheel, and the editor's keys),
# then checked: the process lives, it still draws frames when given input, and its peak memory
# stays under a bound. A failure prints the seed; SOAK_SEED=<seed> replays the same stream.
# usage: soak.sh EDITOR GRAPH [SECONDS]   (SOAK_MAX_RSS_MB: the memory bound, default 1500)
set -euo pipefail
editor=$1
graph=$2
seconds=${3:-60}
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$0" "$@"
fi
seed=${SOAK_SEED:-$(( $(date +%s) % 100000 ))}
max_rss_mb=${SOAK_MAX_RSS_MB:-1500}
scratch=$(mktemp -d)
trap 'kill "$pid" 2> /dev/null || true; rm -rf "$scratch"' EXIT
cp "$graph" "$scratch/graph.json"
cp -r "$(dirname "$graph")/textures" "$scratch/" 2> /dev/null || true
echo "soak: seed $seed, $seconds s, editor $editor"

LIBGL_ALWAYS_SOFTWARE=1 MESA_SHADER_CACHE_DIR="$scratch/cache" XDG_CONFIG_HOME="$scratch/config" \
  "$editor" "$scratch/graph.json" > "$scratch/editor.log" 2>&1 &
pid=$!
sleep 6

fail() {
  echo "soak FAILED (seed $seed, replay with SOAK_SEED=$seed): $*"
  echo "--- editor log (last 40 lines)"
  tail -40 "$scratch/editor.log"
  exit 1
}
alive() { kill -0 "$pid" 2> /dev/null; }
ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }

RANDOM=$seed
keys=(a x Delete ctrl+z ctrl+shift+z ctrl+y ctrl+d ctrl+c ctrl+v Home f Tab shift+a Escape Return
      BackSpace n o i s e m u l t p c h k r b BackSpace Up Down)
point() { echo "$((RANDOM % 1600)) $((RANDOM % 1000))"; }
events=0
deadline=$((SECONDS + seconds))
while [ $SECONDS -lt $deadline ]; do
  alive || fail "the editor died after $events events"
  case $((RANDOM % 10)) in
    0 | 1) xdotool mousemove $(point) ;;
    2 | 3) xdotool mousemove $(point) click $((RANDOM % 3 + 1)) ;;
    4) b=$((RANDOM % 3 + 1)); xdotool mousemove $(point) mousedown $b mousemove $(point) mousemove $(point) mouseup $b ;;
    5) xdotool mousemove $(point) click --repeat $((RANDOM % 3 + 1)) $((RANDOM % 2 + 4)) ;;  # the wheel
    *) xdotool key "${keys[$((RANDOM % ${#keys[@]}))]}" ;;
  esac
  events=$((events + 1))
  sleep "0.$((RANDOM % 30 + 5))"
done
sleep 2
alive || fail "the editor died after the stream"

# It still draws: input makes it work (frames cost CPU), where idle it takes next to none.
xdotool key Escape key Escape
sleep 2
before=$(ticks)
for i in $(seq 20); do xdotool mousemove $((200 + i * 20)) $((300 + i * 10)); sleep 0.05; done
sleep 1
after=$(ticks)
[ "$after" -gt "$before" ] || fail "no frames drawn for input after the stream ($before -> $after ticks)"
peak_kb=$(awk '/VmHWM/ {print $2}' "/proc/$pid/status")
rss_kb=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status")
echo "soak: $events events in $seconds s, alive, drawing; memory now $((rss_kb / 1024)) MB, peak $((peak_kb / 1024)) MB"
[ $((peak_kb / 1024)) -le "$max_rss_mb" ] || fail "peak memory $((peak_kb / 1024)) MB over the bound of $max_rss_mb MB"
if grep -q "AddressSanitizer\|runtime error" "$scratch/editor.log"; then fail "a sanitizer report"; fi
echo "soak: passed (seed $seed)"
