#!/usr/bin/env bash
# Installs every Debian 12 package that building, playing and testing Terranaut needs. Idempotent and
# quick when nothing is missing (one dpkg-query for all packages). As root it runs apt-get; otherwise
# it prints the command. Audit when adding a tool: every program the scripts in tools/ and .ci/, the
# CMake files and the tests call must come from a package below.
set -euo pipefail
packages=(
  # build: compiler, CMake + the Ninja generator both scripts use, pkg-config, glad 2 generator
  build-essential cmake ninja-build pkg-config python3 python3-glad
  # libraries
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libimgui-dev
  libzstd-dev libxxhash-dev
  # GL runtime: EGL/OSMesa over Mesa llvmpipe (and the glvnd loader)
  libegl-dev libegl1 libopengl0 libgl1-mesa-dri libegl-mesa0 libosmesa6
  # tests: GoogleTest, Google Benchmark, glslangValidator, the window test under Xvfb, style check,
  # clang + libFuzzer + sanitizer runtimes for the fuzz harnesses
  libgtest-dev googletest libbenchmark-dev glslang-tools xvfb xauth clang-format
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
# Node.js (for the Khronos glTF validator): only from Debian when the machine has none of its own.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)
# Installed packages print "ii <name>"; a missing one prints nothing (dpkg-query complains on stderr
# and exits 1, which must not end the script under pipefail).
installed=$({ dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' "${packages[@]}" 2>/dev/null || true; } |
  awk '$1 == "ii" {print $2}' | sed 's/:.*//')
missing=()
for p in "${packages[@]}"; do
  grep -qxF "$p" <<<"$installed" || missing+=("$p")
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
