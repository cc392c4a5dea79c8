#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang in build-fuzz, then runs
# each for SECONDS (default 60), one after another:
#   scripts/fuzz.sh [SECONDS] [HARNESS ...]    (harnesses: yaml cfg urdf mesh)
# New corpus entries go to build-fuzz/corpus/HARNESS, crashes to
# build-fuzz/crashes/HARNESS/; the seed corpora in fuzz/corpus are only read.
# Exits non-zero as soon as a harness finds a crash.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(yaml cfg urdf mesh)

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DQMP_FUZZ=ON -DQMP_BUILD_TESTS=OFF -DQMP_VIEWER=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON "${launcher[@]}"
cmake --build build-fuzz --target qmp_fuzzers

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/fuzz/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for h in "${harnesses[@]}"; do
  mkdir -p "build-fuzz/corpus/$h" "build-fuzz/crashes/$h"
  echo "== fuzz $h for $seconds s"
  "build-fuzz/fuzz/qmp_fuzz_$h" "build-fuzz/corpus/$h" "fuzz/corpus/$h" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -artifact_prefix="build-fuzz/crashes/$h/" -print_final_stats=1
done
