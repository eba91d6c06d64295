#!/usr/bin/env bash
# Renders the README's commands, the bundled scenes and a few third-party assets with every method
# at small sizes and prints one "name sha256" line per output file. Run it before and after a
# refactoring and diff the two lists: a change that should not move a pixel must print the same.
#   bash scripts/image-hashes.sh [GLINT] [WORK_DIR] > hashes.txt
set -euo pipefail
cd "$(dirname "$0")/.."
glint=$(realpath "${1:-build/release/src/glint}")
work=${2:-$(mktemp -d)}
mkdir -p "$work"
shared=$(realpath ../shared)
cornell="$shared/scenes/cornell-box/cornell-box.obj"
cornell_camera=(--eye 278,273,-800 --look-at 278,273,0 --up 0,1,0 --fov 39.3077)
khronos="$shared/assets/gltf/khronos-sample-models"

run() {
    local name=$1
    shift
    "$glint" "$@" >/dev/null 2>&1 || echo "$name failed: $?" >&2
}
render() {
    local name=$1
    shift
    run "$name" render "$@" --quiet -o "$work/$name"
}

render default.png
render default-raster.png --integrator raster
for shading in gouraud unlit ambient normals depth uv; do
    render "default-raster-$shading.png" --integrator raster --shading "$shading" --width 160 \
        --height 160
done
render default-raycast-4.png --integrator raycast --spp 4 --width 160 --height 160
render default-depth.exr --integrator depth --width 96 --height 96
render default-bvh.png --accel bvh --width 128 --height 128
render cornell-normals.png "$cornell" "${cornell_camera[@]}" --integrator normals
render cornell-path.exr "$cornell" "${cornell_camera[@]}" --integrator path --spp 8 --width 96 \
    --height 96
render cornell-path-gauss.exr "$cornell" "${cornell_camera[@]}" --integrator path --spp 4 \
    --filter gaussian --sampler independent --no-nee --width 64 --height 64
render cornell-light.exr "$cornell" "${cornell_camera[@]}" --integrator light --spp 4 \
    --width 64 --height 64
render cornell-mlt.exr "$cornell" "${cornell_camera[@]}" --integrator mlt --spp 4 --width 64 \
    --height 64 --mlt-bootstrap 2000 --mlt-chains 16
render cornell-radiosity.png "$cornell" "${cornell_camera[@]}" --integrator radiosity \
    --width 128 --height 128
render cornell-radiosity-raycast.png "$cornell" "${cornell_camera[@]}" --integrator radiosity \
    --radiosity-view raycast --spp 2 --width 96 --height 96 --patch-size 60
render materials.exr scenes/materials.json --spp 4 --width 160 --height 90
render small-lights.exr scenes/small-lights.json --spp 4 --width 96 --height 96
render door-ajar.exr scenes/door-ajar.json --spp 4 --width 80 --height 60 --mlt-bootstrap 4000
render milk-truck.png "$khronos/CesiumMilkTruck/glTF/CesiumMilkTruck.gltf" \
    --integrator normals --width 128 --height 128
render box-textured-raster.png "$khronos/BoxTextured/glTF/BoxTextured.gltf" --integrator raster \
    --shading unlit --width 128 --height 128
run level gen-level --rooms 30 --seed 1 -o "$work/level.json"
render level.png "$work/level.json" --stats-json "$work/level-stats.json" --overlay \
    --map "$work/level-map.png" --width 320 --height 180
render level-nocull.png "$work/level.json" --cull none --width 320 --height 180
mkdir -p "$work/walk"
run walk walk "$work/level.json" --frames 4 -o "$work/walk/%02d.png" --width 160 --height 90 \
    --quiet

# Timings in the culling statistics differ from run to run; everything else must not.
sed -i -E 's/"[a-z_]*(ms|milliseconds)[a-z_]*": *[0-9.e+-]+/"ms": 0/g' "$work/level-stats.json"
(cd "$work" && find . -type f ! -name '*.json' -o -name 'level-stats.json' | sort |
    xargs sha256sum | awk '{print $2, $1}')
