#!/usr/bin/env bash
# Builds the libFuzzer harness of the cloud readers with clang and runs it for N seconds
# (default 60) from the seed corpus in tests/data/fuzz_seed. A crash fails the script and leaves
# the reproducer in build/fuzz/artifacts/. The seed is fixed (FUZZ_SEED, default 1) so that a CI
# run explores the same inputs each time; run longer with another seed to hunt.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target fuzz_readers
mkdir -p build/fuzz/corpus build/fuzz/artifacts
echo "Fuzzing the readers for ${seconds}s"
build/fuzz/tests/fuzz/fuzz_readers -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 \
  -artifact_prefix=build/fuzz/artifacts/ -print_final_stats=1 \
  build/fuzz/corpus tests/data/fuzz_seed 2>build/fuzz/fuzz.log || {
  tail -40 build/fuzz/fuzz.log
  echo "fuzz_readers found a failure (reproducer in build/fuzz/artifacts/)" >&2
  exit 1
}
grep -E "stat::number_of_executed_units|stat::peak_rss_mb" build/fuzz/fuzz.log | tr '\n' ' '
echo
