#include "support/ply_writer.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace penumbra {

namespace {

std::string number(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

class Writer {
  public:
    explicit Writer(const std::string& format) : ascii_(format == "ascii"), bigEndian_(format == "binary_big_endian") {}

    // One value of PLY type `type`, then a blank (ASCII).
    void put(const std::string& type, double v) {
        if (ascii_) {
            out_ += (type == "float" || type == "float32") ? number(double(float(v))) : number(v);
            out_ += ' ';
        } else if (type == "char" || type == "int8") {
            raw(int8_t(v));
        } else if (type == "uchar" || type == "uint8") {
            raw(uint8_t(v));
        } else if (type == "short" || type == "int16") {
            raw(int16_t(v));
        } else if (type == "ushort" || type == "uint16") {
            raw(uint16_t(v));
        } else if (type == "int" || type == "int32") {
            raw(int32_t(v));
        } else if (type == "uint" || type == "uint32") {
            raw(uint32_t(v));
        } else if (type == "float" || type == "float32") {
            raw(float(v));
        } else if (type == "double" || type == "float64") {
            raw(v);
        } else {
            throw std::logic_error("ply_writer: unknown type " + type);
        }
    }
    void endRow() {
        if (ascii_) out_.back() = '\n';
    }
    std::string& text() { return out_; }

  private:
    template <typename T>
    void raw(T v) {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &v, sizeof(T));
        if (bigEndian_)
            for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
        out_.append(bytes, sizeof(T));
    }

    bool ascii_, bigEndian_;
    std::string out_;
};

}  // namespace

std::string writePly(const PlyMesh& mesh, const PlyWriteOptions& o) {
    const std::string& c = o.coordinateType;
    const bool normals = !mesh.normals.empty();
    std::string h = "ply\nformat " + o.format + " 1.0\ncomment written by tests/scene/support/ply_writer.cpp\n";
    h += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
    h += "property " + c + " x\nproperty " + c + " y\n";
    if (o.extras) h += "property uchar red\nproperty list uchar float weights\n";
    h += "property " + c + " z\n";
    if (normals) h += "property " + c + " nx\nproperty " + c + " ny\nproperty " + c + " nz\n";
    if (o.extras) h += "element edge 2\nproperty int vertex1\nproperty int vertex2\nelement material 1\nproperty list uchar uchar name\n";
    h += "element face " + std::to_string(mesh.faces.size()) + "\n";
    if (o.extras) h += "property int flags\n";
    h += "property list " + o.countType + " " + o.indexType + " vertex_indices\nend_header\n";

    Writer w(o.format);
    w.text() = h;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3& p = mesh.positions[i];
        w.put(c, p.x);
        w.put(c, p.y);
        if (o.extras) {
            w.put("uchar", double(i % 256));
            w.put("uchar", double(i % 3));
            for (size_t k = 0; k < i % 3; ++k) w.put("float", 0.25 * double(k));
        }
        w.put(c, p.z);
        if (normals)
            for (int k = 0; k < 3; ++k) w.put(c, mesh.normals[i][size_t(k)]);
        w.endRow();
    }
    if (o.extras) {
        for (int e = 0; e < 2; ++e) {
            w.put("int", e);
            w.put("int", e + 1);
            w.endRow();
        }
        w.put("uchar", 3);
        for (const char ch : std::string("red")) w.put("uchar", double(ch));
        w.endRow();
    }
    for (const std::vector<int64_t>& face : mesh.faces) {
        if (o.extras) w.put("int", -7);
        w.put(o.countType, double(face.size()));
        for (const int64_t i : face) w.put(o.indexType, double(i));
        w.endRow();
    }
    return w.text();
}

std::string writeObj(const PlyMesh& mesh) {
    std::string out = "# written by tests/scene/support/ply_writer.cpp\n";
    char line[128];
    for (const Vec3& p : mesh.positions) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
        out += line;
    }
    for (const Vec3& n : mesh.normals) {
        std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", double(n.x), double(n.y), double(n.z));
        out += line;
    }
    for (const std::vector<int64_t>& face : mesh.faces) {
        out += "f";
        for (const int64_t i : face) out += " " + std::to_string(i + 1) + (mesh.normals.empty() ? "" : "//" + std::to_string(i + 1));
        out += '\n';
    }
    return out;
}

}  // namespace penumbra
