// aperture: command-line entry point. Dispatches to the subcommands; user errors (bad scene,
// bad flag) print one message and exit 1 (2 for usage), never a stack trace.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "apps/convert_command.h"
#include "apps/experiment_command.h"
#include "apps/options.h"
#include "apps/render_command.h"
#include "apps/view_command.h"
#include "tracer/scene/parser.h"
#include "tracer/vk/context.h"

namespace {

const char* const kUsage =
    R"(usage: aperture <command> [options]
commands:
  render SCENE [options]   render a 2014-format scene (aperture render --help)
  convert SCENE --to pov|mitsuba -o OUT   convert for POV-Ray or Mitsuba (aperture convert --help)
  view SCENE [options]     an interactive window (aperture view --help)
  experiment run|report|list FILE   experiments and convergence reports (aperture experiment --help)
  experiment submit FILE --slurm    the same as a Slurm job array; report merges, resubmit retries
  list-devices             list the Vulkan devices
  version                  print the version
)";

int ListDevicesCommand() {
    const auto devices = aperture::vk::ListDevices();
    if (devices.empty())
        std::printf("no Vulkan devices found\n");
    for (const auto& d : devices)
        std::printf("%s\n", d.Describe().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
        std::fputs(kUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    const std::string& command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
        if (command == "render") {
            for (const std::string& a : rest) {
                if (a == "-h" || a == "--help") {
                    std::fputs(aperture::kRenderUsage, stdout);
                    return 0;
                }
            }
            return aperture::RunRender(aperture::ParseRenderOptions(rest));
        }
        if (command == "convert")
            return aperture::ConvertMain(rest);
        if (command == "view")
            return aperture::viewer::ViewMain(rest);
        if (command == "experiment")
            return aperture::ExperimentMain(rest);
        if (command == "list-devices")
            return ListDevicesCommand();
        if (command == "version" || command == "--version") {
            std::printf("aperture %s\n", APERTURE_VERSION);
            return 0;
        }
        std::fprintf(stderr, "aperture: error: unknown command '%s'\n%s", command.c_str(), kUsage);
        return 2;
    } catch (const aperture::UsageError& e) {
        std::fprintf(stderr, "aperture: error: %s\n%s", e.what(), aperture::kRenderUsage);
        return 2;
    } catch (const aperture::SceneError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture: error: %s\n", e.what());
        return 1;
    }
}
