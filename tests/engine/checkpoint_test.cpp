// Checkpoints of the cell engine (engine/checkpoint.hpp): a study stopped part way and rerun
// with its journal computes only the missing cells and ends with exactly the result of an
// uninterrupted run; a journal cut short or damaged loses only its bad tail; a journal of
// another study, a missing folder, a folder, a file in use and a file that is no checkpoint
// are refused, and the refused file is left as it was.
#include "hoplab/engine/checkpoint.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "hoplab/core/errors.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/engine/cell_engine.hpp"

namespace hoplab {
namespace {

namespace fs = std::filesystem;

// Cell i: one row (i, 1 / i) — 1 / 0 is inf, and cell 3 gives NaN and -0, so the journal must
// keep every double bit for bit. Cells in `failing` raise. `computed` counts the cells run.
struct Counted final : CellWorker {
  Counted(std::atomic<int>& computed, std::vector<std::size_t> failing, bool slow)
      : computed_(computed), failing_(std::move(failing)), slow_(slow) {}
  CellRows compute(std::size_t i) override {
    ++computed_;
    if (slow_) std::this_thread::sleep_for(std::chrono::microseconds(200));
    for (std::size_t f : failing_)
      if (f == i) throw std::runtime_error("cell " + std::to_string(i) + " raised");
    if (i == 3) return {{}, {NAN, -0.0}};
    return {{}, {static_cast<double>(i), 1.0 / static_cast<double>(i)}};
  }
  std::atomic<int>& computed_;
  std::vector<std::size_t> failing_;
  bool slow_;
};

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoplab-checkpoint-XXXXXX";
    dir_ = mkdtemp(pattern);
    path_ = (dir_ / "study.ckpt").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  Study study(std::size_t cells = 30, std::vector<std::size_t> failing = {}, bool slow = false) {
    Study s;
    s.cells = cells;
    s.key_columns = {"job"};
    s.key = [](std::size_t i) { return std::vector<double>{static_cast<double>(i + 1)}; };
    s.value_columns = {"a", "b"};
    s.make_worker = [this, failing, slow] {
      return std::make_unique<Counted>(computed_, failing, slow);
    };
    s.identity = {{"grid", {0.1, 0.2}}, {"k", 4000}};
    return s;
  }
  StudyResult run(const Study& s, OnError on_error = OnError::stop, bool stop_early = false) {
    EngineOptions options;
    options.workers = 2;
    options.checkpoint = path_;
    options.on_error = on_error;
    // Stops after a few cells, as Ctrl-C (or kill -9 after the journal's last write) would.
    if (stop_early) options.progress = [](std::size_t, std::size_t) { request_interrupt(); };
    computed_ = 0;
    StudyResult result = run_study(s, options);
    clear_interrupt();
    return result;
  }
  std::string bytes() const {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }
  void write_bytes(const std::string& text) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << text;
  }
  std::string refusal(const Study& s) {
    try {
      run(s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "not refused";
  }

  fs::path dir_;
  std::string path_;
  std::atomic<int> computed_{0};
};

// The cells of two results are the same, bit for bit.
void expect_same(const StudyResult& a, const StudyResult& b) {
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    SCOPED_TRACE("cell " + std::to_string(i));
    EXPECT_EQ(a.cells[i].status, b.cells[i].status);
    EXPECT_EQ(a.cells[i].message, b.cells[i].message);
    const auto& x = a.cells[i].rows.values;
    const auto& y = b.cells[i].rows.values;
    ASSERT_EQ(x.size(), y.size());
    if (!x.empty()) {
      EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0);
    }
  }
}

StudyResult uninterrupted(const Study& s, OnError on_error = OnError::stop) {
  EngineOptions options;
  options.on_error = on_error;
  return run_study(s, options);
}

TEST_F(CheckpointTest, AStudyStoppedPartWayResumesWithOnlyTheMissingCells) {
  const Study s = study(3000, {}, true);
  const StudyResult first = run(s, OnError::stop, true);
  ASSERT_EQ(first.end, StudyEnd::interrupted);
  ASSERT_GT(first.cells_done, 0u);
  ASSERT_LT(first.cells_done, 3000u);
  const StudyResult resumed = run(s);
  EXPECT_EQ(resumed.end, StudyEnd::complete);
  EXPECT_EQ(resumed.cells_resumed, first.cells_done);
  EXPECT_EQ(static_cast<std::size_t>(computed_.load()), 3000 - first.cells_done);
  expect_same(resumed, uninterrupted(s));
  EXPECT_TRUE(std::isnan(resumed.cells[3].rows.values[0]));
  EXPECT_TRUE(std::signbit(resumed.cells[3].rows.values[1]));

  const StudyResult again = run(s);  // everything is in the journal now
  EXPECT_EQ(computed_.load(), 0);
  EXPECT_EQ(again.cells_resumed, 3000u);
  expect_same(again, resumed);
}

TEST_F(CheckpointTest, APartialLastRecordIsDroppedAndItsCellComputedAgain) {
  const Study s = study();
  run(s);
  const std::string whole = bytes();
  for (std::size_t cut : {1, 7, 20}) {  // inside a record's payload, its header, and more
    SCOPED_TRACE("cut " + std::to_string(cut));
    write_bytes(whole.substr(0, whole.size() - cut));
    const StudyResult resumed = run(s);
    EXPECT_FALSE(resumed.checkpoint_note.empty());
    EXPECT_NE(resumed.checkpoint_note.find("dropped its last "), std::string::npos);
    EXPECT_EQ(computed_.load(), 1);  // a record is 45 bytes: only the last one is cut
    expect_same(resumed, uninterrupted(s));
    // The cut tail was replaced by whole records: a rerun reads every cell and drops nothing.
    const StudyResult again = run(s);
    EXPECT_EQ(computed_.load(), 0);
    EXPECT_TRUE(again.checkpoint_note.empty());
  }
}

TEST_F(CheckpointTest, ADamagedRecordIsDroppedWithEverythingAfterIt) {
  const Study s = study();
  run(s);
  std::string damaged = bytes();
  const std::size_t at = damaged.size() / 2;
  damaged[at] = static_cast<char>(damaged[at] ^ 0x20);
  write_bytes(damaged);
  const StudyResult resumed = run(s);
  EXPECT_GT(computed_.load(), 0);
  EXPECT_LT(computed_.load(), 30);
  EXPECT_FALSE(resumed.checkpoint_note.empty());
  expect_same(resumed, uninterrupted(s));
}

TEST_F(CheckpointTest, AJournalOfAnotherStudyIsRefusedAndLeftAsItWas) {
  const Study s = study();
  run(s);
  const std::string kept = bytes();
  Study other = s;
  other.identity["k"] = 5000;
  EXPECT_EQ(refusal(other),
            "checkpoint must be a checkpoint of this study (or a new file), got \"" + path_ +
                "\" (written for another study, /study/k: 4000 in the file, 5000 here; give "
                "another path, or delete it to start again)");
  Study bigger = study(31);
  EXPECT_NE(refusal(bigger).find("/cells: 30 in the file, 31 here"), std::string::npos);
  EXPECT_EQ(bytes(), kept);

  write_bytes("x,y\n1,2\n");
  EXPECT_NE(refusal(s).find("(not a hoplab checkpoint)"), std::string::npos);
  EXPECT_EQ(bytes(), "x,y\n1,2\n");
  std::string header = kept.substr(0, 40);
  header[30] = static_cast<char>(header[30] ^ 1);
  write_bytes(header + kept.substr(40));
  EXPECT_NE(refusal(s).find("a damaged header"), std::string::npos);
}

// A header whose checksum is right but whose text is no JSON (a journal written by hand, or by
// another tool) names no study: it is refused, whatever study reads it.
TEST_F(CheckpointTest, AHeaderThatDoesNotParseIsRefused) {
  const Study s = study();
  run(s);
  const std::string kept = bytes();
  const std::string magic = "HOPLAB-CHECKPOINT\n";
  const std::string garbage = "{\"grid\": [0.1, 0.2], \"k\": 4000";  // no closing brace
  auto u32 = [](std::uint32_t v) {
    std::string out(4, '\0');
    for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    return out;
  };
  const std::uint32_t crc = [&] {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char byte : garbage) {
      c ^= byte;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
  }();
  const std::uint32_t length = [&] {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(static_cast<unsigned char>(kept[magic.size() + 4 + i]))
           << (8 * i);
    return v;
  }();
  const std::string records = kept.substr(magic.size() + 12 + length);
  write_bytes(magic + u32(1) + u32(static_cast<std::uint32_t>(garbage.size())) + u32(crc) +
              garbage + records);
  Study other = s;
  other.identity["k"] = 5000;
  for (const Study* reader : std::vector<const Study*>{&s, &other})
    EXPECT_NE(refusal(*reader).find("a header that does not parse"), std::string::npos)
        << refusal(*reader);
  EXPECT_EQ(computed_.load(), 0);
}

TEST_F(CheckpointTest, APathThatCannotBeAJournalIsRefusedBeforeAnyCellRuns) {
  const Study s = study();
  path_ = (dir_ / "missing" / "study.ckpt").string();
  EXPECT_EQ(refusal(s),
            "checkpoint must be a file in an existing folder this process can write, "
            "got \"" +
                path_ + "\" (No such file or directory)");
  EXPECT_EQ(computed_.load(), 0);
  path_ = dir_.string();
  EXPECT_NE(refusal(s).find("checkpoint must be a file in an existing folder"), std::string::npos);
  path_ = (dir_ / "study.ckpt").string();
  Checkpoint open(path_, nlohmann::json::object(), 1);  // another study has it open
  EXPECT_NE(refusal(s).find("(another hoplab process has it open)"), std::string::npos);
}

TEST_F(CheckpointTest, RecordedFailuresAreResumedAndStoppingOnesComputedAgain) {
  const Study failing = study(30, {5});
  const StudyResult recorded = run(failing, OnError::record);
  EXPECT_EQ(recorded.cells_failed, 1u);
  const StudyResult resumed = run(failing, OnError::record);
  EXPECT_EQ(computed_.load(), 0);
  EXPECT_EQ(resumed.cells[5].message, "cell 5 raised");
  expect_same(resumed, uninterrupted(failing, OnError::record));

  fs::remove(path_);
  const StudyResult stopped = run(failing);
  EXPECT_EQ(stopped.end, StudyEnd::failed);
  const StudyResult fixed = run(study(30));  // the same study, the cause fixed: 5 runs again
  EXPECT_EQ(fixed.end, StudyEnd::complete);
  EXPECT_EQ(fixed.cells[5].status, CellStatus::done);
  EXPECT_GE(computed_.load(), 1);
}

}  // namespace
}  // namespace hoplab
