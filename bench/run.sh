#!/usr/bin/env bash
# bench/run.sh BUILD_DIR [REPETITIONS]: runs every benchmark configuration in a process of its own
# (so its resident-memory growth is its own and one configuration's heap cannot slow the next),
# REPETITIONS times each (default 3), and reports the median and the best repetition: the cores are
# virtual and shared with other machines, so one configuration's time varies by up to 1.5x from
# minute to minute; the best is what the code can do, the median what a user typically gets. It
# writes to BUILD_DIR/bench/:
#   json/*.json      Google Benchmark's JSON per configuration (every repetition and counter)
#   csv/*.csv        its CSV
#   table.md         N, threads, ms/step, particle-steps/s (median and best), pair interactions/s,
#                    bytes/particle, neighbour-list builds per step
#   scaling.dat      the same as columns, for gnuplot
#   scaling.png      ns per particle-step against N, one line per benchmark and thread count
#                    (flat = the cost of a step grows as O(N))
set -euo pipefail
build="$1"
reps="${2:-3}"
out="$build/bench"
mkdir -p "$out/csv" "$out/json"
rm -f "$out"/csv/*.csv "$out"/csv/*.err "$out"/json/*.json
for exe in soil_step contact_step; do
  for t in $("$build/bench/bench_$exe" --benchmark_list_tests); do
    f="$(echo "$t" | tr '/:' '__')"
    echo "bench: $t" >&2
    "$build/bench/bench_$exe" --benchmark_filter="^${t}\$" --benchmark_repetitions="$reps" --benchmark_format=csv \
      --benchmark_out="$out/json/$f.json" --benchmark_out_format=json > "$out/csv/$f.csv" 2> "$out/csv/$f.err" ||
      { echo "bench: $t FAILED:" >&2; tail -3 "$out/csv/$f.err" >&2; rm -f "$out/csv/$f.csv"; }
  done
done
# One row per configuration: Google Benchmark's median row, then the best repetition (the
# repetition rows precede the aggregates in the CSV). Columns are
# found by their CSV header names (the counter set differs between benchmarks).
# scaling.dat columns: 1 bench, 2 particles, 3 threads, 4 ms/step, 5 particle-steps/s, 6 ns per
# particle-step, 7 pair interactions/s, 8 bytes/particle, 9 builds/step (medians), 10 best ms/step,
# 11 best particle-steps/s, 12 best ns per particle-step.
for f in "$out"/csv/*.csv; do
  awk -F, '
    NR == 1 { for (i = 1; i <= NF; ++i) { gsub(/"/, "", $i); col[$i] = i }; next }
    $1 !~ /_(mean|median|stddev|cv)"$/ {
      pps = $col["particle_steps/s"]; if (pps > best) { best = pps; best_ms = $col["real_time"] }
      # The first repetition grows the heap; later ones reuse it: the largest growth is the memory.
      if ($col["bytes_per_particle"] > bytes) bytes = $col["bytes_per_particle"]
    }
    $1 ~ /_median"$/ {
      name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
      split(name, part, "/"); bench = part[1]; sub(/^BM_/, "", bench)
      if (name ~ /BM_EffectAlone/) bench = part[1] "/" part[2]
      med = sprintf("%s %d %d %.4g %.4g %.4g %.4g %.4g %.3g", bench, $col["particles"], $col["threads"],
                    $col["real_time"], $col["particle_steps/s"], 1e9 / $col["particle_steps/s"],
                    $col["pair_interactions/s"], bytes, $col["builds_per_step"])
    }
    END { if (med != "") printf "%s %.4g %.4g %.4g\n", med, best_ms, best, 1e9 / best }' "$f"
done | sort -k1,1 -k2,2n -k3,3n > "$out/scaling.dat"
{
  echo "| benchmark | particles | threads | ms/step (median) | particle-steps/s (median) | particle-steps/s (best of $reps) | pair interactions/s (median) | bytes/particle | list builds/step |"
  echo "|---|---|---|---|---|---|---|---|---|"
  awk '{ printf "| %s | %d | %d | %.3g | %.3g M | %.3g M | %.3g M | %.0f | %.3g |\n", $1, $2, $3, $4, $5 / 1e6, $11 / 1e6, $7 / 1e6, $8, $9 }' "$out/scaling.dat"
} > "$out/table.md"
gnuplot -e "set terminal pngcairo size 900,600; set output '$out/scaling.png'; set logscale x; \
  set xlabel 'particles N'; set ylabel 'ns per particle-step (lines: median of $reps; points: best)'; set grid; \
  set key top right; set yrange [0:*]; \
  set title 'Cost per particle-step (flat = O(N)); soil: DP + AV + artificial stress + walls, contact: + blocks'; \
  plot for [b in 'SoilStep ContactStep'] for [t=1:2] '< grep \"^'.b.' \" $out/scaling.dat' \
       using 2:(\$3==t?\$6:1/0) with linespoints title b.', '.t.' thread'.(t>1?'s':''), \
       for [b in 'SoilStep ContactStep'] for [t=1:2] '< grep \"^'.b.' \" $out/scaling.dat' \
       using 2:(\$3==t?\$12:1/0) with points notitle"
echo "bench: $out/table.md, $out/scaling.dat, $out/scaling.png"
cat "$out/table.md"
