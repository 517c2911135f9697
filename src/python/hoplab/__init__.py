"""hoplab in Python: spring-mass (SLIP) running experiments on hoplab's C++ core.

The functions and classes of this package are generated at import from the specs behind the Lua
API (``hop.*``): same names, keyword arguments, defaults, units, checks and docs
(``hoplab.slip(k=4000).step(y=0.5, vx=2.5, alpha=hoplab.deg(24.3))``). See docs/PYTHON.md.

Each Python thread gets its own embedded hoplab runtime (a Lua state is not thread-safe); an
object remembers the runtime that made it, and a call on it from another thread waits for that
runtime. Calls release the GIL while they run, so threads run studies in parallel.
"""
import functools
import inspect
import re
import sys
import threading
import types

from . import _generate, _hoplab
from ._errors import InputError, InputTypeError, Interrupted, Names
from ._trace import TraceColumns
from ._values import CLASSES, LuaFunction, LuaValue, Record

_local = threading.local()


def session():
    """This thread's hoplab runtime (made on first use)."""
    current = getattr(_local, "session", None)
    if current is None:
        current = _local.session = _hoplab.Session()
    return current


def _session_of(args, options):
    """The runtime of the first hoplab object among the arguments, else this thread's."""
    values = list(args) + list((options or {}).values())
    for value in values:
        for item in value if isinstance(value, (list, tuple)) else (value,):
            if isinstance(item, LuaValue):
                return item._hoplab_object.session
    return session()


def _repr(self):
    try:
        text = self._hoplab_object.session.call("tostring", (self,), None, "repr")
    except _hoplab.LuaError:
        text = self._hoplab_object.class_name
    return "<hoplab %s>" % _NAMES.python(text)


def _method(lua_class, lua_name, python_name, spec):
    method = lua_name.split(":", 1)[1]

    def invoke(self, args, options):
        return self._hoplab_object.call(method, args, options, python_name)

    return _generate.make_callable(spec, python_name, _NAMES, invoke, lua_class, _POSITIONAL)


def _function(lua_name, python_name, spec):
    def invoke(_, args, options):
        return _session_of(args, options).call(lua_name, args, options, python_name)

    return _generate.make_callable(spec, python_name, _NAMES, invoke, None, _POSITIONAL)


def _python_override(own, generated):
    """`own` (a method of _trace.py over the generated one) documented as both."""
    def method(*args, **kwargs):
        return own(*args, **kwargs)

    functools.update_wrapper(method, own)
    method.__doc__ = generated.__doc__ + "\n\nIn Python: " + inspect.cleandoc(own.__doc__)
    method.__signature__ = inspect.signature(own)
    return method


def _make_class(lua_class, specs):
    name = _generate.python_class_name(lua_class["name"])
    attrs = {"__slots__": (), "__module__": __name__, "__repr__": _repr,
             "__doc__": _NAMES.python(lua_class["summary"]) + "\n\nMethods: " +
             ", ".join(m.split(":", 1)[1] for m in lua_class["methods"])}
    bases = (LuaValue,)
    for lua_name in lua_class["methods"]:
        method = lua_name.split(":", 1)[1]
        attrs[method] = _method(lua_class["name"], lua_name, name + "." + method, specs[lua_name])
    if lua_class["name"] == "hop.Trace":  # numpy columns (_trace.py) over the generated methods
        bases = (TraceColumns, LuaValue)
        attrs["__slots__"] = ("_column_views",)
        for key in [k for k in attrs if k in vars(TraceColumns) and not k.startswith("__")]:
            attrs["_generated_" + key] = generated = attrs.pop(key)
            attrs[key] = _python_override(vars(TraceColumns)[key], generated)
    cls = type(name, bases, attrs)
    CLASSES[lua_class["name"]] = cls
    return cls


def _generate_api(namespace):
    global _NAMES, _POSITIONAL
    root = session()
    specs = {spec["name"]: spec for spec in root.function_specs()}
    _POSITIONAL = frozenset(re.split(r"[.:]", name)[-1] for name, spec in specs.items()
                            if spec["shape"] == "positional" and len(spec["params"]) == 1)
    classes = root.class_specs()
    prefixes = {}
    for lua_class in classes:
        for lua_name in lua_class["methods"]:
            prefixes[lua_name.split(":", 1)[0]] = _generate.python_class_name(lua_class["name"])
    _NAMES = Names(prefixes)
    exported = []
    for lua_class in classes:
        cls = _make_class(lua_class, specs)
        namespace[cls.__name__] = cls
        exported.append(cls.__name__)
    for lua_name, spec in specs.items():
        if not lua_name.startswith("hop."):
            continue  # methods (above) and help() (Python has its own)
        parts = lua_name.split(".")[1:]
        target = namespace
        for part in parts[:-1]:  # hoplab.terrain.*
            if part not in target:
                module = types.ModuleType(__name__ + "." + part, "hoplab's hop.%s functions" % part)
                sys.modules[module.__name__] = module
                target[part] = module
                exported.append(part)
            target = vars(target[part])
        target[parts[-1]] = _function(lua_name, "hoplab." + ".".join(parts), spec)
        if len(parts) == 1:
            exported.append(parts[0])
    return exported


_NAMES = None
_POSITIONAL = frozenset()
__all__ = _generate_api(globals()) + ["InputError", "InputTypeError", "Interrupted", "Record",
                                      "LuaFunction", "session"]
