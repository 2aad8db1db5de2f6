#!/usr/bin/env bash
# Installs everything mmm builds and tests with, from Debian 12's packages. Idempotent; run as root.
#   build:  cmake ninja g++ clang (ccache, used by CMake when present, so rebuilds are quick), GLM, libpng, OpenEXR, OpenImageIO (the optional-format module),
#           assimp (mmm-assimp-read, the reader of 3DS, Collada, FBX, ... meshes; skipped by the build when absent),
#           nlohmann-json, CLI11, tinygltf (the glTF reader), pugixml (JUnit files read by `mmm golden merge`),
#           cpp-httplib (`mmm golden review`'s local server), fast_float (float parsing where the
#           standard library has no floating-point std::from_chars, e.g. libc++) (zlib for the tests that build PNG
#           files byte by byte), pybind11 and the Python headers (the Python module, python/)
#   tests:  GoogleTest, Google Benchmark, tinyobjloader (loader cross-check), libdeflate (the PNG
#           benchmark's peer compressor, tools/bench/png.sh; mmm itself deflates with zlib),
#           OSMesa (Mesa cross-check), openimageio-tools (idiff cross-check), chromium (report test),
#           NumPy, pytest and pytest-xdist (the Python module's tests; xdist for the plugin's
#           parallel-run tests, skipped without it), PyYAML (the docs' CI workflow examples parse)
#   python package (MMM_WITH_PYTHON_PACKAGE=0 leaves it out; only for building the package
#           with pip, python/README.md): setuptools and wheel (the build backend), their wheel
#           files (for a build with pip's build isolation and no index: --find-links
#           /usr/share/python-wheels), pip and venv; ctest's python.package test uses them
#   oracle: Node.js and Khronos glTF-Validator (npm `gltf-validator`, pinned, into
#           $MMM_TEST_TOOLS, default /opt/mmm-test-tools; ctest's glTF agreement test runs it;
#           MMM_WITH_VALIDATOR=0 skips it); with the browser, npm `puppeteer-core` (pinned, same
#           folder, no browser download: it drives Debian's chromium) for `mmm golden review`'s test
#   view:   SDL2 and Dear ImGui (`mmm view`'s window); Xvfb, xwd and ImageMagick for its tests,
#           Xlib for its drag-and-drop test
#   cross:  only with MMM_WITH_CROSS="LEG..." (or "all"): the determinism matrix's foreign legs
#           (tools/determinism.sh, docs/determinism.md), each a cross compiler and its runner:
#           s390x ppc64le i686 (qemu-user), riscv64, mingw (wine64), wasm (emscripten, node).
#           AArch64's compiler is always in; its files leg needs MMM_WITH_CROSS=aarch64 (arm64's
#           libpng and zlib, so no foreign architecture is added to a user's machine unasked). For
#           s390x, ppc64le, i686 and aarch64 the static libpng and zlib
#           of that architecture's Debian packages are unpacked under $MMM_CROSS_ROOT/<arch>
#           (default /opt/mmm-cross), not installed: dpkg would demand that they have the very
#           version of the host's own libpng, which the archive's architectures do not always
#           reach on the same day. mingw gets Debian's zlib for Windows; riscv64 and wasm have
#           neither in Debian 12 (see docs/determinism.md for what those legs read).
#   compilers (MMM_WITH_COMPILERS=0 leaves them out): clang-16, and LLVM's libc++ with libc++abi
#           (the standard library of macOS), for tools/compilers.sh
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang lld ccache
  libglm-dev libpng-dev zlib1g-dev libopenexr-dev libopenimageio-dev openimageio-tools libassimp-dev
  nlohmann-json3-dev libcli11-dev libtinygltf-dev libfast-float-dev libpugixml-dev libcpp-httplib-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pytest-xdist
  libgtest-dev libgmock-dev googletest libbenchmark-dev python3-yaml
  libtinyobjloader-dev libosmesa6-dev libdeflate-dev
  libsdl2-dev libimgui-dev libx11-dev xvfb x11-apps imagemagick
  g++-aarch64-linux-gnu qemu-user
)
if [ "${MMM_WITH_PYTHON_PACKAGE:-1}" = 1 ]; then
  packages+=(python3-setuptools python3-wheel python3-setuptools-whl python3-wheel-whl python3-pip python3-venv)
fi
if [ "${MMM_WITH_BROWSER:-1}" = 1 ]; then packages+=(chromium); fi
if [ "${MMM_WITH_VALIDATOR:-1}" = 1 ]; then packages+=(nodejs); fi
gltf_validator_version=2.0.0-dev.3.10
puppeteer_core_version=24.9.0  # the newest line that still runs on Debian 12's Node.js 18
test_tools=${MMM_TEST_TOOLS:-/opt/mmm-test-tools}
# The glTF-Validator comes from npm, the one package not in Debian; a Node.js that brings its own
# npm (as NodeSource's does) is used as it is, else Debian's npm is added.
install_npm_tool() {  # package version
  if [ -f "$test_tools/node_modules/$1/package.json" ] &&
     grep -q "\"version\": \"$2\"" "$test_tools/node_modules/$1/package.json"; then
    echo "install-deps: $1 $2 already in $test_tools"
    return 0
  fi
  if ! command -v npm >/dev/null; then
    apt-get -o DPkg::Lock::Timeout=900 install -y -qq --no-install-recommends npm
  fi
  mkdir -p "$test_tools"
  PUPPETEER_SKIP_DOWNLOAD=1 npm install --prefix "$test_tools" --no-audit --no-fund --save-exact "$1@$2"
}
install_validator() {
  if [ "${MMM_WITH_VALIDATOR:-1}" = 1 ]; then install_npm_tool gltf-validator "$gltf_validator_version"; fi
  if [ "${MMM_WITH_BROWSER:-1}" = 1 ] && [ "${MMM_WITH_VALIDATOR:-1}" = 1 ]; then
    install_npm_tool puppeteer-core "$puppeteer_core_version"
  fi
}
cross=" ${MMM_WITH_CROSS:-} "
[ "$cross" = " all " ] && cross=" aarch64 s390x ppc64le i686 riscv64 mingw wasm "
foreign_architectures=()
cross_root=${MMM_CROSS_ROOT:-/opt/mmm-cross}
unpack_archs=()
add_cross() {  # leg, Debian architecture for libpng/zlib ("" = none), packages...
  local leg=$1 arch=$2
  shift 2
  [[ $cross == *" $leg "* ]] || return 0
  packages+=("$@")
  if [ -n "$arch" ]; then
    unpack_archs+=("$arch")
    dpkg --print-foreign-architectures | grep -qx "$arch" || foreign_architectures+=("$arch")
  fi
}
add_cross aarch64 arm64
add_cross s390x s390x g++-s390x-linux-gnu
add_cross ppc64le ppc64el g++-powerpc64le-linux-gnu
add_cross i686 i386 g++-i686-linux-gnu
add_cross riscv64 "" g++-riscv64-linux-gnu
add_cross mingw "" g++-mingw-w64-x86-64 libz-mingw-w64-dev wine64
add_cross wasm "" emscripten node-acorn nodejs
if [ "${MMM_WITH_COMPILERS:-1}" = 1 ]; then packages+=(clang-16 libc++-dev libc++abi-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
unpack_missing=()
for arch in "${unpack_archs[@]}"; do
  [ -f "$cross_root/$arch/done" ] || unpack_missing+=("$arch")
done
if [ ${#missing[@]} -eq 0 ] && [ ${#unpack_missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  install_validator
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt run (a second install-deps, unattended upgrades) instead of failing.
apt_wait=(-o DPkg::Lock::Timeout=900)
for arch in "${foreign_architectures[@]}"; do dpkg --add-architecture "$arch"; done
apt-get "${apt_wait[@]}" update -qq
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  apt-get "${apt_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}"
fi
for arch in "${unpack_missing[@]}"; do
  echo "install-deps: unpacking libpng-dev and zlib1g-dev for $arch under $cross_root/$arch"
  scratch=$(mktemp -d) && chmod a+rwx "$scratch"  # apt downloads as the _apt user
  (cd "$scratch" && apt-get download -qq "libpng-dev:$arch" "zlib1g-dev:$arch")
  rm -rf "${cross_root:?}/$arch" && mkdir -p "$cross_root/$arch"
  for deb in "$scratch"/*.deb; do dpkg-deb -x "$deb" "$cross_root/$arch"; done
  rm -rf "$scratch"
  touch "$cross_root/$arch/done"
done
install_validator
