"""Calls release the GIL: two Python threads, each on its own hoplab runtime, run studies at the
same time. On 2 cores two studies take about the time of one; the suite asserts overlap in time
and, more loosely than the ideal 1x, that the pair takes well under twice one."""
import os
import threading
import time

import hoplab


def study():
    model = hoplab.slip()
    return model.apex_map(y=[0.3 + 0.3 * i / 399 for i in range(400)], alpha=0.42, E=43.4)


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
    if (os.cpu_count() or 1) >= 2:
        assert pair < 1.8 * single, "two studies took %.3f s, one %.3f s" % (pair, single)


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
    calls = []

    def ground(x):
        calls.append(x)
        return 0.0

    r = hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42, terrain=ground)
    flat = hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42)
    assert calls and r.y == flat.y
