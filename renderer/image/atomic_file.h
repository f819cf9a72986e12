// Writing an output file so that readers never see a half-written one: the content goes to a
// temporary file in the destination's folder (same file system, so the rename is atomic) and
// is renamed onto the destination only after it was written completely. Internal to the image
// module; both the EXR and the preview writer use it.
#pragma once

#include <fstream>
#include <functional>
#include <string>

namespace penumbra {

// Creates the missing parent folders of `path`, opens a temp file beside it (binary), calls
// write(out) on it, closes it and renames it onto `path` (replacing an existing file). The
// temp name keeps `path`'s extension last, so a leftover still opens as what it is. On any
// failure (opening, an exception from `write`, a stream left failed, closing, renaming) the
// temp file is removed and penumbra::Error naming `path` is thrown.
void writeFileAtomically(const std::string& path, const std::function<void(std::ofstream& out)>& write);

}  // namespace penumbra
