#!/bin/sh
# Runs one GUI test command: under a virtual X server when there is no display (CI), and always
# under a timeout, since a GL or SoQt failure can show a modal dialog that nobody closes.
set -eu
limit=${EVOGRASP_GUI_TEST_TIMEOUT:-300}
# QtTest's own watchdog ends a test function after 300 s: give it the same limit.
export QTEST_FUNCTION_TIMEOUT=${QTEST_FUNCTION_TIMEOUT:-$((limit * 1000))}
if [ -z "${DISPLAY:-}" ]; then
  exec timeout --kill-after=10 "$limit" xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
fi
exec timeout --kill-after=10 "$limit" "$@"
