#include "scene/ply_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "scene/mesh_text.h"
#include "scene/ply_body.h"
#include "scene/ply_bulk.h"
#include "scene/ply_header.h"
#include "scene/polygon_triangles.h"

namespace penumbra {

namespace {

// Vertices are numbered in 32 bits (Embree's indices).
constexpr size_t kMaxCount = std::numeric_limits<uint32_t>::max() - 1;
constexpr bool kLittleEndianHost = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

// What a property means to the mesh; the first six index a row's coordinates.
enum class Role : uint8_t { X, Y, Z, NX, NY, NZ, Corners, Skip };

// Which elements and properties the mesh is read from.
struct MeshLayout {
    size_t vertexElement = 0, faceElement = 0;
    std::vector<Role> vertexRoles, faceRoles;  // one per property
    bool hasNormals = false;
};

// The mesh as the rows are read: corners flat; faceSizes is kept from the first face that is
// not a triangle on (polygons).
struct MeshParts {
    VertexArray positions;
    std::vector<Vec3> normals;
    std::vector<uint32_t> corners, faceSizes;
    bool polygons = false;
};

[[noreturn]] void headerError(std::string_view bytes, const std::string& name, const char* at, const std::string& what) {
    throw Error(name + ":" + textPosition(bytes, at) + ": " + what);
}

size_t elementNamed(const PlyHeader& header, const char* name) {
    for (size_t e = 0; e < header.elements.size(); ++e)
        if (header.elements[e].name == name) return e;
    return header.elements.size();
}

MeshLayout layoutOf(const PlyHeader& header, std::string_view bytes, const std::string& name) {
    MeshLayout layout;
    layout.vertexElement = elementNamed(header, "vertex");
    layout.faceElement = elementNamed(header, "face");
    if (layout.vertexElement == header.elements.size()) throw Error(name + ": the header has no element \"vertex\"");
    if (layout.faceElement == header.elements.size()) throw Error(name + ": the header has no element \"face\" (a mesh needs faces)");

    const PlyElement& vertex = header.elements[layout.vertexElement];
    if (vertex.count > kMaxCount) headerError(bytes, name, vertex.at, "more than 2^32 - 2 vertices");
    static constexpr const char* kCoordinates[] = {"x", "y", "z", "nx", "ny", "nz"};
    bool found[6] = {};
    for (const PlyProperty& q : vertex.properties) {
        Role role = Role::Skip;
        for (int c = 0; c < 6; ++c)
            if (q.name == kCoordinates[c]) role = Role(c), found[c] = true;
        if (role != Role::Skip && q.isList) headerError(bytes, name, q.at, "vertex property \"" + q.name + "\" must be a scalar, not a list");
        layout.vertexRoles.push_back(role);
    }
    for (int c = 0; c < 3; ++c)
        if (!found[c]) headerError(bytes, name, vertex.at, std::string("element \"vertex\" has no property \"") + kCoordinates[c] + "\"");
    const int normals = int(found[3]) + int(found[4]) + int(found[5]);
    if (normals != 0 && normals != 3) headerError(bytes, name, vertex.at, "element \"vertex\" has some of nx, ny, nz but not all three");
    layout.hasNormals = normals == 3;

    const PlyElement& face = header.elements[layout.faceElement];
    bool cornersFound = false;
    for (const PlyProperty& q : face.properties) {
        const bool corners = q.name == "vertex_indices" || q.name == "vertex_index";
        if (corners && cornersFound) headerError(bytes, name, q.at, "both \"vertex_indices\" and \"vertex_index\" in element \"face\"");
        if (corners && (!q.isList || !isInteger(q.type)))
            headerError(bytes, name, q.at, "\"" + q.name + "\" must be a list of integers (property list uchar int " + q.name + ")");
        cornersFound = cornersFound || corners;
        layout.faceRoles.push_back(corners ? Role::Corners : Role::Skip);
    }
    if (!cornersFound) headerError(bytes, name, face.at, "element \"face\" has no list property \"vertex_indices\" (or \"vertex_index\")");
    return layout;
}

// "x is NaN", "x is infinite", "x = 1e+300 is outside the range of a float".
std::string notFinite(const std::string& property, double v) {
    if (std::isnan(v)) return property + " is NaN";
    if (std::isinf(v)) return property + " is infinite";
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return property + " = " + text + " is outside the range of a float";
}

template <typename Body>
void readFace(Body& body, const PlyProperty& q, uint64_t face, size_t vertexCount, MeshParts& parts) {
    const int64_t n = body.list(q.countType, q.type, q.name.c_str());
    if (n < 3) body.fail("a face needs at least 3 corners, found " + std::to_string(n));
    if (uint64_t(n) > kMaxCount) body.fail("a face of more than 2^32 - 2 corners");
    for (int64_t j = 0; j < n; ++j) {
        const int64_t index = body.integer(q.type, q.name.c_str());
        if (index < 0 || uint64_t(index) >= vertexCount)
            body.fail("vertex index " + std::to_string(index) + " is out of range (the file has " + std::to_string(vertexCount) +
                      " vertices)");
        parts.corners.push_back(uint32_t(index));
    }
    if (n != 3 && !parts.polygons) {
        parts.faceSizes.assign(face, 3);
        parts.polygons = true;
    }
    if (parts.polygons) parts.faceSizes.push_back(uint32_t(n));
}

// Whether an element's rows are one of ply_bulk.h's layouts: x y z (nx ny nz) floats, in that
// order and nothing else; or the corner list alone, uchar-counted, of int or uint.
bool floatVertexRows(const PlyElement& element, const MeshLayout& layout) {
    if (element.properties.size() != (layout.hasNormals ? 6u : 3u)) return false;
    for (size_t k = 0; k < element.properties.size(); ++k)
        if (layout.vertexRoles[k] != Role(k) || element.properties[k].type != PlyType::Float32) return false;
    return true;
}
bool triangleRows(const PlyElement& element) {
    if (element.properties.size() != 1) return false;
    const PlyProperty& q = element.properties[0];
    return q.countType == PlyType::UInt8 && (q.type == PlyType::Int32 || q.type == PlyType::UInt32);
}

// The positions (returned) and normals, `count` each, to read vertex rows into; with
// IndexedBuffers' padding, so that prepare() does not copy them again.
std::vector<Vec3>& vertexRows(MeshParts& parts, size_t count, const MeshLayout& layout) {
    std::vector<Vec3>& positions = parts.positions.owned();
    positions.reserve(count + 1);
    positions.resize(count);
    if (layout.hasNormals) parts.normals.resize(count);
    return positions;
}

// Reads the element's rows a block at a time where its layout and the byte order allow (and
// every value checks out); false, with nothing read, where the general loop must read them.
// Rows of float x y z viewed in place (`mapping` given) rather than copied where they lie 4-byte
// aligned with 12 bytes of the file after them.
template <typename Body>
bool readBulk(Body& body, const PlyElement& element, bool isVertex, const MeshLayout& layout, size_t vertexCount,
              const std::shared_ptr<const void>& mapping, MeshParts& parts) {
    if constexpr (!std::is_same_v<Body, BinaryPlyBody<false>>) {
        return false;
    } else if (isVertex) {
        if (!floatVertexRows(element, layout)) return false;
        const size_t bytes = vertexCount * (layout.hasNormals ? 24 : 12);  // room() checked it fits
        const unsigned char* rows = body.next(bytes);
        if (!rows) return false;
        const size_t readable = body.bytesLeft() / sizeof(Vec3);
        if (mapping && !layout.hasNormals && reinterpret_cast<uintptr_t>(rows) % alignof(Vec3) == 0 && readable > vertexCount) {
            if (!finiteFloats(rows, 3 * vertexCount)) return false;
            parts.positions = VertexArray::view(mapping, reinterpret_cast<const Vec3*>(rows), vertexCount, readable);
        } else {
            Vec3* positions = vertexRows(parts, vertexCount, layout).data();  // sizes the normals too
            if (!copyFloatVertices(rows, vertexCount, positions, layout.hasNormals ? parts.normals.data() : nullptr)) return false;
        }
        body.pass(bytes);
        return true;
    } else {
        if (!triangleRows(element)) return false;
        const unsigned char* rows = body.next(size_t(element.count) * 13);  // before the corners take memory
        if (!rows) return false;
        parts.corners.resize(3 * size_t(element.count));
        if (!copyTriangles(rows, size_t(element.count), element.properties[0].type == PlyType::Int32, vertexCount,
                           parts.corners.data())) {
            parts.corners.clear();
            return false;
        }
        body.pass(size_t(element.count) * 13);
        return true;
    }
}

template <typename Body>
void readElements(Body& body, const PlyHeader& header, const MeshLayout& layout, const std::shared_ptr<const void>& mapping,
                  MeshParts& parts) {
    const size_t vertexCount = size_t(header.elements[layout.vertexElement].count);
    for (size_t e = 0; e < header.elements.size(); ++e) {
        const PlyElement& element = header.elements[e];
        body.room(element);  // before any allocation for its rows
        if (element.properties.empty()) continue;  // rows of nothing
        const bool isVertex = e == layout.vertexElement, isFace = e == layout.faceElement;
        const std::vector<Role>* roles = isVertex ? &layout.vertexRoles : isFace ? &layout.faceRoles : nullptr;
        if ((isVertex || isFace) && readBulk(body, element, isVertex, layout, vertexCount, mapping, parts)) continue;
        std::vector<Vec3>* positions = isVertex ? &vertexRows(parts, vertexCount, layout) : nullptr;
        if (isFace) parts.corners.reserve(std::min(3 * size_t(element.count), body.bytesLeft()));  // each takes a byte at least
        for (uint64_t i = 0; i < element.count; ++i) {
            body.row(element, i);
            float c[6] = {};
            for (size_t k = 0; k < element.properties.size(); ++k) {
                const PlyProperty& q = element.properties[k];
                const Role role = roles ? (*roles)[k] : Role::Skip;
                if (role == Role::Skip) {
                    body.skip(q);
                } else if (role == Role::Corners) {
                    readFace(body, q, i, vertexCount, parts);
                } else {
                    const double v = body.value(q.type, q.name.c_str());
                    c[int(role)] = float(v);
                    if (!std::isfinite(c[int(role)])) body.fail(notFinite(q.name, v));
                }
            }
            if (isVertex) {
                (*positions)[i] = Vec3(c[0], c[1], c[2]);
                if (layout.hasNormals) {
                    const Vec3 n(c[3], c[4], c[5]);
                    // Shading normalises it in float: its squared length must be a normal float.
                    if (!(lengthSquared(n) >= std::numeric_limits<float>::min())) body.fail("the normal is zero (or too short to normalise)");
                    parts.normals[i] = n;
                }
            }
            body.endRow();
        }
    }
    body.finish();
}

}  // namespace

TriangleMesh parsePly(std::string_view bytes, const std::string& name, std::shared_ptr<const void> mapping) {
    const PlyHeader header = parsePlyHeader(bytes, name);
    const MeshLayout layout = layoutOf(header, bytes, name);
    MeshParts parts;
    if (header.format == PlyFormat::Ascii) {
        AsciiPlyBody body(bytes, header.bodyOffset, name);
        readElements(body, header, layout, mapping, parts);
    } else if ((header.format == PlyFormat::BinaryLittleEndian) == kLittleEndianHost) {
        BinaryPlyBody<false> body(bytes, header.bodyOffset, name);
        readElements(body, header, layout, mapping, parts);
    } else {
        BinaryPlyBody<true> body(bytes, header.bodyOffset, name);
        readElements(body, header, layout, mapping, parts);
    }
    if (parts.corners.empty()) throw Error(name + ": the file has no faces (element \"face\" has no rows)");

    TriangleMesh mesh;
    if (!parts.polygons) {
        mesh.indices = std::move(parts.corners);
    } else {
        size_t first = 0;
        for (const uint32_t n : parts.faceSizes) {
            const uint32_t* corner = &parts.corners[first];
            triangulatePolygon(
                n, [&](size_t k) { return parts.positions[corner[k]]; },
                [&](size_t a, size_t b, size_t c) { mesh.indices.insert(mesh.indices.end(), {corner[a], corner[b], corner[c]}); });
            first += n;
        }
    }
    if (mesh.indices.size() / 3 > kMaxCount) throw Error(name + ": more than 2^32 - 2 triangles");
    mesh.positions = std::move(parts.positions);
    mesh.normals = std::move(parts.normals);
    return mesh;
}

}  // namespace penumbra
