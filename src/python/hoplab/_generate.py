"""The Python face generated from the Lua API's specs (lua/spec.hpp via _hoplab.Session): one
Python function per hop.* function and one class per hoplab class, with the same names, options
(keyword arguments), defaults, units and docs. Nothing here knows any particular function."""
import inspect
import keyword
import re

from . import _errors, _hoplab, _values

_PYTHON_TYPES = {"number": "float", "integer": "int", "boolean": "bool", "string": "str",
                 "choice": "str", "numbers": "list of float | numpy.ndarray",
                 "strings": "list of str", "table": "dict"}


def python_class_name(lua_class):
    """hop.Slip -> Slip."""
    return lua_class.split(".", 1)[1]


def _default(param):
    """The Python default of an option (inspect.Parameter.empty when required), and its text."""
    if param["required"]:
        return inspect.Parameter.empty, "required"
    text = param["default"]
    if param["number_default"] is not None and param["type"] in ("number", "integer"):
        value = param["number_default"]
        return (int(value) if param["type"] == "integer" else value), text
    if text in ("true", "false") and param["type"] == "boolean":
        return text == "true", text
    if param["type"] in ("choice", "string") and text and " " not in text and text != "none":
        return text, repr(text)
    return None, text  # a default hoplab computes ("the model's", "l0 cos(alpha)")


def _param_doc(param, names):
    kind = _PYTHON_TYPES.get(param["type"]) or names.python(param["type_text"] or "value")
    unit = " [%s]" % param["unit"] if param["unit"] else ""
    _, default = _default(param)
    lines = ["%s : %s%s, %s" % (param["name"], kind, unit,
                                "required" if param["required"] else "default " + names.python(default))]
    doc = names.python(param["doc"])
    if param["choices"]:
        doc += "; one of " + ", ".join(map(repr, param["choices"]))
    rule = param["rule"]
    if param["type"] in ("number", "integer", "numbers") and rule not in ("finite", "a number"):
        doc += "; %s %s" % ("each" if param["type"] == "numbers" else "must be", rule)
    lines.append("    " + doc)
    for field in param["fields"]:
        lines.append("    %s.%s" % (param["name"], _param_doc(field, names)[0]))
    return lines


_INNER_TABLE = re.compile(r"(\w+|[)\]])?(\s*)\{([^{}]*)\}")


def _convert_table(match, positional):
    """The innermost Lua table constructor: the options of a call (f{k = 1} -> f(k=1)), the one
    table argument of a positional function (f{...} -> f([...]) or f(dict(...))), a record
    (dict(...)) or a list ([...])."""
    before, space, inner = match.groups()
    keywords = re.sub(r"(\w)\s*=\s*", r"\1=", inner)
    is_record = re.search(r"\w\s*=", re.sub(r"\([^()]*\)", "", inner)) is not None
    table = ("dict(" + keywords + ")") if is_record else "[" + inner + "]"
    if before and before in positional:
        return before + "(" + table + ")"
    if before:
        return before + "(" + keywords + ")"
    return space + table


def python_example(lua, names, positional=frozenset()):
    """The spec's Lua example in Python form (hop.slip{k = 1} -> hoplab.slip(k=1), s:step ->
    s.step, {x = 0} -> dict(x=0), {1, 2} -> [1, 2]); `positional` names the functions that take
    a table as their one argument. Rough for loops and the like."""
    text = names.python(lua)
    text = re.sub(r"--", "#", text)
    text = re.sub(r"\blocal\s+", "", text)
    text = re.sub(r"([\w})\]]):(\w+)", r"\1.\2", text)
    while True:
        converted = _INNER_TABLE.sub(lambda m: _convert_table(m, positional), text)
        if converted == text:
            break
        text = converted
    text = re.sub(r"\bnil\b", "None", text)
    text = re.sub(r"\btrue\b", "True", text)
    return re.sub(r"\bfalse\b", "False", text)


def docstring(spec, python_name, names, positional=frozenset()):
    call = "%s(%s)" % (python_name, ", ".join(
        p["name"] + ("" if spec["shape"] == "positional" else "=" + names.python(_default(p)[1]))
        for p in spec["params"]))
    returns = names.python(spec["returns"])
    lines = [call + (" -> " + returns if returns else ""), "", names.python(spec["summary"])]
    if spec["params"]:
        title = "Parameters" if spec["shape"] == "positional" else "Keyword arguments"
        lines += ["", title, "-" * len(title)]
        for param in spec["params"]:
            lines += _param_doc(param, names)
    if returns or spec["fields"]:
        lines += ["", "Returns", "-------", returns]
        for field in spec["fields"]:
            unit = " [%s]" % field["unit"] if field["unit"] else ""
            lines.append("    %s%s: %s" % (field["name"], unit, names.python(field["doc"])))
    if spec["columns"]:
        lines += ["", "Trace columns", "-------------"]
        for column in spec["columns"]:
            unit = " [%s]" % column["unit"] if column["unit"] else ""
            lines.append("    %s%s: %s" % (column["name"], unit, names.python(column["doc"])))
    if spec["example"]:
        lines += ["", "Example", "-------"]
        lines += [">>> " + line for line in python_example(spec["example"], names, positional).splitlines()]
    lines += ["", "Generated from the spec of the Lua API's %s." % spec["name"]]
    return "\n".join(lines)


def signature(spec, method):
    """The call's inspect.Signature: options as keyword-only arguments with the spec's defaults
    (None where hoplab computes the default), positional arguments in order (None for optional
    ones, and for any after an optional one, as Python requires); **options when an option's
    name is no Python identifier."""
    params = [inspect.Parameter("self", inspect.Parameter.POSITIONAL_ONLY)] if method else []
    positional = spec["shape"] == "positional"
    kind = inspect.Parameter.POSITIONAL_OR_KEYWORD if positional else inspect.Parameter.KEYWORD_ONLY
    open_keywords = optional_seen = False
    for param in spec["params"]:
        name = param["name"]
        if not name.isidentifier() or keyword.iskeyword(name):
            open_keywords = True
            continue
        default = _default(param)[0]
        if positional and (not param["required"] or optional_seen):
            default, optional_seen = None, True
        params.append(inspect.Parameter(name, kind, default=default))
    if open_keywords:
        params.append(inspect.Parameter("options", inspect.Parameter.VAR_KEYWORD))
    return inspect.Signature(params)


def _arguments(spec, python_name, args, kwargs):
    """(positional arguments, options dict or None) for the Lua call."""
    if spec["shape"] == "options":
        if args:
            if len(args) == 1 and isinstance(args[0], dict) and not kwargs:
                return (), args[0]
            raise _errors.InputTypeError(
                "%s: takes keyword arguments only (%s), got %d positional argument(s)"
                % (python_name, ", ".join(p["name"] for p in spec["params"]), len(args)))
        return (), kwargs
    names = [p["name"] for p in spec["params"]]
    if len(args) > len(names):
        raise _errors.InputTypeError("%s: takes %d argument(s) (%s), got %d" % (
            python_name, len(names), ", ".join(names), len(args)))
    values = list(args) + [None] * (len(names) - len(args))
    for key, value in kwargs.items():
        if key not in names:
            raise _errors.InputTypeError("%s: unknown argument %r (arguments: %s)" % (
                python_name, key, ", ".join(names)))
        if names.index(key) < len(args):
            raise _errors.InputTypeError("%s: %s given twice" % (python_name, key))
        values[names.index(key)] = value
    while values and values[-1] is None:
        values.pop()
    return tuple(values), None


def _describe(value):
    if isinstance(value, _values.LuaValue):
        return "a " + value._hoplab_object.class_name.replace("hop.", "hoplab.")
    return "a " + type(value).__name__


def make_callable(spec, python_name, names, invoke, method, positional=frozenset()):
    """A Python function calling invoke(self, args, options); a method of the Lua class `method`
    ("hop.Slip") unless that is None."""
    fields = frozenset(name.strip() for field in spec["fields"] for name in field["name"].split(","))

    def call(*args, **kwargs):
        if method:
            if not args or not isinstance(args[0], _values.LuaValue) or \
                    args[0]._hoplab_object.class_name != method:
                raise _errors.InputTypeError("%s: self must be a %s, got %s" % (
                    python_name, names.python(method), _describe(args[0]) if args else "nothing"))
            self, args = args[0], args[1:]
        else:
            self = None
        lua_args, options = _arguments(spec, python_name, args, kwargs)
        try:
            result = invoke(self, lua_args, options)
        except _hoplab.LuaError as error:
            raise _errors.translate(error, names) from None
        except _hoplab.Interrupted as interrupt:  # keeps the finished cells, in Python form
            interrupt.study = _values.wrap(interrupt.study)
            raise
        return _values.wrap(result, fields)

    call.__name__ = python_name.rsplit(".", 1)[-1]
    call.__qualname__ = python_name.split(".", 1)[1] if python_name.startswith("hoplab.") else python_name
    call.__doc__ = docstring(spec, python_name, names, positional)
    call.__signature__ = signature(spec, method is not None)
    return call
