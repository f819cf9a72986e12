// BulkSet: the shared part of the bulk primitive sets ("cone_set", "cylinder_set", "sphere_set",
// "disk_set", "instance_set"): very many primitives of one kind given as columns — one NumPy .npy
// file per key, one row per primitive (numpy.save writes them; `tools/bulk.py` too) — rather
// than one JSON object each. The files are mapped, not read; every row is checked as its JSON
// object would be, and an error names the file, the row and the set's key path. Materials: one
// for the whole set ("material"), or a list of names ("materials") with a column of indices into
// it ("material_index").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/npy_array.h"
#include "scene/registry.h"

namespace penumbra {

class BulkSet {
  public:
    // The table rows every bulk set takes (materials); the set's own column rows come first.
    static std::vector<Param> materialParams();
    // A column row: `shape` "N", "N×3" or "N×12" (what the manual says a row holds).
    static Param column(const std::string& key, const std::string& shape, const std::string& meaning);

    // Whether the set reads the material keys (instance sets have their prototype's).
    enum class Materials { Read, None };

    // Opens every column (key, numbers per row; all required) and checks that each has that
    // shape — (N,) or (N, 1) for one number, (N, width) for more — and that all have the same N.
    BulkSet(Params& object, SceneBuilder& builder, const std::vector<std::pair<std::string, size_t>>& columns,
            Materials materials = Materials::Read);

    // One opened column, looked up by key once (rows are read by the million).
    struct Column {
        const NpyArray* array;
        const std::string* key;
    };
    Column columnOf(const std::string& key) const;

    size_t size() const { return rows_; }
    // Row i of a column, as floats checked finite and normal (as a scene file's numbers are).
    float number(Column c, size_t i) const;
    Vec3 vector(Column c, size_t i) const;
    void row(Column c, size_t i, float* out) const;
    // The scene material of row i.
    uint32_t material(size_t i) const;
    // Fails naming the set, the row and the column files.
    [[noreturn]] void fail(size_t i, const std::string& what) const;

  private:
    std::string cell(Column c, size_t i) const;  // "base.npy row 12"

    Params& object_;
    std::vector<std::pair<std::string, std::unique_ptr<NpyArray>>> columns_;
    size_t rows_ = 0;
    uint32_t material_ = 0;
    std::vector<uint32_t> materials_;  // "materials", as scene material indices
    std::unique_ptr<NpyArray> materialIndex_;
};

}  // namespace penumbra
