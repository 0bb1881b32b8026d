#include "tracer/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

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
    if (!out)
        throw std::runtime_error("cannot write " + path);
}

TEST_F(AtomicFile, WritesThroughTemporaryInSameFolder) {
    const std::string path = Path("out.txt");
    std::string seenTmp;
    WriteFileAtomically(path, [&](const std::string& tmp) {
        seenTmp = tmp;
        EXPECT_FALSE(std::filesystem::exists(path)) << "final name must appear only at the end";
        WriteText(tmp, "hello");
    });
    EXPECT_EQ(seenTmp.rfind(path + ".tmp-" + std::to_string(::getpid()) + "-", 0), 0u) << seenTmp;
    EXPECT_EQ(std::filesystem::path(seenTmp).parent_path(),
              std::filesystem::path(path).parent_path());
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
    EXPECT_THROW(WriteFileAtomically(Path("x"), [](const std::string&) { throw Custom{}; }),
                 Custom);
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

// ---- Contention: many writers of one path at once, a reader checking every version it sees.

// Writer w's version k: a header naming both, then 256 KiB of one byte, so that a mix of two
// versions (or a partly written one) is detectable by any reader.
std::string Version(int w, int k) {
    const std::string header =
        "writer " + std::to_string(w) + " version " + std::to_string(k) + "\n";
    return header + std::string(256 * 1024, char('a' + (w * 7 + k) % 26));
}

// "" when `text` is some writer's complete version, else what is wrong with it.
std::string CheckVersion(const std::string& text) {
    int w = -1, k = -1;
    if (std::sscanf(text.c_str(), "writer %d version %d", &w, &k) != 2)
        return "no header";
    if (text != Version(w, k))
        return "torn: header of writer " + std::to_string(w) + " version " + std::to_string(k) +
               ", " + std::to_string(text.size()) + " bytes";
    return "";
}

void WriteVersion(const std::string& path, int w, int k) {
    WriteFileAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        const std::string v = Version(w, k);
        // Written in pieces, so that a shared temporary would interleave.
        for (size_t at = 0; at < v.size(); at += 4096)
            out.write(v.data() + at, std::min<size_t>(4096, v.size() - at));
        if (!out)
            throw std::runtime_error("cannot write " + tmp);
    });
}

// Reads `path` until `stop`; returns the first problem seen ("" if none) and counts reads.
std::string ReadUntil(const std::string& path, const std::atomic<bool>& stop, int* reads) {
    while (!stop.load()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec))
            continue;
        const std::string problem = CheckVersion(ReadAll(path));
        ++*reads;
        if (!problem.empty())
            return problem;
    }
    return "";
}

TEST_F(AtomicFile, ThreadsWritingOnePathNeverLeaveATornFile) {
    const std::string path = Path("shared.exr");
    std::atomic<bool> stop{false};
    int reads = 0;
    std::string readerProblem;
    std::thread reader([&] { readerProblem = ReadUntil(path, stop, &reads); });
    std::vector<std::thread> writers;
    std::atomic<int> failures{0};
    for (int w = 0; w < 6; ++w)
        writers.emplace_back([&, w] {
            for (int k = 0; k < 40; ++k) {
                try {
                    WriteVersion(path, w, k);
                } catch (const std::exception&) {
                    ++failures;
                }
            }
        });
    for (std::thread& t : writers)
        t.join();
    stop.store(true);
    reader.join();
    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(readerProblem, "");
    EXPECT_GT(reads, 0);
    EXPECT_EQ(CheckVersion(ReadAll(path)), "");
    EXPECT_EQ(CountEntries(), 1) << "a temporary was left behind";
}

// Two renders writing one output path are two processes: the same, with fork().
TEST_F(AtomicFile, ProcessesWritingOnePathNeverLeaveATornFile) {
    const std::string path = Path("shared.exr");
    std::vector<pid_t> children;
    for (int w = 0; w < 4; ++w) {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            int status = 0;
            for (int k = 0; k < 40; ++k) {
                try {
                    WriteVersion(path, w, k);
                } catch (...) {
                    status = 1;
                }
            }
            ::_exit(status);
        }
        children.push_back(pid);
    }
    std::atomic<bool> stop{false};
    int reads = 0;
    std::string readerProblem;
    std::thread reader([&] { readerProblem = ReadUntil(path, stop, &reads); });
    for (pid_t pid : children) {
        int status = -1;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
    }
    stop.store(true);
    reader.join();
    EXPECT_EQ(readerProblem, "");
    EXPECT_EQ(CheckVersion(ReadAll(path)), "");
    EXPECT_EQ(CountEntries(), 1) << "a temporary was left behind";
}

}  // namespace
}  // namespace aperture
