"""The time history of a shipice FE ship run, for the post-processing scripts beside this file.

`load(run_dir)` reads /time_history/data of RUN_DIR/results.h5 with its `columns` attribute and
returns {column name: numpy array}; it exits with a message naming the file when the file is
missing or the run is not a ship run (no hull_force_x column; fe.scenario = "ship").
"""
import sys


def load(run_dir):
    import h5py

    path = run_dir / "results.h5"
    if not path.exists():
        sys.exit(f"{path}: no such file (a run directory of `shipice run` holds results.h5)")
    with h5py.File(path, "r") as f:
        cols = f["time_history"].attrs["columns"]
        cols = (cols.decode() if isinstance(cols, bytes) else str(cols)).split(",")
        data = f["time_history/data"][()]
    col = {name: data[:, i] for i, name in enumerate(cols)}
    if "hull_force_x" not in col:
        sys.exit(f"{path}: no hull_force_x column (not a ship run: fe.scenario = \"ship\")")
    return col
