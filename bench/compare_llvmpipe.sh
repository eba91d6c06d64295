#!/usr/bin/env bash
# glint's rasterizer against Mesa's llvmpipe on the raster_bench torus frame, in alternating
# rounds so that both see the same load on a shared machine; prints each round's frame times and
# the median of the per-round ratios (glint frame rate / llvmpipe frame rate).
#   bench/compare_llvmpipe.sh [ROUNDS] [BUILD_DIR]      (defaults: 5, build/bench)
set -euo pipefail
rounds=${1:-5}
bench_dir=${2:-build/bench}/bench
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
ratios1=() ratios2=()
for ((round = 1; round <= rounds; ++round)); do
    read -r glint1 glint2 < <("$bench_dir/raster_bench" --runs 3 |
        awk -F'|' '/torus frame time/ { print $3 + 0, $4 + 0 }')
    llvm1=$(LP_NUM_THREADS=1 "$bench_dir/llvmpipe_bench" --runs 3 | sed -n 's/.*frame \([0-9.]*\) ms.*/\1/p')
    llvm2=$(LP_NUM_THREADS=2 "$bench_dir/llvmpipe_bench" --runs 3 | sed -n 's/.*frame \([0-9.]*\) ms.*/\1/p')
    echo "round $round: glint $glint1 / $glint2 ms, llvmpipe $llvm1 / $llvm2 ms (1 / 2 threads)"
    ratios1+=("$(awk -v g="$glint1" -v l="$llvm1" 'BEGIN { print l / g }')")
    ratios2+=("$(awk -v g="$glint2" -v l="$llvm2" 'BEGIN { print l / g }')")
done
echo "glint / llvmpipe frame rate, median of $rounds rounds:" \
    "$(printf '%s\n' "${ratios1[@]}" | median) (1 thread)," \
    "$(printf '%s\n' "${ratios2[@]}" | median) (2 threads)"
