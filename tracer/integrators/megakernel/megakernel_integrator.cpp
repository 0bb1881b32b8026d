// The megakernel (PathTracer) behind the Integrator interface.
#include "tracer/integrators/megakernel/megakernel_integrator.h"

#include <stdexcept>

#include "tracer/integrators/megakernel/path_tracer.h"

namespace aperture {

// What the megakernel honours: every variant choice except the wavefront's queues.
IntegratorSupport MegakernelSupport() {
    return {
        .kernelChoice = true,
        .geometryPlacement = true,
        .regenerate = true,
        .compaction = false,    // no queue of paths to compact
        .materialSort = false,  // no queue to sort
        .motionBlur = true,
        .sampler = true,
        .lightSampling = true,
    };
}

namespace {

class MegakernelIntegrator final : public Integrator {
public:
    MegakernelIntegrator(vk::Context& ctx, const GpuSceneData& scene) : tracer_(ctx, scene) {}

    IntegratorKind Kind() const override { return IntegratorKind::Megakernel; }
    IntegratorSupport Support() const override { return MegakernelSupport(); }

    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override {
        return tracer_.Render(settings, camera, progress, stop, stats);
    }

    IntegratorReport Report(const RenderSettings& settings, const CameraBasis& camera,
                            const RenderStats&) const override {
        const KernelVariant variant = tracer_.VariantFor(settings, camera);
        return {.kernel = variant.Name(),
                .geometry = variant.geometry,
                .regeneratePaths = variant.regeneratePaths};
    }

private:
    PathTracer tracer_;
};

}  // namespace

std::unique_ptr<Integrator> MakeMegakernelIntegrator(vk::Context& ctx, const GpuSceneData& scene) {
    return std::make_unique<MegakernelIntegrator>(ctx, scene);
}

}  // namespace aperture
