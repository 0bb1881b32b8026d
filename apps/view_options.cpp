#include "apps/view_options.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "tracer/viewer/script.h"

namespace aperture::viewer {

namespace {

// The viewer's own options, bound to `o`; the render options it shares follow them.
std::vector<Option> ViewOnlyTable(ViewOptions& o) {
    std::vector<Option> table;
    Option exposure{.flag = "--exposure",
                    .metavar = "STOPS",
                    .help = "display exposure (default 0); saved files stay linear"};
    exposure.set = [&o](const std::string& v) {
        size_t used = 0;
        try {
            o.exposure = std::stof(v, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != v.size() || !std::isfinite(o.exposure) || std::fabs(o.exposure) > 64.0f) {
            throw UsageError("--exposure expects stops in [-64, 64], got '" + v + "'");
        }
    };
    table.push_back(exposure);
    Option noDof{.flag = "--no-dof",
                 .help = "start without the keyframes' depth of field (F toggles it)"};
    noDof.set = [&o](const std::string&) { o.dof = false; };
    table.push_back(noDof);
    table.push_back(IntegerOption("--batch-spp", "N", &o.batchSpp, 1, 4096,
                                  "samples per batch (default: adapted to about 0.1 s)"));
    table.push_back(TextOption("--save-prefix", "P", &o.savePrefix,
                               "the S key writes P.1.exr and P.1.png, then P.2.*, ...\n"
                               "(default: the scene's FILE without extension, plus .view)"));
    table.push_back(
        TextOption("--script", "TEXT", &o.script,
                   "scripted input, steps split by ';': wait SECONDS, wait-spp N,\n"
                   "wait-size W H, key CHAR, orbit DX DY, pan DX DY, zoom STEPS,\n"
                   "save FILE.exr|png, capture FILE.ppm (the window's 8-bit image), quit"));
    Option scriptFile{.flag = "--script-file",
                      .metavar = "FILE",
                      .help = "the same, read from FILE (one step a line, # comments)"};
    scriptFile.set = [&o](const std::string& path) {
        std::ifstream in(path);
        if (!in)
            throw UsageError("--script-file: cannot read '" + path + "'");
        std::stringstream text;
        text << in.rdbuf();
        o.script = text.str();
    };
    table.push_back(scriptFile);
    return table;
}

// The whole table of `aperture view`: its own options, then render's, where an option only a
// render has (an output, a time limit, a stats file, a device list) is an error saying so.
std::vector<Option> ViewTable(ViewOptions& o) {
    std::vector<Option> table = ViewOnlyTable(o);
    for (Option& r : RenderOptionTable(o.render)) {
        if (r.renderOnly) {
            r.set = [flag = r.flag](const std::string&) {
                throw UsageError(flag + " is an option of aperture render; aperture view " +
                                 (flag == "--output" ? "writes files with S or a script's save"
                                  : flag == "--time-limit" ? "stops at --spp"
                                  : flag == "--adaptive"
                                      ? "adds batches of every pixel alike, while its counts "
                                        "need the whole budget first"
                                      : "renders on the one device it presents on (--device)"));
            };
        }
        table.push_back(std::move(r));
    }
    return table;
}

}  // namespace

std::string ViewUsage() {
    ViewOptions unused;
    std::string shared;
    for (const Option& r : RenderOptionTable(unused.render)) {
        if (r.renderOnly || r.flag == "--spp" || r.flag == "--res" || r.flag == "--seed")
            continue;
        shared += (shared.empty() ? "" : ", ") + r.flag;
    }
    // Wrapped at the usage text's width.
    std::string wrapped = "  ";
    size_t column = 2;
    for (size_t b = 0; b < shared.size();) {
        const size_t e = std::min(shared.find(' ', b), shared.size());
        if (column + (e - b) > 90) {
            wrapped += "\n  ";
            column = 2;
        }
        wrapped += shared.substr(b, e - b + 1);
        column += e - b + 1;
        b = e + 1;
    }
    return "usage: aperture view SCENE [options]\n"
           "A window that shows the image converging; any camera change restarts the "
           "accumulation.\n"
           "  --spp N                stop accumulating at N samples per pixel (default: never)\n"
           "  --res WxH              image resolution (default: the scene's RES; on a CPU device\n"
           "                         halved until the longer side is at most 400)\n"
           "  --seed N               first batch's seed (default 0); batch k uses N + k\n" +
           FormatOptions(ViewOnlyTable(unused)) +
           "as for `aperture render` (aperture render --help), with the same checks of their\n"
           "combinations:\n" +
           wrapped +
           "\n"
           "keys: left drag orbit, right or middle drag (or shift+left) pan, wheel zoom,\n"
           "  I integrator path/direct, W megakernel/wavefront (when the other flags allow it),\n"
           "  F depth of field (the keyframe's lens, or else one focused on the orbit's pivot),\n"
           "  N/P (or ]/[) next/previous camera frame (and reset the camera),\n"
           "  S save EXR+PNG, +/- exposure by half a stop, R reset the camera, Q or Esc quit\n";
}

ViewOptions ParseViewOptions(const std::vector<std::string>& args) {
    ViewOptions o;
    ParseArguments(ViewTable(o), args, [&o](const std::string& a) {
        if (!o.render.scene.empty()) {
            throw UsageError("more than one scene file given ('" + o.render.scene + "', '" + a +
                             "')");
        }
        o.render.scene = a;
    });
    if (o.render.scene.empty())
        throw UsageError("no scene file given");
    CheckRenderOptions(o.render);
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
