#!/bin/sh
# Runs a demo test command under a virtual X server (xvfb-run -a; CI has no display). Without xvfb-run the test
# is skipped: exit 77, the tests' SKIP_RETURN_CODE. With --no-server the command runs without one (the checks of
# a demo run's files), skipped the same way so that they skip with the run they check.
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run not found: the demo window tests need a virtual X server (apt-get install xvfb xauth, or tools/setup.sh)"
  exit 77
fi
if [ "$1" = "--no-server" ]; then
  shift
  exec "$@"
fi
exec xvfb-run -a "$@"
