"""The interactive HTML map (wxavoid.spec.draw.html_map, `plan --html`) of a real OPERA case, checked in a
real browser: headless Chromium opens the file with the network unused, the test counts the
layers in the page's DOM and looks at a screenshot; and the page asks for nothing from the network
and is the same bytes for the same plan."""

from __future__ import annotations

import dataclasses
import json
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

import wxavoid.pywrap
from wxavoid.pywrap.cli import parser
from wxavoid.pywrap.cli.html_opt import radar_field_for
from wxavoid.pywrap.cli.weather import plan_from_scans
from wxavoid.spec.draw.field import field_png, radar_field
from wxavoid.spec.draw.html_map import leaflet_assets, page, set_name, write_html
from wxavoid.spec.draw.style import ROUTE_COLOURS
from wxavoid.spec.export.view import PlanView, plan_view
from tests.support.ingest_data import FIXTURES

SCANS = [str(FIXTURES / f"opera_20180824{t}_crop.h5") for t in ("181500", "183000")]
LEG = {"source": [20.8, 51.1], "target": [23.2, 51.1]}
CHROMIUM = Path("/usr/bin/chromium")
ROOT = Path(__file__).resolve().parents[2]


def _browser() -> Path:
    """Headless Chromium (Debian package chromium): required in CI (.ci/run), else skipped if absent."""
    if CHROMIUM.exists():
        return CHROMIUM
    if os.environ.get("CI") or os.environ.get("WXA_REQUIRE_BROWSER"):
        pytest.fail(f"{CHROMIUM} is missing: the HTML map must be checked in a browser in CI (apt-get install chromium)")
    pytest.skip(f"{CHROMIUM} is not installed (Debian package chromium): the HTML map is not opened in a browser")


def _chromium(tmp: Path, page_path: Path, *mode: str) -> subprocess.CompletedProcess[str]:
    """Chromium headless on a local file, no network service, 5 s of virtual time for the scripts."""
    cmd = [str(_browser()), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--host-resolver-rules=MAP * ~NOTFOUND", f"--user-data-dir={tmp / 'profile'}",
           "--virtual-time-budget=5000", *mode, page_path.as_uri()]
    out = subprocess.run(cmd, check=False, capture_output=True, text=True, timeout=90, cwd=tmp)
    assert out.returncode == 0, out.stderr[-2000:]
    return out


@pytest.fixture(scope="module")
def plan(tmp_path_factory: pytest.TempPathFactory) -> tuple[PlanView, object]:
    """The fixture leg planned on two OPERA scans as `wxavoid plan LEG --scans A B` plans it, its
    view, and the newest scan's reflectivity around it."""
    tmp = tmp_path_factory.mktemp("plan")
    leg = tmp / "leg.json"
    leg.write_text(json.dumps(LEG))
    a = parser().parse_args(["plan", str(leg), "--scans", *SCANS, "--quiet"])
    res, doc = plan_from_scans(a, LEG, lambda d: wxavoid.pywrap.plan(d, engine=a.engine, spec=a.spec, with_provenance=True))
    view = plan_view(res, doc)
    return view, radar_field_for(a, view, SCANS)


@pytest.fixture(scope="module")
def written(plan, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The map with the radar field and a flown track (through the turn points)."""
    view, field = plan
    flown = np.array([[tp.lon, tp.lat, tp.t_s] for tp in view.turn_points])
    return write_html(tmp_path_factory.mktemp("html") / "route.html", view, field, flown=flown)


class _Dom(HTMLParser):
    """Elements (tag, classes, attributes) and the text of each <label> of a rendered page."""

    def __init__(self) -> None:
        super().__init__()
        self.elements: list[tuple[str, set[str], dict[str, str]]] = []
        self.labels: list[str] = []
        self._label: list[str] | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        d = {k: v or "" for k, v in attrs}
        self.elements.append((tag, set(d.get("class", "").split()), d))
        if tag == "label":
            self._label = []

    def handle_endtag(self, tag: str) -> None:
        if tag == "label" and self._label is not None:
            self.labels.append(" ".join("".join(self._label).split()))
            self._label = None

    def handle_data(self, data: str) -> None:
        if self._label is not None:
            self._label.append(data)

    def count(self, *classes: str, tag: str | None = None) -> int:
        return sum(1 for t, c, _ in self.elements if set(classes) <= c and (tag is None or t == tag))


@pytest.fixture(scope="module")
def dom(written, tmp_path_factory: pytest.TempPathFactory) -> _Dom:
    out = _chromium(tmp_path_factory.mktemp("dom"), written, "--dump-dom")
    d = _Dom()
    d.feed(out.stdout)
    return d


def test_the_dom_holds_every_layer(plan, dom):
    view, field = plan
    assert field is not None and sum(len(s.cells) for s in view.sets) > 0
    for s in view.sets:
        assert dom.count("wxa-cell", f"set-{s.number}", tag="path") == len(s.cells), s.number
    assert dom.count("wxa-move", tag="path") == len(view.moves) > 0
    assert dom.count("wxa-move", "wxa-weather", tag="path") == sum(m.weather for m in view.moves)
    assert dom.count("wxa-move", "wxa-clear", tag="path") == sum(not m.weather for m in view.moves)
    assert dom.count("wxa-turn", tag="path") == len(view.turn_points) >= 2
    assert dom.count("wxa-corridor", tag="path") == 2
    assert dom.count("wxa-flown", tag="path") == 1
    radar = [a for t, c, a in dom.elements if t == "img" and "wxa-radar" in c]
    assert len(radar) == 1 and radar[0]["src"].startswith("data:image/png;base64,")
    assert dom.count("leaflet-control-scale-line") == 2                    # km and NM
    assert dom.count("wxa-label") == len(view.turn_points)                  # the ETA labels


def test_the_layer_control_names_each_set_by_its_valid_time(plan, dom):
    view, field = plan
    names = [set_name(s) for s in view.sets]
    assert all(re.fullmatch(r"set \d valid \d\d:\d\d–\d\d:\d\dZ", n) for n in names), names
    assert [x for x in dom.labels if x.startswith("set ")] == names
    assert f"radar {field.time:%H:%M}Z, dBZ" in dom.labels
    assert {"corridor", "route", "turn points, ETAs", "flown track"} <= set(dom.labels)


def test_the_title_and_legend_are_on_the_page(plan, dom):
    view, _ = plan
    ids = {a.get("id") for _, _, a in dom.elements}
    assert {"wxa-title", "wxa-legend"} <= ids
    assert dom.count("leaflet-control", "wxa-box") == 2       # both inside Leaflet's control corners
    first, second = view.title().split("\n")
    assert f"<h1>{first}</h1>" in page(view) and "→" in first and second in page(view)


def test_the_screenshot_is_a_map(written, tmp_path_factory: pytest.TempPathFactory):
    from PIL import Image

    tmp = tmp_path_factory.mktemp("shot")
    png = tmp / "map.png"
    _chromium(tmp, written, f"--screenshot={png}", "--window-size=1200,900")
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    assert img.shape[:2] == (900, 1200)
    colours = np.unique(img.reshape(-1, 3), axis=0)
    assert len(colours) > 300, len(colours)                       # radar, cells, text: not a blank page
    blue = np.array([int(ROUTE_COLOURS["clear"][i:i + 2], 16) for i in (1, 3, 5)])
    near_blue = np.abs(img - blue).sum(axis=2) <= 30
    assert near_blue.sum() > 1000, near_blue.sum()                  # the route is drawn
    _, cols = np.nonzero(near_blue)
    assert cols.max() - cols.min() > 500                             # ... across the map


def _ours(html: str) -> str:
    """The page without Leaflet's own code (checked to be the pinned file) and HTML and CSS comments."""
    js, _, _ = leaflet_assets()
    assert html.count(js) == 1
    return re.sub(r"<!--.*?-->|/\*.*?\*/", "", html.replace(js, ""), flags=re.DOTALL)


def _external_refs(html: str) -> list[str]:
    """http(s) and protocol-relative addresses in the page outside Leaflet's code and comments."""
    return re.findall(r"(?:https?:)?//[\w.-]+\.[a-z]{2,}[^\s\"'<>)]*", _ours(html))


def test_the_page_loads_nothing_from_the_network(written, dom):
    html = written.read_text(encoding="utf-8")
    assert _external_refs(html) == []
    assert not re.search(r"""(?:src|href)\s*=\s*["']?(?:https?:)?//""", _ours(html))
    assert not re.search(r"""url\(\s*["']?(?!data:|#)""", html)   # CSS: data: URIs only (and VML's #default)
    csp = re.search(r'http-equiv="Content-Security-Policy" content="([^"]+)"', html).group(1)
    assert "default-src 'none'" in csp and re.search(r"img-src data:;?$", csp)
    assert "Leaflet 1.9.3, BSD 2-Clause License" in html
    rendered = [v for _, _, a in dom.elements for k, v in a.items() if k in ("src", "href")]
    assert not [v for v in rendered if re.match(r"(?:https?:)?//", v)], rendered


def test_tiles_only_when_asked_and_only_in_the_policy_and_the_data(plan):
    view, _ = plan
    url = "https://{s}.tile.openstreetmap.org/{z}/{x}/{y}.png"
    html = page(view, tiles=url)
    assert html.count(url) == 1 and "img-src data: https://*.tile.openstreetmap.org" in html
    assert [r for r in _external_refs(html) if "openstreetmap.org" not in r] == []
    assert "openstreetmap" not in page(view)


def test_coordinates_are_rounded_and_the_page_is_the_same_bytes(plan, written, tmp_path):
    view, field = plan
    html = written.read_text(encoding="utf-8")
    data = re.search(r'<script type="application/json" id="wxa-data">(.*?)</script>', html, re.DOTALL).group(1)
    assert not re.search(r"\d\.\d{8,}", data)                         # 1e-7° at most
    flown = np.array([[tp.lon, tp.lat, tp.t_s] for tp in view.turn_points])
    again = write_html(tmp_path / "again.html", view, field, flown=flown)
    assert again.read_bytes() == written.read_bytes()
    assert field_png(field) == field_png(radar_field(SCANS[1], view.bbox(0.2)))


def test_plan_html_writes_the_same_page_from_the_cli(plan, tmp_path):
    """`wxavoid plan LEG --scans ... --html` draws the newest radar file behind the plan."""
    view, field = plan
    (tmp_path / "leg.json").write_text(json.dumps(LEG))
    out = subprocess.run([sys.executable, "-m", "wxavoid.pywrap.cli", "plan", "leg.json", "--scans", *SCANS[::-1],
                          "--quiet", "--html", "route.html"], check=False, capture_output=True, text=True, cwd=tmp_path,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "route.html").read_text(encoding="utf-8") == page(view, field)


def test_a_plan_in_local_metres_is_refused(plan):
    view, _ = plan
    with pytest.raises(ValueError, match="scenario.frame"):
        page(dataclasses.replace(view, frame="local_m"))
