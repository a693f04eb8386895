#!/bin/sh
# The whole command on the brief's file: `geste info` on one hour of NI text at 1 kHz, 8 columns
# (time + 7 channels, ~330 MB, made by bench_readers --generate into /tmp, never committed).
# Prints, per run, the wall time, the CPU time, the read throughput and the peak RSS measured by
# /usr/bin/time -v, against the decoded doubles (rows x 7 channels x 8 bytes); the goals are
# >= 400 MB/s on one core and a peak RSS <= 1.3 x the decoded doubles.
#
#   bench/readers_whole_command.sh [BUILD_DIR [RUNS]]   (default: build, 3 runs; a Release
#                                                        build with -DGESTE_BUILD_BENCH=ON)
# The figures in docs/performance.md ("Session readers") come from here.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-"$here/../build"}
runs=${2:-3}
geste="$build/geste"
bench="$build/bench/bench_readers"
for tool in "$geste" "$bench" /usr/bin/time; do
  if [ ! -x "$tool" ]; then
    echo "readers_whole_command: $tool not found; build with:" >&2
    echo "  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGESTE_BUILD_BENCH=ON" >&2
    echo "  ninja -C $build geste bench_readers" >&2
    exit 2
  fi
done

file=/tmp/geste_bench_en_60min_1khz.txt
[ -f "$file" ] || "$bench" --generate="$file"
bytes=$(stat -c %s "$file")
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "file: $file, $bytes bytes"

# Warm the page cache: the figure is the reader's, not the disk's.
cat "$file" > /dev/null
"$geste" info --json "$file" > /tmp/geste_bench_info.json
rows=$(sed -n 's/^ *"rows": \([0-9]*\),*/\1/p' /tmp/geste_bench_info.json)
channels=7
decoded=$((rows * channels * 8))
echo "rows: $rows, decoded doubles: $decoded bytes ($channels channels; the uniform time column is not stored)"

i=1
while [ "$i" -le "$runs" ]; do
  /usr/bin/time -v "$geste" info "$file" > /dev/null 2> /tmp/geste_bench_time.txt
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' /tmp/geste_bench_time.txt)
  user=$(sed -n 's/.*User time (seconds): //p' /tmp/geste_bench_time.txt)
  sys=$(sed -n 's/.*System time (seconds): //p' /tmp/geste_bench_time.txt)
  rss_kib=$(sed -n 's/.*Maximum resident set size (kbytes): //p' /tmp/geste_bench_time.txt)
  awk -v w="$wall" -v u="$user" -v s="$sys" -v r="$rss_kib" -v b="$bytes" -v d="$decoded" -v i="$i" \
    'BEGIN {
       n = split(w, p, ":"); secs = 0; for (k = 1; k <= n; k++) secs = secs * 60 + p[k];
       cpu = u + s;
       printf "run %d: wall %.3f s (%.0f MB/s), cpu %.3f s (user %.3f + sys %.3f; %.0f MB/s of cpu), peak RSS %.1f MB = %.3f x decoded\n",
              i, secs, b / secs / 1e6, cpu, u, s, b / cpu / 1e6, r * 1024 / 1e6, r * 1024 / d
     }'
  i=$((i + 1))
done
rm -f /tmp/geste_bench_time.txt /tmp/geste_bench_info.json
