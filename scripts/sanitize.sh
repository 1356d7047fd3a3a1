#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer (gcc by default) into its
# own directory and runs the whole test suite under it. Any sanitizer report fails its test:
# UBSan stops at the first finding, LeakSanitizer reports at exit. Third-party leaks only are
# suppressed, each entry explained, in scripts/lsan.supp.
#   scripts/sanitize.sh [ctest arguments]   EVOGRASP_SANITIZE_BUILD=dir (default build-asan)
#                                           CXX=clang++ to build with clang instead
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${EVOGRASP_SANITIZE_BUILD:-build-asan}
sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEVOGRASP_BUILD_BENCHMARKS=OFF \
  -DEVOGRASP_TEST_TIMEOUT_SCALE=4 \
  -DCMAKE_CXX_FLAGS="$sanitizers" -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" \
  -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" >/dev/null
cmake --build "$build" -j2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:verify_asan_link_order=0}
# Mesa's software GL driver is loaded with the first GL context and unloaded with the display,
# before LeakSanitizer looks: what it still holds then shows as leaks from an "<unknown module>"
# that no suppression can name. Preloaded, it stays mapped to the end and its memory stays
# reachable. (verify_asan_link_order=0 lets it come before the ASan runtime.)
swrast="/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so"
if [ -f "$swrast" ]; then export LD_PRELOAD="$swrast${LD_PRELOAD:+:$LD_PRELOAD}"; fi
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp:print_suppressions=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
start=$(date +%s)
status=0
ctest --test-dir "$build" --output-on-failure -j2 "$@" || status=$?
echo "sanitize: test suite under ASan + UBSan took $(( $(date +%s) - start )) s" >&2
exit $status
