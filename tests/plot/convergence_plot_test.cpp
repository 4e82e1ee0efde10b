// Convergence plot (Fig. 3.6 style): one step line per progress log.
#include "common/plot/convergence_plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "tests/plot/svg_xml.hpp"

namespace tcf::plot {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

int vertex_count(const char* d) {
  int n = 0;
  for (const char* c = d; *c != '\0'; ++c) n += (*c == 'M' || *c == 'L') ? 1 : 0;
  return n;
}

TEST(Convergence, ReadsProgressWithLabel) {
  const auto path =
      write("ga.jsonl",
            "{\"time_s\":0.1,\"objective\":900,\"algorithm\":\"grdgenta\"}\n"
            "{\"time_s\":1.5,\"objective\":800}\n\n{\"time_s\":3,\"objective\":711}\n");
  const ProgressSeries s = read_progress(path);
  EXPECT_EQ(s.label, "grdgenta");
  EXPECT_EQ(s.time_s, (std::vector<double>{0.1, 1.5, 3.0}));
  EXPECT_EQ(s.objective, (std::vector<double>{900, 800, 711}));
  fs::remove(path);
}

TEST(Convergence, OneStepLinePerRun) {
  ConvergencePlotInput input;
  input.series.push_back({"grdgenta", {0.1, 1.5, 3.0}, {900, 800, 711}});
  input.series.push_back({"hcta", {0.2, 5.0}, {950, 880}});
  const auto svg = test::parse_svg(convergence_plot(input).str());
  ASSERT_EQ(svg.error, tinyxml2::XML_SUCCESS) << svg.error_text;
  const auto lines = test::find_all(svg, "path", "series");
  ASSERT_EQ(lines.size(), 2u);
  // n improvements: 1 + 2 (n - 1) vertices, plus one holding the last value to t_max.
  EXPECT_EQ(vertex_count(lines[0]->Attribute("d")), 6);
  EXPECT_EQ(vertex_count(lines[1]->Attribute("d")), 4);
  const auto titles = test::find_all(svg, "text", "axis-title");
  ASSERT_EQ(titles.size(), 2u);
  EXPECT_STREQ(titles[0]->GetText(), "computation time (s)");
  EXPECT_STREQ(titles[1]->GetText(), "objective F (m)");
}

TEST(Convergence, RunsWithTheSameLabelAreNumbered) {
  ConvergencePlotInput input;
  input.series.push_back({"memetic", {0.1}, {300}});
  input.series.push_back({"memetic", {0.2}, {290}});
  input.series.push_back({"grdgenta", {0.3}, {310}});
  const auto svg = test::parse_svg(convergence_plot(input).str());
  const auto lines = test::find_all(svg, "path", "series");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_STREQ(lines[0]->Attribute("data-label"), "memetic (run 1)");
  EXPECT_STREQ(lines[1]->Attribute("data-label"), "memetic (run 2)");
  EXPECT_STREQ(lines[2]->Attribute("data-label"), "grdgenta");
}

TEST(Convergence, BadInputIsRejected) {
  const auto path = write("bad.jsonl", "{\"time_s\":0.1,\"objective\":900}\n{\"time_s\":1}\n");
  try {
    read_progress(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: objective: missing");
  }
  fs::remove(path);
  EXPECT_THROW(convergence_plot({}), InputError);
}

}  // namespace
}  // namespace tcf::plot
