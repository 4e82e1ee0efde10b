// The SVG writer: escaping, number format, and a document that parses as SVG 1.1.
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/plot/svg.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

TEST(SvgWriter, EscapesTheFiveXmlCharacters) {
  EXPECT_EQ(xml_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(xml_escape("plain"), "plain");
}

TEST(SvgWriter, NumbersHaveAtMostTwoDecimalsAndNoTrailingZeros) {
  EXPECT_EQ(format_number(1.0), "1");
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(2.345678), "2.35");
  EXPECT_EQ(format_number(-0.001), "0");
  EXPECT_EQ(format_number(12.3456, 3), "12.346");
}

TEST(SvgWriter, DocumentIsStandaloneSvg11WithEveryElement) {
  SvgDocument svg(200, 100, "t<1>");
  svg.line({0, 0}, {10, 10}, Style{"#000"});
  svg.path({{0, 0}, {5, 5}, {10, 0}}, Style{"red", "none", 2.0}, {{"class", "route"}});
  svg.circle({50, 50}, 5, Style{"none", "blue"});
  svg.begin_group({{"class", "g&"}});
  svg.text({1, 2}, "x < y & z", TextStyle{});
  svg.arrow({0, 0}, {30, 40}, "#123456", 1.0, 8.0, {{"class", "arrow"}});
  svg.end_group();
  const auto parsed = test::parse_svg(svg.str());
  ASSERT_EQ(parsed.error, tinyxml2::XML_SUCCESS) << parsed.error_text;
  const auto* root = parsed.root();
  EXPECT_STREQ(root->Name(), "svg");
  EXPECT_STREQ(root->Attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_STREQ(root->Attribute("version"), "1.1");
  EXPECT_STREQ(root->Attribute("width"), "200");
  EXPECT_STREQ(root->Attribute("viewBox"), "0 0 200 100");
  EXPECT_STREQ(root->FirstChildElement("title")->GetText(), "t<1>");
  const auto routes = test::find_all(parsed, "path", "route");
  ASSERT_EQ(routes.size(), 1u);
  EXPECT_STREQ(routes[0]->Attribute("d"), "M0 0 L5 5 L10 0");
  EXPECT_STREQ(test::find_all(parsed, "text", "")[0]->GetText(), "x < y & z");
  // The arrow is a shaft and a head whose tip is exactly at the end point.
  const auto arrows = test::find_all(parsed, "g", "arrow");
  ASSERT_EQ(arrows.size(), 1u);
  const auto* head = arrows[0]->FirstChildElement("polygon");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(std::string(head->Attribute("points")).substr(0, 5), "30,40");
}

TEST(SvgWriter, UnclosedGroupsAreClosedInOutput) {
  SvgDocument svg(10, 10);
  svg.begin_group({{"class", "a"}});
  svg.begin_group({{"class", "b"}});
  const auto parsed = test::parse_svg(svg.str());
  EXPECT_EQ(parsed.error, tinyxml2::XML_SUCCESS) << parsed.error_text;
}

TEST(SvgWriter, SaveToUnwritablePathThrowsInputError) {
  SvgDocument svg(10, 10);
  EXPECT_THROW(svg.save("/nonexistent-dir/x.svg"), tcf::InputError);
}

}  // namespace
}  // namespace tcf::plot
