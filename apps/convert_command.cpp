#include "apps/convert_command.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "apps/options.h"
#include "apps/scene_input.h"
#include "converters/cis2014_writer.h"
#include "converters/mitsuba.h"
#include "converters/povray.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/io/atomic_file.h"
#include "tracer/scene/parser.h"
#include "tracer/util/log.h"

namespace aperture {

const char* const kConvertUsage =
    R"(usage: aperture convert SCENE --to pov|mitsuba|cis2014 -o OUT [options]
  --to pov|mitsuba|cis2014
                         POV-Ray 3.7 scene (.pov), Mitsuba 3 XML (.xml), or the scene as a
                         2014-edition scene file (.txt) that parses to the same scene
                         (any edition in; docs/scene-editions.md)
  -o, --output FILE      the file to write (written whole or not at all)
  --frame N              camera frame (default 0)
  --res WxH              output resolution (default: the scene's RES)
  --spp N                samples per pixel (Mitsuba's sampler, POV-Ray's focal blur;
                         default: the scene's ITERATIONS)
  --max-depth N          Aperture's scattering events per path (default 8): Mitsuba
                         max_depth N+1, POV-Ray max_trace_level N+1, radiosity levels N-1
  --mode direct|gi       POV-Ray only: direct = light_source equivalents, no radiosity
                         (compare with `aperture render --integrator direct`);
                         gi (default) = the same plus radiosity for indirect light
  --quality preview|reference
                         POV-Ray only: preview (default) renders in seconds (one adaptive
                         area light per emitter face, 3 sub-lights per edge, radiosity
                         60,0.5,0.04); reference is the validation setting (a spotlight
                         per cell, 12 per edge, radiosity 1600,0.15,0.005). Measured bias
                         of both: converters/README.md
  --light-samples N      POV-Ray only: light grid per emitter edge (overrides --quality)
  --radiosity Q          POV-Ray gi only: COUNT,ERROR_BOUND,PRETRACE_END (overrides
                         --quality)
  --strict               warnings about the scene file become errors
  --edition NAME         read SCENE as edition 2013, 2014, 2015, 2016 or json (default:
                         detected, with a note)
  --quiet                no info messages
)";

namespace {

int ParseInt(const std::string& flag, const std::string& text, int min, int max) {
    return int(ParseIntegerFlag(flag, text, min, max));
}

}  // namespace

ConvertCommandOptions ParseConvertOptions(const std::vector<std::string>& args) {
    ConvertCommandOptions o;
    // --quality sets the POV-Ray preset first, so --light-samples and --radiosity override it
    // wherever they stand on the command line.
    bool qualityGiven = false;
    PovQuality quality = PovQuality::Preview;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] != "--quality")
            continue;
        if (i + 1 >= args.size())
            throw UsageError("--quality needs a value");
        if (args[i + 1] != "preview" && args[i + 1] != "reference") {
            throw UsageError("--quality expects 'preview' or 'reference', got '" + args[i + 1] +
                             "'");
        }
        quality = args[i + 1] == "preview" ? PovQuality::Preview : PovQuality::Reference;
        qualityGiven = true;
    }
    ApplyPovQualityPreset(o.convert, quality);
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size())
                throw UsageError(a + " needs a value");
            return args[++i];
        };
        if (a == "--to") {
            o.to = value();
            if (o.to != "pov" && o.to != "mitsuba" && o.to != "cis2014") {
                throw UsageError("--to expects 'pov', 'mitsuba' or 'cis2014', got '" + o.to + "'");
            }
        } else if (a == "-o" || a == "--output") {
            o.output = value();
        } else if (a == "--frame") {
            o.convert.frame = ParseInt(a, value(), 0, std::numeric_limits<int>::max());
        } else if (a == "--res") {
            int w = 0, h = 0;
            ParseResolutionFlag(a, value(), &w, &h);
            o.convert.width = w;
            o.convert.height = h;
        } else if (a == "--spp") {
            o.convert.spp = ParseInt(a, value(), 1, std::numeric_limits<int>::max());
        } else if (a == "--max-depth") {
            o.convert.maxDepth = uint32_t(ParseInt(a, value(), 0, int(gpu::kMaxDepthLimit)));
            o.maxDepthGiven = true;
        } else if (a == "--mode") {
            const std::string& mode = value();
            if (mode != "direct" && mode != "gi") {
                throw UsageError("--mode expects 'direct' or 'gi', got '" + mode + "'");
            }
            o.convert.povMode = mode == "direct" ? PovMode::Direct : PovMode::Gi;
            o.modeGiven = true;
        } else if (a == "--quality") {
            value();  // applied above
        } else if (a == "--light-samples") {
            o.convert.lightSamples = ParseInt(a, value(), 1, 64);
        } else if (a == "--radiosity") {
            const std::string& text = value();
            double count = 0.0, error = 0.0, pretrace = 0.0;
            char extra = 0;
            if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &count, &error, &pretrace, &extra) !=
                    3 ||
                count < 1 || count > 20000 || !(error > 0.0) || !(pretrace > 0.0) ||
                pretrace > 0.08) {
                throw UsageError(
                    "--radiosity expects COUNT,ERROR_BOUND,PRETRACE_END (PRETRACE_END <= 0.08, "
                    "POV-Ray's pretrace_start; e.g. 1600,0.15,0.005), got '" +
                    text + "'");
            }
            o.convert.radiosityCount = int(count);
            o.convert.radiosityErrorBound = error;
            o.convert.radiosityPretraceEnd = pretrace;
        } else if (a == "--strict") {
            o.strict = true;
        } else if (a == "--edition") {
            o.edition = value();
            if (!ParseEditionName(o.edition))
                throw UsageError("--edition expects " + std::string(kEditionChoices) + ", got '" +
                                 o.edition + "'");
        } else if (a == "--quiet" || a == "-q") {
            o.quiet = true;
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
    if (o.to.empty())
        throw UsageError("--to pov|mitsuba|cis2014 is required");
    if (o.output.empty())
        throw UsageError("-o FILE is required");
    if (o.to != "pov" && qualityGiven)
        throw UsageError("--quality applies to --to pov only");
    if (o.to == "cis2014" && o.modeGiven)
        throw UsageError("--mode applies to --to pov only");
    if (o.to == "mitsuba" && o.modeGiven) {
        throw UsageError(
            "--mode applies to --to pov only (Mitsuba's path integrator has no "
            "direct-plus-specular mode)");
    }
    return o;
}

int RunConvert(const ConvertCommandOptions& given) {
    SetQuiet(given.quiet);
    const Scene scene = LoadSceneReporting(given.scene, given.strict, given.edition);
    ConvertCommandOptions o = given;
    if (const std::optional<SceneDepth> fromScene = SceneDepthDefault(scene);
        fromScene && !o.maxDepthGiven) {
        o.convert.maxDepth = fromScene->depth;
        Info(fromScene->note);
    }
    // Convert fully in memory first: a failure leaves no file behind. Mitsuba's side files
    // (tessellated ellipsoids) go beside the XML, before it, under names it refers to.
    const std::filesystem::path output(o.output);
    MitsubaScene converted;
    if (o.to == "cis2014")
        converted.xml = WriteCis2014(scene, {.outputDir = output.parent_path().string()});
    else if (o.to == "pov")
        converted.xml = ToPovray(scene, o.convert);
    else
        converted = ToMitsubaScene(scene, o.convert, output.stem().string());
    auto write = [](const std::string& path, const std::string& text) {
        WriteFileAtomically(path, [&](const std::string& tmp) {
            std::ofstream out(tmp, std::ios::binary);
            out << text;
            out.close();
            if (!out)
                throw std::runtime_error("cannot write " + path);
        });
    };
    for (const MitsubaSideFile& side : converted.sideFiles)
        write((output.parent_path() / side.name).string(), side.text);
    write(o.output, converted.xml);
    Info("wrote " + o.output);
    return 0;
}

int ConvertMain(const std::vector<std::string>& args) {
    for (const std::string& a : args) {
        if (a == "-h" || a == "--help") {
            std::fputs(kConvertUsage, stdout);
            return 0;
        }
    }
    ConvertCommandOptions options;
    try {
        options = ParseConvertOptions(args);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "aperture: error: %s\n%s", e.what(), kConvertUsage);
        return 2;
    }
    return RunConvert(options);
}

}  // namespace aperture
