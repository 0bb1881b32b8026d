// Scenes for the converter tests, written with the format's keys so the tests go through
// the tracer's parser, as the converters' users do.
#pragma once

#include <string>

#include "tracer/scene/parser.h"

namespace aperture::converter_test {

/// A MATERIAL block; `extra` lines override nothing, the arguments set every key.
inline std::string MaterialBlock(int id, const std::string& rgb, float refl, float refr, float ior,
                                 float emittance, float specEx = 0.0f,
                                 const std::string& specRgb = "1 1 1",
                                 const std::string& abs = "0 0 0", float scatter = 0.0f,
                                 float rsct = 0.0f) {
    return "MATERIAL " + std::to_string(id) + "\nRGB " + rgb + "\nSPECEX " +
           std::to_string(specEx) + "\nSPECRGB " + specRgb + "\nREFL " + std::to_string(refl) +
           "\nREFR " + std::to_string(refr) + "\nREFRIOR " + std::to_string(ior) + "\nSCATTER " +
           std::to_string(scatter) + "\nABSCOEFF " + abs + "\nRSCTCOEFF " + std::to_string(rsct) +
           "\nEMITTANCE " + std::to_string(emittance) + "\n\n";
}

inline std::string ObjectBlock(int id, const std::string& type, int material,
                               const std::string& trans, const std::string& rot,
                               const std::string& scale) {
    return "OBJECT " + std::to_string(id) + "\n" + type + "\nmaterial " + std::to_string(material) +
           "\nframe 0\nTRANS " + trans + "\nROTAT " + rot + "\nSCALE " + scale + "\n\n";
}

inline std::string CameraBlock(const std::string& frames, const std::string& res = "64 48") {
    return "CAMERA\nRES " + res + "\nFOVY 25\nITERATIONS 16\nFILE out.png\n" + frames + "\n";
}

inline const std::string kFrame0 = "frame 0\nEYE 0 4.5 12\nVIEW 0 0 -1\nUP 0 1 0\n";

inline Scene ParseText(const std::string& text) {
    return ParseSceneText(text, "t.txt", "");
}

/// Number of non-overlapping occurrences of `needle`.
inline int Count(const std::string& hay, const std::string& needle) {
    int n = 0;
    for (size_t at = hay.find(needle); at != std::string::npos;
         at = hay.find(needle, at + needle.size()))
        ++n;
    return n;
}

}  // namespace aperture::converter_test
