#!/usr/bin/env bash
# gpu-bench.sh — the real-GPU benchmark (issue 13, target 5) for a machine with an NVIDIA GPU and
# its driver but no Vulkan loader and no build tools. Three modes:
#
#   scripts/gpu-bench.sh --prepare [BUNDLE]   here, after the build: copies build/eclair-lab, this
#       script, bunny.obj (../shared/scenes/meshes) and the Debian runtime packages the binary
#       needs (apt-get download: libvulkan1, libstb0, libstdc++6, libgcc-s1, libc6) into BUNDLE
#       (default gpu-bench-bundle). Copy BUNDLE to the GPU machine.
#   BUNDLE/gpu-bench.sh [bench-gpu options]   there: unpacks the packages (dpkg -x) beside it, runs
#       with their libraries (LD_LIBRARY_PATH; through the bundled glibc's loader when the
#       machine's glibc is older than the build's), points VK_ICD_FILENAMES at the NVIDIA ICD
#       (writing its JSON when the driver did not install one) and prints one table:
#       `eclair-lab bench-gpu` on the bunny as glass over a mirror floor and on a generated
#       1,000,000-triangle height field, at 1920x1080 and 3840x2160, tiles 256, 512 and 1024,
#       each with the former BVH walk and with Morton pixels and leaves queued (--coherence 0 97,
#       unless the options name --coherence), with the GPU-vs-CPU-reference error on a 64x64
#       centre crop. Stopped after 7.5 minutes.
#   scripts/gpu-bench.sh --smoke [BUILD]      here: a bundle without packages, run on lavapipe at
#       32x24 on a 2,000-triangle field (tests/CMakeLists.txt runs it as a test).
set -euo pipefail

packages=(libvulkan1 libstb0 libstdc++6 libgcc-s1 libc6)
here="$(cd "$(dirname "$0")" && pwd)"

fail() { echo "gpu-bench.sh: $*" >&2; exit 1; }

# bundle BUILD_DIR BUNDLE WITH_PACKAGES: the binary, this script and the scene files.
make_bundle() {
    local build="$1" bundle="$2" with_packages="$3"
    [ -x "$build/eclair-lab" ] || fail "$build/eclair-lab missing: build first (scripts/setup.sh)"
    mkdir -p "$bundle/debs"
    cp "$build/eclair-lab" "$bundle/"
    cp "$here/gpu-bench.sh" "$bundle/"
    local bunny="$here/../../shared/scenes/meshes/bunny.obj"
    if [ -f "$bunny" ]; then
        cp "$bunny" "$bundle/bunny.obj"
        cp "$here/bunny-glass.json" "$bundle/"
    else
        echo "gpu-bench.sh: $bunny not found: the bundle has the generated scene only" >&2
    fi
    if [ "$with_packages" = 1 ]; then
        (cd "$bundle/debs" && apt-get download "${packages[@]}") || fail "apt-get download ${packages[*]} failed"
    fi
}

# The NVIDIA ICD JSON the loader should read: an installed one, else one written for the
# driver's libGLX_nvidia.so.0; empty when neither exists.
nvidia_icd() {
    local d f lib=""
    for d in /usr/share/vulkan/icd.d /etc/vulkan/icd.d /usr/local/share/vulkan/icd.d; do
        for f in "$d"/nvidia_icd*.json; do [ -f "$f" ] && { echo "$f"; return; }; done
    done
    lib="$( (ldconfig -p 2>/dev/null || true) | awk '/libGLX_nvidia\.so\.0 / {print $NF; exit}')"
    for d in /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/local/nvidia/lib64 /usr/lib; do
        [ -z "$lib" ] && [ -f "$d/libGLX_nvidia.so.0" ] && lib="$d/libGLX_nvidia.so.0"
    done
    [ -n "$lib" ] || return 0
    cat > "$here/nvidia_icd.json" <<JSON
{ "file_format_version": "1.0.0",
  "ICD": { "library_path": "$lib", "api_version": "1.3.0" } }
JSON
    echo "$here/nvidia_icd.json"
}

# Runs the bundle's eclair-lab with the unpacked libraries: "$@" are its arguments.
run_lab() {
    local libs="$here/root/usr/lib/x86_64-linux-gnu:$here/root/lib/x86_64-linux-gnu"
    if LD_LIBRARY_PATH="$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$here/eclair-lab" --version >/dev/null 2>&1; then
        LD_LIBRARY_PATH="$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$here/eclair-lab" "$@"
    elif [ -f "$here/glibc/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2" ]; then
        # lib64/ld-linux-x86-64.so.2 in the package is an absolute link to the machine's own.
        echo "gpu-bench.sh: this machine's glibc is older than the build's: using the bundled one" >&2
        "$here/glibc/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2" \
            --library-path "$here/glibc/lib/x86_64-linux-gnu:$libs:/usr/lib/x86_64-linux-gnu:/usr/lib64" \
            "$here/eclair-lab" "$@"
    else
        LD_LIBRARY_PATH="$libs" "$here/eclair-lab" --version || fail "eclair-lab does not start here"
    fi
}

run_bench() {
    local deb
    for deb in "$here"/debs/*.deb; do
        [ -f "$deb" ] || continue
        case "$(basename "$deb")" in
            libc6_*) dpkg -x "$deb" "$here/glibc" ;;  # only through its own loader, never mixed in
            *) dpkg -x "$deb" "$here/root" ;;
        esac
    done
    if [ -z "${VK_ICD_FILENAMES:-}" ] && [ "${GPU_BENCH_SMOKE:-0}" != 1 ]; then
        local icd
        icd="$(nvidia_icd)"
        if [ -n "$icd" ]; then
            export VK_ICD_FILENAMES="$icd" VK_DRIVER_FILES="$icd"
            echo "gpu-bench.sh: Vulkan ICD $icd" >&2
        else
            echo "gpu-bench.sh: no NVIDIA ICD or libGLX_nvidia.so.0 found: the loader searches its default folders" >&2
        fi
    fi
    local scenes=()
    [ -f "$here/bunny-glass.json" ] && scenes+=("$here/bunny-glass.json")
    local limit=()
    command -v timeout >/dev/null && limit=(timeout 450)
    # The former BVH walk (0) beside Morton pixels and leaves queued by closest-hit and shadow rays
    # (97; the default on CPU devices, not yet measured on a GPU), unless the caller picks modes.
    local modes=(--coherence 0 97)
    case " $* " in *" --coherence "*) modes=() ;; esac
    echo "## eclair-lab bench-gpu ($(date -u +%Y-%m-%dT%H:%MZ))"
    echo
    "${limit[@]}" "$0" --lab-only bench-gpu "${scenes[@]}" "${modes[@]}" "$@"
}

case "${1:-}" in
    --prepare)
        make_bundle "$here/../build" "${2:-gpu-bench-bundle}" 1
        echo "gpu-bench.sh: bundle ready in ${2:-gpu-bench-bundle}: copy it to the GPU machine and run its gpu-bench.sh"
        ;;
    --smoke)
        build="${2:-$here/../build}"
        bundle="$(mktemp -d)"
        trap 'rm -rf "$bundle"' EXIT
        make_bundle "$build" "$bundle" 0
        GPU_BENCH_SMOKE=1 "$bundle/gpu-bench.sh" --generated-triangles 2000 --sizes 32x24 --tiles 8 16 --crop 4 \
            --repeat 1 --device "${ECLAIR_TEST_DEVICE:-llvmpipe}"
        ;;
    --lab-only)
        shift
        run_lab "$@"
        ;;
    *)
        run_bench "$@"
        ;;
esac
