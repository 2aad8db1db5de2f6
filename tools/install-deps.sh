#!/usr/bin/env bash
# Installs everything mmm builds and tests with, from Debian 12's packages. Idempotent; run as root.
#   build:  cmake ninja g++ clang (ccache, used by CMake when present, so rebuilds are quick), GLM, libpng, OpenEXR, OpenImageIO (the optional-format module),
#           nlohmann-json, CLI11, tinygltf (the glTF reader) (zlib for the tests that build PNG
#           files byte by byte), pybind11 and the Python headers (the Python module, python/;
#           setuptools, wheel and pip for `pip install --no-build-isolation ./python`)
#   tests:  GoogleTest, Google Benchmark, tinyobjloader (loader cross-check),
#           OSMesa (Mesa cross-check), openimageio-tools (idiff cross-check), chromium (report test),
#           NumPy and pytest (the Python module's tests)
#   oracle: Node.js and Khronos glTF-Validator (npm `gltf-validator`, pinned, into
#           $MMM_TEST_TOOLS, default /opt/mmm-test-tools; ctest's glTF agreement test runs it;
#           MMM_WITH_VALIDATOR=0 skips it)
#   view:   SDL2 and Dear ImGui (`mmm view`'s window); Xvfb, xwd and ImageMagick for its tests,
#           Xlib for its drag-and-drop test
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang lld ccache
  libglm-dev libpng-dev zlib1g-dev libopenexr-dev libopenimageio-dev openimageio-tools
  nlohmann-json3-dev libcli11-dev libtinygltf-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-wheel python3-pip
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libtinyobjloader-dev libosmesa6-dev
  libsdl2-dev libimgui-dev libx11-dev xvfb x11-apps imagemagick
  g++-aarch64-linux-gnu qemu-user
)
if [ "${MMM_WITH_BROWSER:-1}" = 1 ]; then packages+=(chromium); fi
if [ "${MMM_WITH_VALIDATOR:-1}" = 1 ]; then packages+=(nodejs); fi
gltf_validator_version=2.0.0-dev.3.10
test_tools=${MMM_TEST_TOOLS:-/opt/mmm-test-tools}
# The glTF-Validator comes from npm, the one package not in Debian; a Node.js that brings its own
# npm (as NodeSource's does) is used as it is, else Debian's npm is added.
install_validator() {
  [ "${MMM_WITH_VALIDATOR:-1}" = 1 ] || return 0
  if [ -f "$test_tools/node_modules/gltf-validator/package.json" ] &&
     grep -q "\"version\": \"$gltf_validator_version\"" "$test_tools/node_modules/gltf-validator/package.json"; then
    echo "install-deps: gltf-validator $gltf_validator_version already in $test_tools"
    return 0
  fi
  if ! command -v npm >/dev/null; then
    apt-get -o DPkg::Lock::Timeout=900 install -y -qq --no-install-recommends npm
  fi
  mkdir -p "$test_tools"
  npm install --prefix "$test_tools" --no-audit --no-fund --save-exact "gltf-validator@$gltf_validator_version"
}
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  install_validator
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt run (a second install-deps, unattended upgrades) instead of failing.
apt_wait=(-o DPkg::Lock::Timeout=900)
apt-get "${apt_wait[@]}" update -qq
apt-get "${apt_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}"
install_validator
