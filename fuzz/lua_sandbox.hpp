#pragma once
// The sandboxed interpreter of the Lua fuzz targets (fuzz_lua, fuzz_callbacks).
//
// The sandbox: no os.execute, io, require/package, dofile/loadfile, debug, os.exit, os.remove,
// os.rename, os.tmpname or os.setlocale; load takes text chunks only (binary chunks are
// refused); print formats its arguments and drops them. Files can only be written under a
// private temporary folder (the run is confined to it: relative paths land there, absolute
// ones are refused; it is emptied after each input), and
// PATH points nowhere, so hop.plot finds no gnuplot. Each input gets a budget: 5e6 Lua
// instructions, 256 MiB of Lua memory and 0.5 s of wall time, after which the interrupt flag is
// raised so C++ loops stop too (they poll it); a computation that does not poll it is what
// libFuzzer's -timeout then reports.
#include <cstddef>

namespace hoplab::fuzz {

// Makes the private folder (named after `target`), points PATH nowhere, starts the watchdog.
void init_sandbox(const char* target);

// Runs the Lua text chunk in a fresh sandboxed runtime, then empties the private folder.
void run_sandboxed(const char* text, std::size_t size);

}  // namespace hoplab::fuzz
