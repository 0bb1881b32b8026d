// `aperture convert` end to end: options, exit codes, parser errors, atomic output.
#include "apps/convert_command.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/options.h"
#include "tracer/util/test_folder.h"

namespace fs = std::filesystem;

namespace aperture {
namespace {

TEST(ConvertOptions, ParsesEveryFlag) {
    const ConvertCommandOptions o =
        ParseConvertOptions({"s.txt", "--to", "pov", "-o", "s.pov", "--frame", "2", "--res",
                             "64x32", "--spp", "9", "--max-depth", "3", "--mode", "direct",
                             "--light-samples", "5", "--radiosity", "200,0.5,0.05"});
    EXPECT_EQ(o.scene, "s.txt");
    EXPECT_EQ(o.to, "pov");
    EXPECT_EQ(o.convert.frame, 2);
    EXPECT_EQ(*o.convert.width, 64);
    EXPECT_EQ(*o.convert.height, 32);
    EXPECT_EQ(*o.convert.spp, 9);
    EXPECT_EQ(o.convert.maxDepth, 3u);
    EXPECT_EQ(o.convert.povMode, PovMode::Direct);
    EXPECT_EQ(o.convert.lightSamples, 5);
    EXPECT_EQ(o.convert.radiosityCount, 200);
    EXPECT_DOUBLE_EQ(o.convert.radiosityPretraceEnd, 0.05);
    EXPECT_EQ(o.convert.povQuality, PovQuality::Preview);  // the default
}

TEST(ConvertOptions, QualityPresetsAndExplicitOverrides) {
    const ConvertCommandOptions preview = ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x"});
    EXPECT_EQ(preview.convert.povQuality, PovQuality::Preview);
    EXPECT_EQ(preview.convert.lightSamples, 3);
    EXPECT_EQ(preview.convert.radiosityCount, 60);
    const ConvertCommandOptions reference = ParseConvertOptions(
        {"s.txt", "--light-samples", "7", "--to", "pov", "-o", "x", "--quality", "reference"});
    EXPECT_EQ(reference.convert.povQuality, PovQuality::Reference);
    EXPECT_EQ(reference.convert.lightSamples, 7);  // explicit, although before --quality
    EXPECT_EQ(reference.convert.radiosityCount, 1600);
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x", "--quality", "fast"}),
                 UsageError);
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x", "--quality"}), UsageError);
    EXPECT_THROW(
        ParseConvertOptions({"s.txt", "--to", "mitsuba", "-o", "x", "--quality", "preview"}),
        UsageError);
}

TEST(ConvertOptions, RejectsWhatMakesNoSense) {
    EXPECT_THROW(ParseConvertOptions({"s.txt", "-o", "x"}), UsageError);  // no --to
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pbrt", "-o", "x"}),
                 UsageError);                                                 // unknown target
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov"}), UsageError);  // no -o
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "mitsuba", "-o", "x", "--mode", "gi"}),
                 UsageError);
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x", "--res", "64"}),
                 UsageError);
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x", "--radiosity", "1,2"}),
                 UsageError);
    EXPECT_THROW(ParseConvertOptions({"s.txt", "--to", "pov", "-o", "x", "--max-depth", "65"}),
                 UsageError);
}

class ConvertCli : public ::testing::Test {
protected:
    void SetUp() override { dir_ = testing::FreshTestFolder("aperture_convert_"); }
    void TearDown() override { fs::remove_all(dir_); }

    int Run(const std::string& args, std::string* err = nullptr) {
        const std::string errPath = (dir_ / "stderr.txt").string();
        const std::string cmd = "cd '" + dir_.string() + "' && '" APERTURE_BINARY "' convert " +
                                args + " > /dev/null 2> '" + errPath + "'";
        const int raw = std::system(cmd.c_str());
        if (err) {
            std::stringstream s;
            s << std::ifstream(errPath).rdbuf();
            *err = s.str();
        }
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }

    fs::path dir_;
};

const std::string kSample = std::string(APERTURE_SOURCE_DIR) + "/scenes/sampleScene.txt";

TEST_F(ConvertCli, WritesPovAndMitsuba) {
    EXPECT_EQ(Run("'" + kSample + "' --to pov -o out/s.pov --res 40x30 --quiet"), 0);
    std::stringstream pov;
    pov << std::ifstream(dir_ / "out/s.pov").rdbuf();
    EXPECT_NE(pov.str().find("#version 3.7;"), std::string::npos);
    EXPECT_NE(pov.str().find("+W40 +H30"), std::string::npos);
    EXPECT_EQ(Run("'" + kSample + "' --to mitsuba -o s.xml --spp 7 --quiet"), 0);
    std::stringstream xml;
    xml << std::ifstream(dir_ / "s.xml").rdbuf();
    // --spp is the default of the XML's $spp parameter (mitsuba -D spp=N overrides it).
    EXPECT_NE(xml.str().find("<default name=\"spp\" value=\"7\"/>"), std::string::npos);
    EXPECT_NE(xml.str().find("<integer name=\"sample_count\" value=\"$spp\"/>"), std::string::npos);
}

TEST_F(ConvertCli, SceneErrorsNameLineAndColumnAndWriteNothing) {
    // `1..5` has no single reading: an error even without --strict.
    std::ofstream(dir_ / "bad.txt") << "MATERIAL 0\nRGB 1 1..5 1\n";
    std::string err;
    EXPECT_EQ(Run("bad.txt --to pov -o bad.pov", &err), 1);
    EXPECT_NE(err.find("bad.txt:2:7: error:"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "bad.pov"));
}

TEST_F(ConvertCli, AnyEditionToCis2014RoundTrips) {
    const std::string json = APERTURE_SOURCE_DIR "/scenes/editions/cornell.json";
    std::string err;
    EXPECT_EQ(Run("'" + json + "' --to cis2014 -o c.txt", &err), 0) << err;
    EXPECT_NE(err.find("note: a .json file name: the JSON edition (2024 on)"), std::string::npos)
        << err;
    EXPECT_EQ(Run("c.txt --to cis2014 -o again.txt --quiet", &err), 0) << err;
    std::stringstream first, second;
    first << std::ifstream(dir_ / "c.txt").rdbuf();
    second << std::ifstream(dir_ / "again.txt").rdbuf();
    // The same model writes the same text; only the header line names the source.
    const auto body = [](const std::string& s) { return s.substr(s.find('\n')); };
    EXPECT_EQ(body(first.str()), body(second.str()));
    EXPECT_NE(first.str().find("MATERIAL 4\nRGB         0.98 0.98 0.98"), std::string::npos)
        << first.str();
    EXPECT_EQ(Run("'" + json + "' --to cis2014 -o c.txt --edition 2031", &err), 2);
    EXPECT_NE(err.find("--edition expects 2013, 2014, 2015"), std::string::npos) << err;
    EXPECT_EQ(Run("'" + json + "' --to cis2014 -o c.txt --mode direct", &err), 2);
}

TEST_F(ConvertCli, JsonScenesWithMeshesConvertToPovRay) {
    const std::string json = APERTURE_SOURCE_DIR "/scenes/editions/students.json";
    std::string err;
    EXPECT_EQ(Run("'" + json + "' --to pov -o s.pov --res 40x30", &err), 0) << err;
    std::stringstream pov;
    pov << std::ifstream(dir_ / "s.pov").rdbuf();
    EXPECT_NE(pov.str().find("mesh2 {"), std::string::npos);  // the gem, found and loaded
}

TEST_F(ConvertCli, FrameOutOfRangeFailsAndWritesNothing) {
    std::string err;
    EXPECT_EQ(Run("'" + kSample + "' --to pov -o s.pov --frame 3", &err), 1);
    EXPECT_NE(err.find("--frame 3 is out of range"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "s.pov"));
}

TEST_F(ConvertCli, UsageErrorsExitTwo) {
    std::string err;
    EXPECT_EQ(Run("'" + kSample + "' --to mitsuba -o s.xml --mode direct", &err), 2);
    EXPECT_NE(err.find("see 'aperture convert --help'"), std::string::npos) << err;
    EXPECT_EQ(Run("--help"), 0);
}

}  // namespace
}  // namespace aperture
