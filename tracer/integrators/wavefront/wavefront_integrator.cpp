// The wavefront integrator (WavefrontTracer) behind the Integrator interface.
#include "tracer/integrators/wavefront/wavefront_integrator.h"

#include <stdexcept>

#include "shaders/shared/gpu_types.h"
#include "tracer/integrators/wavefront/wavefront_tracer.h"
#include "tracer/integrators/wavefront/wf_types.h"

namespace aperture {

// What the wavefront honours. When its kernels learn a megakernel feature, flip its line:
// the options table's checks (apps/render_options.cpp) and the viewer follow this table.
IntegratorSupport WavefrontSupport() {
    return {
        .kernelChoice = true,  // the stage kernels are built as the megakernel is
        .geometryPlacement = true,
        .regenerate = false,  // --regenerate: generate always refills free slots
        .compaction = true,
        .materialSort = true,
        .pathSlots = true,
        .motionBlur = true,
        .sampler = true,        // the path state keeps the sampler's stream (wf_path_state.glsl)
        .lightSampling = true,  // lib/path_vertex.glsl's, shared
    };
}

namespace {

class WavefrontIntegrator final : public Integrator {
public:
    WavefrontIntegrator(vk::Context& ctx, const GpuSceneData& scene, uint32_t materialSort)
        : tracer_(ctx, scene) {
        tracer_.SetMaterialSort(materialSort);
    }

    IntegratorKind Kind() const override { return IntegratorKind::Wavefront; }
    IntegratorSupport Support() const override { return WavefrontSupport(); }

    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override {
        return tracer_.Render(settings, camera, progress, stop, stats);
    }

    IntegratorReport Report(const RenderSettings& settings, const CameraBasis& camera,
                            const RenderStats& stats) const override {
        const KernelVariant variant = tracer_.VariantFor(settings, camera);
        IntegratorReport report{.kernel = "wavefront " + variant.Name(),
                                .geometry = variant.geometry};
        report.notes.push_back(DescribeWavefrontStats(tracer_.CompactionFor(settings), stats));
        if (tracer_.MaterialSort() != gpu::kMaterialSortOff) {
            report.notes.push_back(DescribeBinTotals(tracer_.BinTotals()));
        }
        return report;
    }

private:
    WavefrontTracer tracer_;
};

}  // namespace

std::unique_ptr<Integrator> MakeWavefrontIntegrator(vk::Context& ctx, const GpuSceneData& scene,
                                                    uint32_t materialSort) {
    return std::make_unique<WavefrontIntegrator>(ctx, scene, materialSort);
}

}  // namespace aperture
