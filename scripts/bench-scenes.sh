#!/usr/bin/env bash
# bench-scenes.sh — the acceleration benchmark of issue 3, on the Vulkan backend and the CPU
# reference. Needs the large scenes of ../shared/scenes (or the folder given as $1) and a built
# eclair (scripts/setup.sh). Prints:
#   1. `eclair-lab bench-scenes`: bunny (69,630 triangles) at 640x480 with camera rays only and with
#      its framed lighting and shadows; bunny as glass over a mirror floor (full Whitted: shadow,
#      reflected and refracted rays); balls-sf4 (7,381 spheres) at 512x512. BVH build ms, render
#      ms, Mrays/s by ray kind, GPU-vs-CPU error, machine and device.
#   2. End to end, process start to PNG written, every SPD scene at 512x512 on Vulkan (best of 3).
set -euo pipefail
cd "$(dirname "$0")/.."
shared="${1:-../shared/scenes}"
eclair=build/eclair-lab
[ -x "$eclair" ] || { echo "bench-scenes.sh: $eclair missing: run scripts/setup.sh first" >&2; exit 1; }
for f in "$shared/meshes/bunny.obj" "$shared/spd/balls-sf4.nff"; do
    [ -f "$f" ] || { echo "bench-scenes.sh: $f not found (pass the shared scenes folder as \$1)" >&2; exit 1; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The bunny in glass on a mirror floor (scripts/bunny-glass.json, which names bunny.obj beside it).
cp scripts/bunny-glass.json "$work/"
ln -s "$(realpath "$shared/meshes/bunny.obj")" "$work/bunny.obj"

echo "## eclair bench-scenes"
echo
"$eclair" bench-scenes "$shared/meshes/bunny.obj" --camera-only --repeat 3
echo
"$eclair" bench-scenes "$work/bunny-glass.json" "$shared/spd/balls-sf4.nff" --width 512 --height 512 --repeat 3 | tail -n +6
echo
echo "## End to end: process start to PNG, 512x512, Vulkan (best of 3 runs)"
echo
echo "| scene | seconds |"
echo "|---|---|"
for scene in "$shared"/spd/*.nff; do
    best=""
    for _ in 1 2 3; do
        start=$(date +%s.%N)
        "$eclair" render "$scene" -o "$work/out.png" --width 512 --height 512 --quiet
        end=$(date +%s.%N)
        t=$(echo "$end - $start" | bc -l)
        if [ -z "$best" ] || [ "$(echo "$t < $best" | bc -l)" = 1 ]; then best=$t; fi
    done
    printf '| %s | %.2f |\n' "$(basename "$scene" .nff)" "$best"
done
