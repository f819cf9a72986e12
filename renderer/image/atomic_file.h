// Writing output files so that readers never see a half-written one, and a scene's outputs
// change together or not at all. Each file's content goes to a temporary file in its
// destination's folder (same file system, so the rename is atomic), is flushed, fsynced and
// closed — every step checked, so a full disk at any point is an error — and is renamed onto
// the destination only when every file of the set was written. Internal to the image module and
// its callers' output code; the EXR, preview, stats, trace and checkpoint writers use it.
#pragma once

#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace penumbra {

// A set of files written as one. stage() writes one completely into its temporary file (or
// throws penumbra::Error naming the destination, its temporary removed); commit() renames them
// all into place in staging order. Destroying a set that was not committed removes its
// temporaries, so an exception anywhere between the first stage() and commit() leaves every
// existing destination byte for byte as it was.
class OutputStage {
  public:
    OutputStage() = default;
    OutputStage(const OutputStage&) = delete;
    OutputStage& operator=(const OutputStage&) = delete;
    ~OutputStage();

    // Creates the missing parent folders of `path` and writes write(out) into a temporary beside
    // it (a short name, ".penumbra-XXXXXX", so any legal file name works).
    void stage(const std::string& path, const std::function<void(std::ofstream& out)>& write);
    void commit();

  private:
    struct Staged {
        std::string path, temp;
    };
    std::vector<Staged> staged_;
};

// One file on its own: stage and commit. With `stage`, only staged there (committed with it).
void writeFileAtomically(const std::string& path, const std::function<void(std::ofstream& out)>& write,
                         OutputStage* stage = nullptr);

}  // namespace penumbra
