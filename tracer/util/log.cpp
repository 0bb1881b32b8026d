#include "tracer/util/log.h"

#include <atomic>
#include <cstdio>

namespace aperture {

namespace {

std::atomic<bool> gQuiet{false};

// One fwrite per message: stderr is unbuffered, so building the line first keeps
// messages from different threads from interleaving mid-line.
void WriteLine(const std::string& line) {
    std::fwrite(line.data(), 1, line.size(), stderr);
}

}  // namespace

void SetQuiet(bool quiet) {
    gQuiet.store(quiet, std::memory_order_relaxed);
}

bool IsQuiet() {
    return gQuiet.load(std::memory_order_relaxed);
}

void Warning(const std::string& message) {
    WriteLine("warning: " + message + "\n");
}

void Info(const std::string& message) {
    if (!IsQuiet())
        WriteLine(message + "\n");
}

}  // namespace aperture
