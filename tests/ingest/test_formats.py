"""Readers: ODIM fixture, NEXRAD Level III (Py-ART's bundled KBMX file),
NEXRAD Level II (Py-ART's bundled volumes; the shared KLBB volume when
present), format detection and bad files -> clear ValueErrors."""

from __future__ import annotations

import os
from datetime import datetime, timezone
from pathlib import Path

import h5py
import numpy as np
import pytest
import shapely

from wxavoid.spec.ingest import (BadArgumentError, CorruptFileError, NoCellsError, UnknownFormatError, cells_from_grid,
                         detect_format, read_grid)
from wxavoid.spec.ingest.grid import dbz_to_rain_rate
from tests.support.ingest_data import FIXTURES, KLBB, OPERA_DIR

os.environ.setdefault("PYART_QUIET", "1")
pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")   # Py-ART on its own sample files
ODIM = FIXTURES / "opera_20180824184500_crop.h5"


def pyart_file(name: str) -> str:
    testing = pytest.importorskip("pyart.testing")
    return str(getattr(testing, name))


def test_odim_fixture_values_time_and_georeferencing() -> None:
    g = read_grid(ODIM)
    assert detect_format(ODIM) == "odim"
    assert g.time == datetime(2018, 8, 24, 18, 45, tzinfo=timezone.utc)
    with h5py.File(ODIM) as f:
        rate = f["dataset1/data1/data"][()].astype(np.float64)
        w = dict(f["where"].attrs)
    assert g.dbz.shape == rate.shape
    hot = rate >= dbz_to_rain_rate(40.0) * (1.0 + 1e-12)
    assert hot.any() and np.all(g.dbz[hot] >= 40.0)          # Marshall-Palmer from RATE
    n_rows, n_cols = rate.shape
    lon, lat = g.corners(np.array([0, n_rows - 1]), np.array([0, n_cols - 1]))
    assert (lon[0, 0], lat[0, 0]) == pytest.approx((w["UL_lon"], w["UL_lat"]), abs=1e-7)     # LAEA round trip, < 1 cm
    assert (lon[1, 2], lat[1, 2]) == pytest.approx((w["LR_lon"], w["LR_lat"]), abs=1e-7)
    cells = cells_from_grid(g)
    assert cells and all(c.max_dbz >= 40.0 for c in cells)


def test_odim_fixture_cells_match_the_full_composite() -> None:
    full = OPERA_DIR / "T_PAAH21_C_EUOC_20180824184500.hdf"
    if not full.exists():
        pytest.skip(f"shared data not found at {full}")
    crop = cells_from_grid(read_grid(ODIM))
    lon, lat = read_grid(ODIM).corners(np.array([0, 159]), np.array([0, 139]))
    inner = shapely.box(lon.min() + 0.1, lat.min() + 0.1, lon.max() - 0.1, lat.max() - 0.1)
    whole = [c.polygon() for c in cells_from_grid(read_grid(full)) if inner.contains(c.polygon())]
    mine = [c.polygon() for c in crop if inner.contains(c.polygon())]
    assert whole and all(any(p.equals_exact(q, 1e-7) for q in mine) for p in whole[:20])


def test_nexrad_level3_bundled_kbmx() -> None:
    path = pyart_file("NEXRAD_LEVEL3_MSG19")
    assert detect_format(path) == "nexrad3"
    g = read_grid(path)
    assert g.periodic_rows and g.dbz.shape == (360, 230)
    assert g.time == datetime(2015, 1, 2, 2, 5, 28, tzinfo=timezone.utc)
    assert "KBMX" in g.source
    cells = cells_from_grid(g)
    centre = shapely.Point(-86.770, 33.172)
    assert cells and all(c.polygon().distance(centre) < 2.5 for c in cells)   # within 230 km of the site


def msg1_with_icao(icao: bytes, dst: Path) -> Path:
    """Py-ART's message-1 sample (its volume header's ICAO is blank) with `icao` written into the header."""
    import bz2

    raw = bytearray(bz2.decompress(Path(pyart_file("NEXRAD_ARCHIVE_MSG1_FILE")).read_bytes()))
    assert raw[:9] == b"ARCHIVE2." and raw[20:24] == b"\0\0\0\0"
    raw[20:24] = icao
    dst.write_bytes(bz2.compress(bytes(raw)))
    return dst


def test_nexrad_level2_message1_site_from_the_table(tmp_path: Path) -> None:
    from pyart.io.nexrad_common import NEXRAD_LOCATIONS

    path = pyart_file("NEXRAD_ARCHIVE_MSG1_FILE")
    assert detect_format(path) == "nexrad2"                 # bzip2-compressed "ARCHIVE2." volume
    with pytest.raises(BadArgumentError, match="site: .* carries no site position and no ICAO"):
        read_grid(path)                                      # the sample's header leaves the ICAO blank
    for icao in ("KLBB", "KTLX", "PHKI"):                    # the header's ICAO, looked up in Py-ART's table
        g = read_grid(msg1_with_icao(icao.encode(), tmp_path / "v.bz2"))
        site = NEXRAD_LOCATIONS[icao]
        lon, lat = g.centres(np.array([0]), np.array([0]))  # first gate: within 2 km of the site
        assert abs(lon[0] - site["lon"]) < 0.03 and abs(lat[0] - site["lat"]) < 0.03 and icao in g.source
    named = tmp_path / "KAMA20030102_153000"                 # NCEI file name: the ICAO when the header has none
    named.write_bytes(Path(path).read_bytes())
    lon, lat = read_grid(named).centres(np.array([0]), np.array([0]))
    assert abs(lon[0] - NEXRAD_LOCATIONS["KAMA"]["lon"]) < 0.03
    g = read_grid(msg1_with_icao(b"KLBB", tmp_path / "v.bz2"), site="KAMA")      # --site overrides the header
    lon, lat = g.centres(np.array([0]), np.array([0]))
    assert abs(lon[0] - NEXRAD_LOCATIONS["KAMA"]["lon"]) < 0.03
    with pytest.raises(BadArgumentError, match="site: .* its ICAO: 'KXYZ' not in the NEXRAD site table"):
        read_grid(msg1_with_icao(b"KXYZ", tmp_path / "v.bz2"))
    with pytest.raises(BadArgumentError, match="site: 'KXYZ' not in the NEXRAD site table"):
        read_grid(path, site="KXYZ")


def test_site_table_is_pyarts_in_metres_and_stable() -> None:
    from pyart.io.nexrad_common import NEXRAD_LOCATIONS
    from wxavoid.spec.ingest.sites import site_position, site_table

    assert len(site_table()) >= len(NEXRAD_LOCATIONS) > 150
    before = site_position("KLBB")
    assert before == pytest.approx((33.65417, -101.81361, 3259 * 0.3048))
    from pyart.io.nexrad_common import get_nexrad_location

    get_nexrad_location("KLBB")                               # Py-ART converts its entry in place ...
    assert site_position("klbb") == before                   # ... our copy does not change


def test_nexrad_level2_message31_without_echo_and_wrong_site() -> None:
    path = pyart_file("NEXRAD_ARCHIVE_MSG31_FILE")
    with pytest.raises(NoCellsError, match="no pixel reaches 40.0 dBZ"):
        cells_from_grid(read_grid(path))
    with pytest.raises(BadArgumentError, match="KLBB lies .* km from the position"):
        read_grid(path, site="KLBB")


def test_nexrad_level2_shared_klbb() -> None:
    if not KLBB.exists():
        pytest.skip(f"shared data not found at {KLBB}")
    g = read_grid(KLBB)
    assert detect_format(KLBB) == "nexrad2" and "KLBB" in g.source
    assert g.time.replace(microsecond=0) == datetime(2016, 6, 1, 15, 0, 25, tzinfo=timezone.utc)
    cells = cells_from_grid(g)
    assert cells and all(c.max_dbz >= 40.0 for c in cells)


def test_level3_product_without_reflectivity() -> None:
    with pytest.raises(CorruptFileError, match="no reflectivity field"):
        read_grid(pyart_file("NEXRAD_LEVEL3_MSG163"))


def _truncated(src: Path | str, n: int, dst: Path) -> Path:
    dst.write_bytes(Path(src).read_bytes()[:n])
    return dst


def test_bad_files(tmp_path: Path) -> None:
    with pytest.raises(CorruptFileError, match="not a readable HDF5 file"):
        read_grid(_truncated(ODIM, 20000, tmp_path / "cut.h5"))
    with pytest.raises(CorruptFileError, match="not a readable NEXRAD Level III"):
        read_grid(_truncated(pyart_file("NEXRAD_LEVEL3_MSG19"), 5000, tmp_path / "cut.l3"))
    (tmp_path / "notes.txt").write_text("hello radar\n")
    with pytest.raises(UnknownFormatError, match="notes.txt: not ODIM HDF5, NEXRAD Level II or Level III"):
        read_grid(tmp_path / "notes.txt")
    (tmp_path / "empty").write_bytes(b"")
    with pytest.raises(CorruptFileError, match="is empty"):
        read_grid(tmp_path / "empty")
    with pytest.raises(CorruptFileError, match="no such file"):
        read_grid(tmp_path / "missing.h5")
    with pytest.raises(CorruptFileError, match="not a readable HDF5"):
        read_grid(pyart_file("NEXRAD_LEVEL3_MSG19"), format="odim")
    with pytest.raises(UnknownFormatError, match="format: 'grib'"):
        read_grid(ODIM, format="grib")


def test_truncated_level2_volume(tmp_path: Path) -> None:
    if not KLBB.exists():
        pytest.skip(f"shared data not found at {KLBB}")
    with pytest.raises(CorruptFileError, match="truncated: the lowest sweep has .* gap"):
        read_grid(_truncated(KLBB, 300_000, tmp_path / "cut_ar2v"))


def test_odim_missing_attribute_named(tmp_path: Path) -> None:
    bad = tmp_path / "bad.h5"
    bad.write_bytes(ODIM.read_bytes())
    with h5py.File(bad, "a") as f:
        del f["where"].attrs["projdef"]
    with pytest.raises(CorruptFileError, match="where: missing ODIM attribute 'projdef'"):
        read_grid(bad)
