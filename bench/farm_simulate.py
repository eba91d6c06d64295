#!/usr/bin/env python3
"""A farm of 8 to 1,024 nodes, simulated from what bench/farm_scaling.sh measures on one.

glint's MPI farm (src/farm/mpi_farm.cpp) as an event simulation: every node (rank 0 included)
asks for a chunk, renders it (shares × seconds per share, each node's speed drawn once within
±spread), and sends its film back; rank 0 receives the films one at a time (size / bandwidth)
and adds each (the merge time per film, measured), so the films queue at rank 0 when they come
faster than it adds them. Chunks are guided as in glint (what is left over twice the nodes,
at most --max-chunk, at least what keeps rank 0 half busy: src/farm/chunking.h). Efficiency =
the rendering work / (nodes × makespan).

    bench/farm_simulate.py [--share-seconds T] [--film-mib M] [--merge-seconds C]
                           [--startup-seconds S] [--bandwidth-gbps G] [--shares N] ...
"""
import argparse
import math
import heapq
import random


def simulate(nodes, shares, share_s, film_bytes, merge_s, startup_s, bandwidth, spread,
             max_chunk, adaptive=True, seed=1):
    rng = random.Random(seed)
    speed = [1.0 + rng.uniform(-spread, spread) for _ in range(nodes)]
    pending = shares
    events = []  # (time a node is ready for a chunk, node)
    for n in range(nodes):
        heapq.heappush(events, (startup_s, n))
    rank0_free = 0.0  # when rank 0 can take the next film
    chunks = 0
    done_at = 0.0
    busy_rank0 = 0.0
    while events:
        t, n = heapq.heappop(events)
        if pending == 0:
            continue
        # glint's ChunkCosts: chunks no smaller than what keeps rank 0 half busy collecting.
        least = math.ceil(2 * nodes * (film_bytes / bandwidth + merge_s) / share_s) if adaptive else 1
        least = max(1, min(least, shares // nodes))
        size = min(pending, max(min(least, max_chunk), min(max_chunk, pending // (2 * nodes))))
        pending -= size
        chunks += 1
        finished = t + size * share_s * speed[n]
        # The film crosses the network and is added, one film at a time at rank 0.
        start = max(finished, rank0_free)
        cost = film_bytes / bandwidth + merge_s
        rank0_free = start + cost
        busy_rank0 += cost
        done_at = max(done_at, rank0_free)
        heapq.heappush(events, (rank0_free if n == 0 else finished, n))
    work = shares * share_s
    return done_at, work / (nodes * done_at), chunks, busy_rank0 / done_at


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--share-seconds", type=float, default=1.5,
                   help="one pass of the job on one node (measured: 1080p Cornell box, 2 threads)")
    p.add_argument("--film-mib", type=float, default=94.9, help="a chunk's film (1080p: 94.9 MiB)")
    p.add_argument("--merge-seconds", type=float, default=0.6,
                   help="rank 0's time to read and add one film (measured by farm_scaling.sh)")
    p.add_argument("--startup-seconds", type=float, default=0.7,
                   help="mpirun, MPI start and scene load")
    p.add_argument("--bandwidth-gbps", type=float, default=10.0, help="rank 0's link")
    p.add_argument("--shares", type=int, default=16384, help="passes of the job")
    p.add_argument("--spread", type=float, default=0.2, help="nodes' speeds vary by ± this")
    p.add_argument("--max-chunk", type=int, default=1 << 30)
    p.add_argument("--plain-guided", action="store_true",
                   help="chunks as small as one share at the end (glint before ChunkCosts)")
    a = p.parse_args()
    film = a.film_mib * 2**20
    bandwidth = a.bandwidth_gbps * 1e9 / 8
    print(f"job: {a.shares} shares of {a.share_seconds} s, films of {a.film_mib} MiB, "
          f"merge {a.merge_seconds} s, link {a.bandwidth_gbps} Gb/s, start-up {a.startup_seconds} s")
    print(f"{'nodes':>6} {'makespan s':>11} {'efficiency':>10} {'chunks':>7} {'rank 0 busy':>11}")
    for nodes in (8, 16, 32, 64, 128, 256, 512, 1024):
        makespan, efficiency, chunks, busy = simulate(
            nodes, a.shares, a.share_seconds, film, a.merge_seconds, a.startup_seconds,
            bandwidth, a.spread, a.max_chunk, not a.plain_guided)
        print(f"{nodes:6d} {makespan:11.1f} {efficiency:10.3f} {chunks:7d} {busy:11.2f}")
    # The smallest share (seconds per share) that keeps 90% at each size, shares fixed.
    print("seconds per share for efficiency >= 0.9 (same films, merge and link):")
    for nodes in (64, 256, 1024):
        t = 0.05
        while t < 1e4:
            _, efficiency, _, _ = simulate(nodes, a.shares, t, film, a.merge_seconds,
                                           a.startup_seconds, bandwidth, a.spread, a.max_chunk,
                                           not a.plain_guided)
            if efficiency >= 0.9:
                break
            t *= 1.25
        print(f"  {nodes:5d} nodes: {t:8.2f} s per share")


if __name__ == "__main__":
    main()
