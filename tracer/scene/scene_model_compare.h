// Test helper: two scene models compared field by field, every float by its bits, so "the
// same scene" means the same render. Where a scene was written (paths, source positions,
// warnings and notes) is not part of the model and is not compared.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "tracer/scene/scene.h"

namespace aperture::testing_util {

inline ::testing::AssertionResult SameBits(float a, float b, const std::string& what) {
    if (std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << ": " << a << " vs " << b;
}

inline ::testing::AssertionResult SameBits(const glm::vec3& a, const glm::vec3& b,
                                           const std::string& what) {
    for (int k = 0; k < 3; ++k)
        if (auto r = SameBits(a[k], b[k], what + "[" + std::to_string(k) + "]"); !r)
            return r;
    return ::testing::AssertionSuccess();
}

/// Adds a failure naming the first differing field of each kind.
inline void ExpectSameModel(const Scene& a, const Scene& b) {
    const Camera& ca = a.camera;
    const Camera& cb = b.camera;
    EXPECT_EQ(ca.width, cb.width);
    EXPECT_EQ(ca.height, cb.height);
    EXPECT_TRUE(SameBits(ca.fovyDeg, cb.fovyDeg, "FOVY"));
    EXPECT_EQ(ca.iterations, cb.iterations);
    EXPECT_EQ(ca.maxDepth, cb.maxDepth);
    EXPECT_EQ(ca.file, cb.file);
    ASSERT_EQ(ca.frames.size(), cb.frames.size());
    for (size_t f = 0; f < ca.frames.size(); ++f) {
        const std::string at = "camera frame " + std::to_string(f) + " ";
        EXPECT_TRUE(SameBits(ca.frames[f].eye, cb.frames[f].eye, at + "EYE"));
        EXPECT_TRUE(SameBits(ca.frames[f].view, cb.frames[f].view, at + "VIEW"));
        EXPECT_TRUE(SameBits(ca.frames[f].up, cb.frames[f].up, at + "UP"));
        EXPECT_TRUE(SameBits(ca.frames[f].dof, cb.frames[f].dof, at + "DOF"));
        EXPECT_TRUE(SameBits(ca.frames[f].aperture, cb.frames[f].aperture, at + "APERATURE"));
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t m = 0; m < a.materials.size(); ++m) {
        const Material& x = a.materials[m];
        const Material& y = b.materials[m];
        const std::string at = "MATERIAL " + std::to_string(m) + " ";
        EXPECT_TRUE(SameBits(x.rgb, y.rgb, at + "RGB"));
        EXPECT_TRUE(SameBits(x.specExponent, y.specExponent, at + "SPECEX"));
        EXPECT_TRUE(SameBits(x.specRgb, y.specRgb, at + "SPECRGB"));
        EXPECT_TRUE(SameBits(x.refl, y.refl, at + "REFL"));
        EXPECT_TRUE(SameBits(x.refr, y.refr, at + "REFR"));
        EXPECT_TRUE(SameBits(x.ior, y.ior, at + "REFRIOR"));
        EXPECT_TRUE(SameBits(x.scatter, y.scatter, at + "SCATTER"));
        EXPECT_TRUE(SameBits(x.absCoeff, y.absCoeff, at + "ABSCOEFF"));
        EXPECT_TRUE(SameBits(x.rsctCoeff, y.rsctCoeff, at + "RSCTCOEFF"));
        EXPECT_TRUE(SameBits(x.emittance, y.emittance, at + "EMITTANCE"));
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t o = 0; o < a.objects.size(); ++o) {
        const Object& x = a.objects[o];
        const Object& y = b.objects[o];
        const std::string at = "OBJECT " + std::to_string(o) + " ";
        EXPECT_EQ(x.type, y.type) << at;
        EXPECT_EQ(x.meshPath, y.meshPath) << at;
        EXPECT_EQ(x.material, y.material) << at;
        ASSERT_EQ(x.frames.size(), y.frames.size()) << at;
        for (size_t f = 0; f < x.frames.size(); ++f) {
            EXPECT_TRUE(SameBits(x.frames[f].translate, y.frames[f].translate, at + "TRANS"));
            EXPECT_TRUE(SameBits(x.frames[f].rotateDeg, y.frames[f].rotateDeg, at + "ROTAT"));
            EXPECT_TRUE(SameBits(x.frames[f].scale, y.frames[f].scale, at + "SCALE"));
        }
    }
}

}  // namespace aperture::testing_util
