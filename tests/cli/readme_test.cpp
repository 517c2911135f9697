// The documentation is real: every ```text block with `hop> ` lines in the README and in the
// tutorial is replayed through `hoplab -i`, one session a document (its blocks build on each
// other), and what the REPL prints must be what the document shows, line for line; the README's
// first batch run prints what it shows; and every relative link of the documents resolves.
#include <cctype>
#include <fstream>
#include <regex>
#include <set>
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

std::string read_source(const std::string& relative) {
  std::ifstream file(std::string(HOPLAB_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

using ReadmeTest = CliTest;

void expect_transcripts_replay(const std::string& document, std::size_t least_input,
                               const std::filesystem::path& dir) {
  const Transcript transcript = readme_transcript(read_source(document));
  ASSERT_GT(transcript.input.size(), least_input) << document << ": transcripts not found";
  ProcessOptions options;
  options.input = transcript.input;
  options.working_directory = dir.string();  // the files the tour writes land here
  options.env = {"COLUMNS=100", "HOME=" + dir.string()};
  const ProcessResult result = run_hoplab({"-i"}, options);
  EXPECT_EQ(result.exit_code, 0) << document;
  EXPECT_EQ(result.err, "") << document;
  EXPECT_EQ(result.out, transcript.expected) << document;
}

TEST_F(ReadmeTest, EveryReplTranscriptPrintsWhatTheReadmeShows) {
  expect_transcripts_replay("README.md", 300, dir_);
}

TEST_F(ReadmeTest, EveryReplTranscriptPrintsWhatTheTutorialShows) {
  expect_transcripts_replay("docs/TUTORIAL.md", 1000, dir_);
}

// The front page's batch run: the ```console block under its command is what it prints.
TEST_F(ReadmeTest, TheFirstBatchRunPrintsWhatTheReadmeShows) {
  const std::string readme = read_source("README.md");
  const std::string command =
      "$ build/src/cli/hoplab run examples/quickstart.lua --out out/quickstart --set steps=3\n";
  const std::size_t start = readme.find("```console\n" + command);
  ASSERT_NE(start, std::string::npos) << "the README's first batch run was not found";
  const std::size_t body = start + 11 + command.size();
  const std::string expected = readme.substr(body, readme.find("```", body) - body);
  ProcessOptions options;
  options.working_directory = dir_.string();
  const ProcessResult result =
      run_hoplab({"run", std::string(HOPLAB_SOURCE_DIR) + "/examples/quickstart.lua", "--out",
                  "out/quickstart", "--set", "steps=3"},
                 options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, expected);
  for (const char* file : {"quickstart.csv", "quickstart.csv.json", "quickstart.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out/quickstart" / file)) << file;
}

// GitHub's anchor of a heading: lower case, punctuation but - and _ dropped, spaces as -.
std::string anchor_of(const std::string& heading) {
  std::string anchor;
  for (unsigned char c : heading) {
    if (std::isalnum(c) || c == '-' || c == '_')
      anchor += static_cast<char>(std::tolower(c));
    else if (c == ' ')
      anchor += '-';
  }
  return anchor;
}

// The text of a document outside its fenced code blocks, and without inline code unless
// `keep_code` (a heading's anchor keeps the text of its code).
std::string prose_of(const std::string& text, bool keep_code = false) {
  std::istringstream lines(text);
  std::string out, line;
  bool fenced = false;
  while (std::getline(lines, line)) {
    const bool fence = line.rfind("```", 0) == 0;
    if (fence) fenced = !fenced;
    if (fenced || fence) continue;
    out += (keep_code ? line : std::regex_replace(line, std::regex("`[^`]*`"), "")) + "\n";
  }
  return out;
}

std::set<std::string> anchors_of(const std::string& text) {
  std::set<std::string> anchors;
  std::istringstream lines(prose_of(text, true));
  for (std::string line; std::getline(lines, line);) {
    std::smatch heading;
    if (std::regex_match(line, heading, std::regex("#+ (.*)")))
      anchors.insert(anchor_of(heading[1]));
  }
  return anchors;
}

TEST_F(ReadmeTest, EveryRelativeLinkOfTheDocumentsResolves) {
  namespace fs = std::filesystem;
  const fs::path source(HOPLAB_SOURCE_DIR);
  std::vector<std::string> documents = {"README.md", "CHANGELOG.md", "examples/cluster/README.md"};
  for (const auto& entry : fs::directory_iterator(source / "docs"))
    if (entry.path().extension() == ".md")
      documents.push_back("docs/" + entry.path().filename().string());
  int links = 0;
  for (const std::string& document : documents) {
    const std::string text = read_source(document);
    ASSERT_FALSE(text.empty()) << document;
    const std::string prose = prose_of(text);
    const std::regex link(R"(\]\(([^)\s]+)\))");
    for (std::sregex_iterator it(prose.begin(), prose.end(), link), end; it != end; ++it) {
      const std::string target = (*it)[1];
      if (target.rfind("http", 0) == 0 || target.rfind("mailto:", 0) == 0) continue;
      ++links;
      const std::size_t hash = target.find('#');
      const std::string file = target.substr(0, hash);
      const fs::path path =
          file.empty() ? source / document : (source / document).parent_path() / file;
      EXPECT_TRUE(fs::exists(path)) << document << ": " << target;
      if (hash == std::string::npos || !fs::exists(path)) continue;
      std::ifstream in(path);
      std::stringstream linked;
      linked << in.rdbuf();
      EXPECT_TRUE(anchors_of(linked.str()).count(target.substr(hash + 1)))
          << document << ": " << target;
    }
  }
  EXPECT_GT(links, 50);
}

}  // namespace
}  // namespace hoplab::test
