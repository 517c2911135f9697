#include "function_code.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hoplab::lua {
namespace {

// Lua 5.4's instructions (lopcodes.h): 7 bits of opcode, then A (8 bits), k (1), B (8), C (8).
constexpr unsigned kGetUpval = 9;   // R[A] := UpValue[B]
constexpr unsigned kGetTabUp = 11;  // R[A] := UpValue[B][K[C]:string]
constexpr char kSignature[] = "\x1bLua\x54\x00\x19\x93\r\n\x1a\n";
constexpr std::size_t kSignatureSize = sizeof kSignature - 1;

struct BadChunk : std::runtime_error {
  BadChunk() : std::runtime_error("not a Lua 5.4 chunk") {}
};

// A chunk of lua_dump (ldump.c), read as lundump.c reads it.
class ChunkReader {
 public:
  explicit ChunkReader(const std::string& bytes) : bytes_(bytes) {}

  unsigned char byte() {
    if (at_ >= bytes_.size()) throw BadChunk();
    return static_cast<unsigned char>(bytes_[at_++]);
  }
  std::string raw(std::size_t n) {
    if (n > bytes_.size() - at_) throw BadChunk();
    std::string out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  // Sizes and ints: 7 bits a byte, most significant first, the last byte flagged 0x80.
  std::size_t size() {
    std::size_t x = 0;
    for (int i = 0;; ++i) {
      const unsigned char b = byte();
      if (i > 8) throw BadChunk();
      x = (x << 7) | (b & 0x7fu);
      if (b & 0x80u) return x;
    }
  }
  // A string: its length + 1 (0: none), then its bytes; nullptr-like "" for none.
  std::string text() {
    const std::size_t n = size();
    return n == 0 ? std::string() : raw(n - 1);
  }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

// One function of the chunk (ldump.c's dumpFunction) and the functions it defines.
struct Proto {
  std::vector<unsigned> instructions;
  std::vector<std::string> strings;  // the string constants, by index ("" for the others)
  std::vector<std::pair<unsigned char, unsigned char>> upvalues;  // instack, idx
  std::vector<Proto> children;
};

Proto read_function(ChunkReader& in, std::string& hashed) {
  Proto f;
  if (!in.text().empty()) throw BadChunk();  // a stripped chunk has no source name
  in.size();
  in.size();            // linedefined, lastlinedefined: left out of the hash
  hashed += in.raw(3);  // numparams, is_vararg, maxstacksize
  const std::size_t n_code = in.size();
  const std::string code = in.raw(n_code * 4);
  hashed += code;
  f.instructions.resize(n_code);
  std::memcpy(f.instructions.data(), code.data(), code.size());
  f.strings.resize(in.size());
  for (std::string& constant : f.strings) {
    const unsigned char tag = in.byte();
    hashed += static_cast<char>(tag);
    if (tag == 3 || tag == 19)  // integer, float
      hashed += in.raw(8);
    else if (tag == 4 || tag == 20)  // short, long string
      hashed += std::to_string((constant = in.text()).size()) + ":" + constant;
    else if (tag != 0 && tag != 1 && tag != 17)  // nil, false, true
      throw BadChunk();
  }
  f.upvalues.resize(in.size());
  for (auto& [instack, idx] : f.upvalues) {
    const std::string descriptor = in.raw(3);  // instack, idx, kind
    hashed += descriptor;
    instack = static_cast<unsigned char>(descriptor[0]);
    idx = static_cast<unsigned char>(descriptor[1]);
  }
  f.children.resize(in.size());
  for (Proto& child : f.children) child = read_function(in, hashed);
  for (int debug = 0; debug < 4; ++debug)
    if (in.size() != 0) throw BadChunk();  // stripped: no lines, locals or upvalue names
  return f;
}

// The globals `f` and the functions it defines read; `env` flags its upvalues that are _ENV.
void scan_globals(const Proto& f, const std::vector<bool>& env, FunctionCode& out) {
  for (unsigned instruction : f.instructions) {
    const unsigned op = instruction & 0x7fu, b = (instruction >> 16) & 0xffu;
    const unsigned c = instruction >> 24;
    if (b >= env.size() || !env[b]) continue;
    if (op == kGetTabUp && c < f.strings.size())
      out.globals.push_back(f.strings[c]);
    else if (op == kGetUpval)  // _ENV itself as a value: names computed at run time
      out.globals_complete = false;
  }
  for (const Proto& child : f.children) {
    // A defined function's upvalue is _ENV when it is an upvalue of `f` that is (instack 0).
    std::vector<bool> child_env;
    for (const auto& [instack, idx] : child.upvalues)
      child_env.push_back(instack == 0 && idx < env.size() && env[idx]);
    scan_globals(child, child_env, out);
  }
}

int collect_bytes(lua_State*, const void* data, size_t size, void* out) {
  static_cast<std::string*>(out)->append(static_cast<const char*>(data), size);
  return 0;
}

std::string hex_hash(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a
  for (char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace

FunctionCode function_code(lua_State* L, int index) {
  index = lua_absindex(L, index);
  std::string chunk;
  lua_pushvalue(L, index);
  lua_dump(L, collect_bytes, &chunk, 1);  // 1: strip the debug information
  lua_pop(L, 1);
  std::vector<bool> env;  // the live function still has its upvalues' names
  for (int i = 1; const char* name = lua_getupvalue(L, index, i); ++i) {
    env.push_back(std::strcmp(name, "_ENV") == 0);
    lua_pop(L, 1);
  }
  FunctionCode out;
  try {
    ChunkReader in(chunk);
    if (in.raw(kSignatureSize) != std::string(kSignature, kSignatureSize)) throw BadChunk();
    // sizeof Instruction, lua_Integer, lua_Number; LUAC_INT, LUAC_NUM; the main upvalue count
    const std::string sizes = in.raw(3);
    if (sizes != std::string("\x04\x08\x08", 3)) throw BadChunk();
    in.raw(8 + 8 + 1);
    std::string hashed;
    const Proto main = read_function(in, hashed);
    out.hash = hex_hash(hashed);
    out.globals_complete = true;
    scan_globals(main, env, out);
  } catch (const BadChunk&) {
    out = FunctionCode{hex_hash(chunk), {}, false};
  }
  std::sort(out.globals.begin(), out.globals.end());
  out.globals.erase(std::unique(out.globals.begin(), out.globals.end()), out.globals.end());
  return out;
}

}  // namespace hoplab::lua
