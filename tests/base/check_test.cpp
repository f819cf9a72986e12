// CHECK and DCHECK (core/check.h): a failed check names the condition and the values and
// aborts; DCHECKs are compiled only into builds with PENUMBRA_DCHECKS (Debug, sanitizers), and
// elsewhere do not even evaluate their arguments.
#include <gtest/gtest.h>

#include "core/check.h"

namespace penumbra {
namespace {

TEST(CheckDeathTest, FailedCheckNamesConditionAndValues) {
    EXPECT_DEATH(CHECK(1 + 1 == 3), "internal error .*CHECK\\(1 \\+ 1 == 3\\) failed");
    const int a = 4, b = 7;
    EXPECT_DEATH(CHECK_EQ(a, b), "CHECK\\(a == b\\) failed \\(4 vs 7\\)");
    CHECK_LT(a, b);  // holds: nothing happens
}

TEST(CheckDeathTest, DchecksFollowTheBuild) {
    int evaluations = 0;
    auto count = [&] { return ++evaluations; };
#ifdef PENUMBRA_DCHECKS
    EXPECT_DEATH(DCHECK_GT(count(), 5), "CHECK\\(count\\(\\) > 5\\) failed");
    DCHECK_GE(count(), 1);
    EXPECT_EQ(evaluations, 1);
#else
    DCHECK_GT(count(), 5);
    EXPECT_EQ(evaluations, 0);
#endif
}

}  // namespace
}  // namespace penumbra
