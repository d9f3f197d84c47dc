// image_compare_test.cpp — the GPU-vs-CPU comparison counts what it claims to count.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/image_compare.h"

namespace eclair {
namespace {

TEST(ImageCompare, IdenticalImagesPass) {
    Image a(10, 10);
    ImageComparison c = compareImages(a, a);
    EXPECT_EQ(c.over1, 0);
    EXPECT_EQ(c.maxAbsDiff, 0.0);
    EXPECT_TRUE(c.passes({}));
}

TEST(ImageCompare, CountsPixelsByThreshold) {
    Image ref(50, 50), test(50, 50);
    test.pixels[0] = {2.0f / 255.0f, 0, 0};   // > 1/255
    test.pixels[1] = {0, 40.0f / 255.0f, 0};  // > 32/255
    test.pixels[2] = {0, 0, 1e-5f};           // within atol
    ImageComparison c = compareImages(test, ref);
    EXPECT_EQ(c.over1, 2);
    EXPECT_EQ(c.over32, 1);
    EXPECT_EQ(c.outsideTolerance, 2);
    EXPECT_NEAR(c.maxAbsDiff, 40.0 / 255.0, 1e-6);
    EXPECT_FALSE(c.passes({}));  // 1 of 2500 pixels > 32/255 is 0.04 %, above 0.02 %
    Image large(100, 100);
    large.pixels[0] = test.pixels[1];
    EXPECT_TRUE(compareImages(large, Image(100, 100)).passes({}));  // 0.01 %
}

TEST(ImageCompare, NanPixelsFail) {
    Image ref(2, 2), test(2, 2);
    test.pixels[3] = {std::nanf(""), 0, 0};
    ImageComparison c = compareImages(test, ref);
    EXPECT_EQ(c.nonFinite, 1);
    EXPECT_FALSE(c.passes({}));
}

TEST(ImageCompare, SizeMismatchThrows) {
    EXPECT_THROW(compareImages(Image(1, 2), Image(2, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace eclair
