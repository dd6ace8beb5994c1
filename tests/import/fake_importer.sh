#!/bin/sh
# Stands in for the Python importer (GW_PYTHON): writes GW_BAD_SCENE, a scene the scene rules
# refuse, into the --staging folder gwdebug import gives it, and says it worked.
while [ $# -gt 0 ]; do
  [ "$1" = "--staging" ] && staging=$2
  shift
done
cp "$GW_BAD_SCENE" "$staging/"
