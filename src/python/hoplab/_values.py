"""Results as Python sees them: records with attribute access, and Lua objects wrapped in the
Python class of their hoplab class (hoplab.Slip, hoplab.Trace, ...)."""
from . import _hoplab


class Record(dict):
    """A result table: a dict whose keys read as attributes too (r.y is r["y"]). A field the
    function's spec declares but this result lacks (failure when ok) reads as None."""

    __slots__ = ("_fields",)

    def __init__(self, values=(), fields=()):
        super().__init__(values)
        self._fields = fields

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            if name in self._fields:
                return None
            raise AttributeError(
                "result has no field %r (fields: %s)" % (name, ", ".join(map(str, self)))) from None

    def __dir__(self):
        return list(self) + list(dict.__dir__(self))


class LuaValue:
    """A Lua value hoplab handed out (an object, a function); its session made it."""

    __slots__ = ("_hoplab_object", "__weakref__")
    _python_name = "hoplab object"

    def __init__(self, lua_object):
        self._hoplab_object = lua_object

    def __repr__(self):
        return "<%s>" % self._hoplab_object.class_name


class LuaFunction(LuaValue):
    """A Lua function returned by hoplab; calling it calls the function."""

    __slots__ = ()

    def __call__(self, *args):
        return wrap(self._hoplab_object.call("", args, None, "a Lua function"))


CLASSES = {}  # "hop.Slip" -> the Python class, filled by _generate


def wrap(value, fields=()):
    """A converted Lua result with records and objects in their Python form."""
    if isinstance(value, dict):
        return Record({key: wrap(item) for key, item in value.items()}, fields)
    if isinstance(value, list):
        return [wrap(item) for item in value]
    if isinstance(value, tuple):
        return tuple(wrap(item) for item in value)
    if isinstance(value, _hoplab.LuaObject):
        if value.class_name == "function":
            return LuaFunction(value)
        return CLASSES.get(value.class_name, LuaValue)(value)
    return value
