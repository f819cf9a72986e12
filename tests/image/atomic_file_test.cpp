// writeFileAtomically: the destination only ever holds a complete file, the old one or the new.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/atomic_file.h"
#include "support/temp_folder.h"

namespace penumbra {
namespace {

using test::TempFolder;
namespace fs = std::filesystem;

std::string contents(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(AtomicFile, WritesThroughATempFileBesideTheTarget) {
    TempFolder folder;
    const std::string path = folder.file("out.exr");
    std::vector<std::string> seen;
    writeFileAtomically(path, [&](std::ofstream& out) {
        seen = folder.entries();  // the temp file, in the target's folder (same file system)
        EXPECT_FALSE(fs::exists(path)) << "the target must not appear before it is complete";
        out << "new";
    });
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].rfind("out.exr.", 0), 0u) << seen[0];  // says which file it belongs to
    EXPECT_EQ(fs::path(seen[0]).extension(), ".exr");        // and still opens as one
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.exr"});
}

TEST(AtomicFile, FailedWriteKeepsTheOldFileAndRemovesTheTemp) {
    TempFolder folder;
    const std::string path = folder.file("out.png");
    std::ofstream(path) << "old";
    try {
        writeFileAtomically(path, [&](std::ofstream& out) {
            out << "half-writ";
            throw std::runtime_error("disk full");
        });
        FAIL() << "expected penumbra::Error";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path), std::string::npos) << msg;
        EXPECT_NE(msg.find("disk full"), std::string::npos) << msg;
    }
    EXPECT_EQ(contents(path), "old");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.png"});
}

TEST(AtomicFile, FailedStreamThrowsAndKeepsTheOldFile) {
    // A writer that reports nothing but leaves the stream failed (as OpenEXR's destructor does).
    TempFolder folder;
    const std::string path = folder.file("out.exr");
    std::ofstream(path) << "old";
    try {
        writeFileAtomically(path, [](std::ofstream& out) { out.setstate(std::ios::badbit); });
        FAIL() << "expected penumbra::Error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(contents(path), "old");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.exr"});
}

TEST(AtomicFile, ReplacesTheOldFile) {
    TempFolder folder;
    const std::string path = folder.file("out.png");
    std::ofstream(path) << "old";
    writeFileAtomically(path, [](std::ofstream& out) { out << "new"; });
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.png"});
}

}  // namespace
}  // namespace penumbra
