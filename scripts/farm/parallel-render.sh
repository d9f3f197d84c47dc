#!/usr/bin/env bash
# parallel-render.sh — the GNU parallel recipe: N pieces (eclair render --tile K/N) run J at a
# time on this machine, or on several with parallel's --sshloginfile (the scene, the binary and
# the work folder on a shared file system), then eclair merge. See docs/render-farms.md.
#
#   scripts/farm/parallel-render.sh [--pieces N] [--jobs J] [--eclair BIN] [--work DIR]
#                                   [--sshloginfile FILE] SCENE OUT [-- RENDER OPTIONS...]
set -euo pipefail
. "$(dirname "$0")/farm-job.sh"

pieces=4 jobs=2 eclair=eclair work="" logins=()
usage() { sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 1; }
while (($#)); do
    case "$1" in
        --pieces) pieces="${2:?--pieces needs N}"; shift 2 ;;
        --jobs) jobs="${2:?--jobs needs J}"; shift 2 ;;
        --eclair) eclair="${2:?--eclair needs BIN}"; shift 2 ;;
        --work) work="${2:?--work needs DIR}"; shift 2 ;;
        --sshloginfile) logins=(--sshloginfile "${2:?--sshloginfile needs FILE}"); shift 2 ;;
        -h|--help) usage ;;
        --) break ;;
        -*) echo "parallel-render: unknown option $1" >&2; usage ;;
        *) break ;;
    esac
done
farm_job parallel-render "$@"

# One piece per job; the first failure stops the others (--halt now,fail=1).
seq 1 "$pieces" | parallel --quote --halt now,fail=1 -j "$jobs" "${logins[@]}" \
    "$eclair" render "$scene" "${render_options[@]}" -q --tile "{}/$pieces" -o "$work/piece-{}.exr"
"$eclair" merge "${piece_files[@]}" -o "$out"
echo "parallel-render: $pieces pieces merged -> $out"
