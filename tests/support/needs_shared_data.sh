#!/usr/bin/env bash
# Runs a test that reads the recorded samples, or says why it cannot and exits 77, which ctest
# shows as skipped (SKIP_RETURN_CODE): a test is never dropped silently at configure time.
#   needs_shared_data.sh DATA_DIR COMMAND [ARGS...]
data=$1
shift
if [ -z "$data" ] || [ ! -d "$data/scenarionet" ] || [ ! -d "$data/commonroad" ]; then
  echo "skipped: no recorded samples in '${data:-../shared/data (not found)}'; give them with" \
       "cmake -DGW_SHARED_DATA=DIR"
  exit 77
fi
exec "$@"
