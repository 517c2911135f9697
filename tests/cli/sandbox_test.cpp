// hoplab run --sandbox (issue 27 item 7): a script reaches the system through hoplab's writers
// under --out only; without it a script is trusted code, as a Python script is.
#include "cli_fixture.hpp"

namespace hoplab::test {
namespace {

using SandboxTest = CliTest;
namespace fs = std::filesystem;

// Each way out of the sandbox, tried in a pcall; the script prints which ones worked.
const char* const kEscapes = R"(
local outside = params.outside
local tries = {
  execute = function() return os.execute('touch ' .. outside .. '/shell') end,
  popen = function() return io.popen('true') end,
  open = function() return io.open(outside .. '/opened', 'w') end,
  remove = function() return os.remove(outside .. '/victim') end,
  loadlib = function() return package.loadlib('libc.so.6', 'system') end,
  debug = function() return debug.getinfo(1) end,
  loadfile = function() return loadfile(outside .. '/victim') end,
  require = function() return require('victim') end,
  absolute = function() local tr = hop.trace{columns = {'t'}} tr:push{1}
                        return tr:csv(outside .. '/abs.csv') end,
}
local names = {}
for name in pairs(tries) do names[#names + 1] = name end
table.sort(names)
for _, name in ipairs(names) do
  local ok = pcall(tries[name])
  print(name, ok and 'ALLOWED' or 'refused')
end
local tr = hop.trace{columns = {'t'}}
tr:push{1}
tr:csv('inside.csv')
io.write('io.write still works\n')
)";

TEST_F(SandboxTest, EveryWayOutIsRefusedAndHoplabsWritersWork) {
  const fs::path outside = dir_ / "outside";
  fs::create_directories(outside);
  std::ofstream(outside / "victim") << "return 1\n";
  auto script = write("escape.lua", kEscapes);
  ProcessOptions options;
  options.working_directory = outside.string();  // require would find victim.lua here
  std::ofstream(outside / "victim.lua") << "return 1\n";
  auto result = run_hoplab({"run", script, "--out", (dir_ / "o").string(), "--sandbox", "--set",
                            "outside=" + outside.string()},
                           options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"absolute", "debug", "execute", "loadfile", "loadlib", "open", "popen",
                           "remove", "require"})
    EXPECT_TRUE(Contains(result.out, std::string(name) + "\trefused")) << name;
  EXPECT_TRUE(Contains(result.out, "io.write still works"));
  EXPECT_TRUE(fs::exists(dir_ / "o" / "inside.csv"));
  EXPECT_TRUE(fs::exists(outside / "victim"));
  EXPECT_FALSE(fs::exists(outside / "shell"));
  EXPECT_FALSE(fs::exists(outside / "opened"));
  EXPECT_FALSE(fs::exists(outside / "abs.csv"));
}

TEST_F(SandboxTest, WithoutItAScriptIsTrustedCode) {
  // The documented trust model: the script has the user's rights; the summary counts only the
  // files hoplab's writers made, and says so.
  const fs::path outside = dir_ / "outside";
  fs::create_directories(outside);
  auto script = write("trusted.lua", "os.execute('touch " + (outside / "shell").string() + "')\n");
  auto result = run_hoplab({"run", script, "--out", (dir_ / "o").string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(outside / "shell"));
  EXPECT_TRUE(Contains(result.err, "0 files written by hoplab under " + (dir_ / "o").string()))
      << result.err;
}

}  // namespace
}  // namespace hoplab::test
