#pragma once
// One embedded hoplab Lua runtime, as the Python module uses it: the Python layer keeps one per
// Python thread (a Lua state is not thread-safe), and every object remembers the session that
// made it. A recursive mutex guards the state, so an object used from another thread (or a
// Python callback that calls hoplab again) waits its turn; the GIL is released while Lua runs.
//
// Lock order, which rules out a deadlock between the GIL and the mutex: the mutex is only ever
// taken with the GIL released (a Python callback running inside a Lua call holds the mutex and
// then takes the GIL, never the other way round). Objects dropped by Python queue their registry
// references (a small lock never held across either) and the next call releases them.
#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hoplab/lua/runtime.hpp"

namespace hoplab::python {

namespace py = pybind11;

class Session;

// A Lua value kept alive for Python (a model, a trace, a Lua function): a registry reference
// in the session that made it.
class LuaObject {
 public:
  LuaObject(std::shared_ptr<Session> session, int ref, std::string class_name);
  ~LuaObject();
  LuaObject(const LuaObject&) = delete;
  LuaObject& operator=(const LuaObject&) = delete;

  const std::shared_ptr<Session>& session() const { return session_; }
  int ref() const { return ref_; }
  // The Lua class ("hop.Slip", "hop.Trace"), "function", or the Lua type of another value.
  const std::string& class_name() const { return class_name_; }

 private:
  std::shared_ptr<Session> session_;
  int ref_;
  std::string class_name_;
};

// What to call: a function by its path under the Lua globals ("hop.terrain.steps"), or the
// method `name` of `object`, or `object` itself (a Lua function) when name is empty.
struct Callee {
  std::string path;
  const LuaObject* object = nullptr;
  std::string method;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  lua_State* state() { return runtime_.state(); }

  // Calls `callee` with `args` (converted to Lua, to_lua.hpp) and, unless None, the options
  // table made from the dict `options`; returns its result converted back (None, one value, or
  // a tuple). A Lua error raises LuaError (its message as Lua has it); a Ctrl-C raises
  // Interrupted carrying hop.interrupted_study; an exception a Python callback raised is raised
  // again as it was. `python_name` ("hoplab.slip") names the function in conversion errors.
  py::object call(const Callee& callee, const py::tuple& args, const py::object& options,
                  const std::string& python_name);

  // The result of `read(L)` run in protected mode with the mutex held (for the specs and for
  // reading a trace's columns).
  template <typename Read>
  auto read(Read&& read_state) {
    std::unique_lock<std::recursive_mutex> lock(mutex_, std::defer_lock);
    {
      py::gil_scoped_release no_gil;
      lock.lock();
    }
    return read_state(state());
  }

  // Called by ~LuaObject (any thread, GIL held): the reference is released by the next call.
  void release_later(int ref);
  // A Python callback's exception, kept while Lua unwinds (GIL held).
  void keep_callback_error(py::error_already_set&& error);

 private:
  void release_pending();
  [[noreturn]] void raise_error(int base);

  lua::Runtime runtime_;
  std::recursive_mutex mutex_;
  std::mutex pending_mutex_;
  std::vector<int> pending_refs_;
  std::unique_ptr<py::error_already_set> callback_error_;
};

// Runs `body(L)` under lua_pcall, so that no Lua API call it makes can raise outside protected
// mode; a C++ exception it throws (a Python error included) is kept in `error` and the pcall
// fails. Leaves body's results on the stack; returns the pcall status.
int protected_run(lua_State* L, int (*body)(lua_State*, void*), void* data,
                  std::exception_ptr& error, int nargs_on_stack = 0);

}  // namespace hoplab::python
