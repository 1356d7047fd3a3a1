#!/bin/sh
# First-result figures of issue 17: `energy` of one state (cold and warm build cache), many
# states through --states against one call each, and how soon the GUI window is up.
#
#   bench/first_result.sh BUILD_DIR [RUNS] [SEPARATE_CALLS] [STATES]
#
# RUNS (5) paired cold/warm runs; SEPARATE_CALLS (100) single calls, timed and scaled to
# STATES (1000) for the ratio against one --states call over STATES placements. Uses GraspIt!'s
# Barrett + glass from $EVOGRASP_GRASPIT_MODELS or ../shared/graspit-models/models, else the
# built-in barrett + glass. Wall-clock figures: run it on an idle machine. Never a test.
set -eu
build=${1:?usage: bench/first_result.sh BUILD_DIR [RUNS] [SEPARATE_CALLS] [STATES]}
runs=${2:-5}
separate=${3:-100}
states=${4:-1000}
cli="$build/app/evograsp-cli"
gui="$build/app/evograsp"
here=$(cd "$(dirname "$0")/.." && pwd)
models=${EVOGRASP_GRASPIT_MODELS:-$here/../shared/graspit-models/models}
if [ -f "$models/robots/Barrett/Barrett.xml" ]; then
  hand="$models/robots/Barrett/Barrett.xml"
  object="$models/objects/glass.xml"
else
  hand=barrett
  object=glass
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
seconds() { echo "$2 - $1" | bc -l; }
one() { "$cli" energy --hand "$hand" --object "$object" --pose "0 0 300 0 1 0 0" \
  --dofs "0 0.5 0.5 0.5" "$@" >/dev/null 2>&1; }

echo "pair: $hand + $object"
echo "energy of one state (s): cold (empty cache) / warm, paired runs"
i=0
while [ "$i" -lt "$runs" ]; do
  rm -rf "$work/cache"
  t0=$(now); XDG_CACHE_HOME="$work/cache" one; t1=$(now)
  XDG_CACHE_HOME="$work/cache" one; t2=$(now)
  printf '  run %d: cold %.3f  warm %.3f  ratio %.1fx\n' "$i" "$(seconds "$t0" "$t1")" \
    "$(seconds "$t1" "$t2")" "$(echo "($t1 - $t0) / ($t2 - $t1)" | bc -l)"
  i=$((i + 1))
done

# Placements on a ring above the glass, all different.
awk -v n="$states" 'BEGIN { for (i = 0; i < n; ++i) {
  a = 6.283185307 * i / n; printf "{\"pose\": [%f, %f, 300, 0, 1, 0, 0], \"dofs\": [0, 0.5, 0.5, 0.5]}\n", 40 * cos(a), 40 * sin(a) } }' \
  >"$work/states.jsonl"
export XDG_CACHE_HOME="$work/cache"
one  # warm the cache for both
t0=$(now)
"$cli" energy --hand "$hand" --object "$object" --states "$work/states.jsonl" >"$work/out.jsonl" 2>/dev/null
t1=$(now)
batch=$(seconds "$t0" "$t1")
test "$(wc -l <"$work/out.jsonl")" -eq "$states"
head -n "$separate" "$work/states.jsonl" | awk -F'[][,]' '{ printf "%s %s\n", $2, $3 }' >"$work/xy"
t2=$(now)
while read -r x y; do
  "$cli" energy --hand "$hand" --object "$object" --pose "$x $y 300 0 1 0 0" \
    --dofs "0 0.5 0.5 0.5" >/dev/null 2>&1
done <"$work/xy"
t3=$(now)
single=$(seconds "$t2" "$t3")
scaled=$(echo "$single * $states / $separate" | bc -l)
printf '%d states: one --states call %.2f s; %d separate calls %.2f s (%.3f s each), scaled to %d: %.1f s; ratio %.0fx\n' \
  "$states" "$batch" "$separate" "$single" "$(echo "$single / $separate" | bc -l)" "$states" \
  "$scaled" "$(echo "$scaled / $batch" | bc -l)"

if [ -x "$gui" ]; then
  echo "GUI (xvfb-run, evograsp --quit-after-show; the window is up before the models load):"
  i=0
  while [ "$i" -lt "$runs" ]; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$gui" --hand "$hand" --object "$object" \
      --quit-after-show 2>&1 | grep -E "window shown|models loaded" | tr '\n' ' '
    echo
    i=$((i + 1))
  done
fi
