#!/usr/bin/env bash
# setup.sh — make a fresh Debian 12 machine ready and build Eclair into build/.
# Installs only the Debian packages that are missing (apt-get; as root, or through sudo), then
# configures and builds. Safe to run again: it does nothing that is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
    cmake ninja-build g++ pkg-config           # build tools
    libvulkan-dev glslang-tools spirv-tools    # Vulkan loader and headers, GLSL -> SPIR-V, SPIRV-Tools (frozen specialization)
    mesa-vulkan-drivers                        # lavapipe, the CPU Vulkan device
    vulkan-validationlayers vulkan-tools       # validation in tests, vulkaninfo
    libglm-dev libstb-dev nlohmann-json3-dev libcli11-dev libgtest-dev
    clang libclang-rt-dev                      # libFuzzer and sanitizer runtimes (scripts/sanitize.sh)
    man-db                                     # the install test renders the generated man pages
    slurm-wlm munge parallel                   # the farm scripts and their single-node Slurm test (scripts/farm/)
    libpng-dev libopenexr-dev                  # PNG and EXR image files
    povray                                     # eclair-lab bench-counts: POV-Ray 3.7 +GS beside the counts
    libembree-dev                              # eclair-lab bench-embree: Embree 3 beside Eclair (optional)
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    sudo=()
    if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
