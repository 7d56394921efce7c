#!/usr/bin/env bash
# Installs every Debian 12 package that building, playing and testing Terranaut needs. Idempotent:
# packages already present are skipped. As root it runs apt-get; otherwise it prints the command.
set -euo pipefail
packages=(
  build-essential cmake pkg-config python3 python3-glad
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libimgui-dev
  libegl-dev libegl1 libopengl0 libgl1-mesa-dri libegl-mesa0 libosmesa6
  libgtest-dev googletest libbenchmark-dev glslang-tools
  libxxhash-dev
  xvfb xauth
)
# Node.js (for the Khronos glTF validator): only from Debian when the machine has none of its own.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then exit 0; fi
cmd="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "setup-deps: missing packages; run as root:" >&2
  echo "  sudo apt-get update && sudo $cmd" >&2
  exit 1
fi
echo "setup-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq || true
$cmd
