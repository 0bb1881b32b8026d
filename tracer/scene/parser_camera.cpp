// The CAMERA block of the text editions. 2014: RES, FOVY, ITERATIONS, FILE, then `frame N`
// keyframes of EYE, VIEW and UP. 2015 adds DEPTH and drops the frames (EYE, VIEW and UP follow
// the counted lines directly); 2016 on aims at a LOOKAT point instead of along VIEW.
#include <cmath>

#include "tracer/scene/scene_parser.h"

namespace aperture {
namespace {

// Depth-of-field spellings of two or more forks of the later editions (docs/scene-editions.md):
// read with a note naming Aperture's key. (The 2014 forks' spellings, APERTURE, FOCAL and
// the rest, meant different things in different forks and stay warnings.)
bool IsFocusDistanceSpelling(std::string_view key) {
    return key == "FOCALDIST" || key == "FOCAL_DISTANCE" || key == "FOCALDISTANCE";
}
bool IsLensRadiusSpelling(std::string_view key) {
    return key == "LENSRADIUS" || key == "LENS_RADIUS";
}

}  // namespace

void SceneParser::ParseCamera(size_t begin, size_t end) {
    const Line& header = lines_[begin];
    if (cameraLine_ != 0)
        diag_.Error(header, header.Key(),
                    "second CAMERA block (the first is at line " + std::to_string(cameraLine_) +
                        "; a scene has one camera)");
    cameraLine_ = header.number;
    WarnExtraTokens(header, 1);
    Camera& camera = scene_.camera;
    camera.loc = diag_.Loc(header, header.Key());
    KeySet statics;
    std::vector<KeySet> frameKeys;
    std::vector<const Line*> frameHeaders;
    std::vector<glm::vec3> lookAts;  // per frame, when LOOKAT was given
    bool explicitFrames = false;
    float staticDof = 0.0f, staticAperture = 0.0f, staticLensRadius = 0.0f;
    const auto frameName = [&] {
        return explicitFrames ? FrameName(camera.frames.size() - 1, "CAMERA")
                              : std::string("CAMERA");
    };

    const auto closeFrame = [&] {
        if (frameHeaders.empty())
            return;
        const std::string name = frameName();
        KeySet& keys = frameKeys.back();
        CameraFrame& f = camera.frames.back();
        const bool hasView = keys.count("VIEW") > 0, hasLookAt = keys.count("LOOKAT") > 0;
        if (hasView && hasLookAt)
            diag_.Error(keys.at("LOOKAT").line, keys.at("LOOKAT").keyColumn,
                        "both VIEW and LOOKAT in " + name +
                            " (VIEW is a direction, LOOKAT a point: give one)");
        RequireKeys(keys, {"EYE"}, *frameHeaders.back(), name);
        if (!hasView && !hasLookAt)
            RequireKeys(keys, {edition_ == Edition::Cis2016 ? "LOOKAT" : "VIEW"},
                        *frameHeaders.back(), name);
        if (hasLookAt) {
            // The 2016 base: view = normalize(LOOKAT - EYE), so the image plane is 1 unit away.
            const glm::vec3 toward = lookAts.back() - f.eye;
            if (glm::length(toward) == 0.0f)
                diag_.Error(keys.at("LOOKAT").line, keys.at("LOOKAT").keyColumn,
                            "LOOKAT equals EYE in " + name + " (expected a point to look at)");
            f.view = glm::normalize(toward);
        }
        RequireKeys(keys, {"UP"}, *frameHeaders.back(), name);
        const KeyUse& up = keys.at("UP");
        // VIEW is known to be non-zero here; the basis needs cross(VIEW, UP) != 0.
        const float upLength = glm::length(f.up);
        if (upLength == 0.0f)
            diag_.Error(up.line, up.keyColumn,
                        "zero-length UP in " + name + " (expected a direction)");
        if (glm::length(glm::cross(glm::normalize(f.view), f.up / upLength)) < 1e-6f)
            diag_.Error(
                up.line, up.keyColumn,
                "UP is parallel to VIEW in " + name + " (expected an up direction not along VIEW)");
    };
    const auto openFrame = [&](const Line& line) {
        CameraFrame f;
        f.loc = diag_.Loc(line, line.Key());
        camera.frames.push_back(f);
        frameKeys.emplace_back();
        frameHeaders.push_back(&line);
        lookAts.emplace_back(0.0f);
    };

    for (size_t i = begin + 1; i < end; ++i) {
        const Line& line = lines_[i];
        const std::string_view key = line.Key().text;
        if (key == "frame") {
            if (!camera.frames.empty() && !explicitFrames)
                diag_.Error(line, line.Key(),
                            "frame line after EYE, VIEW, LOOKAT or UP in CAMERA (keyframes start "
                            "with 'frame 0')");
            explicitFrames = true;
            closeFrame();
            const int n = ReadInts(line, 1, "a frame number")[0];
            const int expected = int(camera.frames.size());
            if (n != expected)
                diag_.Error(line, line.tokens[1],
                            "frame " + std::to_string(n) +
                                " out of order in CAMERA (expected frame " +
                                std::to_string(expected) + ")");
            openFrame(line);
            continue;
        }
        const bool inFrame = !camera.frames.empty() && explicitFrames;
        const std::string block = inFrame ? frameName() : "CAMERA";
        if (key == "RES") {
            MarkSeen(statics, line, key, "CAMERA");
            const std::array<int, 2> res = ReadInts(line, 2, "2 integers");
            for (int k = 0; k < 2; ++k)
                if (res[k] <= 0)
                    diag_.Error(line, line.tokens[1 + k],
                                "non-positive RES value " + Quoted(line.tokens[1 + k].text) +
                                    " (expected a positive width and height in pixels)");
            camera.width = res[0];
            camera.height = res[1];
        } else if (key == "FOVY") {
            MarkSeen(statics, line, key, "CAMERA");
            camera.fovyDeg = ReadReal(line);
            if (!(camera.fovyDeg > 0.0f && camera.fovyDeg < 90.0f))
                diag_.Error(line, line.tokens[1],
                            "FOVY " + Quoted(line.tokens[1].text) +
                                " out of range (expected a vertical half-angle in degrees, "
                                "0 < FOVY < 90)");
        } else if (key == "ITERATIONS") {
            MarkSeen(statics, line, key, "CAMERA");
            camera.iterations = ReadInts(line, 1, "1 integer")[0];
            if (camera.iterations <= 0)
                diag_.Error(line, line.tokens[1],
                            "non-positive ITERATIONS " + Quoted(line.tokens[1].text) +
                                " (expected a positive number of samples per pixel)");
        } else if (key == "DEPTH" && !inFrame) {
            // 2015 on (also read in 2014 files, where a fork wrote it): bounces per path.
            MarkSeen(statics, line, key, "CAMERA");
            const std::optional<int> depth =
                line.tokens.size() > 1 ? ParseInt(line.tokens[1].text) : std::nullopt;
            const Token& at = line.tokens.size() > 1 ? line.tokens[1] : line.Key();
            if (!depth || *depth <= 0 || *depth > 64)
                diag_.Tolerate(line, at,
                               "DEPTH " + Quoted(line.tokens.size() > 1 ? at.text : "") +
                                   " is not a path depth (expected an integer from 1 to 64)",
                               "ignored (--max-depth decides)");
            else
                camera.maxDepth = *depth;
            WarnExtraTokens(line, 2);
        } else if (key == "FILE") {
            MarkSeen(statics, line, key, "CAMERA");
            if (line.tokens.size() < 2)
                diag_.Error(line, line.Key(), "missing value for FILE (expected a file name)");
            camera.file = std::string(line.tokens[1].text);
            WarnExtraTokens(line, 2);
        } else if (key == "EYE" || key == "VIEW" || key == "UP" || key == "LOOKAT") {
            if (camera.frames.empty()) {
                if (TextEditionHasFrames())
                    diag_.Error(line, line.Key(),
                                std::string(key) +
                                    " before the first frame of CAMERA (expected "
                                    "'frame 0' first)");
                openFrame(header);  // 2015 on: one camera, no frame lines
            }
            MarkSeen(frameKeys.back(), line, key, frameName());
            CameraFrame& f = camera.frames.back();
            const glm::vec3 v = ReadVec3(line);
            if (key == "EYE")
                f.eye = v;
            if (key == "UP")
                f.up = v;
            if (key == "LOOKAT")
                lookAts.back() = v;
            if (key == "VIEW") {
                if (glm::length(v) == 0.0f)
                    diag_.Error(
                        line, line.Key(),
                        "zero-length VIEW in " + frameName() + " (expected a view direction)");
                f.view = v;
            }
        } else if (IsFocusDistanceSpelling(key) || IsLensRadiusSpelling(key)) {
            const bool focus = IsFocusDistanceSpelling(key);
            MarkSeen(statics, line, focus ? "DOF" : "APERATURE", "CAMERA");
            const float v = ReadReal(line);
            if (v < 0.0f)
                diag_.Error(line, line.tokens[1],
                            "negative " + std::string(key) + " " + Quoted(line.tokens[1].text) +
                                " in CAMERA (expected a value >= 0; 0 = pinhole)");
            (focus ? staticDof : staticLensRadius) = v;
            diag_.Note(line.number, line.Key().column,
                       "read " + Quoted(key) +
                           (focus ? " as the focus distance (Aperture's DOF)"
                                  : " as the lens radius in world units (Aperture's APERATURE, "
                                    "converted to its units)"));
        } else if (key == "DOF" || key == "APERATURE") {
            // Per frame (pr15) or in the static part, where it serves every frame without its own.
            MarkSeen(inFrame ? frameKeys.back() : statics, line, key, block);
            const float v = ReadReal(line);
            if (v < 0.0f)
                diag_.Error(line, line.tokens[1],
                            "negative " + std::string(key) + " " + Quoted(line.tokens[1].text) +
                                " in " + block + " (expected a value >= 0; 0 = pinhole)");
            float& target =
                inFrame ? (key == "DOF" ? camera.frames.back().dof : camera.frames.back().aperture)
                        : (key == "DOF" ? staticDof : staticAperture);
            target = v;
        } else {
            IgnoreKey(line, block);
        }
    }
    closeFrame();
    RequireKeys(statics, {"RES", "FOVY", "ITERATIONS", "FILE"}, header, "CAMERA");
    if (camera.frames.empty())
        diag_.Error(header, header.Key(),
                    TextEditionHasFrames()
                        ? "CAMERA has no frames (expected 'frame 0' with EYE, VIEW and UP)"
                        : "CAMERA has no EYE (expected EYE, VIEW or LOOKAT, and UP)");
    for (size_t k = 0; k < camera.frames.size(); ++k) {
        if (!frameKeys[k].count("DOF"))
            camera.frames[k].dof = staticDof;
        if (!frameKeys[k].count("APERATURE"))
            camera.frames[k].aperture = staticAperture;
        // The model's aperture is in the format author's units (camera.cpp): lens radius =
        // 0.5 * APERATURE * |VIEW| * tan(FOVY) / RES_y.
        if (staticLensRadius > 0.0f && !frameKeys[k].count("APERATURE"))
            camera.frames[k].aperture =
                2.0f * staticLensRadius * float(camera.height) /
                (glm::length(camera.frames[k].view) * std::tan(glm::radians(camera.fovyDeg)));
    }
}

}  // namespace aperture
