#include <algorithm>
#include <bit>
#include <limits>

#include "apps/options.h"
#include "tracer/kernels/sampler_choice.h"
#include "tracer/renderers/megakernel/adaptive_sampling.h"
#include "tracer/renderers/renderer_factory.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/scene/edition.h"

namespace aperture {

namespace {

// "--kernel baked": an option and its value as an error message shows them.
template <typename T, size_t N>
std::function<std::string()> Shown(const std::string& flag,
                                   const std::array<NamedChoice<T>, N>& choices, const T* value) {
    return [flag, &choices, value] { return flag + " " + ChoiceName(choices, *value); };
}

// An option some renderers lack: given() says whether it asks for anything.
Option Needs(Option o, bool RendererSupport::*support, std::function<bool()> given,
             std::function<std::string()> shown) {
    o.needs = support;
    o.given = std::move(given);
    if (shown)
        o.shown = std::move(shown);
    else
        o.shown = [flag = o.flag] { return flag; };
    return o;
}

Option RenderOnly(Option o) {
    o.renderOnly = true;
    return o;
}

// Options that only mean something together, or exclude each other: each rule is a message
// for the first combination that breaks it.
struct Rule {
    std::function<bool(const RenderOptions&)> broken;
    std::function<std::string(const RenderOptions&)> message;
};

const std::vector<Rule>& Rules() {
    static const std::vector<Rule> rules = {
        {[](const RenderOptions& o) {
             return o.materialSort != gpu::kMaterialSortOff && o.compaction == gpu::kCompactionNone;
         },
         [](const RenderOptions& o) {
             return std::string("--material-sort ") +
                    ChoiceName(kMaterialSortChoices, o.materialSort) +
                    " does not work with --compaction none: it sorts the queue of live paths, "
                    "which --compaction none does not build; use atomic, subgroup or scan";
         }},
        {[](const RenderOptions& o) { return o.sceneOutput && !o.outputs.empty(); },
         [](const RenderOptions&) {
             return std::string(
                 "--scene-output does not work with -o: give one way to name the outputs");
         }},
        {[](const RenderOptions& o) { return !o.devices.empty() && !o.device.empty(); },
         [](const RenderOptions&) {
             return std::string("--device does not work with --devices: give one device or a list");
         }},
        {[](const RenderOptions& o) {
             return o.devices.empty() && (o.deterministic || o.chunkSpp > 0);
         },
         [](const RenderOptions& o) {
             return std::string(o.deterministic ? "--deterministic" : "--chunk-spp") +
                    " needs --devices (a one-device render is always deterministic)";
         }},
        // --adaptive: its counts come from a pilot over the whole film and are fixed before
        // the rest is drawn, so the rest cannot be cut into chunks of spp or by a clock, and
        // only independent samples give the pilot a variance and the rest an unbiased mean.
        {[](const RenderOptions& o) {
             return o.adaptive &&
                    (!o.devices.empty() || o.timeLimit > 0.0 ||
                     o.sampler != gpu::kSamplerIndependent || (o.spp && *o.spp < kMinAdaptiveSpp));
         },
         [](const RenderOptions& o) {
             if (!o.devices.empty())
                 return std::string(
                     "--adaptive does not work with --devices: the pilot's counts are for the "
                     "whole image on one device");
             if (o.timeLimit > 0.0)
                 return std::string(
                     "--adaptive does not work with --time-limit: the counts are fixed for the "
                     "--spp budget");
             if (o.sampler != gpu::kSamplerIndependent)
                 return "--adaptive does not work with --sampler " +
                        std::string(ChoiceName(kSamplerChoices, o.sampler)) +
                        ": its samples of a pixel are not independent, so the pilot's variance "
                        "is no estimate and counts chosen from it bias the rest; use "
                        "independent";
             return "--adaptive needs --spp " + std::to_string(kMinAdaptiveSpp) +
                    " or more (a pilot of 2 and the rest), got " + std::to_string(*o.spp);
         }},
        {[](const RenderOptions& o) { return o.chunkSpp > 0 && !o.deterministic; },
         [](const RenderOptions&) {
             return std::string(
                 "--chunk-spp needs --deterministic (otherwise chunks are sized by measured "
                 "speed)");
         }},
    };
    return rules;
}

void CheckDeviceList(const std::string& list) {
    // The syntax here; the indices are checked against the devices when they open.
    bool ok = list == "all";
    for (size_t b = 0; !ok;) {
        const size_t e = std::min(list.find(',', b), list.size());
        if (e == b || list.find_first_not_of("0123456789", b) < e)
            break;
        if (e == list.size())
            ok = true;
        b = e + 1;
    }
    if (!ok) {
        throw UsageError(
            "--devices expects 'all' or comma-separated device indices such as 0,1, got '" + list +
            "'");
    }
}

}  // namespace

std::vector<Option> RenderOptionTable(RenderOptions& t) {
    constexpr int64_t kMaxSpp = int64_t(1) << 31;
    std::vector<Option> table;
    Option output =
        TextOption("--output", "FILE", nullptr,
                   "output image, .exr (linear float32 + variance) or .png (sRGB 8-bit);\n"
                   "repeatable; default: the scene file's name in the working folder, as\n"
                   ".exr and .png (SCENE.exr; SCENE.N.exr for camera frame N of several)");
    output.alias = "-o";
    output.set = [&t](const std::string& v) { t.outputs.push_back(v); };
    table.push_back(RenderOnly(output));
    table.push_back(RenderOnly(
        FlagOption("--scene-output", &t.sceneOutput,
                   "without -o: name the outputs after the scene's FILE with .N before\n"
                   "the extension (FILE.N.exr and .png), as the format's base code did")));
    Option spp{.flag = "--spp",
               .metavar = "N",
               .help = "samples per pixel (default: the scene's ITERATIONS)"};
    spp.set = [&t](const std::string& v) { t.spp = ParseIntegerFlag("--spp", v, 1, kMaxSpp); };
    table.push_back(spp);
    Option timeLimit{.flag = "--time-limit",
                     .metavar = "S",
                     .help = "stop after S seconds (with --spp: whichever comes first)"};
    timeLimit.set = [&t](const std::string& v) {
        t.timeLimit = ParseSecondsFlag("--time-limit", v);
    };
    table.push_back(RenderOnly(timeLimit));
    Option batch{.flag = "--batch-seconds",
                 .metavar = "S",
                 .help =
                     "how long each submit aims to run (default 0.2; 1 for the\n"
                     "megakernel on one CPU device); batches start at 1 spp and at\n"
                     "most double, so a large S makes the batch sizes depend on --spp\n"
                     "alone (profiling, bench/kernel_callgrind.sh)"};
    batch.set = [&t](const std::string& v) {
        t.batchSeconds = ParseSecondsFlag("--batch-seconds", v);
    };
    table.push_back(batch);
    table.push_back(IntegerOption("--seed", "N", &t.seed, 0, std::numeric_limits<uint32_t>::max(),
                                  "random seed (default 0); same seed + device = identical image"));
    Option res{
        .flag = "--res", .metavar = "WxH", .help = "output resolution (default: the scene's RES)"};
    res.set = [&t](const std::string& v) {
        int w = 0, h = 0;
        ParseResolutionFlag("--res", v, &w, &h);
        t.width = w;
        t.height = h;
    };
    table.push_back(res);
    Option depth{.flag = "--max-depth",
                 .metavar = "N",
                 .help = "scattering events per path, 0.." + std::to_string(gpu::kMaxDepthLimit) +
                         " (default: the scene's DEPTH,\nelse " + std::to_string(kDefaultMaxDepth) +
                         ")"};
    depth.set = [&t](const std::string& v) {
        t.maxDepth = uint32_t(ParseIntegerFlag("--max-depth", v, 0, gpu::kMaxDepthLimit));
    };
    table.push_back(depth);
    table.push_back(
        ChoiceOption("--integrator", "NAME", kIntegratorChoices, &t.integrator,
                     "path: full path tracing with NEE and MIS; direct: emitters seen\n"
                     "directly or through mirror/glass chains plus direct light at the\n"
                     "first diffuse or glossy surface",
                     "path"));
    Option renderer = ChoiceOption("--renderer", "NAME", kRendererChoices, &t.renderer,
                                   "how paths are scheduled: megakernel (one thread runs whole\n"
                                   "paths) or wavefront (one kernel per stage over queues of\n"
                                   "paths: extend, shade, ...); --integrator-impl is its old name",
                                   "megakernel");
    renderer.alias = "--integrator-impl";
    table.push_back(renderer);
    table.push_back(Needs(
        ChoiceOption(
            "--compaction", "NAME", kCompactionChoices, &t.compaction,
            "wavefront: how the queue of live paths is rebuilt after each bounce",
            std::string(ChoiceName(kCompactionChoices,
                                   DefaultCompaction(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU))) +
                " on GPUs, " +
                ChoiceName(kCompactionChoices, DefaultCompaction(VK_PHYSICAL_DEVICE_TYPE_CPU)) +
                " on CPU devices"),
        &RendererSupport::compaction, [&t] { return t.compaction.has_value(); },
        [&t] {
            return "--compaction " + std::string(ChoiceName(kCompactionChoices, *t.compaction));
        }));
    table.push_back(Needs(
        ChoiceOption("--material-sort", "MODE", kMaterialSortChoices, &t.materialSort,
                     "wavefront: bin groups the live paths by material class before\n"
                     "shading (not with --compaction none)",
                     "off"),
        &RendererSupport::materialSort, [&t] { return t.materialSort != gpu::kMaterialSortOff; },
        Shown("--material-sort", kMaterialSortChoices, &t.materialSort)));
    table.push_back(Needs(
        IntegerOption(
            "--path-slots", "N", &t.pathSlots, 1, int64_t(1) << 28,
            "wavefront: paths in flight at once (default 2^" +
                std::to_string(
                    std::countr_zero(DefaultPathSlots(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU))) +
                " on GPUs,\n2^" +
                std::to_string(std::countr_zero(DefaultPathSlots(VK_PHYSICAL_DEVICE_TYPE_CPU))) +
                " on CPU devices, at most the samples of a batch)"),
        &RendererSupport::pathSlots, [&t] { return t.pathSlots > 0; },
        [&t] { return "--path-slots " + std::to_string(t.pathSlots); }));
    table.push_back(Needs(
        ChoiceOption("--kernel", "KIND", kKernelChoices, &t.kernel,
                     "how the kernels are built: auto (baked when the scene allows\n"
                     "it, else specialized), generic (every material's and the lens's\n"
                     "code), specialized (only what the scene uses), baked (specialized,\n"
                     "with a small mesh-free scene compiled in as constants)",
                     "auto"),
        &RendererSupport::kernelChoice, [&t] { return t.kernel != KernelChoice::Auto; },
        Shown("--kernel", kKernelChoices, &t.kernel)));
    Option geometry{.flag = "--geometry",
                    .metavar = "WHERE",
                    .help =
                        "where shapes and materials are read from: storage or uniform\n"
                        "buffers, or shared memory staged per workgroup; a scene that\n"
                        "does not fit runs with storage (a notice says why)\n"
                        "choices: auto, " +
                        JoinChoiceNames(kGeometryPlacementChoices) +
                        " (default: auto = uniform on CPU\ndevices when the scene fits, "
                        "else storage)"};
    geometry.set = [&t](const std::string& v) {
        if (v == "auto") {
            t.geometry.reset();
            return;
        }
        if (const auto p = FindChoice(kGeometryPlacementChoices, v)) {
            t.geometry = *p;
            return;
        }
        throw UsageError("--geometry expects auto, " + JoinChoiceNames(kGeometryPlacementChoices) +
                         ", got '" + v + "'");
    };
    table.push_back(Needs(
        geometry, &RendererSupport::geometryPlacement, [&t] { return t.geometry.has_value(); },
        [&t] { return "--geometry " + std::string(GeometryPlacementName(*t.geometry)); }));
    table.push_back(Needs(
        ChoiceOption("--regenerate", "WHEN", kRegenerateChoices, &t.regenerate,
                     "megakernel: a lane whose path ends starts its pixel's next\n"
                     "sample at once; auto is on for GPUs at --max-depth >= 4, off for\n"
                     "CPU devices such as lavapipe, where it costs more than it saves",
                     "auto"),
        &RendererSupport::regenerate, [&t] { return t.regenerate != RegenerateChoice::Auto; },
        Shown("--regenerate", kRegenerateChoices, &t.regenerate)));
    table.push_back(Needs(
        ChoiceOption("--sampler", "NAME", kSamplerChoices, &t.sampler,
                     "independent: a hash per sample and dimension; stratified:\n"
                     "jittered strata of the spp, per pixel and dimension; sobol:\n"
                     "Owen-scrambled Sobol, padded per dimension. With stratified or\n"
                     "sobol the EXR has no variance layer (per-pixel variance is no\n"
                     "error estimate there: render replicas with --seed)",
                     "independent"),
        &RendererSupport::sampler, [&t] { return t.sampler != gpu::kSamplerIndependent; },
        Shown("--sampler", kSamplerChoices, &t.sampler)));
    table.push_back(Needs(
        ChoiceOption("--light-sampling", "HOW", kLightSamplingChoices, &t.lightSampling,
                     "area: uniform points on an emitter chosen by power;\n"
                     "solid-angle: cones of spheres, spherical rectangles of box faces,\n"
                     "emitters chosen by their estimated contribution;\n"
                     "mixed: cones of spheres, uniform points on the other emitters,\n"
                     "emitters chosen by power. The defaults are the least time to a\n"
                     "given error measured on each kind of device",
                     std::string(LightSamplingName(
                         DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU))) +
                         " on GPUs, " +
                         LightSamplingName(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_CPU)) +
                         " on CPU devices"),
        &RendererSupport::lightSampling, [&t] { return t.lightSampling.has_value(); },
        [&t] { return "--light-sampling " + std::string(LightSamplingName(*t.lightSampling)); }));
    table.push_back(RenderOnly(Needs(
        FlagOption("--adaptive", &t.adaptive,
                   "megakernel: a pilot of spp/16 (2 to 32) estimates the relative\n"
                   "variance of each 8x8 tile, and the rest of the budget goes to the\n"
                   "tiles in proportion to its square root; the image is the mean of\n"
                   "the samples after the pilot, which is unbiased (independent\n"
                   "sampler, one device, --spp 4 or more, no --time-limit)"),
        &RendererSupport::adaptive, [&t] { return t.adaptive; }, nullptr)));
    Option frame{.flag = "--frame",
                 .metavar = "N",
                 .help = "render only camera frame N (default: every frame in turn)"};
    frame.set = [&t](const std::string& v) {
        t.frame = int(ParseIntegerFlag("--frame", v, 0, std::numeric_limits<int>::max()));
    };
    table.push_back(frame);
    table.push_back(Needs(
        FlagOption("--motion-blur", &t.motionBlur,
                   "the shutter opens at frame N and closes at frame N + 1: objects'\n"
                   "TRS and the camera move linearly in between (the last frame, with\n"
                   "no N + 1, stays sharp)"),
        &RendererSupport::motionBlur, [&t] { return t.motionBlur; }, nullptr));
    table.push_back(TextOption("--device", "INDEX|NAME", &t.device,
                               "Vulkan device (default: a discrete GPU, else lavapipe);\n"
                               "also APERTURE_DEVICE; see `aperture list-devices`"));
    Option devices{.flag = "--devices",
                   .metavar = "all|LIST",
                   .help =
                       "render on several devices at once, one thread each: all GPUs, or\n"
                       "comma-separated indices from `aperture list-devices` (0,0 opens\n"
                       "device 0 twice); chunks of samples go to each by measured speed"};
    devices.set = [&t](const std::string& v) {
        CheckDeviceList(v);
        t.devices = v;
    };
    table.push_back(RenderOnly(devices));
    table.push_back(RenderOnly(
        FlagOption("--deterministic", &t.deterministic,
                   "with --devices: a fixed grid of chunks merged in order, so seed and\n"
                   "spp give the same bits on any number of identical devices")));
    table.push_back(RenderOnly(IntegerOption("--chunk-spp", "N", &t.chunkSpp, 1, kMaxSpp,
                                             "with --deterministic: samples per chunk "
                                             "(default: spp / 32)")));
    table.push_back(
        RenderOnly(TextOption("--stats", "FILE.json", &t.stats, "timings and counters as JSON")));
    table.push_back(
        FlagOption("--strict", &t.strict, "warnings about the scene file become errors"));
    Option edition{.flag = "--edition",
                   .metavar = "NAME",
                   .help =
                       "read the scene as edition 2013, 2014, 2015, 2016 (2016-2023) or\n"
                       "json (2024 on); default: detected from the file, with a note\n"
                       "(docs/scene-editions.md)"};
    edition.set = [&t](const std::string& v) {
        if (!ParseEditionName(v))
            throw UsageError("--edition expects " + std::string(kEditionChoices) + ", got '" + v +
                             "'");
        t.edition = v;
    };
    table.push_back(edition);
    table.push_back(FlagOption("--validate", &t.validate, "enable the Vulkan validation layer"));
    Option quiet = FlagOption("--quiet", &t.quiet, "no progress bar, no info messages");
    quiet.alias = "-q";
    table.push_back(quiet);
    table.push_back(
        FlagOption("--dry-run", &t.dryRun,
                   "check everything a render would, without a device: the flags and\n"
                   "their combinations, the scene and its OBJ files, --frame and the\n"
                   "output names; print the files it would write, render nothing, exit 0\n"
                   "(or 1 for a bad scene, 2 for bad flags, as a render would)"));
    return table;
}

std::string RendererFlag(RendererKind kind) {
    switch (kind) {
        case RendererKind::Megakernel:
            return "--renderer megakernel (the default)";
        case RendererKind::Wavefront:
            return "--renderer wavefront";
    }
    return "?";
}

void CheckRenderOptions(const RenderOptions& o) {
    const RendererKind kind = o.renderer;
    const RendererSupport support = SupportOf(kind);
    RenderOptions copy = o;  // the table binds to a target; its given() and shown() read it
    for (const Option& option : RenderOptionTable(copy)) {
        if (option.needs && !(support.*option.needs) && option.given()) {
            throw UsageError(option.shown() + " does not work with " + RendererFlag(kind) +
                             ": the " + RendererKindName(kind) + " renderer does not support it");
        }
    }
    for (const Rule& rule : Rules()) {
        if (rule.broken(o))
            throw UsageError(rule.message(o));
    }
}

RenderOptions ParseRenderOptions(const std::vector<std::string>& args) {
    RenderOptions o;
    ParseArguments(RenderOptionTable(o), args, [&o](const std::string& a) {
        if (!o.scene.empty())
            throw UsageError("more than one scene file given ('" + o.scene + "', '" + a + "')");
        o.scene = a;
    });
    if (o.scene.empty())
        throw UsageError("no scene file given");
    CheckRenderOptions(o);
    return o;
}

std::string RenderUsage() {
    RenderOptions unused;
    return "usage: aperture render SCENE [options]\n" + FormatOptions(RenderOptionTable(unused)) +
           "Options that a renderer does not support are errors naming both flags (for example\n"
           "--compaction with the megakernel, --regenerate with --renderer wavefront).\n";
}

}  // namespace aperture
