#pragma once
// What a running script needs from the way hoplab was started: where relative output paths
// land (batch mode's --out DIR), the command line for CSV sidecars, and the files written.
#include <filesystem>
#include <lua.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hoplab::lua {

struct RunContext {
  std::filesystem::path out_dir;  // empty: relative paths are relative to the working directory
  std::string command_line;
  std::vector<std::string> written;                  // every file a trace or plot wrote, in order
  nlohmann::json params = nlohmann::json::object();  // batch mode's --set values, for sidecars
  // With out_dir: refuse absolute paths too, so nothing is written outside out_dir (the fuzzer).
  bool confined = false;
  // False on MPI ranks other than 0 (engine/mpi.hpp): every rank runs the script and sees the same
  // results, and only rank 0 writes files; tr:csv, hop.plot, hop.animate and hop.view there
  // check their input and return the path without writing it.
  bool writes_files = true;

  // An output path, its parent folders created. Without out_dir, the path as given. With
  // out_dir (batch mode's --out), a relative path lands under out_dir and may not climb out of
  // it (InputError for "../x.csv" or "a/../../x.csv", judged on the path's text); an absolute
  // path is used as given (and reported as outside by the batch summary) unless `confined`.
  // Its folders are made when `make_folders` and this process writes files (writes_files).
  // A name with a NUL byte is refused (the system would cut it there). Errors name `parameter`.
  std::string output_path(const std::string& path, bool make_folders = true,
                          const std::string& parameter = "path") const;
  // True when `path` (as output_path returned it) lies inside out_dir.
  bool under_out_dir(const std::string& path) const;
};

// The context of the runtime that owns L (set by Runtime).
RunContext& run_context(lua_State* L);
void set_run_context(lua_State* L, RunContext* context);

}  // namespace hoplab::lua
