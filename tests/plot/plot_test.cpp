// libs/plot: tables resolve columns by name and write exact CSV; scripts carry every
// series with its columns; bad figures are refused naming the field; gnuplot renders a
// PNG whose header and size are those asked for; the key never covers the data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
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

TEST(PlotScript, BandsShadeTheirSpanBehindTheDataAndAreChecked) {
  Figure f;
  f.title = "bands";
  Panel p;
  p.series.push_back({"y", "data.csv", 1, 2});
  p.bands = {{0.0, 28.0, "training"}, {31.0, 39.0, "out-of-distribution"}};
  f.panels.push_back(p);
  const std::string script = gnuplot_script(f, "out.png");
  EXPECT_NE(script.find("set object 1 rect from 0, graph 0 to 28, graph 1 behind"), std::string::npos) << script;
  EXPECT_NE(script.find("set object 2 rect from 31, graph 0 to 39, graph 1 behind"), std::string::npos) << script;
  EXPECT_NE(script.find("set label 2 'out-of-distribution' at 35, graph 0.89 center front"), std::string::npos);
  // Each panel starts from `reset`, so a band does not leak into the next panel.
  f.panels.push_back(f.panels.front());
  f.panels.back().bands.clear();
  const std::string two = gnuplot_script(f, "out.png");
  EXPECT_LT(two.rfind("set object"), two.rfind("reset"));
  f.panels.back().bands = {{5.0, 5.0, "empty"}};
  try {
    f.validate();
    FAIL() << "an empty band was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("band 'empty': expected finite from_x < to_x"), std::string::npos) << e.what();
  }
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

// The report's Fig. 5.4 panel (esn_prediction.png) showed its lines broken from ~15 s on
// in f_a north/east: both series run along the top of the range there, where the
// opaque key box sat and painted over them. The key must cover nothing: the figure must
// come out the same, pixel for pixel, when the key is drawn without its opaque box.
TEST(PlotRender, TheKeyHidesNoPartOfTheData) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot (gnuplot-nox) not installed";
  const auto dir = temp_dir();
  // Like f_a north of a learning run: a start-up transient from -1, then ~5 N to the end.
  Table t({"time_s", "label", "pred"});
  for (int i = 0; i < 1000; ++i) {
    const double time_s = 0.02 * i;
    const double settle = 1.0 - std::exp(-time_s / 0.1);
    t.add_row({time_s, 5.0 + 0.02 * std::sin(time_s), -1.0 + 6.0 * settle + 0.03 * std::cos(3.0 * time_s)});
  }
  t.write_csv(dir / "t.csv");
  Figure f;
  f.title = "ESN prediction against the label";
  f.width_px = 1000;
  f.height_px = 500;
  for (int k = 0; k < 2; ++k) {
    Panel p;
    p.x_label = "time [s]";
    p.y_label = "f_a north [N]";
    p.series = {Series::of(t, dir / "t.csv", "time_s", "label", "label"),
                Series::of(t, dir / "t.csv", "time_s", "pred", "ESN prediction")};
    p.series[1].dashed = true;
    f.panels.push_back(p);
  }
  const std::string terminal = png_terminal();
  render(f, dir / "as_is.png", terminal);
  // The same script with every key drawn without a box fill ("noopaque" wins over an
  // earlier "opaque" on the same line).
  std::istringstream script(gnuplot_script(f, dir / "no_fill.png", terminal));
  std::ostringstream variant;
  std::size_t keys = 0;
  for (std::string line; std::getline(script, line);) {
    if (line.rfind("set key", 0) == 0) {
      line += " noopaque";
      ++keys;
    }
    variant << line << "\n";
  }
  ASSERT_EQ(keys, 2u) << "each panel sets its key";
  std::ofstream(dir / "no_fill.gp") << variant.str();
  ASSERT_EQ(std::system(("gnuplot '" + (dir / "no_fill.gp").string() + "'").c_str()), 0);
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string a = bytes(dir / "as_is.png"), b = bytes(dir / "no_fill.png");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "the key's box paints over part of the plot (compare " << (dir / "as_is.png") << " and "
                      << (dir / "no_fill.png") << ")";
  if (a == b) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tf::plot
