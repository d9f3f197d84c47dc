#!/usr/bin/env bash
# large-scenes.sh — writes the two scenes whose records exceed one Vulkan binding on lavapipe
# (maxStorageBufferRange 128 MiB), for the by-hand runs of docs/large-scenes.md:
#   spheres-1e7.nff   10,000,000 spheres (a 250 x 200 x 200 grid) under one light, 175 MB;
#   terrain-5m.obj    a smooth height field of 4,992,800 triangles (1,581^2 vertices with
#                     vertex normals), framed automatically, 390 MB.
# Usage: scripts/large-scenes.sh [FOLDER]   (default /tmp/eclair-large)
set -euo pipefail
out="${1:-/tmp/eclair-large}"
mkdir -p "$out"

awk 'BEGIN {
    print "b 0.1 0.1 0.2"
    print "v"; print "from -60 150 -120"; print "at 125 100 100"; print "up 0 1 0"
    print "angle 40"; print "hither 0.01"; print "resolution 64 48"
    print "l -100 400 -300"
    print "f 0.9 0.6 0.3 0.7 0.3 20 0 1"
    for (x = 0; x < 250; ++x) for (y = 0; y < 200; ++y) for (z = 0; z < 200; ++z)
        printf "s %d %d %d 0.35\n", x, y, z
}' > "$out/spheres-1e7.nff"

awk 'BEGIN {
    n = 1581; s = 20.0 / (n - 1)
    for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) {
        x = -10 + i * s; z = -10 + j * s
        h = 0.6 * sin(0.9 * x) * cos(0.7 * z)
        dx = 0.6 * 0.9 * cos(0.9 * x) * cos(0.7 * z); dz = -0.6 * 0.7 * sin(0.9 * x) * sin(0.7 * z)
        l = sqrt(dx * dx + 1 + dz * dz)
        printf "v %.5f %.5f %.5f\nvn %.5f %.5f %.5f\n", x, h, z, -dx / l, 1 / l, -dz / l
    }
    for (j = 0; j < n - 1; ++j) for (i = 0; i < n - 1; ++i) {
        a = j * n + i + 1; b = a + 1; c = a + n; d = c + 1
        printf "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a, c, c, b, b, b, b, c, c, d, d
    }
}' > "$out/terrain-5m.obj"
ls -l "$out"
