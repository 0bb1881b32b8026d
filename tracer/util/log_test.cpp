#include "tracer/util/log.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

TEST(Log, QuietSilencesInfoButNotWarning) {
    ::testing::internal::CaptureStderr();
    SetQuiet(false);
    Info("hello");
    Warning("careful");
    SetQuiet(true);
    EXPECT_TRUE(IsQuiet());
    Info("hidden");
    Warning("still shown");
    SetQuiet(false);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(),
              "hello\nwarning: careful\nwarning: still shown\n");
}

}  // namespace
}  // namespace aperture
