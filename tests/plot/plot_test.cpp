// libs/plot: tables resolve columns by name and write exact CSV; scripts carry every
// series with its columns; bad figures are refused naming the field; gnuplot renders a
// PNG whose header and size are those asked for.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <cmath>
#include <sstream>

#include "tf/plot/gnuplot.hpp"
#include "tf/plot/table.hpp"

namespace tf::plot {
namespace {

std::filesystem::path temp_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / ("tf-plot-" + std::to_string(::getpid()) + "-" + test->name());
  std::filesystem::create_directories(dir);
  return dir;
}

Table sine_table() {
  Table t({"t_s", "a", "b", "c"});
  for (int i = 0; i < 50; ++i) {
    const double x = 0.1 * i;
    t.add_row({x, std::sin(x), std::cos(x), x * x});
  }
  return t;
}

TEST(PlotTable, ColumnsAreOneBasedAndTheCsvRoundTrips) {
  Table t({"x", "y"});
  t.add_row({0.1, 1.0 / 3.0});
  EXPECT_EQ(t.column("x"), 1);
  EXPECT_EQ(t.column("y"), 2);
  EXPECT_THROW(t.column("z"), std::out_of_range);
  EXPECT_THROW(t.add_row({1.0}), std::invalid_argument);
  EXPECT_THROW(Table({"a", "a"}), std::invalid_argument);
  EXPECT_THROW(Table({"a,b"}), std::invalid_argument);
  const auto file = temp_dir() / "t.csv";
  t.write_csv(file);
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "x,y");
  const auto comma = row.find(',');
  EXPECT_EQ(std::strtod(row.substr(0, comma).c_str(), nullptr), 0.1);
  EXPECT_EQ(std::strtod(row.substr(comma + 1).c_str(), nullptr), 1.0 / 3.0);
}

TEST(PlotScript, StacksPanelsAndNamesEverySeries) {
  const Table t = sine_table();
  Figure f;
  f.title = "it's a test";
  Panel p2;
  p2.title = "two";
  p2.series = {Series::of(t, "/d/t.csv", "t_s", "a", "sin"), Series::of(t, "/d/t.csv", "t_s", "b", "cos")};
  p2.series[1].dashed = true;
  Panel p3;
  p3.three_d = true;
  p3.equal_axes = true;
  p3.series = {Series::of3(t, "/d/t.csv", "a", "b", "c", "helix")};
  f.panels = {p2, p3};
  const std::string s = gnuplot_script(f, "/d/out.png", "png");
  EXPECT_NE(s.find("set terminal png size 1000,600"), std::string::npos) << s;
  EXPECT_NE(s.find("set output '/d/out.png'"), std::string::npos);
  EXPECT_NE(s.find("set multiplot layout 2,1 title 'it''s a test'"), std::string::npos) << s;
  EXPECT_NE(s.find("plot '/d/t.csv' using 1:2 with lines lw 1.5 dt 1 title 'sin'"), std::string::npos) << s;
  EXPECT_NE(s.find("'/d/t.csv' using 1:3 with lines lw 1.5 dt 2 title 'cos'"), std::string::npos) << s;
  EXPECT_NE(s.find("splot '/d/t.csv' using 2:3:4"), std::string::npos) << s;
  EXPECT_NE(s.find("set view equal xyz"), std::string::npos);
  EXPECT_NE(s.find("unset multiplot"), std::string::npos);
}

TEST(PlotScript, BadFiguresNameTheField) {
  Figure f;
  try {
    gnuplot_script(f, "x.png");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Figure.panels"), std::string::npos) << e.what();
  }
  f.panels.push_back(Panel{});
  try {
    gnuplot_script(f, "x.png");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Figure.panels[0]"), std::string::npos) << e.what();
  }
  Panel p;
  p.three_d = true;
  p.series = {Series{}};
  p.series[0].data_file = "d.csv";
  f.panels = {p};
  EXPECT_THROW(gnuplot_script(f, "x.png"), std::invalid_argument);  // 3-D without z
  f.width_px = 50;
  EXPECT_THROW(f.validate(), std::invalid_argument);
}

TEST(PlotRender, GnuplotWritesAPngOfTheRequestedSize) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot (gnuplot-nox) not installed";
  const auto dir = temp_dir();
  const Table t = sine_table();
  t.write_csv(dir / "t.csv");
  Figure f;
  f.title = "render";
  f.width_px = 640;
  f.height_px = 480;
  Panel p;
  p.series = {Series::of(t, dir / "t.csv", "t_s", "a", "sin")};
  f.panels = {p};
  const auto png = dir / "out.png";
  render(f, png, png_terminal());
  std::ifstream in(png, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  ASSERT_TRUE(in) << "no PNG written";
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, head));
  auto be32 = [&](int at) {
    return (static_cast<unsigned>(head[at]) << 24) | (static_cast<unsigned>(head[at + 1]) << 16) |
           (static_cast<unsigned>(head[at + 2]) << 8) | head[at + 3];
  };
  EXPECT_EQ(be32(16), 640u);  // IHDR width
  EXPECT_EQ(be32(20), 480u);  // IHDR height
  EXPECT_TRUE(std::filesystem::exists(dir / "out.gp"));

  // A script gnuplot rejects is an error with gnuplot's message.
  Figure bad = f;
  bad.panels[0].series[0].style = "nosuchstyle";
  EXPECT_THROW(render(bad, dir / "bad.png", png_terminal()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tf::plot
