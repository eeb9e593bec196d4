#!/usr/bin/env bash
# Precompute the image features of the default corpora (Debian's clip-art and stamps) and
# their caption index, once per machine, so a robot's first learning runs the network on
# the user's picture only (issue 15: a cold learning took 40-75 s; with the pack, the
# network's load and one picture). Writes .venv/homekb_features/ (or $HOMEKB_FEATURE_PACKS).
# Resumes where it stopped; a second run with nothing new takes seconds. About 8,400
# pictures: roughly 10 minutes on 2 idle cores, much longer on busy ones. Needs
# scripts/setup.sh first. Extra arguments go to `homekb images precompute` (e.g. --reuse
# out/bench-learning/learning/features to take rows an earlier benchmark computed).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -x .venv/bin/homekb ]] || { echo "learning_cache.sh: run scripts/setup.sh first" >&2; exit 1; }
workers=$(nproc 2>/dev/null || echo 1)
exec .venv/bin/homekb images precompute --workers "$workers" "$@"
