#!/usr/bin/env bash
# The long randomized suites at full size (the ordinary suite runs each with a small
# fixed budget): 100 kill -9 cycles against a real server, with the disk-error cases;
# the differential test against HermiT over 1,000 KB states (500 examples of two writes).
# Safe to run twice; needs what scripts/test.sh set up.
#   bash scripts/test_slow.sh            # about 25-30 minutes on 2 cores
#   HOMEKB_KILL_SEED=7 bash scripts/test_slow.sh   # another sequence of kill moments
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
export HOMEKB_KILL_CYCLES="${HOMEKB_KILL_CYCLES:-100}"
export HOMEKB_DIFF_EXAMPLES="${HOMEKB_DIFF_EXAMPLES:-500}"
export HOMEKB_REQUIRE_ORACLE=1
echo "homekb slow tests: $HOMEKB_KILL_CYCLES kill cycles, $HOMEKB_DIFF_EXAMPLES differential examples"
exec .venv/bin/python -m pytest -q tests/kb/test_crash_recovery.py tests/kb/test_disk_errors.py \
    tests/kb/test_differential_hermit.py "$@" </dev/null
