"""The exceptions of the Python module, and the translation of the Lua API's error messages.

Every hoplab function checks its input in C++ against its spec and raises a Lua error naming the
function, the parameter, the rule and the value ("hop.slip: k must be > 0, got -5"). Python sees
the same message with its own names ("hoplab.slip: k must be > 0, got -5", "Slip.step: ...") as
InputError, a ValueError; when the value has the wrong type (a string for a number, a missing
required value, a hop.Slip where a hop.Leg belongs, a misspelt keyword) as InputTypeError, which is
both an InputError and a TypeError.
"""
import re

from . import _hoplab

Interrupted = _hoplab.Interrupted  # a KeyboardInterrupt; .study holds a study's finished cells


class InputError(ValueError):
    """Bad input to a hoplab function: the message names the function, parameter, rule and value."""


class InputTypeError(InputError, TypeError):
    """Bad input of the wrong type (or missing, or an unknown keyword)."""


_NUMBER = re.compile(r"-?(\d+\.?\d*(e[-+]?\d+)?|\.\d+|nan|inf|-nan)$", re.IGNORECASE)
_RULE = re.compile(r"must be (.*?), got (.*)$", re.DOTALL)


class Names:
    """Lua names to Python names: hop.x -> hoplab.x, slip:step -> Slip.step."""

    def __init__(self, method_classes):
        self._classes = dict(method_classes)  # "slip" -> "Slip"
        prefixes = "|".join(sorted(map(re.escape, self._classes), key=len, reverse=True))
        self._method = re.compile(r"\b(%s):(\w+)" % prefixes) if prefixes else None

    def python(self, text):
        text = re.sub(r"\bhop\.", "hoplab.", text)
        if self._method:
            text = self._method.sub(lambda m: "%s.%s" % (self._classes[m.group(1)], m.group(2)), text)
        return text


def is_type_error(message):
    """True when the message says the value had the wrong type rather than a wrong value."""
    if "unknown option" in message or "argument #" in message:
        return True
    match = _RULE.search(message)
    if not match:
        return False
    expected, got = match.group(1), match.group(2).strip()
    if not re.match(r"(a|an|given)\b", expected):
        return False
    return not (_NUMBER.match(got) and "number" in expected)


def translate(error, names):
    """The hoplab exception for a _hoplab.LuaError."""
    message = names.python(str(error))
    return (InputTypeError if is_type_error(message) else InputError)(message)
