#include "tracer/io/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tracer/io/test_temp_dir.h"

namespace aperture {
namespace {

class AtomicFile : public TempDirTest {};

std::string ReadAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void WriteText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

TEST_F(AtomicFile, WritesThroughTemporaryInSameFolder) {
    const std::string path = Path("out.txt");
    std::string seenTmp;
    WriteFileAtomically(path, [&](const std::string& tmp) {
        seenTmp = tmp;
        EXPECT_FALSE(std::filesystem::exists(path)) << "final name must appear only at the end";
        WriteText(tmp, "hello");
    });
    EXPECT_EQ(seenTmp, TemporaryPathFor(path));
    EXPECT_EQ(std::filesystem::path(seenTmp).parent_path(), std::filesystem::path(path).parent_path());
    EXPECT_EQ(ReadAll(path), "hello");
    EXPECT_FALSE(std::filesystem::exists(seenTmp));
    EXPECT_EQ(CountEntries(), 1);
}

TEST_F(AtomicFile, ThrowingWriterLeavesNoFileAndNoTemporary) {
    const std::string path = Path("out.txt");
    EXPECT_THROW(WriteFileAtomically(path,
                                     [&](const std::string& tmp) {
                                         WriteText(tmp, "half of it");
                                         throw std::runtime_error("encoder failed");
                                     }),
                 std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(CountEntries(), 0);
}

TEST_F(AtomicFile, WriterExceptionPropagatesUnchanged) {
    struct Custom {};
    EXPECT_THROW(WriteFileAtomically(Path("x"), [](const std::string&) { throw Custom{}; }), Custom);
    EXPECT_EQ(CountEntries(), 0);
}

TEST_F(AtomicFile, FailureKeepsThePreviousFile) {
    const std::string path = Path("out.txt");
    WriteText(path, "old");
    EXPECT_ANY_THROW(WriteFileAtomically(path, [&](const std::string& tmp) {
        WriteText(tmp, "new but broken");
        throw std::runtime_error("boom");
    }));
    EXPECT_EQ(ReadAll(path), "old");
    EXPECT_EQ(CountEntries(), 1);
}

TEST_F(AtomicFile, SuccessReplacesThePreviousFile) {
    const std::string path = Path("out.txt");
    WriteText(path, "old");
    WriteFileAtomically(path, [&](const std::string& tmp) { WriteText(tmp, "new"); });
    EXPECT_EQ(ReadAll(path), "new");
    EXPECT_EQ(CountEntries(), 1);
}

TEST_F(AtomicFile, WriterThatWritesNothingIsAnError) {
    const std::string path = Path("out.txt");
    try {
        WriteFileAtomically(path, [](const std::string&) {});
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(CountEntries(), 0);
}

TEST_F(AtomicFile, CreatesMissingParentFolders) {
    const std::string path = Path("a/b/c/out.txt");
    WriteFileAtomically(path, [&](const std::string& tmp) { WriteText(tmp, "deep"); });
    EXPECT_EQ(ReadAll(path), "deep");
}

TEST_F(AtomicFile, UncreatableFolderErrorNamesThePath) {
    // A regular file where a folder should be: create_directories must fail.
    WriteText(Path("blocker"), "");
    const std::string path = Path("blocker/sub/out.txt");
    bool writerRan = false;
    try {
        WriteFileAtomically(path, [&](const std::string&) { writerRan = true; });
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(writerRan);
}

}  // namespace
}  // namespace aperture
