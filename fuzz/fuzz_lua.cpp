// Fuzz target: a Lua chunk run against the hop API in a sandboxed interpreter (lua_sandbox.hpp).
#include <cstdint>

#include "lua_sandbox.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hoplab::fuzz::init_sandbox("lua");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hoplab::fuzz::run_sandboxed(reinterpret_cast<const char*>(data), size);
  return 0;
}
