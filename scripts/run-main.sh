#!/usr/bin/env bash
# The README's main job after a build: the GUI on the Barrett hand and the glass with the
# thesis defaults when a display exists, the headless CLI otherwise (ssh, CI, containers).
# Run from the repository root; BUILD_DIR overrides build/.
set -euo pipefail
build="${BUILD_DIR:-build}"

if [ -n "${DISPLAY:-}" ] && [ -x "$build/app/evograsp" ]; then
  exec "$build/app/evograsp" --hand barrett --object glass "$@"
fi

echo "run-main: no display (DISPLAY is unset); running the headless job instead" >&2
cli="$build/app/evograsp-cli"
# `render` (headless OSMesa) arrives with render/; older builds only have `info`.
if "$cli" help 2>&1 | grep -q '^  render '; then
  exec "$cli" render --hand barrett --object glass --out barrett-glass.png
fi
exec "$cli" info --hand barrett --object glass
