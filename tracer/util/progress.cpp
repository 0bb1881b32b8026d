#include "tracer/util/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace aperture {

std::string FormatDuration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0)
        seconds = 0.0;
    char buf[32];
    if (seconds < 10.0) {
        std::snprintf(buf, sizeof(buf), "%.1fs", seconds);
    } else if (seconds < 60.0) {
        std::snprintf(buf, sizeof(buf), "%.0fs", std::floor(seconds));
    } else if (seconds < 3600.0) {
        const long s = static_cast<long>(seconds);
        std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
    } else {
        const long m = static_cast<long>(seconds / 60.0);
        std::snprintf(buf, sizeof(buf), "%ldh%02ldm", m / 60, m % 60);
    }
    return buf;
}

std::string FormatSampleRate(double r) {
    if (!std::isfinite(r) || r < 0.0)
        r = 0.0;
    char buf[48];
    if (r < 1e3)
        std::snprintf(buf, sizeof(buf), "%.0f samples/s", r);
    else if (r < 1e6)
        std::snprintf(buf, sizeof(buf), "%.1f K samples/s", r / 1e3);
    else if (r < 1e9)
        std::snprintf(buf, sizeof(buf), "%.1f M samples/s", r / 1e6);
    else
        std::snprintf(buf, sizeof(buf), "%.1f G samples/s", r / 1e9);
    return buf;
}

ProgressReporter::ProgressReporter(std::string title, int64_t totalSpp, double timeLimitSeconds,
                                   std::FILE* stream, bool quiet, Clock now)
    : title_(std::move(title)),
      totalSpp_(std::max<int64_t>(totalSpp, 0)),
      timeLimit_(timeLimitSeconds > 0.0 ? timeLimitSeconds : 0.0),
      stream_(stream),
      quiet_(quiet || stream == nullptr),
      now_(std::move(now)) {
    if (!now_) {
        now_ = [] {
            return std::chrono::duration<double>(
                       std::chrono::steady_clock::now().time_since_epoch())
                .count();
        };
    }
    if (!quiet_) {
        const int fd = ::fileno(stream_);
        terminal_ = fd >= 0 && ::isatty(fd);
    }
    start_ = now_();
}

ProgressReporter::~ProgressReporter() {
    // No final "done" line here: being destroyed without Done() usually means an error is
    // unwinding. Just end the in-place line so the error message starts on its own line.
    if (!done_ && !quiet_ && terminal_ && drawn_) {
        std::fputc('\n', stream_);
        std::fflush(stream_);
    }
}

std::string ProgressReporter::FormatLine(int64_t spp, double rate, double elapsed,
                                         bool final) const {
    // Each bound that is set gives a fraction done and a time left; the one that ends
    // first is the one the render will stop at.
    std::optional<double> fraction, eta;
    auto consider = [&](double f, std::optional<double> left) {
        fraction = std::max(fraction.value_or(0.0), f);
        if (left)
            eta = std::min(eta.value_or(*left), *left);
    };
    if (totalSpp_ > 0) {
        consider(static_cast<double>(spp) / static_cast<double>(totalSpp_),
                 spp > 0 ? std::optional<double>(elapsed * static_cast<double>(totalSpp_ - spp) /
                                                 static_cast<double>(spp))
                         : std::nullopt);
    }
    if (timeLimit_ > 0.0)
        consider(elapsed / timeLimit_, std::max(0.0, timeLimit_ - elapsed));

    std::string line = title_;
    if (fraction) {
        const double f = std::clamp(*fraction, 0.0, 1.0);
        const int filled = std::min(kBarWidth, static_cast<int>(f * kBarWidth));
        std::string bar(static_cast<size_t>(filled), '=');
        if (filled < kBarWidth)
            bar += '>';
        bar.resize(kBarWidth, ' ');
        line.append(" [").append(bar).append("] ");
        line.append(std::to_string(static_cast<int>(f * 100.0))).append("%");
    }
    // Appended piece by piece: "literal" + std::string trips GCC 12's -Wrestrict (PR105329).
    line.append(" ").append(std::to_string(spp));
    if (totalSpp_ > 0)
        line.append("/").append(std::to_string(totalSpp_));
    line.append(" spp");
    if (rate > 0.0 && std::isfinite(rate))
        line.append("  ").append(FormatSampleRate(rate));
    if (final)
        line.append(interrupted_ ? "  interrupted after " : "  done in ")
            .append(FormatDuration(elapsed));
    else if (eta)
        line.append("  ETA ").append(FormatDuration(*eta));
    else
        line.append("  ETA --");
    return line;
}

void ProgressReporter::Draw(bool final) {
    const double t = now_();
    const std::string line = FormatLine(spp_, rate_, t - start_, final);
    if (terminal_) {
        std::string out = "\r" + line;
        if (line.size() < lastLength_)
            out.append(lastLength_ - line.size(), ' ');
        if (final)
            out += '\n';
        std::fputs(out.c_str(), stream_);
        lastLength_ = line.size();
    } else {
        std::fputs((line + "\n").c_str(), stream_);
    }
    std::fflush(stream_);
    lastDraw_ = t;
    drawn_ = true;
}

void ProgressReporter::Update(int64_t sppDone, double samplesPerSecond) {
    if (done_)
        return;
    spp_ = sppDone;  // kept when quiet too: EstimatedTotalSeconds reads it
    rate_ = samplesPerSecond;
    if (quiet_)
        return;
    const double interval = terminal_ ? kTerminalInterval : kPlainInterval;
    const bool reachedEnd = totalSpp_ > 0 && sppDone >= totalSpp_;
    // The end is left to Done() in plain mode, so a log gets one final line, not two.
    if (!drawn_ || now_() - lastDraw_ >= interval || (reachedEnd && terminal_))
        Draw(false);
}

void ProgressReporter::Done(bool interrupted) {
    if (done_)
        return;
    done_ = true;
    interrupted_ = interrupted;
    if (quiet_)
        return;
    Draw(true);
}

void ProgressReporter::Note(const std::string& text) {
    if (terminal_ && drawn_ && !done_) {
        // Blank the bar, print the note in its place, and draw the bar again under it.
        std::fprintf(stream_, "\r%s\r%s\n", std::string(lastLength_, ' ').c_str(), text.c_str());
        lastLength_ = 0;
        Draw(false);
        return;
    }
    std::fprintf(stream_, "%s\n", text.c_str());
    std::fflush(stream_);
}

std::optional<double> ProgressReporter::EstimatedTotalSeconds() const {
    const double elapsed = now_() - start_;
    std::optional<double> total;
    if (totalSpp_ > 0 && spp_ > 0)
        total = elapsed * double(totalSpp_) / double(spp_);
    if (timeLimit_ > 0.0)
        total = std::min(total.value_or(timeLimit_), timeLimit_);
    return total;
}

}  // namespace aperture
