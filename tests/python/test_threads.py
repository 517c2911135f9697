"""Calls release the GIL: two Python threads, each on its own hoplab runtime, run studies at the
same time. On 2 idle cores two studies take about the time of one; on the shared CI machine the
ratio depends on the load, so the suite asserts what proves the GIL is released: the two calls
overlap in time (a call holding the GIL would keep the other thread from starting its own).
The ratio is printed (pytest -s) and recorded in docs/BENCHMARKS.md."""
import threading
import time

import hoplab
from conftest import PRINT, lua_numbers


def study():  # 8000 cells on one worker thread: about half a second
    return hoplab.sweep(model=hoplab.slip(), alpha=[0.30 + 0.002 * i for i in range(200)],
                        k=[3000 + 50 * i for i in range(40)], E=43.4, y=[0.45, 0.6], threads=1,
                        progress=False)


def timed(spans, index):
    start = time.perf_counter()
    study()
    spans[index] = (start, time.perf_counter())


def test_two_threads_run_studies_in_parallel():
    study()  # warm up
    one = [None]
    timed(one, 0)
    single = one[0][1] - one[0][0]
    spans = [None, None]
    threads = [threading.Thread(target=timed, args=(spans, i)) for i in range(2)]
    start = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    pair = time.perf_counter() - start
    (a0, a1), (b0, b1) = spans
    overlap = min(a1, b1) - max(a0, b0)
    assert overlap > 0.5 * min(a1 - a0, b1 - b0), (spans, "the studies ran one after the other")
    print("two studies at once: %.3f s, one: %.3f s, ratio %.2f" % (pair, single, pair / single))


def test_each_thread_has_its_own_runtime_and_objects_remember_theirs():
    model = hoplab.slip()
    seen = {}

    def work():
        seen["session"] = hoplab.session()
        seen["step"] = model.step(y=0.5, vx=2.5, alpha=0.42).y  # the main thread's model
        seen["own"] = hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42).y

    thread = threading.Thread(target=work)
    thread.start()
    thread.join()
    assert seen["session"] is not hoplab.session()
    assert seen["step"] == seen["own"] == model.step(y=0.5, vx=2.5, alpha=0.42).y


def test_a_python_callback_runs_with_the_gil_from_a_released_call():
    # The same ground as a Lua function gives the same step, bit for bit.
    calls = []

    def ground(x):
        calls.append(x)
        return 0.02 * x

    r = hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42, terrain=ground)
    lua_y = lua_numbers(PRINT + "p(hop.slip{}:step{y = 0.5, vx = 2.5, alpha = 0.42, "
                        "terrain = function(x) return 0.02 * x end}.y)")
    assert calls and [r.y] == lua_y
