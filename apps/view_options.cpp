#include "apps/view_options.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tracer/viewer/script.h"

namespace aperture::viewer {

const char* const kViewUsage =
    R"(usage: aperture view SCENE [options]
A window that shows the image converging; any camera change restarts the accumulation.
  --spp N                stop accumulating at N samples per pixel (default: never)
  --res WxH              image resolution (default: the scene's RES; on a CPU device
                         halved until the longer side is at most 400)
  --seed N               first batch's seed (default 0); batch k uses N + k
  --max-depth N, --integrator path|direct, --frame N, --device INDEX|NAME,
  --integrator-impl, --kernel, --geometry, --regenerate, --compaction,
  --material-sort, --motion-blur, --strict, --validate, --quiet, --dry-run
                         as for `aperture render`, with the same checks of their
                         combinations (--devices is render's only)
  --exposure STOPS       display exposure (default 0); saved files stay linear
  --no-dof               start without the keyframes' depth of field (F toggles it)
  --batch-spp N          samples per batch (default: adapted to about 0.1 s)
  --save-prefix P        the S key writes P.1.exr and P.1.png, then P.2.*, ...
                         (default: the scene's FILE without extension, plus .view)
  --script TEXT          scripted input, steps split by ';': wait SECONDS, wait-spp N,
                         wait-size W H, key CHAR, orbit DX DY, pan DX DY, zoom STEPS,
                         save FILE.exr|png, capture FILE.ppm (the window's 8-bit image), quit
  --script-file FILE     the same, read from FILE (one step a line, # comments)
keys: left drag orbit, right or middle drag (or shift+left) pan, wheel zoom,
  I integrator path/direct, W megakernel/wavefront (when the other flags allow it),
  F depth of field (the keyframe's lens, or else one focused on the orbit's pivot),
  N/P (or ]/[) next/previous camera frame (and reset the camera),
  S save EXR+PNG, +/- exposure by half a stop, R reset the camera, Q or Esc quit
)";

ViewOptions ParseViewOptions(const std::vector<std::string>& args) {
    ViewOptions o;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size())
                throw UsageError(a + " needs a value");
            return args[++i];
        };
        if (a == "--exposure") {
            const std::string& v = value();
            size_t used = 0;
            try {
                o.exposure = std::stof(v, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != v.size() || !std::isfinite(o.exposure) || std::fabs(o.exposure) > 64.0f) {
                throw UsageError("--exposure expects stops in [-64, 64], got '" + v + "'");
            }
        } else if (a == "--script") {
            o.script = value();
        } else if (a == "--script-file") {
            const std::string& path = value();
            std::ifstream in(path);
            if (!in)
                throw UsageError("--script-file: cannot read '" + path + "'");
            std::stringstream text;
            text << in.rdbuf();
            o.script = text.str();
        } else if (a == "--batch-spp") {
            const std::string& v = value();
            const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), o.batchSpp);
            if (ec != std::errc() || end != v.data() + v.size() || o.batchSpp < 1 ||
                o.batchSpp > 4096) {
                throw UsageError("--batch-spp expects an integer in [1, 4096], got '" + v + "'");
            }
        } else if (a == "--save-prefix") {
            o.savePrefix = value();
        } else if (a == "--no-dof") {
            o.dof = false;
        } else {
            rest.push_back(a);
        }
    }
    o.render = ParseRenderOptions(rest);
    if (!o.render.outputs.empty())
        throw UsageError("view writes files with S or a script's save, not -o");
    if (o.render.timeLimit > 0.0)
        throw UsageError("--time-limit is a render option; view stops at --spp");
    if (!o.render.stats.empty())
        throw UsageError("--stats is a render option");
    // The window presents on one device; --deterministic and --chunk-spp need --devices.
    if (!o.render.devices.empty()) {
        throw UsageError(
            "--devices does not work with aperture view: it renders on the device it presents "
            "on (--device)");
    }
    // A bad script fails before any window opens, and so does a wait that could never end.
    std::vector<ScriptStep> steps;
    try {
        steps = ParseScript(o.script);
    } catch (const std::runtime_error& e) {
        throw UsageError(e.what());
    }
    for (const ScriptStep& step : steps) {
        if (step.kind == ScriptStep::Kind::WaitSpp && o.render.spp &&
            step.a > double(*o.render.spp)) {
            throw UsageError("script step 'wait-spp " + std::to_string(int64_t(step.a)) +
                             "' would never end: --spp is " + std::to_string(*o.render.spp));
        }
    }
    return o;
}

}  // namespace aperture::viewer
