// ObjectRuns gives back every primitive's object on random increasing sequences, within its
// stated memory (no run shorter than two primitives but the last: ≤ 6 bytes a primitive), and in
// one run for a bulk set's consecutive rows and for regularly alternating kinds; ObjectNames
// makes the documented names of objects, set rows and instanced objects, and keeps a run of
// default names ("cone_7", "cone_8", …) as one block.
#include <gtest/gtest.h>

#include <random>

#include "geometry/object_names.h"
#include "geometry/object_runs.h"

namespace penumbra {
namespace {

TEST(ObjectRuns, GivesBackEveryObjectWithinItsMemoryBound) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 1 + int(rng() % 500);
        std::vector<uint32_t> objects;
        ObjectRuns runs;
        uint32_t object = rng() % 5;
        for (int i = 0; i < n; ++i) {
            // Mostly constant steps, now and then a jump (another kind's objects in between).
            object += rng() % 4 == 0 ? 1 + rng() % 9 : (trial % 3) + 1;
            objects.push_back(object);
            runs.push(object);
        }
        for (uint32_t p = 0; p < uint32_t(n); ++p) ASSERT_EQ(runs.at(p), objects[p]) << trial << " " << p;
        EXPECT_LE(runs.bytes(), size_t(6 * n + 12)) << trial;
    }
}

TEST(ObjectRuns, ConsecutiveRowsAndRegularKindsAreOneRun) {
    ObjectRuns rows, everyFourth, instances;
    for (uint32_t i = 0; i < 100000; ++i) {
        rows.push(7 + i);
        everyFourth.push(2 + 4 * i);
        instances.push(3 + 5 * i);  // a prototype of 5 objects
    }
    for (const ObjectRuns* r : {&rows, &everyFourth, &instances}) EXPECT_EQ(r->bytes(), 12u);
    EXPECT_EQ(rows.at(99999), 7u + 99999);
    EXPECT_EQ(everyFourth.at(12345), 2u + 4 * 12345);
    EXPECT_EQ(instances.at(4), 23u);
}

TEST(ObjectNames, NamesObjectsRowsAndInstancedObjects) {
    ObjectNames prototype;
    prototype.addObject("trunk");
    prototype.addRows("leaves", 2);
    ObjectNames scene;
    EXPECT_EQ(scene.addObject("floor"), 0u);
    EXPECT_EQ(scene.addRows("rocks", 3), 1u);
    EXPECT_EQ(scene.addNumbered("tree", 0, &prototype), 4u);
    EXPECT_EQ(scene.addRows("empty", 0), 7u);  // an empty set takes no number
    EXPECT_EQ(scene.addInstances("forest", 2, true, prototype), 7u);
    EXPECT_EQ(scene.size(), 13u);
    EXPECT_EQ(scene.all(), (std::vector<std::string>{"floor", "rocks[0]", "rocks[1]", "rocks[2]", "tree_0/trunk",
                                                     "tree_0/leaves[0]", "tree_0/leaves[1]", "forest[0]/trunk",
                                                     "forest[0]/leaves[0]", "forest[0]/leaves[1]", "forest[1]/trunk",
                                                     "forest[1]/leaves[0]", "forest[1]/leaves[1]"}));
}

TEST(ObjectNames, DefaultNamesNumberedOnAreOneBlock) {
    ObjectNames prototype;
    prototype.addObject("trunk");
    prototype.addObject("crown");
    ObjectNames scene;
    for (uint64_t k = 0; k < 100000; ++k) EXPECT_EQ(scene.addNumbered("cone", k), k);
    EXPECT_EQ(scene.blockCount(), 1u);
    // A gap in the numbers, another base, another prototype or a given name start a block.
    scene.addNumbered("cone", 100001);
    scene.addNumbered("sphere", 100002);
    scene.addObject("sphere_100003");
    scene.addNumbered("sphere", 100004);
    scene.addNumbered("tree", 0, &prototype);
    scene.addNumbered("tree", 1, &prototype);
    EXPECT_EQ(scene.addNumbered("tree", 2, &prototype), 100008u);
    EXPECT_EQ(scene.blockCount(), 6u);
    EXPECT_EQ(scene.name(0), "cone_0");
    EXPECT_EQ(scene.name(99999), "cone_99999");
    EXPECT_EQ(scene.name(100000), "cone_100001");
    EXPECT_EQ(scene.name(100001), "sphere_100002");
    EXPECT_EQ(scene.name(100002), "sphere_100003");
    EXPECT_EQ(scene.name(100003), "sphere_100004");
    const std::vector<std::string> trees = {"tree_0/trunk", "tree_0/crown", "tree_1/trunk", "tree_1/crown", "tree_2/trunk",
                                            "tree_2/crown"};
    for (uint32_t i = 0; i < trees.size(); ++i) EXPECT_EQ(scene.name(100004 + i), trees[i]);
    EXPECT_EQ(scene.size(), 100010u);
}

}  // namespace
}  // namespace penumbra
