#include "scene/mesh_reader.h"

#include <memory>
#include <string_view>

#include "core/error.h"
#include "core/file.h"
#include "scene/obj_reader.h"
#include "scene/ply_reader.h"

namespace penumbra {

TriangleMesh loadMesh(const std::string& path) {
    // Shared: a mesh whose vertices are read in place keeps the file mapped.
    const auto file = std::make_shared<const MappedFile>(path, "mesh");
    const std::string_view bytes(reinterpret_cast<const char*>(file->data()), file->size());
    const std::string name = excerpt(path, 200);
    const bool ply = bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n";
    return ply ? parsePly(bytes, name, file) : parseObj(bytes, name);
}

}  // namespace penumbra
