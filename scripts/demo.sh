#!/usr/bin/env bash
# Sets everything up (scripts/setup.sh), then runs the main demo: homekb demo [ARGS...].
# Setup's progress goes to stderr, so the demo's own output can be piped.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup.sh >&2
exec .venv/bin/homekb demo "$@"
