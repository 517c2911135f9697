#include "hoplab/core/csv.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hoplab/core/csv_format.hpp"
#include "hoplab/core/version.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

class CsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-csv-XXXXXX";
    dir_ = mkdtemp(pattern);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CsvTest, FullPrecisionRoundTripWithSidecar) {
  Trace trace({"t", "E_total", "custom"});
  const double third = 1.0 / 3.0;
  trace.push({0.0, third, std::nan("")});
  trace.push({1e-300, -2.5e17, INFINITY});
  trace.metadata()["model"] = {{"k", 4000}};
  auto path = (dir_ / "a.csv").string();
  write_csv(trace, path, {"hoplab run x.lua"});

  std::istringstream csv(slurp(path));
  std::string header, row1, row2;
  std::getline(csv, header);
  std::getline(csv, row1);
  std::getline(csv, row2);
  EXPECT_EQ(header, "t,E_total,custom");
  EXPECT_EQ(row1.substr(row1.find(',') + 1), "0.33333333333333331,nan");
  EXPECT_EQ(std::strtod(row1.c_str() + row1.find(',') + 1, nullptr), third);
  EXPECT_EQ(row2, "1e-300,-2.5e+17,inf");

  auto sidecar = nlohmann::json::parse(slurp(path + ".json"));
  EXPECT_EQ(sidecar["hoplab_version"], kVersion);
  EXPECT_EQ(sidecar["command"], "hoplab run x.lua");
  EXPECT_EQ(sidecar["rows"], 2);
  EXPECT_EQ(sidecar["columns"][1]["unit"], "J");
  EXPECT_EQ(sidecar["columns"][2]["unit"], "");
  EXPECT_EQ(sidecar["model"]["k"], 4000);
}

TEST_F(CsvTest, FailureLeavesNoFileBehind) {
  Trace trace({"t"});
  trace.push({1.0});
  EXPECT_THROW(write_csv(trace, (dir_ / "missing" / "a.csv").string(), {}), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(CsvTest, ReplacesAnOldFileWhole) {
  auto path = (dir_ / "b.csv").string();
  Trace big({"t"});
  for (int i = 0; i < 1000; ++i) big.push({double(i)});
  write_csv(big, path, {});
  Trace small({"t"});
  small.push({7.0});
  write_csv(small, path, {});
  EXPECT_EQ(slurp(path), "t\n7\n");
  // Readable by others, as a file written with fopen would be under the usual umask 022.
  const mode_t mask = umask(022);
  write_csv(small, path, {});
  umask(mask);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
  int files = 0;
  for (auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);  // b.csv and b.csv.json, no temporaries
}

TEST_F(CsvTest, ColumnNamesWithCommasQuotesAndLineBreaksAreQuoted) {
  Trace trace({"t", "a,b", "say \"hi\"", "two\nlines"});
  trace.push({1, 2, 3, 4});
  auto path = (dir_ / "q.csv").string();
  write_csv(trace, path, {});
  const std::string text = slurp(path);
  EXPECT_EQ(text, "t,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\"\n1,2,3,4\n");
  CsvReader reader(text, path);
  std::vector<std::string> header, row;
  ASSERT_TRUE(reader.next(header));
  EXPECT_EQ(header, trace.names());
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row.size(), 4u);
}

TEST_F(CsvTest, SidecarIsValidJsonWhateverTheBytes) {
  // Latin-1 and stray bytes in a column name, the command line and a metadata string.
  Trace trace({"t", "caf\xe9", "\xff"});
  trace.push({1, 2, 3});
  trace.metadata()["label"] = std::string("bad \xc3\x28 utf-8");
  auto path = (dir_ / "u.csv").string();
  ASSERT_NO_THROW(write_csv(trace, path, {"hoplab run 'd\xe9j\xe0.lua' --set name=\xfe"}));
  auto sidecar = nlohmann::json::parse(slurp(path + ".json"));  // throws on invalid UTF-8
  EXPECT_EQ(sidecar["columns"][1]["name"], "caf\xef\xbf\xbd");  // U+FFFD for the stray byte
  EXPECT_EQ(sidecar["columns"][2]["name"], "\xef\xbf\xbd");
  EXPECT_EQ(sidecar["command"],
            "hoplab run 'd\xef\xbf\xbdj\xef\xbf\xbd.lua' --set name=\xef\xbf\xbd");
  EXPECT_EQ(sidecar["label"], "bad \xef\xbf\xbd( utf-8");
  EXPECT_EQ(sidecar["rows"], 1);
  // The CSV keeps the bytes as given.
  EXPECT_EQ(slurp(path).substr(0, 9), "t,caf\xe9,\xff\n");
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// The sidecar's rename is made to fail (a folder sits where PATH.json goes) after the CSV's has
// succeeded: the CSV must get its old content back, so the pair on disk never disagrees.
TEST_F(CsvTest, FailedSecondRenameRollsTheFirstBack) {
  auto path = (dir_ / "pair.csv").string();
  Trace old_trace({"t"});
  old_trace.push({1.0});
  write_csv(old_trace, path, {});
  fs::remove(path + ".json");
  fs::create_directories(path + ".json/blocker");
  Trace new_trace({"t"});
  for (int i = 0; i < 20; ++i) new_trace.push({double(i)});
  EXPECT_THROW(write_csv(new_trace, path, {}), std::runtime_error);
  EXPECT_EQ(slurp(path), "t\n1\n");
  EXPECT_EQ(entries(dir_), (std::vector<std::string>{"pair.csv", "pair.csv.json"}));
  EXPECT_TRUE(fs::is_directory(path + ".json"));

  // A CSV that did not exist before is removed again.
  auto fresh = (dir_ / "fresh.csv").string();
  fs::create_directories(fresh + ".json/blocker");
  EXPECT_THROW(write_csv(new_trace, fresh, {}), std::runtime_error);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(entries(dir_),
            (std::vector<std::string>{"fresh.csv.json", "pair.csv", "pair.csv.json"}));
}

}  // namespace
}  // namespace hoplab
