#!/usr/bin/env bash
# `pip install -e python` works (python/pyproject.toml), offline, in a venv that sees Debian's
# numpy and torch, and the three packages then import from any folder without PYTHONPATH.
#   check_editable_install.sh PYTHON SOURCE_DIR SCRATCH
set -euo pipefail
python=$1
source_dir=$2
scratch=$3
rm -rf "$scratch"
"$python" -m venv --system-site-packages "$scratch/venv"
"$scratch/venv/bin/pip" install --quiet --no-build-isolation --no-deps --no-index -e "$source_dir/python"
cd /
env -u PYTHONPATH "$scratch/venv/bin/python" -c "
import gwscene, gwimport.scenarionet, graphworld.config
from gwscene.settings import SETTINGS
assert graphworld.config.GraphWorldConfig().K == 8
print('imported from', gwscene.__file__, 'with', len(SETTINGS), 'settings')"
