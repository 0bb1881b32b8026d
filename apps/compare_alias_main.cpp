// aperture-compare A.exr B.exr [options]: `aperture compare` under its older name, for the
// scripts that call it (validation/, bench/): the same options, output and exit status.
#include <string>
#include <vector>

#include "apps/compare_command.h"

int main(int argc, char** argv) {
    return aperture::CompareMain(std::vector<std::string>(argv + 1, argv + argc));
}
