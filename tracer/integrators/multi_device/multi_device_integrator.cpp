// The megakernel on several devices (MultiDeviceRenderer) behind the Integrator interface.
#include "tracer/integrators/multi_device/multi_device_integrator.h"

#include <cstdio>

#include "tracer/integrators/megakernel/megakernel_integrator.h"
#include "tracer/integrators/multi_device/multi_device_render.h"
#include "tracer/util/progress.h"

namespace aperture {

// Every device runs the megakernel, so this follows MegakernelSupport() (no wavefront yet).
IntegratorSupport MultiDeviceSupport() {
    return MegakernelSupport();
}

namespace {

class MultiDeviceIntegrator final : public Integrator {
public:
    MultiDeviceIntegrator(const std::vector<vk::Context*>& contexts, const GpuSceneData& scene,
                          const MultiDeviceSettings& multi)
        : renderer_(contexts, scene), multi_(multi) {}

    IntegratorKind Kind() const override { return IntegratorKind::MultiDevice; }
    IntegratorSupport Support() const override { return MultiDeviceSupport(); }

    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override {
        MultiDeviceResult result = renderer_.Render(settings, multi_, camera, progress, stop);
        if (stats)
            *stats = result.stats;
        last_ = {.devices = std::move(result.devices),
                 .schedule = result.schedule,
                 .chunkSpp = result.chunkSpp};
        return std::move(result.film);
    }

    IntegratorReport Report(const RenderSettings& settings, const CameraBasis& camera,
                            const RenderStats&) const override {
        const KernelVariant variant = renderer_.VariantFor(settings, camera);
        IntegratorReport report = last_;
        report.kernel = variant.Name();
        report.geometry = variant.geometry;
        report.regeneratePaths = variant.regeneratePaths;
        int64_t total = 0;
        for (const DeviceShare& d : report.devices)
            total += d.spp;
        for (const DeviceShare& d : report.devices) {
            char line[256];
            std::snprintf(line, sizeof line,
                          "device %u (%s): %lld spp (%.1f%%) in %d chunk(s), %.2f s, %s", d.index,
                          d.name.c_str(), (long long)d.spp,
                          total > 0 ? 100.0 * double(d.spp) / double(total) : 0.0, d.chunks,
                          d.seconds, FormatSampleRate(d.samplesPerSecond).c_str());
            report.notes.push_back(line);
        }
        return report;
    }

private:
    MultiDeviceRenderer renderer_;
    MultiDeviceSettings multi_;
    IntegratorReport last_;  // the devices' shares of the last render
};

}  // namespace

std::unique_ptr<Integrator> MakeMultiDeviceIntegrator(const std::vector<vk::Context*>& contexts,
                                                      const GpuSceneData& scene,
                                                      const MultiDeviceSettings& multi) {
    return std::make_unique<MultiDeviceIntegrator>(contexts, scene, multi);
}

}  // namespace aperture
