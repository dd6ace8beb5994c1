#!/usr/bin/env bash
# Rewrites the lists in the docs that the code defines (settings, panels, CSV columns) from the
# code: builds gwdebug, then tools/generated_docs.py --write.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target gwdebug > /dev/null
/usr/bin/python3 tools/generated_docs.py build/app/gwdebug --write
