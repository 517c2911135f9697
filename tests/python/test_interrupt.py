"""Ctrl-C (SIGINT) during a study raises KeyboardInterrupt and keeps the finished cells, as in Lua
(hop.interrupted_study): .study of the exception holds them."""
import os
import signal
import threading
import time

import pytest

import hoplab


def test_sigint_stops_a_study_and_keeps_its_finished_cells():
    model = hoplab.slip()
    alphas = [0.30 + 0.001 * i for i in range(400)]
    stiffnesses = [3000 + 10 * i for i in range(200)]  # 80000 cells: about 5 s
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    try:
        with pytest.raises(KeyboardInterrupt) as raised:
            hoplab.sweep(model=model, alpha=alphas, k=stiffnesses, E=43.4, y=[0.45, 0.6],
                         threads=1, progress=False)
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 60
    error = raised.value
    assert isinstance(error, hoplab.Interrupted)
    assert "interrupted after" in str(error)
    assert "their rows are in the exception's .study" in str(error)
    done = int(str(error).split("after ")[1].split(" of")[0])
    assert 0 < done < len(alphas) * len(stiffnesses)
    study = error.study  # the sweep's rows of the finished cells, as Lua's hop.interrupted_study
    assert isinstance(study, hoplab.Trace)
    assert study.metadata["cells_done"] == done and study.metadata["complete"] is False
    assert len(study) > 0 and set(study["alpha"]) <= set(alphas)


def test_the_runtime_works_after_an_interrupt():
    assert hoplab.slip().step(y=0.5, vx=2.5, alpha=0.42).ok


def test_sigint_outside_hoplab_calls_is_pythons_keyboard_interrupt():
    # The module's SIGINT handler forwards to Python's own while no hoplab call runs.
    hoplab.slip()
    with pytest.raises(KeyboardInterrupt) as raised:
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(1000):
            time.sleep(0.01)
    assert not isinstance(raised.value, hoplab.Interrupted)
