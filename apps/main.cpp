// aperture: command-line entry point. Dispatches to the subcommands; user errors (bad scene,
// bad flag) print one message and exit 1 (2 for usage, with a pointer to --help), never a
// stack trace.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "apps/compare_command.h"
#include "apps/convert_command.h"
#include "apps/experiment_command.h"
#include "apps/options.h"
#include "apps/render_command.h"
#include "apps/version_command.h"
#include "apps/view_command.h"
#include "tracer/scene/parser.h"
#include "tracer/vk/context.h"

namespace {

const char* const kUsage =
    R"(usage: aperture <command> [options]
commands:
  render SCENE [options]   render a scene (aperture render --help)
  convert SCENE --to pov|mitsuba|cis2014 -o OUT   convert for POV-Ray or Mitsuba, or to the
                           2014 edition (aperture convert --help)
  compare A.exr B.exr      error metrics and the per-pixel Welch test (aperture compare --help)
  view SCENE [options]     an interactive window (aperture view --help)
  experiment run|report|list FILE   experiments and convergence reports (aperture experiment --help)
  experiment submit FILE --slurm    the same as a Slurm job array; report merges, resubmit retries
  list-devices             list the Vulkan devices
  version                  the version, commit, build, compiler, Vulkan loader and devices
)";

const std::vector<std::string> kCommands = {"render",     "convert",      "compare", "view",
                                            "experiment", "list-devices", "version", "help"};

int ListDevicesCommand(const std::vector<std::string>& args) {
    if (aperture::WantsHelp(args)) {
        std::printf(
            "usage: aperture list-devices\nthe Vulkan devices, as --device and --devices "
            "take them\n");
        return 0;
    }
    aperture::ParseArguments({}, args, nullptr);  // no options: anything given is an error
    const auto devices = aperture::vk::ListDevices();
    if (devices.empty())
        std::printf("no Vulkan devices found\n");
    for (const auto& d : devices)
        std::printf("%s\n", d.Describe().c_str());
    return 0;
}

int Run(const std::string& command, const std::vector<std::string>& rest) {
    try {
        if (command == "render") {
            if (aperture::WantsHelp(rest)) {
                std::fputs(aperture::RenderUsage().c_str(), stdout);
                return 0;
            }
            return aperture::RunRender(aperture::ParseRenderOptions(rest));
        }
        if (command == "convert")
            return aperture::ConvertMain(rest);
        if (command == "compare")
            return aperture::CompareMain(rest);
        if (command == "view")
            return aperture::viewer::ViewMain(rest);
        if (command == "experiment")
            return aperture::ExperimentMain(rest);
        if (command == "list-devices")
            return ListDevicesCommand(rest);
        return aperture::VersionMain(rest);
    } catch (const aperture::UsageError& e) {
        return aperture::ReportUsageError(command, e);
    } catch (const aperture::SceneError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture: error: %s\n", e.what());
        return 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
        std::fputs(kUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    const std::string command = args[0] == "--version" ? "version" : args[0];
    if (std::find(kCommands.begin(), kCommands.end(), command) == kCommands.end()) {
        std::fprintf(stderr, "aperture: error: unknown command '%s'%s\nsee 'aperture --help'\n",
                     command.c_str(), aperture::DidYouMean(command, kCommands).c_str());
        return 2;
    }
    return Run(command, std::vector<std::string>(args.begin() + 1, args.end()));
}
