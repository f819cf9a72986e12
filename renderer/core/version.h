// The one place the version lives; written into every EXR header and the stats file.
#pragma once

namespace penumbra {
constexpr const char* kVersion = "0.1.0";
}
