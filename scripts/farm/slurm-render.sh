#!/usr/bin/env bash
# slurm-render.sh — render a scene on a Slurm cluster: a job array of N pieces (eclair render
# --tile K/N, one piece per array task) and a merge job that starts when every piece succeeded
# (--dependency=afterok), writing OUT. Prints the two job ids. See docs/render-farms.md.
#
#   scripts/farm/slurm-render.sh [--pieces N] [--gpu] [--partition P] [--cpus C] [--eclair BIN]
#                                [--work DIR] [--wait] SCENE OUT [-- RENDER OPTIONS...]
#
#   --pieces N     array tasks, one row band each (default 4)
#   --gpu          ask each piece for one GPU (--gres=gpu:1)
#   --partition P  submit to partition P (default: the cluster's default)
#   --cpus C       CPUs per piece (--cpus-per-task; default 1)
#   --eclair BIN   the eclair binary the nodes run (default: eclair on PATH); the scene, BIN and
#                  the work folder must be on a file system every node sees
#   --work DIR     the pieces and the job logs (default: OUT's folder/OUT-pieces)
#   --wait         return only when the merge job has ended, with its exit status
# Options after -- go to every `eclair render` (e.g. --aa adaptive --width 1920 --height 1080).
set -euo pipefail
. "$(dirname "$0")/farm-job.sh"

pieces=4 gpu=0 partition="" cpus=1 eclair=eclair work="" wait=0
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 1; }
while (($#)); do
    case "$1" in
        --pieces) pieces="${2:?--pieces needs N}"; shift 2 ;;
        --gpu) gpu=1; shift ;;
        --partition) partition="${2:?--partition needs P}"; shift 2 ;;
        --cpus) cpus="${2:?--cpus needs C}"; shift 2 ;;
        --eclair) eclair="${2:?--eclair needs BIN}"; shift 2 ;;
        --work) work="${2:?--work needs DIR}"; shift 2 ;;
        --wait) wait=1; shift ;;
        -h|--help) usage ;;
        --) break ;;
        -*) echo "slurm-render: unknown option $1" >&2; usage ;;
        *) break ;;
    esac
done
farm_job slurm-render "$@"

common=(--parsable --cpus-per-task="$cpus")
[ -n "$partition" ] && common+=(--partition="$partition")
render="$(printf '%q ' "$eclair" render "$scene" "${render_options[@]}" -q)"
piece="--tile \$SLURM_ARRAY_TASK_ID/$pieces -o $(printf '%q' "$work")/piece-\$SLURM_ARRAY_TASK_ID.exr"
gres=()
((gpu)) && gres=(--gres=gpu:1)
array=$(sbatch "${common[@]}" "${gres[@]}" --job-name=eclair-pieces --array="1-$pieces" \
    --output="$work/logs/piece-%a.log" --wrap="$render $piece")
array="${array%%;*}"

merge_cmd="$(printf '%q ' "$eclair" merge "${piece_files[@]}" -o "$out")"
waiting=()
((wait)) && waiting=(--wait)
echo "slurm-render: pieces job $array (array 1-$pieces) -> $work"
status=0
merge=$(sbatch "${common[@]}" "${waiting[@]}" --job-name=eclair-merge --dependency="afterok:$array" \
    --kill-on-invalid-dep=yes --output="$work/logs/merge.log" --wrap="$merge_cmd") || status=$?
echo "slurm-render: merge job ${merge%%;*} (afterok:$array) -> $out${waiting:+ (ended with status $status)}"
exit "$status"
