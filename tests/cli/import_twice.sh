#!/usr/bin/env bash
# import_twice.sh GWDEBUG DIR SHARED_DATA: importing into a folder that already has the scene
# fails (one line, the file kept as it was) unless --force; two inputs of one run that would
# write the same scene fail before the second overwrites the first. Both importers.
set -u
gwdebug=$1 dir=$2 data=$3
expect="$(dirname "$0")/expect.sh"
xml="$data/commonroad/USA_US101-4_1_T-1.xml"
pkl="$data/scenarionet/sd_waymo_v1.2_eb4b91b10ca94ff2.pkl"
rm -rf "$dir" && mkdir -p "$dir/same"
fail=0
for input in "$xml" "$pkl"; do
  out="$dir/out-$(basename "$input")"
  "$expect" 0 "wrote" "$gwdebug" import "$input" -o "$out" || fail=1
  scene=$(ls "$out"/*.gwscene.json)
  before=$(sha256sum < "$scene")
  echo '{"user": "edited"}' >> "$scene"
  edited=$(sha256sum < "$scene")
  "$expect" 1 "already exists \\(pass --force to replace it\\)" "$gwdebug" import "$input" -o "$out" || fail=1
  [ "$(sha256sum < "$scene")" = "$edited" ] || { echo "the user's file changed: $scene"; fail=1; }
  "$expect" 0 "wrote" "$gwdebug" import "$input" -o "$out" --force || fail=1
  [ "$(sha256sum < "$scene")" = "$before" ] || { echo "--force did not rewrite $scene"; fail=1; }
done
cp "$xml" "$dir/same/a.xml" && cp "$xml" "$dir/same/b.xml"
"$expect" 1 "b.xml: name: scene name .* is also the name of .*a.xml's scene in this run" \
  "$gwdebug" import "$dir/same" -o "$dir/out-same" || fail=1
exit $fail
