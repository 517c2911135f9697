#include "repl.hpp"

#include <editline/readline.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "completion.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/safe_loading.hpp"
#include "pretty.hpp"

namespace hoplab::lua {
namespace {

constexpr const char* kPrompt = "hop> ";
constexpr const char* kContinuation = ".. ";

// Source of input lines: libedit on a terminal, plain stdin otherwise.
class LineReader {
 public:
  virtual ~LineReader() = default;
  // nullopt at end of input; an interrupted read (Ctrl-C) gives an empty line with
  // interrupt_requested() set.
  virtual std::optional<std::string> read(const char* prompt) = 0;
  virtual void remember(const std::string&) {}
};

// SIGINT at the prompt only flags the interrupt; the line being typed is dropped.
extern "C" void on_prompt_sigint(int) {
  request_interrupt();
}

// Installs on_prompt_sigint while a line is read (no default action: the REPL survives).
class PromptSignal {
 public:
  PromptSignal() {
    struct sigaction action {};
    action.sa_handler = on_prompt_sigint;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_);
  }
  ~PromptSignal() { sigaction(SIGINT, &previous_, nullptr); }
  PromptSignal(const PromptSignal&) = delete;
  PromptSignal& operator=(const PromptSignal&) = delete;

 private:
  struct sigaction previous_ {};
};

class PlainReader : public LineReader {
 public:
  std::optional<std::string> read(const char* prompt) override {
    PromptSignal signal;
    std::fputs(prompt, stdout);
    std::fflush(stdout);
    std::string line;
    if (std::getline(std::cin, line)) return line;
    if (!interrupt_requested() || std::feof(stdin)) return std::nullopt;
    // Ctrl-C interrupted the read: drop the line, keep reading.
    std::clearerr(stdin);
    std::cin.clear();
    std::fputs("\n", stdout);
    return std::string();
  }
};

lua_State* completion_state = nullptr;

std::string completion_before;  // the line before the word: option keys inside a call's table

char* completion_generator(const char* text, int state) {
  static std::vector<std::string> matches;
  static std::size_t next = 0;
  if (state == 0) {
    matches = protected_completions(completion_state, text, completion_before);
    next = 0;
  }
  if (next >= matches.size()) return nullptr;
  return strdup(matches[next++].c_str());
}

char** complete(const char* text, int start, int) {
  rl_attempted_completion_over = 1;  // never fall back to file names
  completion_before.assign(rl_line_buffer, static_cast<std::size_t>(std::max(start, 0)));
  return rl_completion_matches(text, completion_generator);
}

class EditlineReader : public LineReader {
 public:
  EditlineReader(lua_State* L, std::string history_path) : history_path_(std::move(history_path)) {
    completion_state = L;
    rl_readline_name = "hoplab";
    rl_attempted_completion_function = complete;
    rl_basic_word_break_characters = " \t\n\"\\'`@$><=;|&{(,+-*/%^~#[]";
    rl_completion_append_character = '\0';
    rl_catch_signals = 0;
    using_history();
    stifle_history(1000);
    if (!history_path_.empty()) read_history(history_path_.c_str());
  }
  ~EditlineReader() override {
    if (!history_path_.empty()) write_history(history_path_.c_str());
    completion_state = nullptr;
  }

  std::optional<std::string> read(const char* prompt) override {
    char* line = nullptr;
    {
      PromptSignal signal;
      line = readline(prompt);
    }
    if (interrupt_requested()) {
      std::free(line);
      std::fputs("\n", stdout);
      return std::string();
    }
    if (!line) return std::nullopt;
    std::string text(line);
    std::free(line);
    return text;
  }

  void remember(const std::string& chunk) override {
    if (!chunk.empty()) add_history(chunk.c_str());
  }

 private:
  std::string history_path_;
};

// True when `status` is a syntax error at the end of the chunk: more lines may complete it.
bool incomplete(lua_State* L, int status) {
  if (status != LUA_ERRSYNTAX) return false;
  std::size_t length;
  const char* message = lua_tolstring(L, -1, &length);
  const std::size_t mark = std::strlen("<eof>");
  return length >= mark && std::strcmp(message + length - mark, "<eof>") == 0;
}

enum class ChunkRead {
  compiled,      // the function is on the stack
  syntax_error,  // the message is on the stack
  dropped,       // Ctrl-C at the prompt: nothing on the stack
  end_of_input,
};

// Compiles a chunk, reading continuation lines while it is incomplete; a bare expression is
// compiled as "return <expression>" so that its value is printed.
ChunkRead read_chunk(lua_State* L, LineReader& reader, std::string& chunk) {
  auto first = reader.read(kPrompt);
  if (!first) return ChunkRead::end_of_input;
  chunk = *first;
  while (true) {
    if (interrupt_requested()) return ChunkRead::dropped;
    std::string as_expression = "return " + chunk + ";";
    if (luaL_loadbufferx(L, as_expression.data(), as_expression.size(), "=stdin", "t") == LUA_OK)
      return ChunkRead::compiled;
    lua_pop(L, 1);
    int status = luaL_loadbufferx(L, chunk.data(), chunk.size(), "=stdin", "t");
    locate_load_error(L, status, "=stdin");
    if (status == LUA_OK) return ChunkRead::compiled;
    if (!incomplete(L, status)) return ChunkRead::syntax_error;
    auto more = reader.read(kContinuation);
    if (!more) return ChunkRead::syntax_error;  // input ended inside a chunk: report it
    lua_pop(L, 1);
    chunk += "\n" + *more;
  }
}

// Prints its arguments readably, tab-separated, on one line.
int print_values(lua_State* L) {
  std::string line;
  for (int i = 1; i <= lua_gettop(L); ++i) line += (i > 1 ? "\t" : "") + pretty(L, i);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  return 0;
}

// The chunk's results, printed in protected mode (a __tostring may raise, or loop until
// Ctrl-C); a failure is reported and the session goes on.
void print_results(Runtime& runtime, int base) {
  lua_State* L = runtime.state();
  const int count = lua_gettop(L) - base;
  if (count == 0) return;
  lua_pushcfunction(L, print_values);
  lua_insert(L, base + 1);
  runtime.report(runtime.call(count, 0), "error printing the result: ");
  lua_settop(L, base);
}

}  // namespace

void run_repl(Runtime& runtime, const ReplOptions& options) {
  lua_State* L = runtime.state();
  std::unique_ptr<LineReader> reader;
  if (options.line_editing)
    reader = std::make_unique<EditlineReader>(L, options.history_path);
  else
    reader = std::make_unique<PlainReader>();

  std::string chunk;
  while (true) {
    clear_interrupt();
    int base = lua_gettop(L);
    ChunkRead read = read_chunk(L, *reader, chunk);
    if (read == ChunkRead::end_of_input) break;
    if (read == ChunkRead::dropped) continue;
    reader->remember(chunk);
    if (read != ChunkRead::compiled)
      runtime.report(LUA_ERRSYNTAX, "");
    else if (int status = runtime.call(0, LUA_MULTRET); status == LUA_OK)
      print_results(runtime, base);
    else
      runtime.report(status, "");
    lua_settop(L, base);
  }
  if (options.line_editing) std::fputs("\n", stdout);
}

}  // namespace hoplab::lua
