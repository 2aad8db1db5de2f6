#!/usr/bin/env bash
# Installs everything mmm builds and tests with, from Debian 12's packages. Idempotent; run as root.
#   build:  cmake ninja g++ clang (ccache, used by CMake when present, so rebuilds are quick), GLM, libpng, OpenEXR, OpenImageIO (the optional-format module),
#           nlohmann-json, CLI11, tinygltf (the glTF reader), fast_float (float parsing where the
#           standard library has no floating-point std::from_chars, e.g. libc++) (zlib for the tests that build PNG
#           files byte by byte), pybind11 and the Python headers (the Python module, python/;
#           setuptools, wheel and pip for `pip install --no-build-isolation ./python`)
#   tests:  GoogleTest, Google Benchmark, tinyobjloader (loader cross-check),
#           OSMesa (Mesa cross-check), openimageio-tools (idiff cross-check), chromium (report test),
#           NumPy and pytest (the Python module's tests)
#   view:   SDL2 and Dear ImGui (`mmm view`'s window); Xvfb, xwd and ImageMagick for its tests,
#           Xlib for its drag-and-drop test
#   compilers (MMM_WITH_COMPILERS=0 leaves them out): clang-16, and LLVM's libc++ with libc++abi
#           (the standard library of macOS), for tools/compilers.sh
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang lld ccache
  libglm-dev libpng-dev zlib1g-dev libopenexr-dev libopenimageio-dev openimageio-tools
  nlohmann-json3-dev libcli11-dev libtinygltf-dev libfast-float-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-wheel python3-pip
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libtinyobjloader-dev libosmesa6-dev
  libsdl2-dev libimgui-dev libx11-dev xvfb x11-apps imagemagick
  g++-aarch64-linux-gnu qemu-user
)
if [ "${MMM_WITH_BROWSER:-1}" = 1 ]; then packages+=(chromium); fi
if [ "${MMM_WITH_COMPILERS:-1}" = 1 ]; then packages+=(clang-16 libc++-dev libc++abi-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt run (a second install-deps, unattended upgrades) instead of failing.
apt_wait=(-o DPkg::Lock::Timeout=900)
apt-get "${apt_wait[@]}" update -qq
apt-get "${apt_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}"
