// End-to-end tests of the `aperture` binary: exit codes, messages, and what it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/cli_test_util.h"
#include "tracer/io/exr_io.h"

namespace fs = std::filesystem;

namespace {

using aperture::testing::CliRun;

class RenderCli : public ::testing::Test {
protected:
    void SetUp() override { dir_ = aperture::testing::FreshTestFolder("aperture_cli_"); }
    void TearDown() override { fs::remove_all(dir_); }

    std::string Write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }

    CliRun Aperture(const std::string& args) { return Shell("'" APERTURE_BINARY "' " + args); }

    // Runs a command line in the test's folder; stdout is dropped, stderr kept.
    CliRun Shell(const std::string& commandLine) {
        return aperture::testing::RunInFolder(dir_, commandLine);
    }

    size_t FileCount() {
        size_t n = 0;
        for (const auto& e : fs::directory_iterator(dir_))
            n += e.path().filename() != "stderr.txt" && e.path().filename() != "stdout.txt";
        return n;
    }

    fs::path dir_;
};

const char* kTinyScene =
    "MATERIAL 0\nRGB 0.5 0.5 0.5\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
    "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 0\n\n"
    "MATERIAL 1\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
    "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 5\n\n"
    "CAMERA\nRES 16 12\nFOVY 30\nITERATIONS 3\nFILE img.bmp\n"
    "frame 0\nEYE 0 0 6\nVIEW 0 0 -1\nUP 0 1 0\n"
    "frame 1\nEYE 0 1 6\nVIEW 0 0 -1\nUP 0 1 0\n\n"
    "OBJECT 0\nsphere\nmaterial 0\nframe 0\nTRANS 0 0 0\nROTAT 0 0 0\nSCALE 3 3 3\n\n"
    "OBJECT 1\ncube\nmaterial 1\nframe 0\nTRANS 0 4 0\nROTAT 0 0 0\nSCALE 2 0.2 2\n";

// Without -o the outputs are named after the scene file, in the working folder, .N for each
// frame of several; one frame's are just SCENE.exr and SCENE.png.
TEST_F(RenderCli, OutputsAreNamedAfterTheSceneFile) {
    Write("tiny.txt", kTinyScene);
    const CliRun all = Aperture("render tiny.txt --quiet --spp 1");
    ASSERT_EQ(all.status, 0) << all.err;
    for (const char* f : {"tiny.0.exr", "tiny.0.png", "tiny.1.exr", "tiny.1.png"})
        EXPECT_TRUE(fs::exists(dir_ / f)) << f;
    const CliRun one = Aperture("render tiny.txt --quiet --spp 1 --frame 1");
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_TRUE(fs::exists(dir_ / "tiny.exr"));
    EXPECT_TRUE(fs::exists(dir_ / "tiny.png"));
    EXPECT_FALSE(fs::exists(dir_ / "img.0.exr"));  // the scene's FILE only with --scene-output
    EXPECT_EQ(Aperture("render tiny.txt --scene-output -o x.exr").status, 2);
}

// --scene-output: the 2014 base code's names, the scene's FILE with .N.
TEST_F(RenderCli, RendersEveryFrameToTheScenesFileName) {
    Write("tiny.txt", kTinyScene);
    const CliRun r = Aperture("render tiny.txt --quiet --scene-output --stats stats.json");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* f :
         {"img.0.exr", "img.0.png", "img.1.exr", "img.1.png", "stats.0.json", "stats.1.json"}) {
        EXPECT_TRUE(fs::exists(dir_ / f)) << f;
    }
    const aperture::ExrImage exr = aperture::ReadExr((dir_ / "img.1.exr").string());
    EXPECT_EQ(exr.radiance.width, 16);
    EXPECT_EQ(exr.radiance.height, 12);
    ASSERT_TRUE(exr.variance.has_value());
    bool foundSpp = false;
    for (const auto& [key, value] : exr.metadata)
        foundSpp |= key == "aperture:spp" && value == "3";
    EXPECT_TRUE(foundSpp);
    std::ifstream stats(dir_ / "stats.0.json");
    std::stringstream s;
    s << stats.rdbuf();
    for (const char* key :
         {"\"seconds\"", "\"spp\": 3", "\"samples_per_second\"", "\"rays_per_second\"",
          "\"nonfinite_samples\": 0", "\"paths_alive_per_bounce\"", "\"device\""}) {
        EXPECT_NE(s.str().find(key), std::string::npos) << key << " in " << s.str();
    }
}

TEST_F(RenderCli, ExplicitOutputsAndOneFrame) {
    Write("tiny.txt", kTinyScene);
    const CliRun r =
        Aperture("render tiny.txt --quiet --frame 1 --spp 2 --res 8x8 -o out/a.exr -o b.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "out/a.exr"));
    EXPECT_TRUE(fs::exists(dir_ / "b.png"));
    EXPECT_EQ(aperture::ReadExr((dir_ / "out/a.exr").string()).radiance.width, 8);
}

// --dry-run: what the experiment runner calls up front. It checks what a render checks before
// it opens a device (a device that does not exist proves none is opened) and writes nothing.
TEST_F(RenderCli, DryRunChecksFlagsAndSceneAndWritesNothing) {
    Write("tiny.txt", kTinyScene);
    const CliRun ok = Shell(
        "(APERTURE_DEVICE=no-such-device '" APERTURE_BINARY
        "' render tiny.txt --dry-run --scene-output --stats s.json --integrator-impl wavefront "
        "--compaction scan > listing.txt)");
    ASSERT_EQ(ok.status, 0) << ok.err;
    std::ifstream listing(dir_ / "listing.txt");
    std::stringstream text;
    text << listing.rdbuf();
    EXPECT_EQ(text.str(),
              "would write img.0.exr\nwould write img.0.png\nwould write s.0.json\n"
              "would write img.1.exr\nwould write img.1.png\nwould write s.1.json\n");
    EXPECT_EQ(FileCount(), 2u);  // tiny.txt and the listing

    const CliRun combination =
        Aperture("render tiny.txt --dry-run --regenerate off --integrator-impl wavefront");
    EXPECT_EQ(combination.status, 2);
    EXPECT_NE(combination.err.find("--regenerate off does not work with --renderer wavefront"),
              std::string::npos)
        << combination.err;
    const CliRun frame = Aperture("render tiny.txt --dry-run --frame 7");
    EXPECT_EQ(frame.status, 1);
    EXPECT_NE(frame.err.find("--frame 7 is out of range"), std::string::npos) << frame.err;
    const CliRun missingObj = Aperture(
        "render " +
        Write("mesh.txt", std::string(kTinyScene) + "\nOBJECT 2\nnone.obj\nmaterial 0\nframe 0\n"
                                                    "TRANS 0 0 0\nROTAT 0 0 0\nSCALE 1 1 1\n") +
        " --dry-run");
    EXPECT_EQ(missingObj.status, 1);
    EXPECT_NE(missingObj.err.find("none.obj"), std::string::npos) << missingObj.err;
    EXPECT_EQ(FileCount(), 3u);  // and mesh.txt: nothing written
}

// The viewer's dry run needs no display: the flags, the scene and its OBJ files, --frame.
TEST_F(RenderCli, ViewDryRunNeedsNoDisplay) {
    Write("tiny.txt", kTinyScene);
    const CliRun ok =
        Shell("env -u DISPLAY '" APERTURE_BINARY
              "' view tiny.txt --dry-run --integrator-impl wavefront --material-sort bin");
    EXPECT_EQ(ok.status, 0) << ok.err;
    const CliRun bad =
        Shell("env -u DISPLAY '" APERTURE_BINARY "' view tiny.txt --dry-run --compaction scan");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(
        bad.err.find("--compaction scan does not work with --renderer megakernel (the default)"),
        std::string::npos)
        << bad.err;
    EXPECT_NE(bad.err.find("see 'aperture view --help'"), std::string::npos) << bad.err;
}

// Every edition reaches the renderer through the one loader; the note names the edition.
TEST_F(RenderCli, DryRunReadsEveryEditionWithANote) {
    for (const char* name :
         {"cornell_2015.txt", "cornell_2016.txt", "cornell.json", "students.json"}) {
        const CliRun r = Aperture(std::string("render '" APERTURE_SOURCE_DIR "/scenes/editions/") +
                                  name + "' --dry-run");
        EXPECT_EQ(r.status, 0) << name << ": " << r.err;
        EXPECT_NE(r.err.find(std::string(name) + ": note: "), std::string::npos) << r.err;
    }
    const CliRun forced = Aperture("render '" APERTURE_SOURCE_DIR
                                   "/scenes/editions/cornell_2016.txt' --dry-run --edition 2014");
    EXPECT_EQ(forced.status, 1);  // a 2014 camera needs frame lines
    EXPECT_NE(forced.err.find("before the first frame of CAMERA"), std::string::npos) << forced.err;
    EXPECT_EQ(Aperture("render x.txt --edition 1999").status, 2);
}

// DEPTH (2015 on) is the max depth where --max-depth is not given, as ITERATIONS is the spp.
TEST_F(RenderCli, SceneDepthIsTheMaxDepthUnlessTheFlagIsGiven) {
    std::stringstream scene;
    scene << std::ifstream(APERTURE_SOURCE_DIR "/scenes/editions/cornell_2015.txt").rdbuf();
    std::string text = scene.str();
    const size_t at = text.find("DEPTH       8");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 13, "DEPTH       3");
    Write("depth.txt", text);
    for (const auto& [flags, depth] :
         {std::pair{std::string(""), 3}, std::pair{std::string("--max-depth 5"), 5}}) {
        const CliRun r =
            Aperture("render depth.txt --res 8x8 --spp 1 -o d.exr --stats d.json " + flags);
        ASSERT_EQ(r.status, 0) << r.err;
        std::stringstream json;
        json << std::ifstream(dir_ / "d.json").rdbuf();
        EXPECT_NE(json.str().find("\"max_depth\": " + std::to_string(depth) + ","),
                  std::string::npos)
            << flags << json.str();
        EXPECT_EQ(r.err.find("from the scene's DEPTH 3") != std::string::npos, flags.empty())
            << r.err;
    }
}

TEST_F(RenderCli, SceneErrorNamesLineAndColumnAndWritesNothing) {
    std::string text = kTinyScene;
    // `1..5` has no single reading: an error even without --strict (`1.5.5` is repaired).
    text.replace(text.find("TRANS 0 4 0"), 11, "TRANS 0 1..5 0");
    Write("bad.txt", text);
    const CliRun r = Aperture("render bad.txt -o x.exr");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bad.txt:51:9: error:"), std::string::npos) << r.err;
    EXPECT_EQ(FileCount(), 1u);  // only the scene itself
}

TEST_F(RenderCli, BadOutputExtensionFailsBeforeRendering) {
    Write("tiny.txt", kTinyScene);
    const CliRun r = Aperture("render tiny.txt -o picture.tiff");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(".tiff"), std::string::npos) << r.err;
    EXPECT_EQ(FileCount(), 1u);
}

TEST_F(RenderCli, UsageErrorsExitTwo) {
    EXPECT_EQ(Aperture("render").status, 2);
    EXPECT_EQ(Aperture("render x.txt --spp zero").status, 2);
    EXPECT_EQ(Aperture("frobnicate").status, 2);
}

// A mistake gets one line that names the fix and a pointer to the subcommand's help, never
// the whole usage text.
TEST_F(RenderCli, UsageErrorsAreOneLineWithTheNearestName) {
    const std::vector<std::pair<std::string, std::string>> mistakes = {
        {"render x.txt --sp 4",
         "aperture: error: unknown option '--sp' (did you mean --spp?)\n"
         "see 'aperture render --help'\n"},
        {"rendr x.txt",
         "aperture: error: unknown command 'rendr' (did you mean render?)\n"
         "see 'aperture --help'\n"},
        {"render x.txt --sampler sobl",
         "aperture: error: --sampler expects independent, stratified or sobol, got 'sobl' (did "
         "you mean sobol?)\nsee 'aperture render --help'\n"},
        {"convert x.txt --to mitsba -o x.xml",
         "aperture: error: --to expects pov, mitsuba or cis2014, got 'mitsba' (did you mean "
         "mitsuba?)\nsee 'aperture convert --help'\n"},
        {"view x.txt --exposur 1",
         "aperture: error: unknown option '--exposur' (did you mean --exposure?)\n"
         "see 'aperture view --help'\n"},
        {"version --bogus",
         "aperture: error: unknown option '--bogus'\nsee 'aperture version --help'\n"},
        {"list-devices extra",
         "aperture: error: unexpected argument 'extra'\nsee 'aperture list-devices --help'\n"},
        {"compare a.exr",
         "aperture: error: two images are needed: aperture compare A.exr B.exr\n"
         "see 'aperture compare --help'\n"},
    };
    for (const auto& [args, message] : mistakes) {
        const CliRun r = Aperture(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r.err, message) << args;
    }
    for (const char* help : {"render --help", "convert --help", "view --help", "compare --help",
                             "version --help", "list-devices --help"}) {
        EXPECT_EQ(Aperture(help).status, 0) << help;
    }
}

TEST_F(RenderCli, VersionNamesTheBuildAndTheDevices) {
    const CliRun r = Aperture("version");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* line : {"aperture ", "\ncommit: ", "\nbuild: ", "\ncompiler: ",
                             "\nvulkan loader: ", "\ndevices:"}) {
        EXPECT_NE(r.out.find(line), std::string::npos) << line << " in " << r.out;
    }
    EXPECT_EQ(r.out.find("commit: unknown"), std::string::npos) << r.out;  // a git checkout
}

// `aperture compare`: metrics and the Welch test of two renders with variance layers; with
// --json the same as one object; against an image without one the test is n/a (exit 3).
TEST_F(RenderCli, CompareTwoRendersAndSaysWhyATestIsNotApplicable) {
    Write("tiny.txt", kTinyScene);
    ASSERT_EQ(Aperture("render tiny.txt --frame 0 --spp 16 --res 16x16 -o a.exr --quiet").status,
              0);
    ASSERT_EQ(
        Aperture("render tiny.txt --frame 0 --spp 16 --res 16x16 --seed 5 -o b.exr --quiet").status,
        0);
    ASSERT_EQ(Aperture("render tiny.txt --frame 0 --spp 16 --res 16x16 --sampler sobol -o s.exr "
                       "--quiet")
                  .status,
              0);
    const CliRun same = Aperture("compare a.exr b.exr");
    EXPECT_EQ(same.status, 0) << same.out << same.err;
    EXPECT_NE(same.out.find("result: PASS"), std::string::npos) << same.out;
    const CliRun json = Aperture("compare a.exr b.exr --json");
    EXPECT_EQ(json.status, 0) << json.err;
    EXPECT_NE(json.out.find("\"welch\": \"pass\""), std::string::npos) << json.out;
    EXPECT_NE(json.out.find("\"rel_mse\": "), std::string::npos) << json.out;
    const CliRun qmc = Aperture("compare a.exr s.exr --json");
    EXPECT_EQ(qmc.status, 3) << qmc.out << qmc.err;
    EXPECT_NE(qmc.out.find("\"welch\": \"n/a\""), std::string::npos) << qmc.out;
    EXPECT_NE(qmc.out.find("no variance layer (sobol sampler)"), std::string::npos) << qmc.out;
}

TEST_F(RenderCli, MissingSceneFileIsAnError) {
    const CliRun r = Aperture("render nowhere.txt");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("nowhere.txt"), std::string::npos) << r.err;
}

TEST_F(RenderCli, FrameOutOfRangeIsAnError) {
    Write("tiny.txt", kTinyScene);
    const CliRun r = Aperture("render tiny.txt --frame 2");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("2 camera frame"), std::string::npos) << r.err;
}

TEST_F(RenderCli, RunsCleanUnderTheValidationLayer) {
    Write("tiny.txt", kTinyScene);
    const CliRun r = Aperture("render tiny.txt --quiet --validate --frame 0 -o v.exr");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
}

TEST_F(RenderCli, GeometryPlacementRunsCleanAndIsRecorded) {
    Write("tiny.txt", kTinyScene);
    for (const std::string g : {"uniform", "shared"}) {
        const CliRun r = Aperture(
            "render tiny.txt --quiet --validate --frame 0 -o g.exr --stats g.json --geometry " + g);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "") << g;  // no validation message, no fallback notice
        std::stringstream json;
        json << std::ifstream(dir_ / "g.json").rdbuf();
        EXPECT_NE(json.str().find("\"geometry\": \"" + g + "\""), std::string::npos) << json.str();
    }
}

// --batch-seconds: with a target no batch reaches, batches start at 1 spp and double, so
// 10 spp run as 1 + 2 + 4 + 3 in either integrator (what bench/kernel_callgrind.sh relies
// on); with a target every batch overshoots, each batch is 1 spp.
TEST_F(RenderCli, BatchSecondsSetsTheBatchSizes) {
    Write("tiny.txt", kTinyScene);
    for (const std::string impl : {"megakernel", "wavefront"}) {
        for (const auto& [seconds, batches] : {std::pair{"1e6", 4}, std::pair{"1e-9", 10}}) {
            const CliRun r =
                Aperture("render tiny.txt --quiet --frame 0 --spp 10 -o b.exr --stats b.json " +
                         std::string("--batch-seconds ") + seconds + " --integrator-impl " + impl);
            ASSERT_EQ(r.status, 0) << r.err;
            std::stringstream json;
            json << std::ifstream(dir_ / "b.json").rdbuf();
            EXPECT_NE(json.str().find("\"batches\": " + std::to_string(batches) + ","),
                      std::string::npos)
                << impl << " " << seconds << json.str();
        }
    }
}

// --sampler and --light-sampling reach the stats JSON and the EXR metadata; the EXR of a
// stratified or Sobol render has no variance layer, and its metadata says why.
TEST_F(RenderCli, SamplerIsRecordedAndVarianceOmittedUnderQmc) {
    Write("tiny.txt", kTinyScene);
    for (const std::string sampler : {"independent", "sobol"}) {
        const CliRun r = Aperture(
            "render tiny.txt --quiet --frame 0 --spp 4 -o q.exr --stats q.json --sampler " +
            sampler + " --light-sampling solid-angle");
        ASSERT_EQ(r.status, 0) << r.err;
        std::stringstream json;
        json << std::ifstream(dir_ / "q.json").rdbuf();
        EXPECT_NE(json.str().find("\"sampler\": \"" + sampler + "\""), std::string::npos)
            << json.str();
        EXPECT_NE(json.str().find("\"light_sampling\": \"solid-angle\""), std::string::npos)
            << json.str();
        const aperture::ExrImage exr = aperture::ReadExr((dir_ / "q.exr").string());
        EXPECT_EQ(exr.variance.has_value(), sampler == "independent");
        std::string recorded, variance;
        for (const auto& [key, value] : exr.metadata) {
            if (key == "aperture:sampler")
                recorded = value;
            if (key == "aperture:variance")
                variance = value;
        }
        EXPECT_EQ(recorded, sampler);
        EXPECT_EQ(variance.rfind("omitted", 0) == 0, sampler != "independent") << variance;
    }
}

TEST_F(RenderCli, GeometryFallbackIsNoticedAndRecorded) {
    // 600 spheres: more than the 512 uniform records and than 64 KiB of shared memory holds.
    std::string scene = kTinyScene;
    for (int i = 0; i < 600; ++i) {
        scene += "\nOBJECT " + std::to_string(2 + i) + "\nsphere\nmaterial 0\nframe 0\nTRANS " +
                 std::to_string(-3 + 0.25 * (i % 25)) + " " + std::to_string(-3 + 0.25 * (i / 25)) +
                 " -4\nROTAT 0 0 0\nSCALE 0.2 0.2 0.2\n";
    }
    Write("many.txt", scene);
    for (const std::string g : {"uniform", "shared"}) {
        const CliRun r = Aperture(
            "render many.txt --quiet --frame 0 --spp 1 -o m.exr --stats m.json --geometry " + g);
        ASSERT_EQ(r.status, 0) << r.err;
        // One line, even with --quiet: what was asked, why not, what ran instead.
        EXPECT_NE(r.err.find("--geometry " + g + ": 602 shapes and 2 materials"), std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("reading shapes and materials from storage buffers instead\n"),
                  std::string::npos)
            << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        std::stringstream json;
        json << std::ifstream(dir_ / "m.json").rdbuf();
        EXPECT_NE(json.str().find("\"geometry\": \"storage\""), std::string::npos) << json.str();
        EXPECT_NE(json.str().find("\"geometry_requested\": \"" + g + "\""), std::string::npos)
            << json.str();
    }
}

TEST_F(RenderCli, GeometryAutoIsSilentAndRecordsWhatRan) {
    // The default: uniform on a CPU device (lavapipe here) for a small scene, storage on a GPU
    // or when the scene does not fit; never a notice, since nothing was asked for.
    Write("tiny.txt", kTinyScene);
    const CliRun r = Aperture("render tiny.txt --quiet --frame 0 --spp 1 -o a.exr --stats a.json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    std::stringstream json;
    json << std::ifstream(dir_ / "a.json").rdbuf();
    const bool cpu = json.str().find("llvmpipe") != std::string::npos;
    EXPECT_NE(
        json.str().find(std::string("\"geometry\": \"") + (cpu ? "uniform" : "storage") + "\""),
        std::string::npos)
        << json.str();
    EXPECT_NE(json.str().find("\"geometry_requested\": \"auto\""), std::string::npos) << json.str();
}

TEST_F(RenderCli, InterruptWritesWhatAccumulatedWithItsTrueSpp) {
    Write("tiny.txt", kTinyScene);
    // SIGINT once the render has said how long it would take (not after a fixed delay, which a
    // loaded machine can spend in start-up): a render of hours announces it once its rate is
    // known, with the flags that shorten it. The shell exits with aperture's own status and
    // passes its stderr on.
    const CliRun r =
        Shell("( '" APERTURE_BINARY
              "' render tiny.txt --frame 0 --res 256x256 --spp 1000000"
              " -o part.exr 2> log.txt & pid=$!; for i in $(seq 600); do"
              " grep -q 'takes about' log.txt && break; sleep 0.1; done;"
              " kill -INT $pid; wait $pid; status=$?; cat log.txt >&2; exit $status )");
    EXPECT_EQ(r.status, 130) << r.err;
    EXPECT_NE(r.err.find("note: frame 0 takes about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(1000000 spp, --spp); --spp N or --time-limit S makes it shorter"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("interrupted after"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("done in"), std::string::npos) << r.err;
    const aperture::ExrImage exr = aperture::ReadExr((dir_ / "part.exr").string());
    long spp = -1;
    bool flagged = false;
    for (const auto& [key, value] : exr.metadata) {
        if (key == "aperture:spp")
            spp = std::stol(value);
        flagged |= key == "aperture:interrupted" && value == "true";
    }
    EXPECT_GT(spp, 0);
    EXPECT_LT(spp, 1000000);
    EXPECT_TRUE(flagged);
}

TEST_F(RenderCli, ListsDevices) {
    EXPECT_EQ(Aperture("list-devices").status, 0);
}

}  // namespace
