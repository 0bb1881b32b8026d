#include "tracer/viewer/script.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace aperture::viewer {

namespace {

std::string Trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double Number(const std::string& word, const std::string& step) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0' || !std::isfinite(v)) {
        throw std::runtime_error("script step '" + step + "': '" + word + "' is not a number");
    }
    return v;
}

ScriptStep ParseStep(const std::string& step) {
    std::istringstream in(step);
    std::vector<std::string> words;
    for (std::string w; in >> w;)
        words.push_back(w);
    const std::string& verb = words[0];
    auto expect = [&](size_t n, const char* form) {
        if (words.size() != n + 1) {
            throw std::runtime_error("script step '" + step + "': expected '" + form + "'");
        }
    };
    using K = ScriptStep::Kind;
    ScriptStep s;
    if (verb == "wait") {
        expect(1, "wait SECONDS");
        s = {K::Wait, Number(words[1], step)};
        if (s.a < 0)
            throw std::runtime_error("script step '" + step + "': negative wait");
    } else if (verb == "wait-spp") {
        expect(1, "wait-spp N");
        s = {K::WaitSpp, Number(words[1], step)};
    } else if (verb == "wait-size") {
        expect(2, "wait-size W H");
        s = {K::WaitSize, Number(words[1], step), Number(words[2], step)};
    } else if (verb == "key") {
        expect(1, "key CHAR");
        if (words[1].size() != 1) {
            throw std::runtime_error("script step '" + step + "': a key is one character");
        }
        s = {K::Key, 0, 0, words[1]};
    } else if (verb == "orbit" || verb == "pan") {
        expect(2, verb == "orbit" ? "orbit DX DY" : "pan DX DY");
        s = {verb == "orbit" ? K::Orbit : K::Pan, Number(words[1], step), Number(words[2], step)};
    } else if (verb == "zoom") {
        expect(1, "zoom STEPS");
        s = {K::Zoom, Number(words[1], step)};
    } else if (verb == "save" || verb == "capture") {
        expect(1, verb == "save" ? "save PATH" : "capture PATH");
        s = {verb == "save" ? K::Save : K::Capture, 0, 0, words[1]};
    } else if (verb == "quit") {
        expect(0, "quit");
        s = {K::Quit};
    } else {
        throw std::runtime_error(
            "script step '" + step + "': unknown command '" + verb +
            "' (wait, wait-spp, wait-size, key, orbit, pan, zoom, save, capture, quit)");
    }
    return s;
}

}  // namespace

std::vector<ScriptStep> ParseScript(const std::string& text) {
    std::vector<ScriptStep> steps;
    std::string current;
    auto flush = [&] {
        const std::string step = Trim(current);
        current.clear();
        if (!step.empty())
            steps.push_back(ParseStep(step));
    };
    bool comment = false;
    for (char c : text) {
        if (c == '\n')
            comment = false;
        if (c == ';' || c == '\n') {
            flush();
        } else if (c == '#') {
            comment = true;
        } else if (!comment) {
            current += c;
        }
    }
    flush();
    return steps;
}

std::optional<ScriptStep> ScriptPlayer::Next(double now, int64_t spp, int shownWidth,
                                             int shownHeight) {
    while (next_ < steps_.size()) {
        const ScriptStep& s = steps_[next_];
        if (s.kind == ScriptStep::Kind::Wait) {
            if (!waitStart_)
                waitStart_ = now;
            if (now - *waitStart_ < s.a)
                return std::nullopt;
            waitStart_.reset();
            ++next_;
        } else if (s.kind == ScriptStep::Kind::WaitSize) {
            if (shownWidth != int(s.a) || shownHeight != int(s.b))
                return std::nullopt;
            ++next_;
        } else if (s.kind == ScriptStep::Kind::WaitSpp) {
            if (double(spp) < s.a)
                return std::nullopt;
            ++next_;
        } else {
            return steps_[next_++];
        }
    }
    return std::nullopt;
}

bool ScriptPlayer::WaitingForSamples() const {
    return next_ < steps_.size() && steps_[next_].kind == ScriptStep::Kind::WaitSpp;
}

}  // namespace aperture::viewer
