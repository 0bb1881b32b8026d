// Scripted input for the viewer, so tests and recordings drive it without a keyboard:
// steps separated by ';' or newlines, '#' starts a comment.
//   wait SECONDS      wait-spp N        wait-size W H     key CHAR       orbit DX DY
//   pan DX DY         zoom STEPS        save PATH         capture PATH.ppm     quit
// `key` presses the same key a user would (see ViewerKeys in viewer.h); `save` writes the
// current image as `aperture render -o` would (linear EXR with variance, or sRGB PNG);
// `capture` writes the tone-mapped 8-bit image the window shows, as a binary PPM;
// `wait-size` waits until the window shows a W x H frame (after an outside resize).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aperture::viewer {

struct ScriptStep {
    enum class Kind { Wait, WaitSpp, WaitSize, Key, Orbit, Pan, Zoom, Save, Capture, Quit };
    Kind kind = Kind::Quit;
    double a = 0.0, b = 0.0;  // seconds, spp, a size, or pixel/scroll deltas
    std::string text;         // path, or the key's character
};

/// Throws std::runtime_error naming the bad step and its position.
std::vector<ScriptStep> ParseScript(const std::string& text);

/// Plays the steps against the viewer's clock and sample count.
class ScriptPlayer {
public:
    explicit ScriptPlayer(std::vector<ScriptStep> steps) : steps_(std::move(steps)) {}

    /// The next action step that is due at time `now` with `spp` samples accumulated and a
    /// frame of shownWidth x shownHeight on screen, or nothing while a wait is pending or
    /// the script is over. Call until it returns nothing.
    std::optional<ScriptStep> Next(double now, int64_t spp, int shownWidth = 0,
                                   int shownHeight = 0);
    bool Done() const { return next_ >= steps_.size(); }
    /// True while the script waits for samples: the viewer must keep rendering.
    bool WaitingForSamples() const;

private:
    std::vector<ScriptStep> steps_;
    size_t next_ = 0;
    std::optional<double> waitStart_;
};

}  // namespace aperture::viewer
