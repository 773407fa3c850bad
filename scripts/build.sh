#!/usr/bin/env bash
# Installs what is missing, then configures and builds the release tree in build/ (2 jobs).
# Usage: scripts/build.sh [cmake --build targets...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset release --target "$@"
else
  cmake --build --preset release
fi
