#include "scene/ply_body.h"

#include <limits>

namespace penumbra {

namespace {

// Whether an integer value fits the PLY integer type it is written as.
bool fits(int64_t v, PlyType type) {
    switch (type) {
        case PlyType::Int8: return v >= INT8_MIN && v <= INT8_MAX;
        case PlyType::UInt8: return v >= 0 && v <= UINT8_MAX;
        case PlyType::Int16: return v >= INT16_MIN && v <= INT16_MAX;
        case PlyType::UInt16: return v >= 0 && v <= UINT16_MAX;
        case PlyType::Int32: return v >= INT32_MIN && v <= INT32_MAX;
        case PlyType::UInt32: return v >= 0 && v <= int64_t(UINT32_MAX);
        default: return false;
    }
}

}  // namespace

void AsciiPlyBody::room(const PlyElement& element) {
    const size_t rowBytes = 2 * element.properties.size();
    const size_t left = size_t(end_ - p_) + 1;  // the last row needs no line end
    if (rowBytes > 0 && element.count > left / rowBytes)
        throw Error(name_ + ":" + textPosition(text_, p_) + ": element \"" + excerpt(element.name, 40) + "\": " +
                    std::to_string(element.count) + " rows of " + std::to_string(element.properties.size()) +
                    " values do not fit in the " + std::to_string(left - 1) +
                    " bytes left (the file is truncated, or the count is wrong)");
}

void AsciiPlyBody::row(const PlyElement& element, uint64_t index) {
    element_ = &element;
    index_ = index;
    while (p_ < end_ && isBlank(*p_)) ++p_;  // blank lines between rows are allowed
    last_ = p_;
    if (p_ == end_)
        fail("the file ends before this row; the header promises " + std::to_string(element.count) +
             " (the file is truncated, or the count is too large)");
    eol_ = static_cast<const char*>(std::memchr(p_, '\n', size_t(end_ - p_)));
    if (!eol_) eol_ = end_;
}

void AsciiPlyBody::endRow() {
    while (p_ < eol_ && isBlank(*p_)) ++p_;
    if (p_ < eol_) failAt(p_, "more values on the line than the element has properties: " + quotedToken(p_, eol_));
    p_ = eol_;
}

const char* AsciiPlyBody::token(const char* what) {
    while (p_ < eol_ && isBlank(*p_)) ++p_;
    if (p_ == eol_) failAt(p_, std::string("the line ends before ") + what);
    return last_ = p_;
}

double AsciiPlyBody::value(PlyType type, const char* what) {
    if (isInteger(type)) return double(integer(type, what));
    const char* t = token(what);
    double v = 0;
    NumberProblem problem;
    if (type == PlyType::Float32) {
        float f = 0;
        problem = readNumberToken(p_, eol_, f);
        v = f;
    } else {
        problem = readNumberToken(p_, eol_, v);
    }
    if (problem != NumberProblem::None)
        failAt(t, std::string(what) + ": " +
                      numberMessage(problem, t, eol_, NumberKind::Float, type == PlyType::Float32 ? "a float" : "a double"));
    return v;
}

int64_t AsciiPlyBody::integer(PlyType type, const char* what) {
    const char* t = token(what);
    int64_t v = 0;
    const NumberProblem problem = readNumberToken(p_, eol_, v);
    if (problem != NumberProblem::None) failAt(t, std::string(what) + ": " + numberMessage(problem, t, eol_, NumberKind::Integer));
    if (!fits(v, type)) failAt(t, std::string(what) + ": " + std::to_string(v) + " is outside the range of " + nameOf(type));
    return v;
}

int64_t AsciiPlyBody::list(PlyType countType, PlyType itemType, const char* what) {
    const char* t = token(what);
    const int64_t n = integer(countType, what);
    if (n < 0) failAt(t, std::string(what) + ": the list's count is " + std::to_string(n));
    // Each item takes a blank and a character at least.
    if (uint64_t(n) > size_t(eol_ - p_) / 2)
        failAt(t, std::string(what) + ": a list of " + std::to_string(n) + " values does not fit on the line");
    return n;
}

void AsciiPlyBody::skip(const PlyProperty& property) {
    const int64_t n = property.isList ? list(property.countType, property.type, property.name.c_str()) : 1;
    for (int64_t i = 0; i < n; ++i) value(property.type, property.name.c_str());
}

void AsciiPlyBody::finish() {
    while (p_ < end_ && isBlank(*p_)) ++p_;
    if (p_ < end_)
        throw Error(name_ + ":" + textPosition(text_, p_) + ": " + quotedToken(p_, end_) +
                    " follows the last element (the header's counts are smaller than the data?)");
}

void AsciiPlyBody::failAt(const char* at, const std::string& what) const {
    throw Error(name_ + ":" + textPosition(text_, at) + ": " + excerpt(element_->name, 40) + " " + std::to_string(index_) + ": " + what);
}

}  // namespace penumbra
