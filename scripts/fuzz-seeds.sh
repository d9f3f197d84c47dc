#!/usr/bin/env bash
# fuzz-seeds.sh — (re)writes the seed inputs (seed-*) of tests/fuzz/corpus/ from scenes/; the
# other inputs there (regression-*) are kept. The result is checked in.
set -euo pipefail
cd "$(dirname "$0")/.."
corpus=tests/fuzz/corpus
mkdir -p "$corpus"/{json,nff,obj,scene}
for f in scenes/*.json scenes/*/*.json; do
    cp "$f" "$corpus/json/seed-$(echo "${f#scenes/}" | tr / -)"
done
for f in scenes/spd/*.nff; do cp "$f" "$corpus/nff/seed-$(basename "$f")"; done
# obj_fuzz reads the OBJ up to a backslash followed by another byte ("\\" is one backslash), the
# MTL after it.
for f in scenes/meshes/*.obj; do
    mtl="${f%.obj}.mtl"
    { sed 's/\\/\\\\/g' "$f"; printf '\\\n'; cat "$mtl"; } > "$corpus/obj/seed-$(basename "$f")"
done
# scene_fuzz decodes any bytes into a scene: the scene files' bytes are as good a start as any.
for f in scenes/showcase.json scenes/meshes.json scenes/features/area_light.json; do
    cp "$f" "$corpus/scene/seed-$(basename "$f")"
done
