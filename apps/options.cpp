#include "apps/options.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "apps/flag_checks.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/render/kernel_features.h"
#include "tracer/render/sampler_choice.h"
#include "tracer/scene/edition.h"

namespace aperture {

const char* const kRenderUsage =
    R"(usage: aperture render SCENE [options]
  -o, --output FILE      output image, .exr (linear float32 + variance) or .png (sRGB 8-bit);
                         repeatable; default: the scene's FILE as .exr and .png, with .N
                         (the camera frame) before the extension
  --spp N                samples per pixel (default: the scene's ITERATIONS)
  --time-limit S         stop after S seconds (with --spp: whichever comes first)
  --batch-seconds S      how long each GPU submit aims to run (default 0.2); batches
                         start at 1 spp and at most double, so a large S makes the batch
                         sizes depend on --spp alone (profiling, bench/kernel_callgrind.sh)
  --seed N               random seed (default 0); same seed + device = identical image
  --res WxH              output resolution (default: the scene's RES)
  --max-depth N          scattering events per path, 0..64 (default: the scene's DEPTH,
                         else 8)
  --integrator NAME      path (default): full path tracing with NEE and MIS; direct:
                         emitters seen directly or through mirror/glass chains plus
                         direct light at the first diffuse or glossy surface
  --integrator-impl NAME megakernel (default): one thread runs whole paths; wavefront:
                         one kernel per stage over queues of paths (extend, shade, ...)
  --compaction NAME      wavefront only: none, atomic, subgroup or scan: how the queue
                         of live paths is rebuilt after each bounce (default: scan on
                         GPUs, subgroup on CPU devices)
  --material-sort MODE   wavefront only: off (default) or bin: group the live paths by
                         material class before shading (not with --compaction none)
  --path-slots N         wavefront only: paths in flight at once (default 2^22 on GPUs,
                         2^20 on CPU devices, at most the samples of a batch)
  --kernel KIND          how the kernels are built: auto (default: baked when the scene
                         allows it, else specialized), generic (every material's and the
                         lens's code), specialized (only what the scene uses), baked
                         (specialized, with a small mesh-free scene compiled in as constants)
  --geometry WHERE       where shapes and materials are read from: auto
                         (default: uniform buffers on CPU devices when the scene fits, else
                         storage), storage or uniform buffers, or shared memory staged per
                         workgroup; a scene that does not fit runs with storage (a notice says why)
  --regenerate WHEN      megakernel only: a lane whose path ends starts its pixel's next
                         sample at once: auto (default: on for GPUs at --max-depth >= 4, off
                         for CPU devices such as lavapipe, where it costs more than it saves),
                         on or off
  --sampler NAME         independent (default: a hash per sample and
                         dimension), stratified (jittered strata of the spp, per pixel and
                         dimension) or sobol (Owen-scrambled Sobol, padded per dimension);
                         with stratified or sobol the EXR has no variance layer (per-pixel
                         variance is no error estimate there: render replicas with --seed)
  --light-sampling HOW   area (default: uniform points on an emitter chosen
                         by power) or solid-angle (cones of spheres, spherical rectangles of
                         box faces, emitters chosen by their estimated contribution)
  --frame N              render only camera frame N (default: every frame in turn)
  --motion-blur          the shutter opens at frame N and closes at frame N + 1: objects'
                         TRS and the camera move linearly in between (the last frame, with
                         no N + 1, stays sharp)
  --device INDEX|NAME    Vulkan device (default: a discrete GPU, else lavapipe);
                         also APERTURE_DEVICE; see `aperture list-devices`
  --devices all|LIST     render on several devices at once, one thread each: all GPUs, or
                         comma-separated indices from `aperture list-devices` (0,0 opens
                         device 0 twice); chunks of samples go to each by measured speed
  --deterministic        with --devices: a fixed grid of chunks merged in order, so seed and
                         spp give the same bits on any number of identical devices
  --chunk-spp N          with --deterministic: samples per chunk (default: spp / 32)
  --stats FILE.json      timings and counters as JSON
  --strict               warnings about the scene file become errors
  --edition NAME         read the scene as edition 2013, 2014, 2015, 2016 (2016-2023) or
                         json (2024 on); default: detected from the file, with a note
                         (docs/scene-editions.md)
  --validate             enable the Vulkan validation layer
  --quiet                no progress bar, no info messages
  --dry-run              check everything a render would, without a device: the flags and
                         their combinations, the scene and its OBJ files, --frame and the
                         output names; print the files it would write, render nothing, exit 0
                         (or 1 for a bad scene, 2 for bad flags, as a render would)
Flags that an integrator does not support are errors naming both flags (for example
--compaction with the megakernel, --regenerate with --integrator-impl wavefront).
)";

namespace {

template <typename T>
T ParseInteger(const std::string& flag, const std::string& text, T min, T max) {
    return T(ParseIntegerFlag(flag, text, int64_t(min), int64_t(max)));
}

double ParseSeconds(const std::string& flag, const std::string& text) {
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !(value > 0.0) || value > 1e9) {
        throw UsageError(flag + " expects a positive number of seconds, got '" + text + "'");
    }
    return value;
}

// `text` when `parse` (ParseKernelChoice, ParseRegenerateChoice, ...) accepts it; otherwise a
// usage error with the flag and the parser's own list of the choices.
template <typename Parse>
std::string CheckedChoice(const std::string& flag, const std::string& text, Parse parse) {
    try {
        parse(text);
    } catch (const std::invalid_argument& e) {
        throw UsageError(flag + ": " + e.what());
    }
    return text;
}

}  // namespace

int64_t ParseIntegerFlag(const std::string& flag, const std::string& text, int64_t min,
                         int64_t max) {
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
        throw UsageError(flag + " expects an integer in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "], got '" + text + "'");
    }
    return value;
}

void ParseResolutionFlag(const std::string& flag, const std::string& text, int* width,
                         int* height) {
    const size_t x = text.find('x');
    if (x == std::string::npos) {
        throw UsageError(flag + " expects WxH (e.g. 800x600), got '" + text + "'");
    }
    *width = int(ParseIntegerFlag(flag, text.substr(0, x), 1, 16384));
    *height = int(ParseIntegerFlag(flag, text.substr(x + 1), 1, 16384));
}

RenderOptions ParseRenderOptions(const std::vector<std::string>& args) {
    RenderOptions o;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size())
                throw UsageError(a + " needs a value");
            return args[++i];
        };
        if (a == "-o" || a == "--output") {
            o.outputs.push_back(value());
        } else if (a == "--spp") {
            o.spp = ParseInteger<int64_t>(a, value(), 1, int64_t(1) << 31);
        } else if (a == "--time-limit") {
            o.timeLimit = ParseSeconds(a, value());
        } else if (a == "--batch-seconds") {
            o.batchSeconds = ParseSeconds(a, value());
        } else if (a == "--seed") {
            o.seed = ParseInteger<uint32_t>(a, value(), 0, std::numeric_limits<uint32_t>::max());
        } else if (a == "--res") {
            int w = 0, h = 0;
            ParseResolutionFlag(a, value(), &w, &h);
            o.width = w;
            o.height = h;
        } else if (a == "--max-depth") {
            o.maxDepth = ParseInteger<uint32_t>(a, value(), 0, gpu::kMaxDepthLimit);
            o.maxDepthGiven = true;
        } else if (a == "--integrator") {
            o.integrator = value();
            if (o.integrator != "path" && o.integrator != "direct") {
                throw UsageError("--integrator expects 'path' or 'direct', got '" + o.integrator +
                                 "'");
            }
        } else if (a == "--kernel") {
            o.kernel = CheckedChoice(a, value(), ParseKernelChoice);
        } else if (a == "--geometry") {
            o.geometry = value();
            try {
                if (o.geometry != "auto")
                    ParseGeometryPlacement(o.geometry);
            } catch (const std::invalid_argument&) {
                throw UsageError("--geometry: expected auto, storage, uniform or shared, got '" +
                                 o.geometry + "'");
            }
        } else if (a == "--regenerate") {
            o.regenerate = CheckedChoice(a, value(), ParseRegenerateChoice);
        } else if (a == "--sampler") {
            o.sampler = CheckedChoice(a, value(), ParseSampler);
        } else if (a == "--light-sampling") {
            o.lightSampling = CheckedChoice(a, value(), ParseLightSampling);
        } else if (a == "--integrator-impl") {
            o.integratorImpl = value();
            if (o.integratorImpl != "megakernel" && o.integratorImpl != "wavefront") {
                throw UsageError("--integrator-impl expects 'megakernel' or 'wavefront', got '" +
                                 o.integratorImpl + "'");
            }
        } else if (a == "--compaction") {
            o.compaction = value();
            if (*o.compaction != "none" && *o.compaction != "atomic" &&
                *o.compaction != "subgroup" && *o.compaction != "scan") {
                throw UsageError(
                    "--compaction expects 'none', 'atomic', 'subgroup' or 'scan', got '" +
                    *o.compaction + "'");
            }
        } else if (a == "--material-sort") {
            o.materialSort = value();
            if (o.materialSort != "off" && o.materialSort != "bin") {
                throw UsageError("--material-sort expects 'off' or 'bin', got '" + o.materialSort +
                                 "'");
            }
        } else if (a == "--frame") {
            o.frame = ParseInteger<int>(a, value(), 0, std::numeric_limits<int>::max());
        } else if (a == "--motion-blur") {
            o.motionBlur = true;
        } else if (a == "--device") {
            o.device = value();
        } else if (a == "--devices") {
            o.devices = value();
            // The syntax here; the indices are checked against the devices when they open.
            bool ok = o.devices == "all";
            for (size_t b = 0; !ok;) {
                const size_t e = std::min(o.devices.find(',', b), o.devices.size());
                if (e == b || o.devices.find_first_not_of("0123456789", b) < e)
                    break;
                if (e == o.devices.size())
                    ok = true;
                b = e + 1;
            }
            if (!ok) {
                throw UsageError(
                    "--devices expects 'all' or comma-separated device indices such as 0,1, got '" +
                    o.devices + "'");
            }
        } else if (a == "--deterministic") {
            o.deterministic = true;
        } else if (a == "--path-slots") {
            o.pathSlots = uint32_t(ParseInteger<int64_t>(a, value(), 1, int64_t(1) << 28));
        } else if (a == "--chunk-spp") {
            o.chunkSpp = ParseInteger<int64_t>(a, value(), 1, int64_t(1) << 31);
        } else if (a == "--stats") {
            o.stats = value();
        } else if (a == "--strict") {
            o.strict = true;
        } else if (a == "--edition") {
            o.edition = value();
            if (!ParseEditionName(o.edition))
                throw UsageError("--edition expects " + std::string(kEditionChoices) + ", got '" +
                                 o.edition + "'");
        } else if (a == "--validate") {
            o.validate = true;
        } else if (a == "--quiet" || a == "-q") {
            o.quiet = true;
        } else if (a == "--dry-run") {
            o.dryRun = true;
        } else if (!a.empty() && a[0] == '-') {
            throw UsageError("unknown option '" + a + "'");
        } else if (o.scene.empty()) {
            o.scene = a;
        } else {
            throw UsageError("more than one scene file given ('" + o.scene + "', '" + a + "')");
        }
    }
    if (o.scene.empty())
        throw UsageError("no scene file given");
    CheckFlagCombinations(o);
    return o;
}

}  // namespace aperture
