// `aperture convert`: a scene to POV-Ray 3.7, Mitsuba 3 or a 2014 scene file, through the
// converters library.
#pragma once

#include <string>
#include <vector>

#include "converters/convert_options.h"

namespace aperture {

struct ConvertCommandOptions {
    std::string scene;
    std::string to;      // "pov" | "mitsuba" | "cis2014"
    std::string output;  // -o
    ConvertOptions convert;
    bool modeGiven = false;
    bool maxDepthGiven = false;  // else the scene's DEPTH, where it has one
    bool strict = false;
    std::string edition;  // --edition; empty = detected
    bool quiet = false;
};

/// Parses the arguments after "convert". Throws UsageError.
ConvertCommandOptions ParseConvertOptions(const std::vector<std::string>& args);

/// Loads, converts and writes atomically; returns the exit status. Scene errors propagate
/// as SceneError (FILE:LINE:COL), other failures as std::runtime_error; nothing is written then.
int RunConvert(const ConvertCommandOptions& options);

/// The whole subcommand: --help, usage errors (one line and a pointer to --help, exit 2), then
/// RunConvert.
/// Scene and other errors propagate to main's handlers (message, exit 1).
int ConvertMain(const std::vector<std::string>& args);

/// `aperture convert --help`, from its table.
std::string ConvertUsage();

}  // namespace aperture
