// Invariant checks (pbrt-v4's util/check.h is the model). A failed check is a bug in Penumbra,
// never a user's mistake (those are Errors, core/error.h): it prints the file, line, the
// condition and the values compared, and aborts.
//  - CHECK(cond), CHECK_EQ/NE/LT/LE/GT/GE(a, b): always on; for cheap checks off the hot path.
//  - DCHECK…: the same, compiled only into Debug builds (PENUMBRA_DCHECKS, set by CMake for
//    Debug and sanitizer builds); for the hot paths. In Release they vanish, and their
//    arguments are not evaluated.
#pragma once

#include <sstream>
#include <string>

namespace penumbra {

[[noreturn]] void checkFailed(const char* file, int line, const std::string& what);

namespace detail {
template <typename A, typename B>
std::string comparison(const char* expression, const A& a, const B& b) {
    std::ostringstream s;
    s << expression << " (" << a << " vs " << b << ")";
    return s.str();
}
}  // namespace detail

}  // namespace penumbra

#define CHECK(cond) \
    ((cond) ? (void)0 : ::penumbra::checkFailed(__FILE__, __LINE__, "CHECK(" #cond ") failed"))

#define PENUMBRA_CHECK_OP(a, b, op)                                                                    \
    do {                                                                                               \
        const auto& checkA_ = (a);                                                                     \
        const auto& checkB_ = (b);                                                                     \
        if (!(checkA_ op checkB_))                                                                     \
            ::penumbra::checkFailed(__FILE__, __LINE__,                                                \
                                    ::penumbra::detail::comparison("CHECK(" #a " " #op " " #b ") failed", \
                                                                   checkA_, checkB_));                 \
    } while (false)

#define CHECK_EQ(a, b) PENUMBRA_CHECK_OP(a, b, ==)
#define CHECK_NE(a, b) PENUMBRA_CHECK_OP(a, b, !=)
#define CHECK_LT(a, b) PENUMBRA_CHECK_OP(a, b, <)
#define CHECK_LE(a, b) PENUMBRA_CHECK_OP(a, b, <=)
#define CHECK_GT(a, b) PENUMBRA_CHECK_OP(a, b, >)
#define CHECK_GE(a, b) PENUMBRA_CHECK_OP(a, b, >=)

#ifdef PENUMBRA_DCHECKS
#define DCHECK(cond) CHECK(cond)
#define DCHECK_EQ(a, b) CHECK_EQ(a, b)
#define DCHECK_NE(a, b) CHECK_NE(a, b)
#define DCHECK_LT(a, b) CHECK_LT(a, b)
#define DCHECK_LE(a, b) CHECK_LE(a, b)
#define DCHECK_GT(a, b) CHECK_GT(a, b)
#define DCHECK_GE(a, b) CHECK_GE(a, b)
#else
#define DCHECK(cond) ((void)0)
#define DCHECK_EQ(a, b) ((void)0)
#define DCHECK_NE(a, b) ((void)0)
#define DCHECK_LT(a, b) ((void)0)
#define DCHECK_LE(a, b) ((void)0)
#define DCHECK_GT(a, b) ((void)0)
#define DCHECK_GE(a, b) ((void)0)
#endif
