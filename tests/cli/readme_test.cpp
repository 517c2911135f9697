// The README's REPL transcripts are real: every ```text block with `hop> ` lines is replayed
// through `hoplab -i` in one session (the tour's blocks build on each other), and what the REPL
// prints must be what the README shows, line for line.
#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

struct Transcript {
  std::string input;     // the lines typed after "hop> " and ".. "
  std::string expected;  // what `hoplab -i` prints for them: prompts without echo, then output
};

bool starts_with(const std::string& line, const std::string& prefix) {
  return line.compare(0, prefix.size(), prefix) == 0;
}

// Adds one README block: lines before the first prompt ("$ hoplab", the banner) are the
// terminal's, not the REPL's on a pipe.
void add_block(const std::string& block, Transcript& transcript) {
  if (block.find("hop> ") == std::string::npos) return;
  std::istringstream lines(block);
  std::string line;
  bool started = false;
  while (std::getline(lines, line)) {
    started = started || starts_with(line, "hop> ");
    if (!started) continue;
    for (const std::string prompt : {"hop> ", ".. "}) {
      if (starts_with(line, prompt)) {
        transcript.input += line.substr(prompt.size()) + "\n";
        transcript.expected += prompt;
        line.clear();
        break;
      }
    }
    if (!line.empty()) transcript.expected += line + "\n";
  }
}

Transcript readme_transcript(const std::string& readme) {
  Transcript transcript;
  const std::string open = "```text\n", close = "```";
  for (std::size_t start = readme.find(open); start != std::string::npos;
       start = readme.find(open, start)) {
    start += open.size();
    const std::size_t end = readme.find(close, start);
    add_block(readme.substr(start, end - start), transcript);
    start = end + close.size();
  }
  transcript.expected += "hop> ";  // the prompt that meets the end of input
  return transcript;
}

using ReadmeTest = CliTest;

TEST_F(ReadmeTest, EveryReplTranscriptPrintsWhatTheReadmeShows) {
  std::ifstream file(std::string(HOPLAB_SOURCE_DIR) + "/README.md");
  std::stringstream readme;
  readme << file.rdbuf();
  const Transcript transcript = readme_transcript(readme.str());
  ASSERT_GT(transcript.input.size(), 1000u) << "the README's tour transcripts were not found";

  ProcessOptions options;
  options.input = transcript.input;
  options.working_directory = dir_.string();  // the files the tour writes land here
  options.env = {"COLUMNS=100", "HOME=" + dir_.string()};
  const ProcessResult result = run_hoplab({"-i"}, options);
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(result.out, transcript.expected);
}

}  // namespace
}  // namespace hoplab::test
