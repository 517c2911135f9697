// Signals while hoplab waits for a helper program (issue 27 item 3): Ctrl-C, SIGTERM and SIGHUP
// during hop.plot's gnuplot (PNG and SVG) or hop.animate's ffmpeg end hoplab with 130, 143 or
// 129, kill and reap the helper and everything it started (its process group), and leave no
// .NAME.tmp-XXXXXX file; a helper never outlives hoplab, even one killed by SIGKILL. The
// helpers here are slow stand-ins first on PATH: a script that notes its pid, then sleeps.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <thread>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

namespace fs = std::filesystem;

class ChildSignalTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    fs::create_directories(dir_ / "bin");
    fs::create_directories(dir_ / "out");
    fs::create_directories(dir_ / "tmp");
  }
  // A stand-in for `program` that writes its pid (atomically) and then sleeps for a minute in a
  // child of its own, so a helper's children count too.
  std::string slow_program(const std::string& program) {
    const fs::path path = dir_ / "bin" / program;
    write("bin/" + program,
          "#!/bin/sh\nsleep 60 &\necho $! > \"$0.grandchild\"\necho $$ > \"$0.tmp\"\n"
          "mv \"$0.tmp\" \"$0.pid\"\nwait\n");
    fs::permissions(path, fs::perms::owner_all);
    return path.string() + ".pid";
  }
  ProcessResult run(const std::string& script, const std::string& marker, int signal_number,
                    bool group = false) {
    ProcessOptions options;
    options.working_directory = dir_.string();
    options.env = {"PATH=" + (dir_ / "bin").string() + ":" + std::getenv("PATH"),
                   "TMPDIR=" + (dir_ / "tmp").string()};
    options.signal_on_file = marker;
    options.sigint_after = 0.2;
    options.signal_number = signal_number;
    options.signal_group = group;
    return run_hoplab({"run", write("s.lua", script), "--out", (dir_ / "out").string()}, options);
  }
  static pid_t pid_in(const std::string& file) {
    std::ifstream in(file);
    pid_t pid = 0;
    in >> pid;
    return pid;
  }
  // True when the process `pid` ends within a few seconds: it no longer exists, or it is a
  // zombie (a helper's child whose parent died is left to PID 1, which may never reap it).
  static bool gone(pid_t pid) {
    for (int i = 0; pid > 0 && i < 300; ++i) {
      if (kill(pid, 0) != 0 && errno == ESRCH) return true;
      std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
      std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
      const std::size_t paren = text.rfind(')');
      if (paren != std::string::npos && text.compare(paren, 4, ") Z ") == 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  // The .NAME.tmp-XXXXXX files left in the output folder, and the scripts, logs and folders
  // of the helpers left in TMPDIR.
  std::vector<std::string> leftovers() const {
    std::vector<std::string> names;
    for (const char* folder : {"out", "tmp"})
      for (const auto& entry : fs::directory_iterator(dir_ / folder))
        names.push_back(entry.path().string());
    return names;
  }
  void expect_clean(const ProcessResult& result, int status, const std::string& marker) {
    EXPECT_EQ(result.exit_code, status) << result.err;
    const pid_t child = pid_in(marker);
    ASSERT_GT(child, 0) << "the helper never started";
    EXPECT_TRUE(gone(child)) << "the helper " << child << " outlived hoplab";
    const std::string grandchild_file = marker.substr(0, marker.size() - 4) + ".grandchild";
    const pid_t grandchild = pid_in(grandchild_file);
    EXPECT_TRUE(gone(grandchild)) << "the helper's child " << grandchild << " outlived hoplab";
    EXPECT_TRUE(leftovers().empty()) << leftovers().front();
  }
};

const char* kPlot =
    "local tr = hop.trace{columns = {'t', 'y'}, data = {t = {0, 1}, y = {1, 2}}}\n"
    "hop.plot{trace = tr, y = 'y', out = 'p.%s'}\nprint('the script went on')\n";

std::string plot_script(const std::string& extension) {
  char text[512];
  std::snprintf(text, sizeof text, kPlot, extension.c_str());
  return text;
}

TEST_F(ChildSignalTest, CtrlCDuringGnuplotEndsTheRunWith130) {
  for (const std::string extension : {"png", "svg"}) {
    SCOPED_TRACE(extension);
    const std::string marker = slow_program("gnuplot");
    const ProcessResult result = run(plot_script(extension), marker, SIGINT);
    expect_clean(result, 130, marker);
    EXPECT_FALSE(Contains(result.out, "the script went on"));
    fs::remove(marker);
  }
}

TEST_F(ChildSignalTest, CtrlCAtTheTerminalReachesHoplabNotJustGnuplot) {
  const std::string marker = slow_program("gnuplot");
  const ProcessResult result = run(plot_script("png"), marker, SIGINT, true);
  expect_clean(result, 130, marker);
  EXPECT_FALSE(Contains(result.out, "the script went on"));
}

TEST_F(ChildSignalTest, SigtermAndSighupDuringGnuplotKillItAndEndHoplab) {
  for (const auto& [signal_number, status] : {std::pair{SIGTERM, 143}, std::pair{SIGHUP, 129}}) {
    SCOPED_TRACE(signal_number);
    const std::string marker = slow_program("gnuplot");
    expect_clean(run(plot_script("png"), marker, signal_number), status, marker);
    fs::remove(marker);
  }
}

TEST_F(ChildSignalTest, SignalsDuringFfmpegKillItAndEndHoplab) {
  const std::string script =
      "local run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = hop.deg(18.5)}\n"
      "hop.animate{run = run, out = 'a.mp4', fps = 5}\nprint('the script went on')\n";
  for (const auto& [signal_number, status] :
       {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}, std::pair{SIGHUP, 129}}) {
    SCOPED_TRACE(signal_number);
    const std::string marker = slow_program("ffmpeg");
    const ProcessResult result = run(script, marker, signal_number);
    expect_clean(result, status, marker);
    EXPECT_FALSE(Contains(result.out, "the script went on"));
    fs::remove(marker);
  }
}

TEST_F(ChildSignalTest, AHelperDiesWithAHoplabKilledByKill9) {
  const std::string marker = slow_program("gnuplot");
  const ProcessResult result = run(plot_script("png"), marker, SIGKILL);
  EXPECT_EQ(result.exit_code, 128 + SIGKILL);
  EXPECT_TRUE(gone(pid_in(marker))) << "the helper outlived hoplab";
  const pid_t grandchild = pid_in(marker.substr(0, marker.size() - 4) + ".grandchild");
  if (grandchild > 0) kill(grandchild, SIGKILL);  // only the helper itself gets the parent's death
}

}  // namespace
}  // namespace hoplab::test
