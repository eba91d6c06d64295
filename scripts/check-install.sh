#!/usr/bin/env bash
# Installs a built glint into a temporary prefix and builds examples/ against the installed
# tree alone (CMake package and pkg-config), runs the example on a Khronos sample model and
# imports the installed Python module. Used by scripts/test.sh after the Release build.
#   bash scripts/check-install.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S examples -B "$prefix/examples" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/examples" >/dev/null
model=../shared/assets/gltf/khronos-sample-models/BoxTextured/glTF/BoxTextured.gltf
"$prefix/examples/render_gltf" "$model" "$prefix/box.exr"
PKG_CONFIG_PATH="$prefix/lib/pkgconfig" c++ examples/render_gltf.cpp -o "$prefix/render_pc" \
    $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs glint) \
    -Wl,-rpath,"$prefix/lib"
"$prefix/render_pc" "$model" "$prefix/box_pc.exr"
cmp "$prefix/box.exr" "$prefix/box_pc.exr"
PYTHONPATH=$(echo "$prefix"/lib/python3*/dist-packages) /usr/bin/python3 -c \
    'import glint; print("python: glint", glint.version)'
echo "install check: ok"
