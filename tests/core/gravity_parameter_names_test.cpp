#include "core/model/gravity_parameter_names.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

using namespace genu::model;

TEST(GravityParameterNames, FollowPaperEquation13Order)
{
    const auto& names = gravityParameterNames();
    EXPECT_EQ(names[0], "m11");
    EXPECT_EQ(names[1], "mx11");
    EXPECT_EQ(names[7], "mz12");
    EXPECT_EQ(names[26], "my41");
    EXPECT_EQ(names[31], "mz42");
    EXPECT_EQ(names[32], "m_m");
    EXPECT_EQ(names[35], "mz_m");
}

TEST(GravityParameterNames, AreUniqueAndIndexedBack)
{
    const auto& names = gravityParameterNames();
    std::set<std::string_view> unique(names.begin(), names.end());
    EXPECT_EQ(unique.size(), names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
        EXPECT_EQ(gravityParameterIndex(names[k]), static_cast<int>(k)) << names[k];
    }
}

TEST(GravityParameterNames, IndexIsMinusOneWhenNameUnknown)
{
    EXPECT_EQ(gravityParameterIndex("mm"), -1);
    EXPECT_EQ(gravityParameterIndex(""), -1);
    EXPECT_EQ(gravityParameterIndex("M11"), -1);
    EXPECT_EQ(gravityParameterIndex("m13"), -1);
}

} // namespace
