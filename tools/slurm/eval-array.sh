#!/usr/bin/env bash
# Runs `gwdebug eval` on a Slurm cluster: a job array with one shard per task
# (`eval --shard I/N --resume OUT/shard-I`), then a merge job that starts when every task
# succeeded and writes OUT/table.md, OUT/table.csv and OUT/per_frame.csv.
#
#   tools/slurm/eval-array.sh --tasks N --out DIR [options] EVAL_ARGS...
#
#   --tasks N          shards, one array task each
#   --out DIR          results; must be on a filesystem every node sees
#   --gwdebug PATH     the gwdebug each task runs (default: gwdebug on PATH)
#   --sbatch "OPTS"    more sbatch options for every job (partition, time, memory, account)
#   --max-running M    at most M tasks at once (--array=1-N%M)
#   --wait             return when the merge job has finished, with its exit status
#
# EVAL_ARGS are what `gwdebug eval` takes (scenes, --model, --grid, --planner ...). Running the
# same command again after a task failed or was cancelled resumes: finished units are kept.
set -euo pipefail

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
die() { echo "eval-array.sh: $*" >&2; exit 2; }

tasks="" out="" gwdebug="gwdebug" extra="" max_running="" wait=0
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) tasks="${2:-}"; shift 2 ;;
    --out) out="${2:-}"; shift 2 ;;
    --gwdebug) gwdebug="${2:-}"; shift 2 ;;
    --sbatch) extra="${2:-}"; shift 2 ;;
    --max-running) max_running="${2:-}"; shift 2 ;;
    --wait) wait=1; shift ;;
    -h|--help) usage ;;
    --) shift; break ;;
    *) break ;;
  esac
done
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || die "--tasks: expected a whole number >= 1, found '$tasks'"
[ -n "$out" ] || die "--out: give a folder on a shared filesystem"
[ $# -gt 0 ] || die "give the eval arguments (scenes, --model, --grid ...)"
[ -z "$max_running" ] || [[ "$max_running" =~ ^[1-9][0-9]*$ ]] ||
  die "--max-running: expected a whole number >= 1, found '$max_running'"
# --sbatch's words as a shell would split them (quotes and backslashes: "--comment='my run'" is
# one word), but never run: xargs reads quotes and expands nothing ($(...) stays text).
sbatch_extra=()
if [ -n "$extra" ]; then
  parsed=$(printf '%s' "$extra" | xargs -r printf '%s\036' 2>&1) ||
    die "--sbatch: cannot split '$extra' into words (${parsed%%;*})"
  mapfile -d $'\036' -t sbatch_extra < <(printf '%s' "$parsed")
fi
command -v sbatch > /dev/null || die "sbatch not found: run this on a Slurm login node"
if [[ "$gwdebug" == */* ]]; then
  [ -x "$gwdebug" ] || die "--gwdebug: $gwdebug is not an executable file"
  gwdebug="$(cd "$(dirname "$gwdebug")" && pwd)/$(basename "$gwdebug")"
fi

mkdir -p "$out/logs"
out="$(cd "$out" && pwd)"
eval_args=$(printf ' %q' "$@")
gw=$(printf '%q' "$gwdebug")
q_out=$(printf '%q' "$out")

cat > "$out/eval-task.sh" <<TASK
#!/usr/bin/env bash
# One shard of the array: written by eval-array.sh.
set -euo pipefail
i=\$SLURM_ARRAY_TASK_ID
exec $gw eval$eval_args --quiet --jobs "\${SLURM_CPUS_PER_TASK:-1}" \\
  --shard "\$i/$tasks" --resume $q_out/shard-\$i --markdown $q_out/logs/shard-\$i.md
TASK
folders=""
for i in $(seq 1 "$tasks"); do folders+=" $q_out/shard-$i"; done
cat > "$out/merge.sh" <<MERGE
#!/usr/bin/env bash
# The merge after every shard: written by eval-array.sh.
set -euo pipefail
exec $gw eval merge$folders --csv $q_out/table.csv --markdown $q_out/table.md \\
  --per-frame $q_out/per_frame.csv
MERGE
chmod +x "$out/eval-task.sh" "$out/merge.sh"

array="1-$tasks${max_running:+%$max_running}"
array_id=$(sbatch --parsable "${sbatch_extra[@]}" --job-name=gwdebug-eval --array="$array" \
  --output="$out/logs/task-%a.log" "$out/eval-task.sh") ||
  die "sbatch refused the array (its message is above); nothing was submitted"
array_id="${array_id%%;*}"
echo "eval-array.sh: array job $array_id: $tasks tasks (logs in $out/logs)"
merge_args=(--parsable "${sbatch_extra[@]}" --job-name=gwdebug-merge
  --dependency="afterok:$array_id" --kill-on-invalid-dep=yes --output="$out/logs/merge.log")
[ "$wait" -eq 0 ] || merge_args+=(--wait)
status=0
merge_id=$(sbatch "${merge_args[@]}" "$out/merge.sh") || status=$?
merge_id="${merge_id%%;*}"
echo "eval-array.sh: merge job $merge_id after it: $out/table.md, table.csv, per_frame.csv"
if [ "$wait" -eq 1 ]; then
  [ "$status" -eq 0 ] || { echo "eval-array.sh: the merge failed ($out/logs/merge.log)" >&2; }
  exit "$status"
fi
