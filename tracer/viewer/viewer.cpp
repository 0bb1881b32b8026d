#include "tracer/viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "tracer/io/atomic_file.h"
#include "tracer/io/exr_io.h"
#include "tracer/io/output_paths.h"
#include "tracer/io/png_io.h"
#include "tracer/render/film.h"
#include "tracer/render/stats_file.h"
#include "tracer/util/log.h"
#include "tracer/viewer/accumulator.h"
#include "tracer/viewer/input.h"
#include "tracer/viewer/orbit_camera.h"
#include "tracer/viewer/presenter.h"
#include "tracer/viewer/script.h"

namespace aperture::viewer {

namespace {

double Now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// The distance to orbit about: the focal sphere when the keyframe has one, else how far
// along the view the objects' centres lie on average (the sample scene's room centre).
float PivotDistance(const Scene& scene, int frame, const CameraBasis& basis) {
    if (basis.focusDistance > 0.0f)
        return basis.focusDistance;
    glm::vec3 centre(0.0f);
    for (const Object& o : scene.objects)
        centre += o.FrameAt(frame).translate;
    if (!scene.objects.empty())
        centre /= float(scene.objects.size());
    const float along = glm::dot(centre - basis.eye, basis.forward);
    return along > 0.1f * basis.viewLength ? along : 10.0f * basis.viewLength;
}

class ViewerLoop {
public:
    ViewerLoop(const ViewerSettings& o, RenderChoices& choices, const Scene& scene,
               std::shared_ptr<const MeshGeometry> meshes, vk::Context& ctx, const GlfwApi& glfw,
               GLFWwindow* window, int width, int height)
        : o_(o),
          choices_(choices),
          scene_(scene),
          ctx_(ctx),
          glfw_(glfw),
          window_(window),
          width_(width),
          height_(height),
          presenter_(glfw, window, ctx.Info().name),
          estimator_(o.integrator),
          exposure_(o.exposure),
          player_(ParseScript(o.script)),
          nextSeed_(o.seed),
          firstSeed_(o.seed) {
        meshes_ = std::move(meshes);
        prefix_ =
            o.savePrefix.empty() ? ReplaceExtension(scene.camera.file, "") + ".view" : o.savePrefix;
        batchSpp_ = o.batchSpp > 0 ? o.batchSpp : 1;
        SelectFrame(o.frame);
        glfw_.glfwSetWindowUserPointer(window_, &input_);
        InstallInputCallbacks(glfw_, window_);
    }

    void Run() {
        while (!quit_) {
            glfw_.glfwPollEvents();
            if (glfw_.glfwWindowShouldClose(window_))
                break;
            ApplyInput();
            while (!quit_) {
                int shownWidth = 0, shownHeight = 0;
                presenter_.LastFrame(&shownWidth, &shownHeight);
                const std::optional<ScriptStep> step =
                    player_.Next(Now(), acc_.Spp(), shownWidth, shownHeight);
                if (!step)
                    break;
                RunStep(*step);
            }
            if (quit_)
                break;
            const bool rendering = !o_.spp || acc_.Spp() < *o_.spp;
            if (rendering)
                RenderBatch();
            if (rendering || dirty_) {
                presenter_.Present(ToneMap(acc_.Sums(), exposure_, presenter_.Bgra()), width_,
                                   height_);
                dirty_ = false;
            } else {
                // Converged to --spp: refresh now and then (expose, resize) without spinning.
                glfw_.glfwWaitEventsTimeout(0.05);
                dirty_ = true;
            }
            UpdateTitle();
        }
        Info("view: " + title_.substr(title_.find(" - ") + 3));  // the last image's numbers
    }

private:
    /// Keyframe `frame` with its own camera; the tracer is rebuilt only for another frame
    /// (objects move between keyframes), so R and a one-frame scene's N cost no pipeline.
    void SelectFrame(int frame) {
        if (!integrator_ || frame != frame_) {
            integrator_.reset();  // the old scene's buffers go before the new ones are made
            gpuScene_ = BuildGpuScene(scene_, frame, meshes_, choices_.Motion());
            integrator_ = choices_.MakeRenderer(ctx_, gpuScene_);
            if (integrator_->Support().geometryPlacement) {
                const std::string notice = choices_.FallbackNotice(
                    ctx_, gpuScene_, choices_.Settings(ctx_, gpuScene_, width_, height_, 1));
                if (!notice.empty())
                    Warning(notice);
            }
        }
        frame_ = frame;
        const CameraBasis basis = ComputeCameraBasis(scene_.camera, frame, width_, height_);
        camera_.emplace(basis, scene_.camera.frames[frame].up, PivotDistance(scene_, frame, basis));
        // The keyframe as the file has it (a lens only where it defines one), so an unmoved
        // view renders what `aperture render` does; F then toggles a lens on or off.
        dof_ = o_.dof && basis.lensRadius > 0.0f;
        Restart();
    }

    // Any change of what is rendered drops the samples at once (rendering is synchronous, so
    // no batch of the old view is in flight), and a script's wait-spp then counts new ones.
    void Restart() {
        acc_.Reset(width_, height_);
        renderSeconds_ = 0.0;
        nonFinite_ = 0;
        firstSeed_ = nextSeed_;
    }

    void RenderBatch() {
        int64_t spp = batchSpp_;
        if (o_.spp)
            spp = std::min(spp, *o_.spp - acc_.Spp());
        // The flags' settings (variant choices included), this batch's samples and seed.
        RenderSettings settings = choices_.Settings(ctx_, gpuScene_, width_, height_, spp);
        settings.seed = nextSeed_++;  // a new seed each batch: batches are independent
        settings.integrator = estimator_;
        settings.targetBatchSeconds = 0.1;
        RenderStats stats;
        const FilmSums film =
            integrator_->Render(settings, camera_->Basis(dof_), nullptr, nullptr, &stats);
        lastSettings_ = settings;
        acc_.Add(film);
        renderSeconds_ += stats.seconds;
        nonFinite_ += stats.nonFiniteSamples;
        if (o_.batchSpp == 0 && film.spp > 0 && stats.seconds > 0.0) {
            // About 0.1 s a batch keeps the window responsive; grow at most 2x at a time.
            const double perSpp = stats.seconds / double(film.spp);
            batchSpp_ = std::clamp<int64_t>(int64_t(0.1 / perSpp), 1,
                                            std::min<int64_t>(2 * batchSpp_, 256));
        }
    }

    void ApplyInput() {
        if (input_.orbitX != 0.0f || input_.orbitY != 0.0f)
            camera_->Orbit(input_.orbitX, input_.orbitY);
        if (input_.panX != 0.0f || input_.panY != 0.0f)
            camera_->Pan(input_.panX, input_.panY, height_);
        if (input_.zoom != 0.0f)
            camera_->Zoom(input_.zoom);
        if (input_.orbitX || input_.orbitY || input_.panX || input_.panY || input_.zoom)
            Restart();
        input_.orbitX = input_.orbitY = input_.panX = input_.panY = input_.zoom = 0.0f;
        const std::vector<char> keys = std::move(input_.keys);
        input_.keys.clear();
        for (char k : keys)
            Key(k);
    }

    void Key(char key) {
        const int frames = int(scene_.camera.frames.size());
        switch (key) {
            case 'i':
                estimator_ = estimator_ == gpu::kIntegratorPath ? gpu::kIntegratorDirect
                                                                : gpu::kIntegratorPath;
                Restart();
                break;
            case 'f':
                dof_ = !dof_;
                Restart();
                break;
            case 'w':
                SwitchIntegrator();
                break;
            case 'n':
                SelectFrame((frame_ + 1) % frames);
                break;
            case 'p':
                SelectFrame((frame_ + frames - 1) % frames);
                break;
            case 'r':
                SelectFrame(frame_);
                break;
            case '+':
                exposure_ += 0.5f;
                dirty_ = true;
                break;
            case '-':
                exposure_ -= 0.5f;
                dirty_ = true;
                break;
            case 's': {
                const std::string base = prefix_ + "." + std::to_string(++saves_);
                Save(base + ".exr");
                Save(base + ".png");
                break;
            }
            case 'q':
                quit_ = true;
                break;
            default:
                Warning(std::string("view: no action for key '") + key + "'");
        }
    }

    // The W key: megakernel <-> wavefront, when the other flags allow it (the same checks as
    // the command line, so the view never runs a variant with a flag silently dropped).
    void SwitchIntegrator() {
        const std::string refused = choices_.SwitchRenderer();
        if (!refused.empty()) {
            Warning("view: W: " + refused);
            return;
        }
        integrator_.reset();
        SelectFrame(frame_);
        Info(std::string("view: renderer ") + RendererKindName(choices_.Kind()));
    }

    void RunStep(const ScriptStep& s) {
        using K = ScriptStep::Kind;
        switch (s.kind) {
            case K::Key:
                Key(s.text[0]);
                break;
            case K::Orbit:
                input_.orbitX += float(s.a);
                input_.orbitY += float(s.b);
                ApplyInput();
                break;
            case K::Pan:
                input_.panX += float(s.a);
                input_.panY += float(s.b);
                ApplyInput();
                break;
            case K::Zoom:
                input_.zoom += float(s.a);
                ApplyInput();
                break;
            case K::Save:
                Save(s.text);
                break;
            case K::Capture:
                Capture(s.text);
                break;
            case K::Quit:
                quit_ = true;
                break;
            default:
                break;  // waits are the player's
        }
    }

    std::string IntegratorName() const { return ChoiceName(kIntegratorChoices, estimator_); }

    void Save(const std::string& path) {
        const FilmSums& film = acc_.Sums();
        const ImageRGB mean = FilmMean(film);
        if (FormatFromPath(path) == ImageFormat::Exr) {
            RunInfo run{.scene = o_.scenePath,
                        .frame = frame_,
                        .width = width_,
                        .height = height_,
                        .seed = firstSeed_,
                        .maxDepth = o_.maxDepth,
                        .integrator = IntegratorName(),
                        .device = ctx_.Info().name};
            RenderStats stats;
            stats.seconds = renderSeconds_;
            if (film.spp > 0) {
                const RenderReport report =
                    integrator_->Report(lastSettings_, camera_->Basis(dof_), stats);
                run.kernel = report.kernel;
                run.geometry = GeometryPlacementName(report.geometry);
                run.geometryRequested = choices_.GeometryRequested();
                run.regeneratePaths = report.regeneratePaths;
            }
            ExrMetadata metadata = ExrMetadataFor(run, film, stats);
            char seeds[64];
            std::snprintf(seeds, sizeof seeds, "%u..%u (one per batch)", firstSeed_, nextSeed_ - 1);
            metadata.push_back({"aperture:view_seeds", seeds});
            metadata.push_back({"aperture:view_camera", camera_->Moved() ? "moved" : "keyframe"});
            metadata.push_back({"aperture:view_dof", dof_ ? "on" : "off"});
            const ImageRGB variance = FilmVarianceOfMean(film);
            WriteExr(path, mean, &variance, metadata);
        } else {
            WritePng(path, mean);
        }
        Info("view: wrote " + path + " (" + std::to_string(film.spp) + " spp)");
    }

    void Capture(const std::string& path) {
        int w = 0, h = 0;
        const std::vector<uint8_t>& frame = presenter_.LastFrame(&w, &h);
        if (frame.empty()) {
            Warning("view: capture " + path + ": nothing has been shown yet");
            return;
        }
        const bool bgra = presenter_.Bgra();
        WriteFileAtomically(path, [&](const std::string& tmp) {
            std::ofstream out(tmp, std::ios::binary);
            out << "P6\n" << w << " " << h << "\n255\n";
            for (size_t i = 0; i < size_t(w) * size_t(h); ++i) {
                const uint8_t* p = &frame[4 * i];
                const char rgb[3] = {char(bgra ? p[2] : p[0]), char(p[1]),
                                     char(bgra ? p[0] : p[2])};
                out.write(rgb, 3);
            }
            if (!out)
                throw std::runtime_error("cannot write " + tmp);
        });
        Info("view: captured " + path);
    }

    void UpdateTitle() {
        const double samples = double(acc_.Spp()) * double(width_) * double(height_);
        const double rate = renderSeconds_ > 0.0 ? samples / renderSeconds_ : 0.0;
        char title[256];
        std::snprintf(
            title, sizeof title,
            "aperture view - %s - %lld spp - %.2f M samples/s - %s - frame %d/%d - DOF %s - "
            "exposure %+.1f",
            scene_.path.c_str(), (long long)acc_.Spp(), rate * 1e-6,
            (IntegratorName() + " " + RendererKindName(choices_.Kind())).c_str(), frame_,
            int(scene_.camera.frames.size()), dof_ ? "on" : "off", exposure_);
        std::string text = title;
        if (nonFinite_ > 0)
            text += " - " + std::to_string(nonFinite_) + " non-finite samples dropped";
        if (title_ != text) {
            title_ = text;
            glfw_.glfwSetWindowTitle(window_, text.c_str());
        }
    }

    const ViewerSettings& o_;
    RenderChoices& choices_;  // the command line's, with the renderer as the W key last left it
    const Scene& scene_;
    vk::Context& ctx_;
    const GlfwApi& glfw_;
    GLFWwindow* window_;
    int width_, height_;
    Presenter presenter_;
    Input input_;
    std::shared_ptr<const MeshGeometry> meshes_;  // the OBJ files, loaded once for every frame
    GpuSceneData gpuScene_;                       // of frame_
    std::unique_ptr<Renderer> integrator_;        // the flags' integrator for gpuScene_
    RenderSettings lastSettings_;
    std::optional<OrbitCamera> camera_;
    Accumulator acc_;
    uint32_t estimator_;  // gpu::kIntegratorPath or kIntegratorDirect (the I key)
    bool dof_ = false;
    float exposure_;
    ScriptPlayer player_;
    std::string prefix_, title_;
    int frame_ = 0, saves_ = 0;
    int64_t batchSpp_ = 1;
    uint32_t nextSeed_, firstSeed_;
    double renderSeconds_ = 0.0;
    uint64_t nonFinite_ = 0;
    bool dirty_ = true, quit_ = false;
};

}  // namespace

void RunViewer(const ViewerSettings& settings, RenderChoices& choices, const Scene& scene,
               std::shared_ptr<const MeshGeometry> meshes, vk::Context& ctx, const GlfwApi& glfw,
               GLFWwindow* window, int width, int height) {
    ViewerLoop loop(settings, choices, scene, std::move(meshes), ctx, glfw, window, width, height);
    loop.Run();
}

}  // namespace aperture::viewer
