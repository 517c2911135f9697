"""What hoplab.Trace adds in Python to the methods generated from the Lua specs: its columns as
numpy arrays sharing the C++ trace's memory, units, and conversions (dict, pandas, CSV)."""
import json
import weakref

from ._errors import InputError


class TraceColumns:
    """Mixed into the generated Trace class."""

    __slots__ = ()

    def _views(self):
        views = getattr(self, "_column_views", None)
        if views is None:
            views = []
            object.__setattr__(self, "_column_views", views)
        return views

    def _arrays(self):
        columns = self._hoplab_object.trace_columns()
        views = self._views()
        views[:] = [view for view in views if view() is not None]
        views.extend(weakref.ref(array) for _, _, array in columns)
        return columns

    def column(self, name):
        """The column `name` as a float64 numpy array sharing the trace's memory (no copy):
        writing into it changes the trace (and what to_csv writes). The trace refuses push while
        such an array (or a view of one) is alive, since growing moves the memory."""
        for column_name, _, array in self._arrays():
            if column_name == name:
                return array
        raise InputError("Trace.column: name must be one of the trace's columns (%s), got %r"
                         % (", ".join(self.names), name))

    __getitem__ = column

    @property
    def names(self):
        """The column names, in order."""
        return [name for name, _, _ in self._arrays()]

    @property
    def units(self):
        """{column name: SI unit} ("" when dimensionless)."""
        return {name: unit for name, unit, _ in self._arrays()}

    @property
    def metadata(self):
        """What the CSV sidecar records besides the columns (the model's parameters, ...)."""
        return json.loads(self._hoplab_object.trace_metadata())

    def __len__(self):
        columns = self._arrays()
        return len(columns[0][2]) if columns else 0

    def to_dict(self):
        """{column name: numpy array sharing the trace's memory}."""
        return {name: array for name, _, array in self._arrays()}

    def to_pandas(self):
        """A pandas DataFrame of the columns (copied), units in .attrs["units"]; needs pandas."""
        try:
            import pandas
        except ImportError as error:
            raise ImportError("Trace.to_pandas needs pandas (Debian: python3-pandas)") from error
        frame = pandas.DataFrame({name: array.copy() for name, _, array in self._arrays()})
        frame.attrs["units"] = self.units
        return frame

    def to_csv(self, path, **options):
        """Writes the CSV and its JSON sidecar exactly as the Lua API's tr:csv does; returns the
        path written."""
        return self.csv(path, options if options else None)

    def push(self, row):
        """Appends one row (as Trace.push in Lua); refused while a column array is alive."""
        alive = [view for view in self._views() if view() is not None]
        if alive:
            raise InputError("Trace.push: the trace has %d numpy column array(s) alive, which "
                             "share its memory and would be left dangling when it grows; copy "
                             "them (array.copy()) or delete them first" % len(alive))
        return self._generated_push(row)
