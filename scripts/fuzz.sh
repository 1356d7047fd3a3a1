#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan into their own directory and
# runs each for the given seconds (default 60) on a corpus seeded from fuzz/seeds/ and the
# built-in resources. A crash, a sanitizer report, a leak or an input slower than the per-input
# limit fails the run and leaves the input in <build>/artifacts/.
#   scripts/fuzz.sh [seconds [target ...]]     EVOGRASP_FUZZ_BUILD=dir (default build-fuzz)
# Targets: hand_xml object_xml eigengrasp_xml virtual_contact_xml mesh_off mesh_ply mesh_stl
# mesh_obj mesh_iv (all by default).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(hand_xml object_xml eigengrasp_xml virtual_contact_xml urdf
                                     mesh_off mesh_ply mesh_stl mesh_obj mesh_iv)
build=${EVOGRASP_FUZZ_BUILD:-build-fuzz}
[[ "$build" = /* ]] || build="$root/$build"
cxx=${EVOGRASP_FUZZ_CXX:-$(command -v clang++ || command -v clang++-14 || true)}
[ -n "$cxx" ] || { echo "fuzz: clang++ not found (scripts/install-deps.sh installs it)" >&2; exit 2; }

cmake -S fuzz -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
cmake --build "$build" -j2

# Seeds: the hand-made ones for formats the resources do not hold, and the resources.
corpus="$build/corpus"
seed() {
  local target=$1; shift
  mkdir -p "$corpus/$target"
  [ -d "fuzz/seeds/$target" ] && cp -f fuzz/seeds/"$target"/* "$corpus/$target/"
  for f in "$@"; do cp -f "$f" "$corpus/$target/$(echo "$f" | tr / _)"; done
}
seed hand_xml resources/hands/*/*.xml
seed object_xml resources/objects/*.xml resources/hands/*/iv/palm.xml
seed eigengrasp_xml resources/hands/*/eigen/*.xml
seed virtual_contact_xml resources/hands/barrett/virtual/contacts.xml
seed urdf
seed mesh_off resources/objects/box.off resources/objects/tapered_box.off
seed mesh_ply
seed mesh_stl
seed mesh_obj
seed mesh_iv

mkdir -p "$build/artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for target in "${targets[@]}"; do
  log="$build/fuzz_$target.log"
  echo "fuzz: $target for ${seconds}s" >&2
  if "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/artifacts/${target}-" \
       "$corpus/$target" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $target ok, $runs inputs" >&2
  else
    status=1
    echo "fuzz: $target FAILED; log $log, input in $build/artifacts/" >&2
    grep -m1 -A12 -E "ERROR: |runtime error|deadly signal|timeout" "$log" >&2 || tail -20 "$log" >&2
  fi
done
exit $status
