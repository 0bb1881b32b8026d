// One render spread over several Vulkan devices of one host (`aperture render --devices`):
// one vk::Context, renderer (megakernel or wavefront) and GPU scene per device, each driven by its
// own host thread, taking chunks of sample indices [first, first + n) from a shared work queue.
// Because the sample index alone seeds a sample's random stream, the merged film holds exactly the
// samples of a one-device render of the same total; only the float summation order differs.
//
// Two schedules:
//  - dynamic (default): each chunk is sized from its device's measured throughput to last
//    about MultiDeviceSettings::chunkSeconds (shrinking near the end so the devices finish
//    together), so the balance follows the measured speed as the render goes. Chunk
//    boundaries depend on timing, so two runs agree statistically, not bitwise.
//  - deterministic: a fixed grid of chunks of chunkSpp samples, still taken dynamically by
//    whichever device is free, merged on the host in chunk order. The bits depend only on the
//    seed, spp and chunkSpp, not on how many devices ran or which took which chunk, as long as
//    every listed device computes identical bits for a chunk (same model and driver: always
//    true for logical devices on one physical device). When the listed devices differ in
//    name, driver or API version, chunk k goes to device k mod N (static round-robin) instead,
//    which keeps the bits reproducible for that device list at the cost of balance.
//  A time limit or an interruption ends the render after a number of chunks that depends on
//  timing; such renders are not reproducible in either schedule.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/device_share.h"
#include "tracer/render/renderer.h"
#include "tracer/renderers/multi_device/multi_device_settings.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/context.h"

namespace aperture {

/// `all` (every GPU; every device when the loader sees no GPU) or a comma-separated list of
/// indices into `devices` (as `aperture list-devices` prints them; an index may repeat to open
/// several logical devices on one physical device). Throws std::runtime_error naming the bad
/// entry, or the out-of-range index and the available devices.
std::vector<uint32_t> ResolveDeviceList(const std::string& spec,
                                        const std::vector<vk::DeviceInfo>& devices);

/// One context per entry of `indices`, opened in order on this thread (volk's global function
/// pointers are written while contexts are created). With more than one context, volk's
/// device-level entry points are then reloaded through the loader's trampolines, which
/// dispatch on the VkDevice handle, so each thread's calls reach its own device's driver.
std::vector<std::unique_ptr<vk::Context>> CreateDeviceContexts(const std::vector<uint32_t>& indices,
                                                               bool validation);

/// The deterministic grid's default chunk: ceil(spp / 32), so up to 32 chunks to share.
int64_t DefaultChunkSpp(int64_t spp);

struct MultiDeviceResult {
    FilmSums film;      // film.spp = the exact total over all devices
    RenderStats stats;  // counters and gpuSeconds summed; seconds = wall time of the whole render
    std::vector<DeviceShare> devices;
    std::string schedule;  // "dynamic", "deterministic" or "deterministic-static"
    int64_t chunkSpp = 0;  // the deterministic grid's chunk (0 in dynamic mode)
};

/// Makes the renderer one device runs (the factory passes the megakernel's or the wavefront's).
using RendererMaker =
    std::function<std::unique_ptr<Renderer>(vk::Context& ctx, const GpuSceneData& scene)>;

/// Any renderer on several devices: a Renderer itself, whose Render runs the schedule of
/// `multi` over one renderer of `make` per device.
class DeviceScheduler final : public Renderer {
public:
    /// Uploads the scene to every context (in parallel, one thread each). The contexts must
    /// outlive the scheduler.
    DeviceScheduler(const std::vector<vk::Context*>& contexts, const GpuSceneData& scene,
                    const RendererMaker& make, const MultiDeviceSettings& multi = {});
    ~DeviceScheduler() override;

    /// The renderer each device runs, and its table.
    RendererKind Kind() const override { return renderers_[0]->Kind(); }
    RendererSupport Support() const override { return renderers_[0]->Support(); }

    /// Schedule() with the settings given at construction; stats gets its counters.
    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override;
    /// The first device's report, with each device's share of the last render.
    RenderReport Report(const RenderSettings& settings, const CameraBasis& camera,
                        const RenderStats& stats) const override;

    /// Renders sample indices [0, settings.spp) (fewer with a time limit or *stop). progress
    /// gets the samples per pixel done over all devices (merged chunks plus chunks in flight),
    /// called from the device threads one at a time. A device's error stops the others and is
    /// rethrown here. A device fault (vk::DeviceFault) stops them too, but the result keeps
    /// the samples merged so far, with stats.deviceFault naming the device and the fault (as
    /// MegakernelRenderer::Render returns its checkpoint); rethrown when nothing was merged.
    MultiDeviceResult Schedule(const RenderSettings& settings, const MultiDeviceSettings& multi,
                               const CameraBasis& camera, const ProgressFn& progress,
                               const std::atomic<bool>* stop);

private:
    std::vector<vk::Context*> contexts_;
    std::vector<std::unique_ptr<Renderer>> renderers_;
    MultiDeviceSettings multi_;
    RenderReport last_;  // the devices' shares of the last Render
};

}  // namespace aperture
