#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh), then runs all tests: the pytest suites under tests/,
# which also run every prolog/*.plt plunit suite (tests/test_plunit.py).
# Extra arguments go to pytest:  bash scripts/test.sh -q -k wordnet
# Exits non-zero when a test fails, and when no test was collected (pytest status 5).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup.sh

echo "homekb test: .venv/bin/python -m pytest $*"
rc=0
.venv/bin/python -m pytest "$@" </dev/null || rc=$?
if [[ $rc == 5 ]]; then
    echo "homekb test: FAILED: no tests were collected" >&2
elif [[ $rc != 0 ]]; then
    echo "homekb test: FAILED (pytest exit status $rc)" >&2
fi
exit "$rc"
