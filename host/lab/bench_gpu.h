// bench_gpu.h — `eclair-lab bench-gpu`: the table scripts/gpu-bench.sh prints on a real GPU.
// Camera, shadow and secondary rays/s at each image size, tile size and kCoherence mode on each scene (the mesh
// files given, plus a generated height field of at least N triangles with mirror and glass
// spheres), and the GPU-vs-CPU-reference error on a crop at the image's centre.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace eclair {

struct GpuBenchOptions {
    std::vector<std::string> scenes;                   // files, framed as `eclair render` frames them
    std::uint64_t generatedTriangles = 1000000;        // 0: no generated scene
    std::vector<std::pair<int, int>> sizes{{1920, 1080}, {3840, 2160}};
    std::vector<std::uint32_t> tiles{256, 512, 1024};  // tile sides swept
    // gpu::kCoherence* modes swept at each tile side, a row each; empty: one row, the renderer's
    // default (GpuRenderOptions::coherence unset).
    std::vector<std::uint32_t> coherence;
    int crop = 64;                                     // side of the centre crop checked on the CPU
    int repeat = 3;                                    // best of N for each timing
    std::string device;
    unsigned threads = 0;                              // CPU reference threads
};

// A height field of at least `triangles` triangles (smooth normals) under one light, with two
// mirror spheres and a glass one above it, so every ray kind is traced.
Scene generatedTerrain(std::uint64_t triangles);

int runGpuBench(const GpuBenchOptions& options);

}  // namespace eclair
