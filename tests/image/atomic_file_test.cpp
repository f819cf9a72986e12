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
    std::string seenTemp;
    writeFileAtomically(path, [&](const std::string& temp) {
        seenTemp = temp;
        EXPECT_FALSE(fs::exists(path)) << "the target must not appear before it is complete";
        std::ofstream(temp) << "new";
    });
    EXPECT_NE(seenTemp, path);
    EXPECT_EQ(fs::path(seenTemp).parent_path(), fs::path(path).parent_path());  // same file system
    EXPECT_EQ(fs::path(seenTemp).extension(), ".exr");                          // OIIO picks by extension
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.exr"});
}

TEST(AtomicFile, FailedWriteKeepsTheOldFileAndRemovesTheTemp) {
    TempFolder folder;
    const std::string path = folder.file("out.png");
    std::ofstream(path) << "old";
    try {
        writeFileAtomically(path, [&](const std::string& temp) {
            std::ofstream(temp) << "half-writ";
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

TEST(AtomicFile, ReplacesTheOldFile) {
    TempFolder folder;
    const std::string path = folder.file("out.png");
    std::ofstream(path) << "old";
    writeFileAtomically(path, [](const std::string& temp) { std::ofstream(temp) << "new"; });
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.png"});
}

}  // namespace
}  // namespace penumbra
