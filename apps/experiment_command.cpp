#include "apps/experiment_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace aperture {

int ExperimentMain(const std::vector<std::string>& args) {
    // The experiment runner is Python: `python3 -m aperture_tools.experiments` with python/ on
    // PYTHONPATH: $APERTURE_PYTHON_PATH, else the source path compiled in by apps/CMakeLists.txt,
    // else ../python from this binary (build/aperture in a build tree at the repository root). It
    // renders with this binary.
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    std::string pythonPath;
    if (const char* env = std::getenv("APERTURE_PYTHON_PATH"))
        pythonPath = env;
#ifdef APERTURE_PYTHON_PATH
    if (pythonPath.empty() && std::filesystem::exists(APERTURE_PYTHON_PATH "/aperture_tools")) {
        pythonPath = APERTURE_PYTHON_PATH;
    }
#endif
    if (pythonPath.empty())
        pythonPath = (self.parent_path() / "../python").lexically_normal().string();
    if (const char* inherited = std::getenv("PYTHONPATH"); inherited && *inherited) {
        pythonPath += std::string(":") + inherited;
    }
    setenv("PYTHONPATH", pythonPath.c_str(), 1);
    if (!ec)
        setenv("APERTURE_BINARY", self.c_str(), 1);
    std::vector<char*> argvPy = {const_cast<char*>("/usr/bin/python3"), const_cast<char*>("-m"),
                                 const_cast<char*>("aperture_tools.experiments")};
    for (const std::string& a : args)
        argvPy.push_back(const_cast<char*>(a.c_str()));
    argvPy.push_back(nullptr);
    std::fflush(nullptr);
    execv("/usr/bin/python3", argvPy.data());
    std::fprintf(stderr,
                 "aperture: error: cannot run /usr/bin/python3 -m aperture_tools.experiments: %s\n",
                 std::strerror(errno));
    return 1;
}

}  // namespace aperture
