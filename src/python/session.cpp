#include "session.hpp"

#include <optional>

#include "convert.hpp"
#include "hoplab/core/interrupt.hpp"
#include "hoplab/lua/interrupt.hpp"
#include "python_errors.hpp"
#include "sigint.hpp"

namespace hoplab::python {
namespace {

// Ctrl-C stops calls on the main thread (sigint.hpp), where Python delivers KeyboardInterrupt.
unsigned long main_thread_ident = 0;

struct ProtectedBody {
  int (*body)(lua_State*, void*);
  void* data;
  std::exception_ptr* error;
};

int run_body(lua_State* L) {
  auto* call = static_cast<ProtectedBody*>(lua_touserdata(L, lua_upvalueindex(1)));
  int results = 0;
  try {
    results = call->body(L, call->data);
  } catch (const std::exception&) {  // Lua's own errors (C++ mode) are no std::exception
    *call->error = std::current_exception();
  }
  if (*call->error) {
    lua_pushliteral(L, "hoplab: a C++ or Python error");
    return lua_error(L);
  }
  return results;
}

// Pushes the function at "hop.terrain.steps" under the globals (raw lookups: nothing raises).
int push_path(lua_State* L, void* data) {
  const std::string& path = *static_cast<const std::string*>(data);
  lua_pushglobaltable(L);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot - start);
    if (!lua_istable(L, -1)) throw std::logic_error("hoplab: no Lua function " + path);
    lua_pushlstring(L, key.data(), key.size());
    lua_rawget(L, -2);
    lua_remove(L, -2);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return 1;
}

// Upvalue 1: the method's name; arguments: the object, then the call's arguments.
int call_method(lua_State* L) {
  lua_getfield(L, 1, lua_tostring(L, lua_upvalueindex(1)));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

struct PushCall {
  Session* session;
  const Callee* callee;
  const py::tuple* args;
  const py::object* options;
  const std::string* python_name;
};

// Pushes the function to call and its arguments.
int push_call(lua_State* L, void* data) {
  auto& call = *static_cast<PushCall*>(data);
  const auto session = call.session->shared_from_this();
  if (call.callee->object) {
    const LuaObject& object = *call.callee->object;
    if (object.session() != session)
      throw py::value_error(*call.python_name +
                            ": the object belongs to another thread's hoplab "
                            "session");
    if (call.callee->method.empty()) {
      lua_rawgeti(L, LUA_REGISTRYINDEX, object.ref());
    } else {
      lua_pushstring(L, call.callee->method.c_str());
      lua_pushcclosure(L, call_method, 1);
      lua_rawgeti(L, LUA_REGISTRYINDEX, object.ref());
    }
  } else {
    std::string path = call.callee->path;
    push_path(L, &path);
  }
  std::size_t index = 0;
  for (const py::handle& arg : *call.args)
    push_value(L, session, arg, *call.python_name + ": argument " + std::to_string(++index));
  if (!call.options->is_none()) push_value(L, session, *call.options, *call.python_name);
  return lua_gettop(L);
}

struct ConvertResults {
  Session* session;
  py::object result;
};

int convert_results(lua_State* L, void* data) {
  auto& convert = *static_cast<ConvertResults*>(data);
  const auto session = convert.session->shared_from_this();
  const int count = lua_gettop(L);
  if (count == 0) {
    convert.result = py::none();
  } else if (count == 1) {
    convert.result = to_python(L, session, 1);
  } else {
    py::tuple values(count);
    for (int i = 1; i <= count; ++i) values[i - 1] = to_python(L, session, i);
    convert.result = std::move(values);
  }
  return 0;
}

}  // namespace

int protected_run(lua_State* L, int (*body)(lua_State*, void*), void* data,
                  std::exception_ptr& error, int nargs_on_stack) {
  ProtectedBody call{body, data, &error};
  lua_pushlightuserdata(L, &call);
  lua_pushcclosure(L, run_body, 1);
  lua_insert(L, -1 - nargs_on_stack);
  return lua_pcall(L, nargs_on_stack, LUA_MULTRET, 0);
}

LuaObject::LuaObject(std::shared_ptr<Session> session, int ref, std::string class_name)
    : session_(std::move(session)), ref_(ref), class_name_(std::move(class_name)) {}

LuaObject::~LuaObject() {
  session_->release_later(ref_);
}

Session::Session() : runtime_(lua::RunContext{{}, "python3 (hoplab module)", {}}) {
  if (main_thread_ident == 0)
    main_thread_ident =
        py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

Session::~Session() = default;  // lua_close runs the callbacks' __gc, which take the GIL

void Session::release_later(int ref) {
  std::lock_guard<std::mutex> lock(pending_mutex_);
  pending_refs_.push_back(ref);
}

void Session::keep_callback_error(py::error_already_set&& error) {
  if (!callback_error_) callback_error_ = std::make_unique<py::error_already_set>(std::move(error));
}

void Session::release_pending() {
  std::vector<int> refs;
  {
    std::lock_guard<std::mutex> lock(pending_mutex_);
    refs.swap(pending_refs_);
  }
  for (int ref : refs) luaL_unref(state(), LUA_REGISTRYINDEX, ref);  // frees, never raises
}

py::object Session::call(const Callee& callee, const py::tuple& args, const py::object& options,
                         const std::string& python_name) {
  std::unique_lock<std::recursive_mutex> lock(mutex_, std::defer_lock);
  {
    py::gil_scoped_release no_gil;  // the lock order (session.hpp)
    lock.lock();
  }
  lua_State* L = state();
  const int base = lua_gettop(L);
  struct Restore {  // the stack as it was, on every exit
    lua_State* L;
    int top;
    ~Restore() { lua_settop(L, top); }
  } restore{L, base};
  release_pending();
  callback_error_.reset();
  std::exception_ptr error;
  PushCall push{this, &callee, &args, &options, &python_name};
  if (protected_run(L, push_call, &push, error) != LUA_OK) {
    if (error) std::rethrow_exception(error);
    raise_error(base);
  }
  const int nargs = lua_gettop(L) - base - 1;
  int status;
  {
    py::gil_scoped_release no_gil;
    const bool catch_sigint = PyThread_get_thread_ident() == main_thread_ident;
    std::optional<SigintToHoplab> sigint;
    if (catch_sigint) sigint.emplace();
    status = lua_pcall(L, nargs, LUA_MULTRET, 0);
    sigint.reset();
    // A Ctrl-C that came after the last poll: Python raises it once this call has returned.
    if (catch_sigint && interrupt_requested()) {
      clear_interrupt();
      py::gil_scoped_acquire gil;
      PyErr_SetInterrupt();
    }
  }
  if (status != LUA_OK) raise_error(base);
  callback_error_.reset();
  ConvertResults convert{this, py::none()};
  if (protected_run(L, convert_results, &convert, error, lua_gettop(L) - base) != LUA_OK) {
    if (error) std::rethrow_exception(error);
    raise_error(base);
  }
  return std::move(convert.result);
}

// The error on top of the stack as a Python exception.
void Session::raise_error(int base) {
  lua_State* L = state();
  if (callback_error_) {  // a Python callback's exception, as Python raised it
    auto callback_error = std::move(callback_error_);
    throw py::error_already_set(std::move(*callback_error));
  }
  if (lua::is_interrupt_error(L, -1)) {
    lua_getfield(L, -1, "message");
    std::string message = lua_isstring(L, -1) ? lua_tostring(L, -1) : "interrupted";
    const std::string lua_place = "hop.interrupted_study";  // where Lua keeps the cells
    if (const auto at = message.find(lua_place); at != std::string::npos)
      message.replace(at, lua_place.size(), "the exception's .study");
    lua_settop(L, base);
    // The cells a study finished before the interrupt (hop.interrupted_study), if any.
    auto read_study = [](lua_State* L, void* data) {
      lua_getglobal(L, "hop");
      lua_getfield(L, -1, "interrupted_study");
      auto& convert = *static_cast<ConvertResults*>(data);
      convert.result = to_python(L, convert.session->shared_from_this(), -1);
      return 0;
    };
    ConvertResults study{this, py::none()};
    std::exception_ptr error;
    protected_run(L, read_study, &study, error);
    lua_settop(L, base);
    raise_interrupted(message, study.result);
  }
  const std::string message = lua_type(L, -1) == LUA_TSTRING ? std::string(lua_tostring(L, -1))
                                                             : std::string("(error object is a ") +
                                                                   luaL_typename(L, -1) + " value)";
  lua_settop(L, base);
  raise_lua_error(message);
}

}  // namespace hoplab::python
