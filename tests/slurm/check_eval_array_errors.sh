#!/usr/bin/env bash
# tools/slurm/eval-array.sh's refusals: each one line naming the option, exit 2, nothing submitted.
#   check_eval_array_errors.sh SCRIPT OUT_DIR
set -u
script=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
fails=0
expect() {  # expect "WHAT" "MESSAGE" ARGS...
  local what=$1 message=$2
  shift 2
  local said rc
  said=$("$BASH" "$script" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ] || [ "$said" != "eval-array.sh: $message" ]; then
    echo "error: $what: expected exit 2 and 'eval-array.sh: $message', got exit $rc: $said"
    fails=1
  else
    echo "ok: $what: $said"
  fi
}
expect "no tasks" "--tasks: expected a whole number >= 1, found '0'" --tasks 0 --out "$out" s
expect "no out" "--out: give a folder on a shared filesystem" --tasks 2 s
expect "no eval arguments" "give the eval arguments (scenes, --model, --grid ...)" --tasks 2 --out "$out"
expect "bad max-running" "--max-running: expected a whole number >= 1, found 'z'" \
  --tasks 2 --out "$out" --max-running z s
PATH=/nonexistent expect "no sbatch" "sbatch not found: run this on a Slurm login node" \
  --tasks 2 --out "$out" s
expect "a gwdebug that is not there" "--gwdebug: $out/nowhere/gwdebug is not an executable file" \
  --tasks 2 --out "$out" --gwdebug "$out/nowhere/gwdebug" s
[ -z "$(ls -A "$out")" ] || { echo "error: a refusal wrote into $out"; fails=1; }
# A cluster that refuses the job: sbatch's own message, then ours, exit 2.
mkdir -p "$out.bin"
printf '#!/bin/sh\necho "sbatch: error: Invalid partition name specified" >&2\nexit 1\n' > "$out.bin/sbatch"
chmod +x "$out.bin/sbatch"
said=$(PATH="$out.bin:$PATH" "$BASH" "$script" --tasks 2 --out "$out.refused" s 2>&1)
rc=$?
if [ "$rc" -ne 2 ] || [ "$(tail -n 1 <<< "$said")" != \
  "eval-array.sh: sbatch refused the array (its message is above); nothing was submitted" ]; then
  echo "error: a refused sbatch: exit $rc: $said"
  fails=1
else
  echo "ok: a refused sbatch: $(tr '\n' ' ' <<< "$said")"
fi
# --sbatch is split as a shell splits words, quotes kept together, and nothing in it runs.
expect "an unmatched quote in --sbatch" \
  "--sbatch: cannot split '--comment='oops' into words (xargs: unmatched single quote)" \
  --tasks 2 --out "$out.split" --sbatch "--comment='oops" s
printf '#!/bin/sh\nfor a in "$@"; do printf "%%s\\n" "$a"; done >> "%s"\necho 42\n' \
  "$out.args" > "$out.bin/sbatch"
chmod +x "$out.bin/sbatch"
rm -f "$out.args" "$out.pwned"
said=$(PATH="$out.bin:$PATH" "$BASH" "$script" --tasks 2 --out "$out.quoted" \
  --sbatch "--comment='my run' --partition=debug \$(touch $out.pwned)" s 2>&1)
if grep -qx -- "--comment=my run" "$out.args" && grep -qx -- "--partition=debug" "$out.args" &&
  grep -qx -- '$(touch' "$out.args" && [ ! -e "$out.pwned" ]; then
  echo "ok: --sbatch \"--comment='my run'\" reaches sbatch as one word, and nothing ran"
else
  echo "error: --sbatch quoting: $said; sbatch got: $(tr '\n' '|' < "$out.args" 2>/dev/null)"
  fails=1
fi
exit $fails
