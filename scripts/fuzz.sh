#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang in build-fuzz, then runs
# each for SECONDS (default 60), two at a time (QMP_FUZZ_JOBS):
#   scripts/fuzz.sh [SECONDS] [HARNESS ...]    (harnesses: yaml cfg urdf mesh)
# New corpus entries go to build-fuzz/corpus/HARNESS, crashes to
# build-fuzz/crashes/HARNESS/; the seed corpora in fuzz/corpus are only read.
# Exits non-zero if a harness finds a crash.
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
# Two harnesses at a time (the machines here have two cores); each one's
# output goes to build-fuzz/HARNESS.out and is printed when it ends.
run_one() {
  local h=$1
  mkdir -p "build-fuzz/corpus/$h" "build-fuzz/crashes/$h"
  "build-fuzz/fuzz/qmp_fuzz_$h" "build-fuzz/corpus/$h" "fuzz/corpus/$h" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -artifact_prefix="build-fuzz/crashes/$h/" -print_final_stats=1 > "build-fuzz/$h.out" 2>&1
}
jobs=${QMP_FUZZ_JOBS:-2}
status=0
pids=()
names=()
report() {  # waits for pids[0], prints its output, drops it
  local rc=0
  wait "${pids[0]}" || rc=$?
  echo "== fuzz ${names[0]} for $seconds s: exit $rc"
  tail -n 25 "build-fuzz/${names[0]}.out"
  [ "$rc" = 0 ] || status=1
  pids=("${pids[@]:1}")
  names=("${names[@]:1}")
}
for h in "${harnesses[@]}"; do
  [ ${#pids[@]} -lt "$jobs" ] || report
  run_one "$h" &
  pids+=("$!")
  names+=("$h")
done
while [ ${#pids[@]} -gt 0 ]; do report; done
exit $status
