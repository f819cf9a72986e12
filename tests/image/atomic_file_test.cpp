// writeFileAtomically and OutputStage: a destination only ever holds a complete file, the old
// one or the new, and a set of outputs changes together or not at all.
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
    EXPECT_EQ(seen[0].rfind(".penumbra-", 0), 0u) << seen[0];  // short: any legal target name works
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

TEST(AtomicFile, ALongestLegalNameWorks) {
    TempFolder folder;
    const std::string path = folder.file(std::string(251, 'a') + ".exr");  // 255 bytes, NAME_MAX
    writeFileAtomically(path, [](std::ofstream& out) { out << "new"; });
    EXPECT_EQ(contents(path), "new");
}

TEST(AtomicFile, RefusesToReplaceADeviceOrAFolder) {
    TempFolder folder;
    fs::create_directory(folder.file("d.exr"));
    EXPECT_THROW(writeFileAtomically(folder.file("d.exr"), [](std::ofstream& out) { out << "x"; }), Error);
    if (fs::exists("/dev/null"))
        EXPECT_THROW(writeFileAtomically("/dev/null", [](std::ofstream& out) { out << "x"; }), Error);
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    EXPECT_EQ(folder.entries(), std::vector<std::string>{"d.exr"});
}

TEST(OutputStage, AFailedLaterFileLeavesEveryEarlierDestinationAsItWas) {
    TempFolder folder;
    std::ofstream(folder.file("out.exr")) << "old image";
    std::ofstream(folder.file("p.png")) << "old preview";
    {
        OutputStage stage;
        stage.stage(folder.file("out.exr"), [](std::ofstream& out) { out << "new image"; });
        EXPECT_THROW(stage.stage(folder.file("p.png"), [](std::ofstream& out) { out.setstate(std::ios::badbit); }), Error);
    }  // not committed
    EXPECT_EQ(contents(folder.file("out.exr")), "old image");
    EXPECT_EQ(contents(folder.file("p.png")), "old preview");
    EXPECT_EQ(folder.entries(), (std::vector<std::string>{"out.exr", "p.png"}));
}

TEST(OutputStage, CommitPutsEveryFileInPlace) {
    TempFolder folder;
    std::ofstream(folder.file("out.exr")) << "old image";
    OutputStage stage;
    stage.stage(folder.file("out.exr"), [](std::ofstream& out) { out << "new image"; });
    stage.stage(folder.file("sub/p.png"), [](std::ofstream& out) { out << "new preview"; });
    EXPECT_EQ(contents(folder.file("out.exr")), "old image");  // nothing moves before commit
    stage.commit();
    EXPECT_EQ(contents(folder.file("out.exr")), "new image");
    EXPECT_EQ(contents(folder.file("sub/p.png")), "new preview");
    EXPECT_EQ(folder.entries(), (std::vector<std::string>{"out.exr", "sub"}));
}

}  // namespace
}  // namespace penumbra
