#!/usr/bin/env bash
# The long randomized suites at full size (the ordinary suite runs each with a small
# fixed budget): 100 kill -9 cycles against a real server, with the disk-error cases.
# Safe to run twice; needs what scripts/test.sh set up.
#   bash scripts/test_slow.sh            # about 10-15 minutes on 2 cores
#   HOMEKB_KILL_SEED=7 bash scripts/test_slow.sh   # another sequence of kill moments
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
export HOMEKB_KILL_CYCLES="${HOMEKB_KILL_CYCLES:-100}"
echo "homekb slow tests: $HOMEKB_KILL_CYCLES kill cycles"
exec .venv/bin/python -m pytest -q tests/kb/test_crash_recovery.py tests/kb/test_disk_errors.py "$@" </dev/null
