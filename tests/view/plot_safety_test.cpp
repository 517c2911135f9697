// hop.plot's text goes to gnuplot as data, never as commands: backquotes, system(), quotes,
// backslashes and line breaks in any user string (title, labels, legend label, column names and
// units, the output path) run nothing and come out as written. And an image gnuplot could not
// finish (a full disk: it still exits 0) is refused before it replaces anything.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hoplab/view/plot.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;

// A scratch folder that is also the working directory while the test runs, so a payload's
// relative `touch NAME` would land in it.
class PlotSafetyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "hoplab-plot-safety-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    old_cwd_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    fs::remove_all(dir_);
  }
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      if (!entry.is_directory()) names.insert(fs::relative(entry.path(), dir_).string());
    return names;
  }
  static std::string read(const fs::path& path) {
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
  }
  fs::path dir_, old_cwd_;
};

// Each would create the file `pwnN` if gnuplot ran it.
const std::vector<std::string> kPayloads = {
    "`touch pwn1`",
    "'.system('touch pwn2').'",
    "\".system(\"touch pwn3\").\"",
    "line\nsystem('touch pwn4')\n",
    "ends in a backslash \\\n`touch pwn5` \\",
    "cr\r\nsystem('touch pwn6') @GPVAL_PWD",
    "a'b\"c\\d\\n `echo` ''",
};

TEST_F(PlotSafetyTest, HostileTextRunsNothingAndIsShownAsWritten) {
  int n = 0;
  for (const std::string& text : kPayloads) {
    SCOPED_TRACE(text);
    // Column names and units carry the payload too (labels, legend, color bar).
    Trace trace({text + "x", text + "y", text + "g", text + "c"}, {text, text, "", text});
    for (int i = 0; i < 4; ++i) trace.push({double(i), double(i * i), double(i % 2), double(i)});
    PlotSpec spec;
    PlotSeries colored;
    colored.trace = &trace;
    colored.x = text + "x";
    colored.y = {text + "y"};
    colored.color = text + "c";
    colored.label = text;
    PlotSeries grouped = colored;
    grouped.color.clear();
    grouped.group = text + "g";
    grouped.label.clear();
    spec.series = {colored, grouped};
    spec.title = text;
    spec.xlabel = text;
    spec.ylabel = text;
    std::string name = text + std::to_string(n++) + ".svg";
    ASSERT_NO_THROW(render_plot(spec, name));
    const std::string svg = read(dir_ / name);
    // The first line of the text is drawn as written (gnuplot escapes only & < > in SVG).
    const std::string first_line = text.substr(0, text.find_first_of("\r\n"));
    EXPECT_NE(svg.find("<text>" + first_line), std::string::npos) << first_line;
  }
  std::set<std::string> expected;
  for (std::size_t i = 0; i < kPayloads.size(); ++i)
    expected.insert(kPayloads[i] + std::to_string(i) + ".svg");
  EXPECT_EQ(files(), expected);  // nothing touched, no temporaries
}

// A relative path starting with | used to reach gnuplot as `set output '|...'`, a pipe to a
// shell command.
TEST_F(PlotSafetyTest, OutputPathIsNeverAPipe) {
  fs::create_directory(dir_ / "|touch pwn_pipe;");
  Trace trace({"t", "y"});
  trace.push({0, 1});
  trace.push({1, 2});
  PlotSpec spec;
  PlotSeries series;
  series.trace = &trace;
  series.x = "t";
  series.y = {"y"};
  spec.series = {series};
  ASSERT_NO_THROW(render_plot(spec, "|touch pwn_pipe;/plot.svg"));
  EXPECT_EQ(files(), (std::set<std::string>{"|touch pwn_pipe;/plot.svg"}));
}

// A stand-in gnuplot that exits 0 after writing a cut image, as gnuplot does on a full disk.
class TruncatingGnuplot : public PlotSafetyTest {
 protected:
  void SetUp() override {
    PlotSafetyTest::SetUp();
    fs::create_directory(dir_ / "bin");
    const std::string fake = (dir_ / "bin" / "gnuplot").string();
    std::ofstream(fake) << "#!/bin/sh\n"
                           "out=$(sed -n \"s/^set output [\\\"']\\(.*\\)[\\\"']$/\\1/p\" \"$1\")\n"
                           "case \"$out\" in\n"
                           "  *.svg) printf '<?xml version=\"1.0\"?>\\n<svg>\\n<g>' > \"$out\" ;;\n"
                           "  *) printf '\\211PNG\\r\\n\\032\\n\\0\\0\\0\\rIHDR' > \"$out\" ;;\n"
                           "esac\n";
    chmod(fake.c_str(), 0755);
    old_path_ = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", ((dir_ / "bin").string() + ":" + old_path_).c_str(), 1);
  }
  void TearDown() override {
    setenv("PATH", old_path_.c_str(), 1);
    PlotSafetyTest::TearDown();
  }
  std::string old_path_;
};

TEST_F(TruncatingGnuplot, ACutImageIsAnErrorAndReplacesNothing) {
  Trace trace({"t", "y"});
  trace.push({0, 1});
  trace.push({1, 2});
  PlotSpec spec;
  PlotSeries series;
  series.trace = &trace;
  series.x = "t";
  series.y = {"y"};
  spec.series = {series};
  std::ofstream(dir_ / "old.png") << "the previous plot";
  for (const char* name : {"old.png", "new.svg"}) {
    SCOPED_TRACE(name);
    try {
      render_plot(spec, name);
      ADD_FAILURE() << "a cut image was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("incomplete image"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(read(dir_ / "old.png"), "the previous plot");
  EXPECT_EQ(files(), (std::set<std::string>{"bin/gnuplot", "old.png"}));
}

}  // namespace
}  // namespace hoplab
