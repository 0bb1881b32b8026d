#include "apps/experiment_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace aperture {

int ExperimentMain(const std::vector<std::string>& args) {
    // The experiment runner is Python (validation/experiments/aperture_experiment.py):
    // $APERTURE_EXPERIMENT_SCRIPT, else the source path compiled in by apps/CMakeLists.txt
    // (from validation/experiments/CMakeLists.txt), else ../../../validation/experiments/ from
    // this binary (a build tree at the repository root). It renders with this binary.
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::string script;
    if (const char* env = std::getenv("APERTURE_EXPERIMENT_SCRIPT")) script = env;
#ifdef APERTURE_EXPERIMENT_SCRIPT
    if (script.empty() && std::filesystem::exists(APERTURE_EXPERIMENT_SCRIPT)) script = APERTURE_EXPERIMENT_SCRIPT;
#endif
    if (script.empty())
        script = (self.parent_path() / "../../../validation/experiments/aperture_experiment.py")
                     .lexically_normal()
                     .string();
    if (!ec) setenv("APERTURE_BINARY", self.c_str(), 1);
    std::vector<char*> argvPy = {const_cast<char*>("/usr/bin/python3"), script.data()};
    for (const std::string& a : args) argvPy.push_back(const_cast<char*>(a.c_str()));
    argvPy.push_back(nullptr);
    std::fflush(nullptr);
    execv("/usr/bin/python3", argvPy.data());
    std::fprintf(stderr, "aperture: error: cannot run /usr/bin/python3 %s: %s\n", script.c_str(),
                 std::strerror(errno));
    return 1;
}

}  // namespace aperture
