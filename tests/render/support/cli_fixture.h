// Test support: a fixture that runs the penumbra binary (PENUMBRA_BINARY) in a temporary folder
// of its own, removed after the test, and captures its exit status and stderr.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace penumbra {

struct CliResult {
    int status;
    std::string err;
};

class CliFixture : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("penumbra_cli_" + std::to_string(::getpid()) + "_" +
                testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
    // Runs `penumbra ARGS` with stdout and stderr into files of the folder.
    CliResult invoke(const std::string& args) const {
        const std::string errFile = path("stderr.txt");
        const int raw = std::system(
            (std::string(PENUMBRA_BINARY) + " " + args + " 2>" + errFile + " >" + path("stdout.txt")).c_str());
        std::ifstream in(errFile);
        std::stringstream s;
        s << in.rdbuf();
        return {WEXITSTATUS(raw), s.str()};
    }

    std::filesystem::path dir_;
};

}  // namespace penumbra
