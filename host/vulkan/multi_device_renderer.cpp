#include "vulkan/multi_device_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "vulkan/gpu_renderer.h"

namespace eclair {

RenderResult renderOnDevices(const std::vector<VulkanContext*>& contexts, const Scene& scene,
                             const GpuRenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const PixelWindow window = options.window.value_or(wholeImage(scene.width, scene.height));
    const int bands = std::max(1, (window.height() + kDeviceBandRows - 1) / kDeviceBandRows);
    RenderResult total;
    total.window = window;
    total.image = Image(window.width(), window.height());
    for (const VulkanContext* c : contexts) total.device += (total.device.empty() ? "" : " + ") + c->info().name;

    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::mutex mutex;  // guards total, firstError and the progress callback
    std::exception_ptr firstError;
    int bandsDone = 0;
    auto worker = [&](VulkanContext* context) {
        try {
            GpuRenderer renderer(*context);
            for (int k = next++; k < bands && !failed; k = next++) {
                PixelWindow band = tilePieceWindow(k + 1, bands, window.width(), window.height());
                band = {window.x0, window.y0 + band.y0, window.x1, window.y0 + band.y1};
                GpuRenderOptions bandOptions = options;
                bandOptions.window = band;
                bandOptions.progress = {};
                const RenderResult r = renderer.render(scene, bandOptions);
                std::lock_guard lock(mutex);
                for (int y = band.y0; y < band.y1; ++y) {
                    for (int x = band.x0; x < band.x1; ++x) {
                        total.image.at(x - window.x0, y - window.y0) = r.image.at(x - band.x0, y - band.y0);
                    }
                }
                addBandCounts(total, r);
                ++bandsDone;
                if (options.progress) {
                    options.progress(RenderProgress{.pass = 0,
                                                    .passes = 1,
                                                    .passFraction = double(bandsDone) / double(bands),
                                                    .samples = total.rays.camera,
                                                    .rays = total.rays.total()});
                }
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!firstError) firstError = std::current_exception();
            failed = true;
        }
    };
    {
        std::vector<std::jthread> threads;
        for (VulkanContext* c : contexts) threads.emplace_back(worker, c);
    }  // joins
    if (firstError) std::rethrow_exception(firstError);
    total.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();  // wall time, setups included
    return total;
}

}  // namespace eclair
