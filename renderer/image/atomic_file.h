// Writing an output file so that readers never see a half-written one: the content goes to a
// temporary file in the destination's folder (same file system, so the rename is atomic) and
// is renamed onto the destination only after it was written completely. Internal to the image
// module; both the EXR and the preview writer use it.
#pragma once

#include <functional>
#include <string>

namespace penumbra {

// Creates the missing parent folders of `path`, calls write(tempPath) and renames tempPath
// onto `path` (replacing an existing file). The temp name keeps `path`'s extension last,
// because OpenImageIO picks the format from it. On any failure, including an exception from
// `write`, the temp file is removed and penumbra::Error (naming `path`) is thrown.
void writeFileAtomically(const std::string& path, const std::function<void(const std::string& tempPath)>& write);

}  // namespace penumbra
