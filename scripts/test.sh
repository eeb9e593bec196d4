#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh), checks the layer contracts (lint-imports, the
# [tool.importlinter] contracts in pyproject.toml) and the lint rules (ruff check,
# [tool.ruff]), then runs all tests: the pytest suites under tests/, which also run every
# prolog/*.plt plunit suite (tests/test_plunit.py).
# Extra arguments go to pytest:  bash scripts/test.sh -q -k wordnet
# (HOMEKB_TEST_WORKERS=0 bash scripts/test.sh ... runs them in one process, as pytest does.)
# Exits non-zero when a contract or a lint rule is broken (before any test runs), when a
# test fails, and when no test was collected (pytest status 5).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup.sh

# Both checks run, so that one run shows everything to fix; either failing stops here.
lint_failed=()
echo "homekb test: .venv/bin/lint-imports (layer contracts)"
.venv/bin/lint-imports --no-logo </dev/null || lint_failed+=("lint-imports: an import breaks a layer contract (see above; docs/architecture.md says what may import what)")
echo "homekb test: .venv/bin/ruff check"
.venv/bin/ruff check </dev/null || lint_failed+=("ruff check: lint errors (see above)")
if ((${#lint_failed[@]})); then
    for why in "${lint_failed[@]}"; do
        echo "homekb test: FAILED: $why" >&2
    done
    exit 1
fi

# The HermiT oracle must run here: a missing Java fails the tests instead of skipping them.
export HOMEKB_REQUIRE_ORACLE=1
# Two pytest-xdist workers (HOMEKB_TEST_WORKERS; 0 runs in this process): most tests wait on
# a subprocess, a server or the Prolog thread part of the time, so two make the suite about
# a third shorter on 2 cores. Modules stay whole (their fixtures are made once), and the
# tests that learn share one worker and its learning cache (tests/conftest.py).
workers=(-n "${HOMEKB_TEST_WORKERS:-2}" --dist loadgroup)
echo "homekb test: .venv/bin/python -m pytest ${workers[*]} --durations=25 $*"
rc=0
.venv/bin/python -m pytest "${workers[@]}" --durations=25 "$@" </dev/null || rc=$?
if [[ $rc == 5 ]]; then
    echo "homekb test: FAILED: no tests were collected" >&2
elif [[ $rc != 0 ]]; then
    echo "homekb test: FAILED (pytest exit status $rc)" >&2
fi
exit "$rc"
