// A fatal signal undoes every registered change, then still kills the process with that signal.
// Each case runs in a forked child that raises the signal itself.
#include "hoplab/core/signal_cleanup.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hoplab {
namespace {

namespace fs = std::filesystem;

class SignalCleanupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-signal-XXXXXX";
    dir_ = mkdtemp(pattern);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream((dir_ / name).string()) << text;
    return (dir_ / name).string();
  }
  static std::string read(const std::string& path) {
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
  }
  // Runs `body` in a child that then raises `signal_number`; returns the signal that ended it.
  template <class Body>
  static int die_in_child(int signal_number, Body body) {
    pid_t pid = fork();
    if (pid == 0) {
      body();
      raise(signal_number);
      _exit(0);  // not reached when the signal kills
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  fs::path dir_;
};

TEST_F(SignalCleanupTest, SigtermRemovesTemporariesAndStillKills) {
  const std::string temporary = file(".a.csv.tmp-XXXXXX", "half");
  EXPECT_EQ(
      die_in_child(SIGTERM, [&] { static SignalCleanup entry = SignalCleanup::remove(temporary); }),
      SIGTERM);
  EXPECT_FALSE(fs::exists(temporary));
}

TEST_F(SignalCleanupTest, SighupRollsBackAnUncommittedReplacement) {
  const std::string target = file("a.csv", "new");
  const std::string backup = file(".a.csv.old-XXXXXX", "old");
  const std::string created = file("a.csv.json", "new sidecar");
  EXPECT_EQ(
      die_in_child(SIGHUP,
                   [&] {
                     static std::atomic<bool> committed{false};
                     static SignalCleanup a = SignalCleanup::restore(backup, target, committed);
                     static SignalCleanup b = SignalCleanup::remove_unless(created, committed);
                   }),
      SIGHUP);
  EXPECT_EQ(read(target), "old");
  EXPECT_FALSE(fs::exists(backup));
  EXPECT_FALSE(fs::exists(created));
}

TEST_F(SignalCleanupTest, ACommittedReplacementKeepsTheNewFiles) {
  const std::string target = file("a.csv", "new");
  const std::string backup = file(".a.csv.old-XXXXXX", "old");
  const std::string created = file("a.csv.json", "new sidecar");
  EXPECT_EQ(
      die_in_child(SIGTERM,
                   [&] {
                     static std::atomic<bool> committed{true};
                     static SignalCleanup a = SignalCleanup::restore(backup, target, committed);
                     static SignalCleanup b = SignalCleanup::remove_unless(created, committed);
                   }),
      SIGTERM);
  EXPECT_EQ(read(target), "new");
  EXPECT_FALSE(fs::exists(backup));
  EXPECT_EQ(read(created), "new sidecar");
}

TEST_F(SignalCleanupTest, AReleasedEntryIsForgotten) {
  const std::string kept = file("kept.csv", "done");
  EXPECT_EQ(die_in_child(SIGTERM,
                         [&] {
                           SignalCleanup entry = SignalCleanup::remove(kept);
                           entry.release();
                         }),
            SIGTERM);
  EXPECT_TRUE(fs::exists(kept));
}

}  // namespace
}  // namespace hoplab
