#!/usr/bin/env bash
# The batch speed-up of BENCHMARKS.md, "Batch on a cluster (MPI, shards)":
# bench/batch/eight_rooms.json (8 solves of data/scenes/room.json) under
# mpirun with 1 and 2 ranks, unbound and bound to a core each, the four
# runs alternated ROUNDS times; one line per run (wall and CPU from
# /usr/bin/time, which counts the ranks and their solves).
#   scripts/bench_batch_mpi.sh [ISOLUX] [ROUNDS]
set -euo pipefail
isolux=${1:-build/release/app/isolux}
rounds=${2:-3}
manifest=bench/batch/eight_rooms.json
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for round in $(seq 1 "$rounds"); do
  for config in "1 none" "2 none" "1 core" "2 core"; do
    set -- $config
    rm -rf "$out/batch"
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%e %U %S" -o "$out/time" \
      mpirun -n "$1" --bind-to "$2" "$isolux" batch "$manifest" --out "$out/batch" --mpi --quiet \
      >"$out/stdout"
    read -r wall user sys <"$out/time"
    echo "round $round ranks $1 bind $2: wall $wall s, CPU $user s user + $sys s sys, load $load"
  done
done
