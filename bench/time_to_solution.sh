#!/usr/bin/env bash
# bench/time_to_solution.sh BUILD_DIR [CONFIG...]: whole runs as a user waits for them (the granular
# column to 0.8 s at 2 mm, the six-block wall at 0.5 and 0.25 cm), on 1 and 2 threads, one process
# each, one after the other. Writes BUILD_DIR/bench/time_to_solution.jsonl (one JSON line per run:
# steps, wall time, the answer, the thread governor's choices) and time_to_solution.md (the table).
# CONFIG: column, wall_0.5, wall_0.25 (default: column wall_0.5; wall_0.25 takes ~30 min a thread).
set -euo pipefail
build="$1"; shift
configs=("$@")
[[ ${#configs[@]} -gt 0 ]] || configs=(column wall_0.5)
out="$build/bench"
mkdir -p "$out"
: > "$out/time_to_solution.jsonl"
for c in "${configs[@]}"; do
  for t in 1 2; do
    echo "time to solution: $c, $t thread(s)" >&2
    "$build/bench/bench_time_to_solution" "$c" --threads "$t" | tee -a "$out/time_to_solution.jsonl"
  done
done
"$build/bench/bench_time_to_solution" --table "$out/time_to_solution.jsonl" > "$out/time_to_solution.md"
cat "$out/time_to_solution.md"
