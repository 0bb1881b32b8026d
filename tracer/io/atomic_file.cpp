#include "tracer/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace aperture {

namespace fs = std::filesystem;

std::string TemporaryPathFor(const std::string& path) {
    // The pid alone let two threads of one process (multi-frame or multi-device writers) write
    // the same temporary at once and rename a mix of both into place.
    static std::atomic<unsigned long> counter{0};
    return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
           std::to_string(counter.fetch_add(1));
}

void WriteFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& writer) {
    if (path.empty())
        throw std::runtime_error("WriteFileAtomically: empty output path");

    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec)
            throw std::runtime_error(path + ": cannot create folder " + parent.string() + ": " +
                                     ec.message());
    }

    const std::string tmp = TemporaryPathFor(path);
    auto removeTmp = [&tmp] {
        std::error_code ignored;  // best effort: the original error is the one worth reporting
        fs::remove(tmp, ignored);
    };

    try {
        writer(tmp);
    } catch (...) {
        removeTmp();
        throw;
    }

    std::error_code ec;
    if (!fs::is_regular_file(tmp, ec)) {
        removeTmp();
        throw std::runtime_error(path + ": writer produced no file at " + tmp);
    }
    // rename(2) within one folder replaces the target atomically: readers see the old file
    // or the new one, never a mix.
    fs::rename(tmp, path, ec);
    if (ec) {
        removeTmp();
        throw std::runtime_error(path + ": cannot rename " + tmp + " into place: " + ec.message());
    }
}

}  // namespace aperture
