// Small scenes in the 2014 format for the renderer's tests, built as text so each test shows
// exactly what it renders.
#pragma once

#include <string>

namespace aperture::testing {

/// A MATERIAL block with the given values (all ten keys).
std::string MaterialBlock(int id, const std::string& rgb, float refl, float refr, float ior,
                          float emittance, float specEx = 0.0f,
                          const std::string& specRgb = "1 1 1");

/// A CAMERA block with one frame.
std::string CameraBlock(int res, float fovy, const std::string& eye, const std::string& view,
                        int iterations = 16);

/// An OBJECT block with one frame.
std::string ObjectBlock(int id, const std::string& type, int material, const std::string& trans,
                        const std::string& rotat, const std::string& scale);

}  // namespace aperture::testing
