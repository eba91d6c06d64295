#!/usr/bin/env bash
# The render farm on this machine: one process against MPI ranks, what a chunk sends, and what
# merging costs rank 0 by image size; the figures bench/farm_simulate.py extrapolates from.
# See bench/README.md.
#
#   bench/farm_scaling.sh [--rounds R] [--spp N] [--work DIR]
#
# In R rounds, in turn: glint on 1 thread; mpirun -n 1 --mpi on 1 thread; mpirun -n 2 --mpi on 1
# thread each; glint on 2 threads (path tracing, the Cornell box, 320x240). Medians of the rounds.
set -euo pipefail
rounds=5 spp=128 work=/tmp/glint-farm-bench
while [[ $# -gt 0 ]]; do
    case $1 in
        --rounds) rounds=$2; shift 2 ;;
        --spp) spp=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1" >&2; exit 2 ;;
    esac
done
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
glint=${GLINT_BUILD:-$root/build/release}/src/glint
obj=$root/../shared/scenes/cornell-box/cornell-box.obj
camera="--eye 278,273,-800 --look-at 278,273,0 --up 0,1,0 --fov 39.3077"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work"
cd "$work"
job=(render "$obj" $camera --integrator path --width 320 --height 240 --spp "$spp" --seed 1)

seconds() {  # COMMAND...: wall seconds
    local start end
    start=$(date +%s.%N)
    "$@" > /dev/null 2>> "$work/stderr.log"
    end=$(date +%s.%N)
    echo "$end - $start" | bc -l
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

: > one1.txt; : > mpi1.txt; : > mpi2.txt; : > one2.txt; : > parts2.txt
for ((r = 0; r < rounds; ++r)); do
    seconds "$glint" "${job[@]}" -q --threads 1 -o one1.exr >> one1.txt
    seconds mpirun -n 1 "$glint" "${job[@]}" -q --threads 1 --mpi -o mpi1.exr >> mpi1.txt
    seconds mpirun --oversubscribe -n 2 "$glint" "${job[@]}" -q --threads 1 --mpi -o mpi2.exr >> mpi2.txt
    seconds "$glint" "${job[@]}" -q --threads 2 -o one2.exr >> one2.txt
    # Two plain processes side by side, half the passes each: what the cores give without MPI.
    seconds bash -c "\"$glint\" ${job[*]@Q} -q --threads 1 --part 0/2 -o a.glintfilm &
                     \"$glint\" ${job[*]@Q} -q --threads 1 --part 1/2 -o b.glintfilm & wait" >> parts2.txt
done
cmp -s one1.exr mpi2.exr && cmp -s one1.exr one2.exr && echo "images: bit-identical"
t1=$(median < one1.txt) m1=$(median < mpi1.txt) m2=$(median < mpi2.txt) t2=$(median < one2.txt)
p2=$(median < parts2.txt)
printf 'medians of %d rounds, %d passes of 320x240:\n' "$rounds" "$spp"
printf '  1 process, 1 thread      %7.3f s  (%.2f ms per pass)\n' "$t1" "$(echo "1000 * $t1 / $spp" | bc -l)"
printf '  mpirun -n 1, 1 thread    %7.3f s  (farm overhead %.3f)\n' "$m1" "$(echo "$m1 / $t1" | bc -l)"
printf '  mpirun -n 2, 1 thread    %7.3f s  (speed-up %.2f, efficiency %.2f)\n' "$m2" \
    "$(echo "$t1 / $m2" | bc -l)" "$(echo "$t1 / (2 * $m2)" | bc -l)"
printf '  1 process, 2 threads     %7.3f s  (2 ranks / 2 threads: %.3f)\n' "$t2" "$(echo "$m2 / $t2" | bc -l)"
printf '  2 processes, --part 0/2 and 1/2 side by side  %7.3f s  (efficiency %.2f)\n' "$p2" \
    "$(echo "$t1 / (2 * $p2)" | bc -l)"
mpirun --oversubscribe -n 2 "$glint" "${job[@]}" --threads 1 --mpi -o mpi2.exr 2>&1 |
    grep '^farm:' | sed 's/^/  /'

echo "merge (2 parts, normals, 1 pass each), medians of $rounds:"
for size in 320x240 640x480 1280x960 1920x1080 3840x2160; do
    w=${size%x*} h=${size#*x}
    part=(render --integrator normals --width "$w" --height "$h" --spp 2 -q)
    "$glint" "${part[@]}" --part 0/2 -o a.glintfilm
    "$glint" "${part[@]}" --part 1/2 -o b.glintfilm
    : > merge.txt
    for ((r = 0; r < rounds; ++r)); do
        seconds "$glint" merge a.glintfilm b.glintfilm -q -o merged.glintfilm >> merge.txt
    done
    printf '  %-10s film %7.1f MiB  merge %6.3f s\n' "$size" \
        "$(echo "$(stat -c %s a.glintfilm) / 1048576" | bc -l)" "$(median < merge.txt)"
done
