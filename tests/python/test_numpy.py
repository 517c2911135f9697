"""A trace's columns are numpy arrays sharing the C++ trace's memory, with units as metadata."""
import gc

import numpy as np
import pytest

import hoplab


def run():
    return hoplab.slip().trajectory(y=0.5, vx=2.5, alpha=hoplab.deg(24.3), steps=2)


def test_columns_share_the_traces_memory():
    trace = run().trace
    first, second = trace["y"], trace.column("y")
    assert first.dtype == np.float64 and first.ndim == 1 and len(first) == len(trace)
    assert np.shares_memory(first, second)  # both views of the one C++ column
    assert first.base is not None  # a view, not an owner
    first[0] = 123.0  # writes into the trace: what Lua reads changes too
    assert trace.row(1)["y"] == 123.0
    assert trace.to_dict()["y"][0] == 123.0


def test_an_array_keeps_its_trace_alive():
    y = run().trace["y"]
    gc.collect()
    hoplab.slip().trajectory(y=0.6, vx=2, alpha=0.4, steps=3)  # allocates over freed memory
    gc.collect()
    assert y[0] == 0.5  # the start apex height, still readable


def test_units_and_metadata():
    trace = run().trace
    assert trace.units["y"] == "m" and trace.units["vx"] == "m/s" and trace.units["E_total"] == "J"
    assert trace.names[0] == "t"
    assert trace.metadata["model"]["k"] == 4000


def test_energy_is_conserved_along_the_shared_columns():
    # An independent check on the numpy data: SLIP is conservative, E_total stays at the apex's.
    trace = run().trace
    energy = trace["E_total"]
    assert np.max(np.abs(energy - energy[0])) < 1e-6 * energy[0]


def test_push_is_refused_while_a_column_array_is_alive():
    trace = hoplab.trace(columns=["t", "y"])
    trace.push([0.0, 1.0])
    y = trace["y"]
    with pytest.raises(hoplab.InputError, match=r"Trace.push: the trace has 1 numpy column"):
        trace.push([1.0, 2.0])
    del y
    gc.collect()
    trace.push([1.0, 2.0])
    assert list(trace["y"]) == [1.0, 2.0]


def test_to_pandas_when_pandas_is_present():
    pandas = pytest.importorskip("pandas")
    frame = run().trace.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and frame.attrs["units"]["y"] == "m"


def test_lists_of_numbers_come_back_as_arrays_and_records_as_attributes():
    posture = hoplab.leg().posture(alpha=0.3, l=0.28)
    assert isinstance(posture.q, np.ndarray) and posture.q.shape == (4,)
    assert isinstance(posture, dict) and posture["q"] is posture.q
