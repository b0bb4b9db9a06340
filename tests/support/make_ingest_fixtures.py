"""Make the cropped ODIM fixtures in tests/ingest/fixtures/ from the OPERA
composites in ../shared/data (EUMETNET OPERA, via the pysteps example data).

    .venv/bin/python -m tests.support.make_ingest_fixtures

Each fixture keeps the ODIM_H5 structure (root what/where/how, dataset1/what,
dataset1/data1/data, gzip) of a pixel window of the composite; `where` gets
the window's size and its four corners (UL_lon ... LR_lat)."""

from __future__ import annotations

import sys
from pathlib import Path

import h5py
import numpy as np

from tests.support.ingest_data import FIXTURES, SHARED, window_corners

OPERA = SHARED / "opera" / "20180824"
TIMES = ("181500", "183000", "184500", "190000", "191500", "193000", "194500")
ROWS, COLS = slice(1150, 1310), slice(1325, 1465)     # about 20.4-23.6 E, 49.9-52.4 N (Poland)


def _copy_attrs(src: h5py.Group, dst: h5py.Group) -> None:
    for k, v in src.attrs.items():
        dst.attrs[k] = v


def crop(src_path: Path, dst_path: Path, rows: slice = ROWS, cols: slice = COLS) -> None:
    """Write the window rows x cols of an ODIM composite's dataset1 as a small ODIM file."""
    with h5py.File(src_path, "r") as src, h5py.File(dst_path, "w") as dst:
        _copy_attrs(src, dst)
        for g in ("what", "how"):
            if g in src:
                _copy_attrs(src[g], dst.create_group(g))
        dst["how"].attrs["comment"] = np.bytes_(f"cropped rows {rows.start}:{rows.stop} cols {cols.start}:{cols.stop} "
                                                f"of {src_path.name} (EUMETNET OPERA)")
        where = dst.create_group("where")
        _copy_attrs(src["where"], where)
        data = src["dataset1/data1/data"][rows, cols]
        where.attrs["xsize"] = np.uint64(data.shape[1])
        where.attrs["ysize"] = np.uint64(data.shape[0])
        for k, v in window_corners(src["where"], rows.start, rows.stop, cols.start, cols.stop).items():
            where.attrs[k] = np.float64(v)
        ds = dst.create_group("dataset1")
        _copy_attrs(src["dataset1/what"], ds.create_group("what"))
        d = ds.create_group("data1").create_dataset("data", data=data.astype(np.float32), compression="gzip",
                                                    compression_opts=9)
        _copy_attrs(src["dataset1/data1/data"], d)


def main() -> int:
    if not OPERA.is_dir():
        print(f"no shared data at {OPERA}", file=sys.stderr)
        return 1
    FIXTURES.mkdir(parents=True, exist_ok=True)
    for t in TIMES:
        out = FIXTURES / f"opera_20180824{t}_crop.h5"
        crop(OPERA / f"T_PAAH21_C_EUOC_20180824{t}.hdf", out)
        print(out, out.stat().st_size, "bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
