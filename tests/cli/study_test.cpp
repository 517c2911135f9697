// Studies as a user runs them with the built executable: a sweep killed by SIGKILL mid-way and
// rerun with its checkpoint writes the CSV an uninterrupted run writes, byte for byte; under
// mpirun (built with MPI) three ranks write the CSVs of one process, byte for byte, from rank 0
// alone, and ranks whose scripts run different studies stop with an error instead of waiting.
#include <signal.h>

#include <chrono>
#include <fstream>
#include <iterator>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using StudyCliTest = CliTest;

// A SLIP sweep of 2400 cells (about a second on two workers), a stability map and a batch of
// steps through hop.map, each written as CSV.
const char* kStudies =
    "print('rank ' .. hop.mpi.rank .. ' of ' .. hop.mpi.size) io.stdout:flush()\n"
    "local ckpt = params.ckpt\n"
    "local tr = hop.sweep{model = hop.slip{}, alpha = hop.range(0.3, 0.5, 60),\n"
    "  k = hop.range(3000, 6000, 40), E = 35, y = hop.range(0.28, 0.6, 60), checkpoint = ckpt}\n"
    "tr:csv('sweep.csv')\n"
    "hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.5, n_alpha = 5, k_min = 3000,\n"
    "  k_max = 6000, n_k = 4, E = 35, y_min = 0.28, y_max = 0.6, n = 30}:csv('map.csv')\n"
    "hop.map{n = 9, fn = function(i)\n"
    "  local r = hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.28 + 0.01 * i}\n"
    "  return {ok = r.ok, y = r.ok and r.y or 0 / 0}\n"
    "end}:csv('steps.csv')\n";

TEST_F(StudyCliTest, ASweepKilledMidWayResumesFromItsCheckpointToTheUninterruptedResult) {
  const auto script = write("study.lua", kStudies);
  const auto whole = run_hoplab({"run", script, "--out", (dir_ / "whole").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const std::string out = (dir_ / "resumed").string();
  ProcessOptions kill;
  kill.signal_on_output = "rank 0 of 1";
  kill.sigint_after = 0.4;
  kill.signal_number = SIGKILL;
  const auto killed = run_hoplab({"run", script, "--out", out, "--set", "ckpt=sweep.ckpt"}, kill);
  ASSERT_EQ(killed.exit_code, 128 + SIGKILL) << killed.err;
  ASSERT_FALSE(std::filesystem::exists(dir_ / "resumed" / "sweep.csv"));
  ASSERT_TRUE(std::filesystem::exists(dir_ / "resumed" / "sweep.ckpt"));

  const auto resumed = run_hoplab({"run", script, "--out", out, "--set", "ckpt=sweep.ckpt"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  // Some cells came from the journal, not all of them.
  EXPECT_TRUE(Contains(resumed.err, " of 2400 cells read from the checkpoint "));
  EXPECT_FALSE(Contains(resumed.err, "2400 of 2400 cells read"));
  EXPECT_EQ(read(dir_ / "resumed" / "sweep.csv"), read(dir_ / "whole" / "sweep.csv"));
}

#ifdef HOPLAB_MPIEXEC
ProcessResult mpirun(int ranks, const std::vector<std::string>& args) {
  ProcessOptions options;
  options.program = HOPLAB_MPIEXEC;
  // Open MPI's own libraries leave allocations at exit that LeakSanitizer reports (none in
  // hoplab's frames); the ranks keep every other ASan and UBSan check.
  options.env = {"ASAN_OPTIONS=detect_leaks=0:halt_on_error=1"};
  std::vector<std::string> all = {"--oversubscribe", "--allow-run-as-root", "-n",
                                  std::to_string(ranks), HOPLAB_EXE};
  all.insert(all.end(), args.begin(), args.end());
  return run_hoplab(all, options);
}
#endif

TEST_F(StudyCliTest, ThreeMpiRanksWriteTheCsvBytesOfOneProcessFromRankZero) {
#ifndef HOPLAB_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  const auto script = write("study.lua", kStudies);
  const auto one = run_hoplab({"run", script, "--out", (dir_ / "one").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto three = mpirun(3, {"run", script, "--out", (dir_ / "three").string()});
  ASSERT_EQ(three.exit_code, 0) << three.out << three.err;
  for (int rank = 0; rank < 3; ++rank)
    EXPECT_TRUE(Contains(three.out, "rank " + std::to_string(rank) + " of 3"));
  for (const char* csv : {"sweep.csv", "map.csv", "steps.csv"}) {
    SCOPED_TRACE(csv);
    const std::string bytes = read(dir_ / "three" / csv);
    EXPECT_GT(bytes.size(), 100u);
    EXPECT_EQ(bytes, read(dir_ / "one" / csv));
  }
  std::size_t files = 0;  // the three CSVs and their sidecars, written once
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "three")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 6u);
  // One summary line for the job, from rank 0.
  const std::string summary = "hoplab run: ";
  EXPECT_EQ(three.err.find(summary), three.err.rfind(summary)) << three.err;
#endif
}

TEST_F(StudyCliTest, MpiRanksThatRunDifferentStudiesStopWithAnError) {
#ifndef HOPLAB_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  const auto script = write("diverge.lua",
                            "local alpha = hop.mpi.rank == 1 and 0.31 or 0.3\n"
                            "hop.sweep{model = hop.slip{}, alpha = alpha, E = 35,\n"
                            "          y = hop.range(0.28, 0.6, 20)}\n");
  const auto result = mpirun(3, {"run", script, "--out", (dir_ / "out").string()});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_TRUE(Contains(result.err, "hop.sweep: MPI rank 1 runs another study than rank 0"));
#endif
}

TEST_F(StudyCliTest, TheDeathOfOneMpiRankEndsTheOthersWithinSeconds) {
#ifndef HOPLAB_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  // Rank 1 is killed (SIGKILL, by a shell it starts) as a study begins; rank 0, waiting for its
  // cells, is ended by mpirun, which says which rank died and how (issue 27 item 3).
  const auto script = write(
      "die.lua",
      "local pid = io.open('/proc/self/stat'):read('n')\n"
      "print('rank ' .. hop.mpi.rank .. ' pid ' .. pid) io.stdout:flush()\n"
      "if hop.mpi.rank == 1 then os.execute('kill -KILL $PPID') end\n"
      "hop.sweep{model = hop.slip{}, alpha = hop.range(0.3, 0.5, 400),\n"
      "  k = hop.range(3000, 6000, 400), E = 35, y = hop.range(0.28, 0.6, 8)}:csv('s.csv')\n");
  const auto start = std::chrono::steady_clock::now();
  const auto result = mpirun(2, {"run", script, "--out", (dir_ / "out").string()});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(result.exit_code, 0);
  EXPECT_LT(seconds, 30) << "the sweep alone takes minutes";
  EXPECT_TRUE(Contains(result.out + result.err, "exited on signal 9")) << result.out << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "s.csv"));
  // Rank 0 is gone too: no process, or a zombie left to a PID 1 that does not reap.
  const auto at = result.out.find("rank 0 pid ");
  ASSERT_NE(at, std::string::npos) << result.out;
  std::ifstream stat("/proc/" + std::to_string(std::stoi(result.out.substr(at + 11))) + "/stat");
  const std::string state((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(state.empty() || state.find(") Z ") != std::string::npos) << state;
#endif
}

}  // namespace
}  // namespace hoplab::test
