// Progress of a render on the console, pbrt-style: one line redrawn in place on a
// terminal, occasional plain lines when stderr goes to a log file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace aperture {

/// "12s", "4m05s", "1h02m"; under 10 s with one decimal ("3.2s").
std::string FormatDuration(double seconds);

/// "812 samples/s", "4.9 K samples/s", "4.9 M samples/s", "1.2 G samples/s".
std::string FormatSampleRate(double samplesPerSecond);

/// Not thread-safe: call it from the thread that drives the render loop.
class ProgressReporter {
public:
    using Clock = std::function<double()>;  // seconds, monotonic; tests pass a fake

    static constexpr double kPlainInterval = 5.0;     // log files: a line every 5 s at most
    static constexpr double kTerminalInterval = 0.1;  // terminals: redraw at most 10x a second
    static constexpr int kBarWidth = 30;

    /// totalSpp: the spp target, or 0 when only the time limit bounds the render.
    /// timeLimitSeconds: 0 for none. Whichever bound ends first drives the bar and ETA.
    /// The terminal decision is isatty(fileno(stream)); `now` defaults to steady_clock.
    ProgressReporter(std::string title, int64_t totalSpp, double timeLimitSeconds = 0.0,
                     std::FILE* stream = stderr, bool quiet = false, Clock now = {});
    ~ProgressReporter();
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;

    /// Records progress and redraws if the throttle interval has passed (the first call
    /// and the call reaching totalSpp always draw).
    void Update(int64_t sppDone, double samplesPerSecond);

    /// Prints the final line (elapsed time instead of ETA, or "interrupted after" it when the
    /// render was stopped) and a newline. Idempotent.
    void Done(bool interrupted = false);

    /// A line of its own (a note, a warning) that leaves the bar intact: on a terminal the bar
    /// is blanked, the text printed and the bar drawn again below it.
    void Note(const std::string& text);

    /// The rendering time at the rate so far, by the bound that ends first; nullopt until a
    /// sample is done (or with no bound).
    std::optional<double> EstimatedTotalSeconds() const;

    /// Overrides the isatty() decision, for tests and for callers that know better.
    void SetTerminal(bool terminal) { terminal_ = terminal; }
    bool IsTerminal() const { return terminal_; }

    /// The text of one line (no \r or \n) for the given state.
    std::string FormatLine(int64_t sppDone, double samplesPerSecond, double elapsed,
                           bool final) const;

private:
    void Draw(bool final);

    std::string title_;
    int64_t totalSpp_;
    double timeLimit_;
    std::FILE* stream_;
    bool quiet_;
    Clock now_;
    bool terminal_ = false;

    double start_ = 0.0;
    double lastDraw_ = 0.0;
    bool drawn_ = false;
    bool done_ = false;
    bool interrupted_ = false;
    size_t lastLength_ = 0;  // of the line on screen, to blank a longer previous one
    int64_t spp_ = 0;
    double rate_ = 0.0;
};

}  // namespace aperture
