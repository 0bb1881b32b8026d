// `aperture experiment ...`: hands over to the Python experiment runner.
#pragma once

#include <string>
#include <vector>

namespace aperture {

/// Execs /usr/bin/python3 with the runner script and `args`; returns 1 with a message only
/// when that fails.
int ExperimentMain(const std::vector<std::string>& args);

}  // namespace aperture
