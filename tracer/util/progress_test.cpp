#include "tracer/util/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace aperture {
namespace {

// Captures what the reporter writes; a memory stream has no fd, so it is "not a terminal".
class Capture {
public:
    Capture() { stream_ = open_memstream(&buf_, &size_); }
    ~Capture() {
        std::fclose(stream_);
        std::free(buf_);
    }
    std::FILE* stream() { return stream_; }
    // Everything written since the last call.
    std::string Take() {
        std::fflush(stream_);
        std::string all(buf_, size_);
        std::string fresh = all.substr(taken_);
        taken_ = all.size();
        return fresh;
    }

private:
    std::FILE* stream_ = nullptr;
    char* buf_ = nullptr;
    size_t size_ = 0;
    size_t taken_ = 0;
};

struct FakeClock {
    double t = 100.0;  // not zero, so a reporter mixing up absolute and elapsed time shows
    ProgressReporter::Clock Fn() {
        return [this] { return t; };
    }
};

const std::string kEmpty30(30, ' ');

TEST(ProgressReporter, PlainLinesAreThrottledToFiveSeconds) {
    Capture out;
    FakeClock clock;
    ProgressReporter p("Rendering", 5000, 0.0, out.stream(), false, clock.Fn());
    EXPECT_FALSE(p.IsTerminal());

    clock.t = 101.0;
    p.Update(123, 4.9e6);  // first update always prints; ETA = 1 s * 4877 / 123 = 39.65 s
    EXPECT_EQ(out.Take(), "Rendering [>" + std::string(29, ' ') +
                              "] 2% 123/5000 spp  4.9 M samples/s  ETA 39s\n");
    clock.t = 103.0;
    p.Update(300, 4.9e6);
    clock.t = 105.99;
    p.Update(600, 4.9e6);
    EXPECT_EQ(out.Take(), "") << "within 5 s of the last line";

    clock.t = 106.0;
    p.Update(2500, 5.0e6);  // 50%: 15 of 30; ETA 6 s * 2500 / 2500
    EXPECT_EQ(out.Take(), "Rendering [===============>" + std::string(14, ' ') +
                              "] 50% 2500/5000 spp  5.0 M samples/s  ETA 6.0s\n");

    clock.t = 108.0;
    p.Update(5000, 5.0e6);  // the end is left to Done() in a log
    EXPECT_EQ(out.Take(), "");
    clock.t = 112.5;
    p.Done();
    EXPECT_EQ(out.Take(), "Rendering [" + std::string(30, '=') +
                              "] 100% 5000/5000 spp  5.0 M samples/s  done in 12s\n");
    p.Done();
    p.Update(5000, 1.0);
    EXPECT_EQ(out.Take(), "") << "nothing after Done";
}

TEST(ProgressReporter, TerminalRedrawsInPlaceAndBlanksLeftovers) {
    Capture out;
    FakeClock clock;
    ProgressReporter p("R", 1000, 40.0, out.stream(), false, clock.Fn());
    p.SetTerminal(true);

    clock.t = 110.0;
    // Time bound ends first: 10 of 40 s is 25% (7 of 30 cells); ETA min(90 s by spp, 30 s).
    p.Update(100, 2.5e4);
    const std::string first =
        "R [=======>" + std::string(22, ' ') + "] 25% 100/1000 spp  25.0 K samples/s  ETA 30s";
    EXPECT_EQ(out.Take(), "\r" + first);

    clock.t = 110.05;
    p.Update(101, 2.5e4);
    EXPECT_EQ(out.Take(), "") << "terminal redraws at most every 0.1 s";

    clock.t = 130.0;
    // Spp bound ends first now: 900/1000 = 90% (27 cells); ETA 30 s * 100 / 900 = 3.3 s.
    p.Update(900, 500.0);
    const std::string second =
        "R [===========================>  ] 90% 900/1000 spp  500 samples/s  ETA 3.3s";
    ASSERT_LT(second.size(), first.size());
    EXPECT_EQ(out.Take(), "\r" + second + std::string(first.size() - second.size(), ' '));

    clock.t = 130.01;
    p.Update(1000, 500.0);  // reaching the target always draws
    EXPECT_EQ(out.Take().substr(0, 40), "\rR [" + std::string(30, '=') + "] 100%");

    clock.t = 133.0;
    p.Done();
    const std::string done = out.Take();
    EXPECT_EQ(done.front(), '\r');
    EXPECT_EQ(done.back(), '\n');
    EXPECT_NE(done.find("done in 33s"), std::string::npos) << done;
}

TEST(ProgressReporter, TimeLimitOnly) {
    Capture out;
    FakeClock clock;
    ProgressReporter p("Rendering", 0, 100.0, out.stream(), false, clock.Fn());
    clock.t = 150.0;
    p.Update(7, 812.0);
    EXPECT_EQ(out.Take(), "Rendering [===============>" + std::string(14, ' ') +
                              "] 50% 7 spp  812 samples/s  ETA 50s\n");
}

TEST(ProgressReporter, NoBoundHasNoBar) {
    Capture out;
    FakeClock clock;
    ProgressReporter p("Rendering", 0, 0.0, out.stream(), false, clock.Fn());
    clock.t = 101.0;
    p.Update(3, 0.0);
    EXPECT_EQ(out.Take(), "Rendering 3 spp  ETA --\n");
}

TEST(ProgressReporter, QuietPrintsNothing) {
    Capture out;
    FakeClock clock;
    {
        ProgressReporter p("Rendering", 10, 0.0, out.stream(), true, clock.Fn());
        p.SetTerminal(true);
        p.Update(1, 1e6);
        clock.t = 200.0;
        p.Update(10, 1e6);
        p.Done();
    }
    EXPECT_EQ(out.Take(), "");
}

TEST(ProgressReporter, DestroyedWithoutDoneEndsTheTerminalLine) {
    Capture out;
    FakeClock clock;
    {
        ProgressReporter p("R", 10, 0.0, out.stream(), false, clock.Fn());
        p.SetTerminal(true);
        p.Update(1, 0.0);
        out.Take();
    }
    EXPECT_EQ(out.Take(), "\n");
}

// Ctrl-C's final line says so, instead of "done" at a few percent.
TEST(ProgressReporter, AnInterruptedRenderSaysSo) {
    Capture out;
    FakeClock clock;
    ProgressReporter p("frame 0", 5000, 0.0, out.stream(), false, clock.Fn());
    clock.t = 101.0;
    p.Update(50, 1e6);
    out.Take();
    clock.t = 108.0;
    p.Done(true);
    EXPECT_EQ(out.Take(), "frame 0 [>" + std::string(29, ' ') +
                              "] 1% 50/5000 spp  1.0 M samples/s  interrupted after 8.0s\n");
}

// The estimate a long render announces: the spp bound at the rate so far, or the time limit
// when that ends first.
TEST(ProgressReporter, EstimatesTheWholeRenderFromTheRateSoFar) {
    Capture out;
    FakeClock clock;
    ProgressReporter bySpp("r", 5000, 0.0, out.stream(), true, clock.Fn());
    EXPECT_FALSE(bySpp.EstimatedTotalSeconds().has_value());
    clock.t = 102.0;
    bySpp.Update(10, 0.0);
    EXPECT_DOUBLE_EQ(*bySpp.EstimatedTotalSeconds(), 1000.0);  // 2 s per 10 spp, 5000 spp
    ProgressReporter limited("r", 5000, 30.0, out.stream(), true, clock.Fn());
    clock.t = 104.0;
    limited.Update(10, 0.0);
    EXPECT_DOUBLE_EQ(*limited.EstimatedTotalSeconds(), 30.0);
    bySpp.Note("note: long");
    EXPECT_EQ(out.Take(), "note: long\n");  // quiet hides the bar, not notes
}

TEST(FormatDuration, Units) {
    EXPECT_EQ(FormatDuration(0.0), "0.0s");
    EXPECT_EQ(FormatDuration(3.25), "3.2s");
    EXPECT_EQ(FormatDuration(12.9), "12s");
    EXPECT_EQ(FormatDuration(245.0), "4m05s");
    EXPECT_EQ(FormatDuration(3725.0), "1h02m");
    EXPECT_EQ(FormatDuration(-1.0), "0.0s");
}

TEST(FormatSampleRate, Units) {
    EXPECT_EQ(FormatSampleRate(812.0), "812 samples/s");
    EXPECT_EQ(FormatSampleRate(4.94e3), "4.9 K samples/s");
    EXPECT_EQ(FormatSampleRate(4.9e6), "4.9 M samples/s");
    EXPECT_EQ(FormatSampleRate(1.25e9), "1.2 G samples/s");
}

}  // namespace
}  // namespace aperture
