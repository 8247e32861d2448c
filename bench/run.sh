#!/usr/bin/env bash
# bench/run.sh BUILD_DIR [REPETITIONS]: runs every benchmark configuration in a process of its own
# (so its resident-memory growth is its own and one configuration's heap cannot slow the next),
# REPETITIONS times each (default 3; the median is reported: the 2 shared cores are noisy), and
# writes to BUILD_DIR/bench/:
#   json/*.json      Google Benchmark's JSON per configuration (every repetition and counter)
#   csv/*.csv        its CSV (medians)
#   table.md         N, threads, ms/step, particle-steps/s, pair interactions/s, bytes/particle, ...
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
    "$build/bench/bench_$exe" --benchmark_filter="^${t}\$" --benchmark_repetitions="$reps" \
      --benchmark_report_aggregates_only=true --benchmark_format=csv \
      --benchmark_out="$out/json/$f.json" --benchmark_out_format=json > "$out/csv/$f.csv" 2> "$out/csv/$f.err" ||
      { echo "bench: $t FAILED:" >&2; tail -3 "$out/csv/$f.err" >&2; rm -f "$out/csv/$f.csv"; }
  done
done
# One row per configuration: the median of the repetitions. Columns are found by their CSV header
# names (the counter set differs between benchmarks).
awk -F, '
  FNR == 1 { for (i = 1; i <= NF; ++i) { gsub(/"/, "", $i); col[$i] = i }; next }
  $1 ~ /_median"$/ {
    name = $1; gsub(/"/, "", name); sub(/_median$/, "", name)
    split(name, part, "/"); bench = part[1]; sub(/^BM_/, "", bench)
    if (name ~ /BM_EffectAlone/) bench = part[1] "/" part[2]
    pps = $col["particle_steps/s"]
    printf "%s %d %d %.4g %.4g %.4g %.4g %.4g %.3g\n", bench, $col["particles"], $col["threads"], $col["real_time"],
           pps, 1e9 / pps, $col["pair_interactions/s"], $col["bytes_per_particle"], $col["builds_per_step"]
  }' "$out"/csv/*.csv | sort -k1,1 -k2,2n -k3,3n > "$out/scaling.dat"
{
  echo "| benchmark | particles | threads | ms/step | particle-steps/s | ns/particle-step | pair interactions/s | bytes/particle | list builds/step |"
  echo "|---|---|---|---|---|---|---|---|---|"
  awk '{ printf "| %s | %d | %d | %.3g | %.3g M | %.3g | %.3g M | %.0f | %.3g |\n", $1, $2, $3, $4, $5 / 1e6, $6, $7 / 1e6, $8, $9 }' "$out/scaling.dat"
} > "$out/table.md"
gnuplot -e "set terminal pngcairo size 900,600; set output '$out/scaling.png'; set logscale x; \
  set xlabel 'particles N'; set ylabel 'ns per particle-step (median of $reps)'; set grid; set key top left; set yrange [0:*]; \
  set title 'Cost per particle-step (flat = O(N)); soil: DP + AV + artificial stress + walls, contact: + blocks'; \
  plot for [b in 'SoilStep ContactStep'] for [t=1:2] '< grep \"^'.b.' \" $out/scaling.dat' \
       using 2:(\$3==t?\$6:1/0) with linespoints title b.', '.t.' thread'.(t>1?'s':'')"
echo "bench: $out/table.md, $out/scaling.dat, $out/scaling.png"
cat "$out/table.md"
