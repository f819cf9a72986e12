#include "scene/bulk_set.h"

#include <cfloat>
#include <cmath>

#include "core/error.h"

namespace penumbra {

std::vector<Param> BulkSet::materialParams() {
    return {materialParam(),
            Param::custom("materials", "array of material names")
                .defaultIs("none")
                .means("per-row materials: names from `materials`, chosen by `material_index`"),
            Param::custom("material_index", ".npy, N integers")
                .defaultIs("none")
                .means("each row's index into the set's `materials` (with `materials`)")};
}

Param BulkSet::column(const std::string& key, const std::string& shape, const std::string& meaning) {
    return Param::custom(key, ".npy, " + shape + " numbers").required().means(meaning);
}

BulkSet::BulkSet(Params& object, SceneBuilder& builder, const std::vector<std::pair<std::string, size_t>>& columns,
                 Materials materials)
    : object_(object) {
    auto open = [&](const std::string& key) {
        const JsonValue path = *object.value(key);
        const std::string file = path.string();  // its own errors already name the key
        try {
            return std::make_unique<NpyArray>(builder.resolve(file).string());
        } catch (const Error& e) {
            path.fail(e.what());
        }
    };
    bool first = true;
    for (const auto& [key, width] : columns) {
        std::unique_ptr<NpyArray> a = open(key);
        const bool shapeOk = width == 1 ? a->shape().size() == 1 || (a->shape().size() == 2 && a->columns() == 1)
                                        : a->shape().size() == 2 && a->columns() == width;
        if (!shapeOk || a->kind() == NpyArray::Kind::Bool)
            object.value(key)->fail(excerpt(a->path(), 120) + ": a " + a->describe() + "; wanted " +
                                    (width == 1 ? "one number per row, shape (N,)" : "shape (N, " + std::to_string(width) + ")") +
                                    " of floats or integers");
        if (first) rows_ = a->rows();
        if (a->rows() != rows_)
            object.value(key)->fail(excerpt(a->path(), 120) + ": " + std::to_string(a->rows()) + " rows, but " +
                                    columns_.front().first + " has " + std::to_string(rows_) + " (every column needs one per element)");
        first = false;
        columns_.emplace_back(key, std::move(a));
    }
    if (materials == Materials::None) return;
    const std::optional<JsonValue> names = object.value("materials");
    const std::optional<JsonValue> index = object.value("material_index");
    if (names.has_value() != index.has_value())
        object.fail("give \"materials\" and \"material_index\" together (or \"material\" for the whole set)");
    if (names && object.has("material")) object.fail("give either \"material\" or \"materials\", not both");
    if (!names) {
        material_ = builder.material(object);
        return;
    }
    for (size_t i = 0; i < names->size(); ++i) materials_.push_back(builder.materialNamed(names->at(i)));
    if (materials_.empty()) names->fail("needs at least one material");
    materialIndex_ = open("material_index");
    const NpyArray& m = *materialIndex_;
    if (m.kind() == NpyArray::Kind::Float || m.kind() == NpyArray::Kind::Bool || !(m.shape().size() == 1 || m.columns() == 1))
        index->fail(excerpt(m.path(), 120) + ": a " + m.describe() + "; wanted one integer per row, shape (N,)");
    if (m.rows() != rows_)
        index->fail(excerpt(m.path(), 120) + ": " + std::to_string(m.rows()) + " rows, but the columns have " +
                    std::to_string(rows_));
    for (size_t i = 0; i < rows_; ++i)
        if (m.integerAt(i) >= materials_.size() || (m.kind() == NpyArray::Kind::Signed && int64_t(m.integerAt(i)) < 0))
            fail(i, "material_index " + std::to_string(int64_t(m.integerAt(i))) + " is not an index of \"materials\" (0 to " +
                        std::to_string(materials_.size() - 1) + ")");
}

BulkSet::Column BulkSet::columnOf(const std::string& key) const {
    for (const auto& [k, a] : columns_)
        if (k == key) return {a.get(), &k};
    checkFailed(__FILE__, __LINE__, "column " + key + " was not opened");
}

std::string BulkSet::cell(Column c, size_t i) const { return excerpt(c.array->path(), 120) + " row " + std::to_string(i); }

void BulkSet::fail(size_t i, const std::string& what) const { object_.fail("row " + std::to_string(i) + ": " + what); }

void BulkSet::row(Column c, size_t i, float* out) const {
    const NpyArray& a = *c.array;
    for (size_t k = 0; k < a.columns(); ++k) {
        const double x = a.at(i, k);
        const float f = float(x);
        if (!std::isfinite(f) || (x != 0 && !(std::abs(f) >= FLT_MIN)))
            object_.fail(cell(c, i) + ": " + std::to_string(x) + " is not a finite, normal float");
        out[k] = f;
    }
}

float BulkSet::number(Column c, size_t i) const {
    float v;
    row(c, i, &v);
    return v;
}

Vec3 BulkSet::vector(Column c, size_t i) const {
    float v[3];
    row(c, i, v);
    return {v[0], v[1], v[2]};
}

uint32_t BulkSet::material(size_t i) const { return materialIndex_ ? materials_[materialIndex_->integerAt(i)] : material_; }

}  // namespace penumbra
