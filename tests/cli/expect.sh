#!/usr/bin/env bash
# expect.sh CODE REGEX CMD... : runs CMD, passes when it exits with CODE and its output
# (stdout and stderr) matches the extended regular expression REGEX.
set -u
code="$1"; regex="$2"; shift 2
out=$(timeout "${GW_EXPECT_TIMEOUT:-60}" "$@" 2>&1 < /dev/null)
status=$?
if [ "$status" != "$code" ]; then
  echo "expected exit $code, got $status from: $*"; echo "$out"; exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then
  echo "output of '$*' does not match /$regex/:"; echo "$out"; exit 1
fi
lines=$(grep -c . <<<"$out")
if [ "$code" != 0 ] && grep -q '^error:' <<<"$out" && [ "$(grep -c '^error:' <<<"$out")" -ne 1 ]; then
  echo "expected exactly one error line:"; echo "$out"; exit 1
fi
echo "ok ($lines lines)"
