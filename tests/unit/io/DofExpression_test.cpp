#include "core/io/DofExpression.h"

#include <gtest/gtest.h>

namespace evograsp::io {
namespace {

TEST(DofExpression, PlainIndex) {
  const auto p = parseDofExpression("d7");
  ASSERT_TRUE(p.expression) << p.error;
  EXPECT_EQ(p.expression->dof, 7);
  EXPECT_DOUBLE_EQ(p.expression->ratio, 1.0);
  EXPECT_DOUBLE_EQ(p.expression->offset, 0.0);
}

TEST(DofExpression, RatioAndOffsetAsBarrettWritesThem) {
  const auto p = parseDofExpression("d1*0.333333333+40");
  ASSERT_TRUE(p.expression) << p.error;
  EXPECT_EQ(p.expression->dof, 1);
  EXPECT_DOUBLE_EQ(p.expression->ratio, 0.333333333);
  EXPECT_DOUBLE_EQ(p.expression->offset, 40.0);
}

TEST(DofExpression, NegativeRatioAndOffset) {
  const auto p = parseDofExpression(" d12*-1+-5.5 ");
  ASSERT_TRUE(p.expression) << p.error;
  EXPECT_EQ(p.expression->dof, 12);
  EXPECT_DOUBLE_EQ(p.expression->ratio, -1.0);
  EXPECT_DOUBLE_EQ(p.expression->offset, -5.5);
}

TEST(DofExpression, MinusOffsetIsRefusedWithAHint) {
  const auto p = parseDofExpression("d1-5");
  EXPECT_FALSE(p.expression);
  EXPECT_NE(p.error.find("+-"), std::string::npos) << p.error;
}

TEST(DofExpression, GarbageIsRefused) {
  for (const char* bad : {"", "x1", "d", "d*2", "d1*", "d1+", "d1+4x", "d1*0", "d1 extra"}) {
    const auto p = parseDofExpression(bad);
    EXPECT_FALSE(p.expression) << "'" << bad << "' parsed";
    EXPECT_FALSE(p.error.empty());
  }
}

}  // namespace
}  // namespace evograsp::io
