#!/usr/bin/env bash
# glint's rasterizer against Mesa's llvmpipe on the raster_bench torus frame, unshadowed and with
# the point light's shadows from a cube map of 1024² faces drawn every frame, in alternating
# rounds so that both see the same load on a shared machine; prints each round's frame times and
# the medians of the per-round ratios (glint frame rate / llvmpipe frame rate).
#   bench/compare_llvmpipe.sh [ROUNDS] [BUILD_DIR]      (defaults: 5, build/bench)
set -euo pipefail
rounds=${1:-5}
bench_dir=${2:-build/bench}/bench
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
llvmpipe() { # THREADS [ARGS…]: llvmpipe's frame time in ms
    LP_NUM_THREADS=$1 "$bench_dir/llvmpipe_bench" --runs 3 "${@:2}" |
        sed -n 's/.*frame \([0-9.]*\) ms.*/\1/p'
}
ratio() { awk -v g="$1" -v l="$2" 'BEGIN { print l / g }'; }
plain1=() plain2=() shadowed1=() shadowed2=()
for ((round = 1; round <= rounds; ++round)); do
    glint=$("$bench_dir/raster_bench" --runs 3)
    read -r g1 g2 < <(awk -F'|' '/torus frame time, per-pixel/ { print $3 + 0, $4 + 0 }' <<<"$glint")
    read -r s1 s2 < <(awk -F'|' '/torus frame time, shadowed/ { print $3 + 0, $4 + 0 }' <<<"$glint")
    l1=$(llvmpipe 1) l2=$(llvmpipe 2)
    m1=$(llvmpipe 1 --shadows 1024) m2=$(llvmpipe 2 --shadows 1024)
    echo "round $round: glint $g1 / $g2 ms, llvmpipe $l1 / $l2 ms; shadowed: glint $s1 / $s2 ms," \
        "llvmpipe $m1 / $m2 ms (1 / 2 threads)"
    plain1+=("$(ratio "$g1" "$l1")") plain2+=("$(ratio "$g2" "$l2")")
    shadowed1+=("$(ratio "$s1" "$m1")") shadowed2+=("$(ratio "$s2" "$m2")")
done
echo "glint / llvmpipe frame rate, median of $rounds rounds:" \
    "$(printf '%s\n' "${plain1[@]}" | median) (1 thread)," \
    "$(printf '%s\n' "${plain2[@]}" | median) (2 threads);" \
    "shadowed $(printf '%s\n' "${shadowed1[@]}" | median) (1 thread)," \
    "$(printf '%s\n' "${shadowed2[@]}" | median) (2 threads)"
