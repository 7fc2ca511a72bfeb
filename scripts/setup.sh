#!/usr/bin/env bash
# Installs every Debian package shadegraph's build, tests and window tests need; skips what is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libglfw3-dev libimgui-dev libglm-dev libopenimageio-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libepoxy-dev glslang-dev glslang-tools
  libcli11-dev libassimp-dev libegl-dev libgl-dev libopengl-dev libegl1-mesa-dev libgl1-mesa-dri
  libx11-dev xvfb xauth xdotool mesa-utils fonts-dejavu-core
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
