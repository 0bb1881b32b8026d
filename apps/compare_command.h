// `aperture compare A.exr B.exr`: the error metrics of A against B and, where both images carry
// a variance layer (or say they are exact), the per-pixel Welch test; "n/a" and why otherwise.
#pragma once

#include <string>
#include <vector>

namespace aperture {

/// The whole subcommand; exit status 0 pass, 1 fail, 2 usage or unreadable input, 3 n/a.
int CompareMain(const std::vector<std::string>& args);

/// `aperture compare --help`, from its table.
std::string CompareUsage();

}  // namespace aperture
