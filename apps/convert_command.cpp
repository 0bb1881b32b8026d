#include "apps/convert_command.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "apps/option_table.h"
#include "apps/scene_input.h"
#include "converters/cis2014_writer.h"
#include "converters/mitsuba.h"
#include "converters/povray.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/io/atomic_file.h"
#include "tracer/scene/parser.h"
#include "tracer/util/log.h"

namespace aperture {

namespace {

enum class Target { Pov, Mitsuba, Cis2014 };
constexpr std::array<NamedChoice<Target>, 3> kTargetChoices = {{
    {"pov", Target::Pov},
    {"mitsuba", Target::Mitsuba},
    {"cis2014", Target::Cis2014},
}};
constexpr std::array<NamedChoice<PovMode>, 2> kPovModeChoices = {{
    {"direct", PovMode::Direct},
    {"gi", PovMode::Gi},
}};
constexpr std::array<NamedChoice<PovQuality>, 2> kPovQualityChoices = {{
    {"preview", PovQuality::Preview},
    {"reference", PovQuality::Reference},
}};

// What the options set before the POV-Ray preset is applied: --light-samples and --radiosity
// override --quality's preset wherever they stand on the command line.
struct ConvertParse {
    ConvertCommandOptions o;
    Target target = Target::Pov;
    bool targetGiven = false;
    std::optional<PovQuality> quality;
    std::optional<PovMode> mode;
    std::optional<int> lightSamples;
    std::optional<std::array<double, 3>> radiosity;
};

std::vector<Option> ConvertTable(ConvertParse& p) {
    std::vector<Option> table;
    Option to = ChoiceOption("--to", "FORMAT", kTargetChoices, &p.target,
                             "POV-Ray 3.7 scene (.pov), Mitsuba 3 XML (.xml), or the scene as a\n"
                             "2014-edition scene file (.txt) that parses to the same scene\n"
                             "(any edition in; docs/scene-editions.md)",
                             "none: required");
    const auto setTarget = to.set;
    to.set = [&p, setTarget](const std::string& v) {
        setTarget(v);
        p.targetGiven = true;
        p.o.to = v;
    };
    table.push_back(to);
    Option output = TextOption("--output", "FILE", &p.o.output,
                               "the file to write (written whole or not at all)");
    output.alias = "-o";
    table.push_back(output);
    table.push_back(IntegerOption("--frame", "N", &p.o.convert.frame, 0,
                                  std::numeric_limits<int>::max(), "camera frame (default 0)"));
    Option res{
        .flag = "--res", .metavar = "WxH", .help = "output resolution (default: the scene's RES)"};
    res.set = [&p](const std::string& v) {
        int w = 0, h = 0;
        ParseResolutionFlag("--res", v, &w, &h);
        p.o.convert.width = w;
        p.o.convert.height = h;
    };
    table.push_back(res);
    table.push_back(IntegerOption("--spp", "N", &p.o.convert.spp, 1,
                                  std::numeric_limits<int>::max(),
                                  "samples per pixel (Mitsuba's sampler, POV-Ray's focal blur;\n"
                                  "default: the scene's ITERATIONS)"));
    Option depth{.flag = "--max-depth",
                 .metavar = "N",
                 .help =
                     "Aperture's scattering events per path (default: the scene's DEPTH,\n"
                     "else 8): Mitsuba max_depth N+1, POV-Ray max_trace_level N+1,\n"
                     "radiosity levels N-1"};
    depth.set = [&p](const std::string& v) {
        p.o.convert.maxDepth = uint32_t(ParseIntegerFlag("--max-depth", v, 0, gpu::kMaxDepthLimit));
        p.o.maxDepthGiven = true;
    };
    table.push_back(depth);
    table.push_back(ChoiceOption("--mode", "MODE", kPovModeChoices, &p.mode,
                                 "POV-Ray only: direct = light_source equivalents, no radiosity\n"
                                 "(compare with `aperture render --integrator direct`);\n"
                                 "gi = the same plus radiosity for indirect light",
                                 "gi"));
    table.push_back(
        ChoiceOption("--quality", "Q", kPovQualityChoices, &p.quality,
                     "POV-Ray only: preview renders in seconds (one adaptive area light\n"
                     "per emitter face, 3 sub-lights per edge, radiosity 60,0.5,0.04);\n"
                     "reference is the validation setting (a spotlight per cell, 12 per\n"
                     "edge, radiosity 1600,0.15,0.005). Measured bias of both:\n"
                     "converters/README.md",
                     "preview"));
    Option lights{.flag = "--light-samples",
                  .metavar = "N",
                  .help = "POV-Ray only: light grid per emitter edge (overrides --quality)"};
    lights.set = [&p](const std::string& v) {
        p.lightSamples = int(ParseIntegerFlag("--light-samples", v, 1, 64));
    };
    table.push_back(lights);
    Option radiosity{.flag = "--radiosity",
                     .metavar = "Q",
                     .help =
                         "POV-Ray gi only: COUNT,ERROR_BOUND,PRETRACE_END (overrides\n"
                         "--quality)"};
    radiosity.set = [&p](const std::string& text) {
        double count = 0.0, error = 0.0, pretrace = 0.0;
        char extra = 0;
        if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &count, &error, &pretrace, &extra) != 3 ||
            count < 1 || count > 20000 || !(error > 0.0) || !(pretrace > 0.0) || pretrace > 0.08) {
            throw UsageError(
                "--radiosity expects COUNT,ERROR_BOUND,PRETRACE_END (PRETRACE_END <= 0.08, "
                "POV-Ray's pretrace_start; e.g. 1600,0.15,0.005), got '" +
                text + "'");
        }
        p.radiosity = std::array<double, 3>{count, error, pretrace};
    };
    table.push_back(radiosity);
    table.push_back(
        FlagOption("--strict", &p.o.strict, "warnings about the scene file become errors"));
    Option edition{.flag = "--edition",
                   .metavar = "NAME",
                   .help =
                       "read SCENE as edition 2013, 2014, 2015, 2016 or json (default:\n"
                       "detected, with a note)"};
    edition.set = [&p](const std::string& v) {
        if (!ParseEditionName(v))
            throw UsageError("--edition expects " + std::string(kEditionChoices) + ", got '" + v +
                             "'");
        p.o.edition = v;
    };
    table.push_back(edition);
    Option quiet = FlagOption("--quiet", &p.o.quiet, "no info messages");
    quiet.alias = "-q";
    table.push_back(quiet);
    return table;
}

}  // namespace

std::string ConvertUsage() {
    ConvertParse unused;
    return "usage: aperture convert SCENE --to pov|mitsuba|cis2014 -o OUT [options]\n" +
           FormatOptions(ConvertTable(unused));
}

ConvertCommandOptions ParseConvertOptions(const std::vector<std::string>& args) {
    ConvertParse p;
    ParseArguments(ConvertTable(p), args, [&p](const std::string& a) {
        if (!p.o.scene.empty())
            throw UsageError("more than one scene file given ('" + p.o.scene + "', '" + a + "')");
        p.o.scene = a;
    });
    ConvertCommandOptions& o = p.o;
    if (o.scene.empty())
        throw UsageError("no scene file given");
    if (!p.targetGiven)
        throw UsageError("--to pov|mitsuba|cis2014 is required");
    if (o.output.empty())
        throw UsageError("-o FILE is required");
    if (p.target != Target::Pov && p.quality)
        throw UsageError("--quality applies to --to pov only");
    if (p.target == Target::Cis2014 && p.mode)
        throw UsageError("--mode applies to --to pov only");
    if (p.target == Target::Mitsuba && p.mode) {
        throw UsageError(
            "--mode applies to --to pov only (Mitsuba's path integrator has no "
            "direct-plus-specular mode)");
    }
    ApplyPovQualityPreset(o.convert, p.quality.value_or(PovQuality::Preview));
    if (p.mode) {
        o.convert.povMode = *p.mode;
        o.modeGiven = true;
    }
    if (p.lightSamples)
        o.convert.lightSamples = *p.lightSamples;
    if (p.radiosity) {
        o.convert.radiosityCount = int((*p.radiosity)[0]);
        o.convert.radiosityErrorBound = (*p.radiosity)[1];
        o.convert.radiosityPretraceEnd = (*p.radiosity)[2];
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
    if (WantsHelp(args)) {
        std::fputs(ConvertUsage().c_str(), stdout);
        return 0;
    }
    ConvertCommandOptions options;
    try {
        options = ParseConvertOptions(args);
    } catch (const UsageError& e) {
        return ReportUsageError("convert", e);
    }
    return RunConvert(options);
}

}  // namespace aperture
