#!/usr/bin/env bash
# The MPI farm against one process: `mpirun -n 1..4 glint render --mpi` gives the image of a
# plain `glint render` bit for bit for path, light, mlt, raycast and raster; `walk --mpi` writes
# the frames of a plain walk; and a rank killed mid-job (SIGKILL) still ends in the same image:
# at once under `mpirun --enable-recovery`, else through `--resume`; so does one that stops.
#   tests/farm/mpi_farm_test.sh GLINT [WORK_DIR]
set -euo pipefail
glint=$1
work=${2:-$(mktemp -d)}/mpi_farm  # emptied first: no output of an earlier run counts
rm -rf "$work"
mkdir -p "$work"
cd "$work"
# CI runs as root; OpenMPI refuses that unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Under AddressSanitizer, OpenMPI's own allocations (in components it dlopens) are reported as
# leaks at exit: leak checking is off for mpirun's processes, and on for every other test.
mpi() {
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" timeout 300 mpirun --oversubscribe "$@"
}
fail() { echo "FAIL: $*" >&2; exit 1; }

for method in path light mlt raycast raster; do
    job=(render --integrator "$method" --width 48 --height 40 -q)
    [ "$method" != raster ] && job+=(--spp 6 --seed 3)
    [ "$method" = mlt ] && job+=(--mlt-bootstrap 5000)
    "$glint" "${job[@]}" -o "one-$method.pfm"
    for ranks in 1 2 3 4; do
        rm -f "mpi-$method-$ranks.pfm"*
        mpi -n "$ranks" "$glint" "${job[@]}" --mpi -o "mpi-$method-$ranks.pfm"
        cmp -s "one-$method.pfm" "mpi-$method-$ranks.pfm" ||
            fail "$method on $ranks ranks differs from one process"
    done
    echo "ok: $method on 1-4 ranks, bit-identical"
done

"$glint" gen-level --rooms 3 --seed 2 -o level.json 2> /dev/null
"$glint" walk level.json --frames 7 --width 40 --height 24 -q -o one/%02d.png
mpi -n 3 "$glint" walk level.json --frames 7 --width 40 --height 24 -q --mpi -o mpi/%02d.png
for f in one/*.png; do cmp -s "$f" "mpi/${f#one/}" || fail "walk frame $f differs"; done
[ "$(ls mpi | wc -l)" -eq 7 ] || fail "walk --mpi wrote $(ls mpi | wc -l) frames, not 7"
echo "ok: walk --mpi writes the frames of one process"

# A render long enough to kill a rank in the middle of it.
long=(render --integrator path --width 160 --height 120 --spp 384 --seed 5 -q)
"$glint" "${long[@]}" -o one-long.pfm

# The pid of rank `1` of the job writing `2`, once it runs.
rank_pid() {
    for _ in $(seq 100); do
        for pid in $(pgrep -f -- "--mpi -o $2" || true); do
            if tr '\0' '\n' < "/proc/$pid/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1"; then
                echo "$pid"
                return
            fi
        done
        sleep 0.1
    done
}

# The image, written once complete, within `2` seconds; then mpirun is given 60 s to end. OpenMPI
# 4.1 sometimes keeps the surviving ranks in MPI_Finalize after a rank died (docs/farm.md): that
# is reported, not failed — the image is what the job owes.
await_image() {
    for _ in $(seq $((10 * $2))); do
        [ -e "$1" ] && break
        kill -0 "$job" 2> /dev/null || break
        sleep 0.1
    done
    [ -e "$1" ] || return 1
    for _ in $(seq 600); do kill -0 "$job" 2> /dev/null || break; sleep 0.1; done
    if kill -0 "$job" 2> /dev/null; then
        echo "note: mpirun still waiting in MPI_Finalize 60 s after $1 was written; ended here"
        pkill -KILL -f -- "--mpi -o $1" || true
        pkill -KILL -P "$job" || true
        kill -KILL "$job" 2> /dev/null || true
    fi
    wait "$job" 2> /dev/null || true
}

mpi -n 3 --enable-recovery "$glint" "${long[@]}" --mpi-timeout 2 --mpi -o recovered.pfm \
    2> recovered.log &
job=$!
victim=$(rank_pid 2 recovered.pfm)
[ -n "$victim" ] || fail "rank 2 never started"
sleep 1.5
kill -KILL "$victim"
await_image recovered.pfm 250 || fail "the job did not survive a lost rank: $(cat recovered.log)"
grep -q "rank 2 silent" recovered.log || fail "the lost rank was not reported: $(cat recovered.log)"
cmp -s one-long.pfm recovered.pfm || fail "the job that lost a rank differs from one process"
echo "ok: a rank killed under --enable-recovery; its shares went to the others, same image"

# A rank that stops answering (SIGSTOP) is dropped after the timeout; the image is written
# without it, and once it wakes it is told the job is over and ends.
mpi -n 3 --enable-recovery "$glint" "${long[@]}" --mpi-timeout 2 --mpi -o stopped.pfm \
    2> stopped.log &
job=$!
victim=$(rank_pid 2 stopped.pfm)
[ -n "$victim" ] || fail "rank 2 never started"
sleep 1.5
kill -STOP "$victim"
# The same budget as the lost rank's: the two live ranks render the whole long job, which under
# ASan on a loaded 2-core machine takes minutes (60 s was too little once in CI).
for _ in $(seq 2500); do [ -e stopped.pfm ] && break; sleep 0.1; done
[ -e stopped.pfm ] || fail "no image without the stopped rank after 250 s: $(cat stopped.log)"
kill -CONT "$victim"
wait "$job" || fail "the job did not end after the stopped rank woke: $(cat stopped.log)"
cmp -s one-long.pfm stopped.pfm || fail "the job without the stopped rank differs"
echo "ok: a rank stopped (SIGSTOP) was dropped, same image; woken, it ended"

mpi -n 3 "$glint" "${long[@]}" --mpi -o resumed.pfm 2> killed.log &
job=$!
victim=$(rank_pid 1 resumed.pfm)
[ -n "$victim" ] || fail "rank 1 never started"
# Once rank 0 has collected a chunk (its journal exists), so that --resume has shares to keep.
for _ in $(seq 1200); do [ -s resumed.pfm.checkpoint ] && break; sleep 0.1; done
kill -KILL "$victim"
if wait "$job"; then fail "mpirun survived a lost rank without --enable-recovery (the test assumes not)"; fi
[ ! -e resumed.pfm ] || fail "an image was written by a job that did not finish"
[ -s resumed.pfm.checkpoint ] || fail "no shares were saved for --resume"
mpi -n 2 "$glint" "${long[@]}" --mpi --resume -o resumed.pfm
cmp -s one-long.pfm resumed.pfm || fail "the resumed job differs from one process"
echo "ok: a rank killed without recovery; --resume completed the same image"
