// Axes: nice ticks (hand-computed), data-to-pixel mapping, equal aspect, labels with units.
#include "common/plot/axes.hpp"

#include <gtest/gtest.h>

#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

TEST(Axes, NiceTicksAreOneTwoFiveSteps) {
  // span 10, about 6 ticks: raw step 2 -> 2.
  EXPECT_EQ(nice_ticks(0.0, 10.0, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  // span 5.5, 7 ticks: raw 0.917 -> 1; first tick ceil(-1.3) = -1.
  EXPECT_EQ(nice_ticks(-1.3, 4.2, 7), (std::vector<double>{-1, 0, 1, 2, 3, 4}));
  // span 0.37, 5 ticks: raw 0.0925 -> 0.1.
  const auto t = nice_ticks(0.02, 0.39, 5);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0], 0.1, 1e-12);
  EXPECT_NEAR(t[2], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 300.0, 4), 100.0);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 30.0, 7), 5.0);
  EXPECT_EQ(tick_decimals(0.1), 1);
  EXPECT_EQ(tick_decimals(0.05), 2);
  EXPECT_EQ(tick_decimals(5.0), 0);
}

TEST(Axes, MapsCornersToTheFrameWithYUp) {
  AxesOptions options;
  options.padding = 0.0;
  const Axes axes({100, 50, 400, 200}, {0, 4}, {-1, 1}, options);
  EXPECT_DOUBLE_EQ(axes.to_px(0, -1).x, 100.0);
  EXPECT_DOUBLE_EQ(axes.to_px(0, -1).y, 250.0);  // bottom
  EXPECT_DOUBLE_EQ(axes.to_px(4, 1).x, 500.0);
  EXPECT_DOUBLE_EQ(axes.to_px(4, 1).y, 50.0);  // top
}

TEST(Axes, EqualAspectGivesTheSameScaleOnBothAxes) {
  AxesOptions options;
  options.equal_aspect = true;
  options.padding = 0.0;
  const Axes axes({0, 0, 600, 300}, {0, 10}, {0, 10}, options);
  EXPECT_DOUBLE_EQ(axes.x_scale(), axes.y_scale());
  EXPECT_DOUBLE_EQ(axes.y_scale(), 30.0);  // 300 px for 10 m
  // x widened to 20 m around its centre 5.
  EXPECT_DOUBLE_EQ(axes.x_range().min, -5.0);
  EXPECT_DOUBLE_EQ(axes.x_range().max, 15.0);
}

TEST(Axes, DrawsTickLabelsAndTitlesWithUnits) {
  SvgDocument svg(700, 400);
  const AxesOptions options{
      .x_label = "time", .x_unit = "s", .y_label = "F", .y_unit = "m", .padding = 0.0};
  Axes({80, 20, 500, 300}, {0, 10}, {0, 100}, options).draw(svg);
  const auto parsed = test::parse_svg(svg.str());
  ASSERT_EQ(parsed.error, tinyxml2::XML_SUCCESS) << parsed.error_text;
  const auto titles = test::find_all(parsed, "text", "axis-title");
  ASSERT_EQ(titles.size(), 2u);
  EXPECT_STREQ(titles[0]->GetText(), "time (s)");
  EXPECT_STREQ(titles[1]->GetText(), "F (m)");
  // x: 0..10 step 2 (6 labels); y: 0..100 step 20 (6 labels).
  EXPECT_EQ(test::find_all(parsed, "text", "tick-label").size(), 12u);
}

}  // namespace
}  // namespace tcf::plot
