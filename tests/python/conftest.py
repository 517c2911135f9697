"""Shared helpers: running the same computation through the hoplab command (the Lua API)."""
import os
import subprocess

import pytest

HOPLAB_EXE = os.environ.get("HOPLAB_EXE", "hoplab")


def lua(chunk, cwd=None):
    """The standard output of `hoplab -e CHUNK`; fails the test when the chunk fails."""
    done = subprocess.run([HOPLAB_EXE, "-e", chunk], capture_output=True, text=True, cwd=cwd,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout


def lua_numbers(chunk):
    """The numbers a Lua chunk prints one per line with %.17g (exact doubles)."""
    return [float(line) for line in lua(chunk).split()]


def lua_error(call):
    """The message of the error a Lua call raises (`call` is "f, args..." for pcall)."""
    return lua("local ok, e = pcall(%s) assert(not ok) io.write(tostring(e))" % call)


PRINT = "local function p(...) for _, v in ipairs({...}) do print(string.format('%.17g', v)) end end\n"


@pytest.fixture
def tmp_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path
