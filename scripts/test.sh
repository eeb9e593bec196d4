#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh), checks the layer contracts (lint-imports, the
# [tool.importlinter] contracts in pyproject.toml) and the lint rules (ruff check,
# [tool.ruff]), then runs all tests: the pytest suites under tests/, which also run every
# prolog/*.plt plunit suite (tests/test_plunit.py).
# Extra arguments go to pytest:  bash scripts/test.sh -q -k wordnet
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
echo "homekb test: .venv/bin/python -m pytest $*"
rc=0
.venv/bin/python -m pytest "$@" </dev/null || rc=$?
if [[ $rc == 5 ]]; then
    echo "homekb test: FAILED: no tests were collected" >&2
elif [[ $rc != 0 ]]; then
    echo "homekb test: FAILED (pytest exit status $rc)" >&2
fi
exit "$rc"
