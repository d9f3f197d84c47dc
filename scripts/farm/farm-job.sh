# farm-job.sh — sourced by slurm-render.sh and parallel-render.sh once their options are read:
# farm_job NAME SCENE OUT [-- RENDER OPTIONS...] checks the arguments and sets scene, out (both
# absolute), render_options, eclair (absolute when it is a path), work (default OUT-pieces/,
# created) and piece_files (work/piece-K.exr, K = 1..pieces). Needs $pieces, $eclair, $work.
farm_job() {
    local name="$1"
    shift
    (($# >= 2)) || usage
    [ -f "$1" ] || { echo "$name: $1: no such scene file" >&2; exit 1; }
    scene="$(realpath "$1")" out="$(realpath -m "$2")"
    shift 2
    if (($#)) && [ "$1" = "--" ]; then shift; fi
    render_options=("$@")
    [[ "$pieces" =~ ^[1-9][0-9]*$ ]] || { echo "$name: --pieces $pieces: expected a positive integer" >&2; exit 1; }
    if [[ "$eclair" == */* ]]; then eclair="$(realpath "$eclair")"; fi
    work="$(realpath -m "${work:-${out%.*}-pieces}")"
    mkdir -p "$work/logs"
    piece_files=()
    for ((k = 1; k <= pieces; ++k)); do piece_files+=("$work/piece-$k.exr"); done
}
