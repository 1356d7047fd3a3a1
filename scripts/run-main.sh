#!/usr/bin/env bash
# The README's main job after a build: the GUI on the Barrett hand and the glass with the
# default planner when a display exists; otherwise (ssh, CI, containers) the same plan headless:
# its result as JSON (best pre-grasps and final grasps), and the best pre-grasp drawn to a PNG.
# Run from the repository root; BUILD_DIR overrides build/.
set -euo pipefail
build="${BUILD_DIR:-build}"

if [ -n "${DISPLAY:-}" ] && [ -x "$build/app/evograsp" ]; then
  # Planning starts at once, so that a newcomer watches the population converge.
  exec "$build/app/evograsp" --hand barrett --object glass --plan "$@"
fi

echo "run-main: no display (DISPLAY is unset); planning headless instead" >&2
cli="$build/app/evograsp-cli"
"$cli" plan --hand barrett --object glass --threads 0 --out barrett-glass-plan.json > /dev/null
"$cli" render --hand barrett --object glass --session barrett-glass-plan.json \
  --out barrett-glass.png
echo "run-main: wrote barrett-glass-plan.json and barrett-glass.png" >&2
