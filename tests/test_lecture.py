"""``olley lecture``: the lecture's figures as PNG and CSV, the worked examples, ``index.html``.

One directory is written in-process (module fixture) and one by the command in a subprocess; the
tests read those two. The numbers in the CSVs are checked against closed forms and against the
lecture's printed values, written out here independently of the core.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import re
import struct
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from olley.cli import build_parser
from olley.lecture import Entry, write_lecture
from olley.lecture.page import render_index

pytestmark = pytest.mark.slow  # every test reads the directory a full run writes (~8 s)

HEADER = re.compile(r"^[^\[\]]+ \[[^\[\]]+\]$")
"""A CSV header cell: a name, then its unit in brackets ("[-]" for a pure number)."""

# The lecture's cars (MECA0525): quarter car and pitch-bounce exercise.
M_S, M_US, K_S, K_TR = 1814.0, 181.0, 88e3, 704e3
PB_M, PB_RY, PB_LF, PB_LR, PB_KF, PB_KR = 2120.0, 1.33, 1.267, 1.548, 35e3, 38e3

LECTURE_ORDER = (
    "road_psd_iso8608",
    "road_profile_class_c",
    "tire_radial_force_harmonics",
    "tire_critical_speeds",
    "janeway_limits",
    "iso2631_weightings",
    "iso2631_1978_boundaries",
    "absorbed_power_weighting",
    "sdof_transmissibility",
    "quarter_car_transmissibility",
    "study_unsprung_mass",
    "study_stiffness",
    "study_damping",
    "pitch_bounce_modes",
    "bump_response_half_car",
    "wheelbase_filtering",
)

SOURCES = {
    "road_psd_iso8608": "ISO 8608:2016",
    "tire_radial_force_harmonics": "Gillespie Fig. 5.6",
    "janeway_limits": "SAE J6a (Janeway)",
    "iso2631_weightings": "ISO 2631-1:1997 Annex A",
    "iso2631_1978_boundaries": "ISO 2631:1978",
    "sdof_transmissibility": "Wong Fig. 7.8",
    "pitch_bounce_modes": "Wong Fig. 7.19",
    "bump_response_half_car": "Gillespie Fig. 5.35",
    "wheelbase_filtering": "Gillespie Fig. 5.29",
}


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[Entry]]:
    out = tmp_path_factory.mktemp("lecture")
    return out, write_lecture(out)


@pytest.fixture(scope="module")
def out(written: tuple[Path, list[Entry]]) -> Path:
    return written[0]


@pytest.fixture(scope="module")
def entries(written: tuple[Path, list[Entry]]) -> list[Entry]:
    return written[1]


@pytest.fixture(scope="module")
def cli_run(
    tmp_path_factory: pytest.TempPathFactory,
) -> tuple[Path, subprocess.CompletedProcess[str]]:
    out = tmp_path_factory.mktemp("cli") / "figures"
    result = subprocess.run(
        [sys.executable, "-m", "olley.cli", "lecture", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    return out, result


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR", path
    width, height = struct.unpack(">II", data[16:24])
    return int(width), int(height)


def _table(path: Path) -> dict[str, list[str]]:
    with path.open(newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert body, f"{path.name} has no data"
    assert all(len(row) == len(header) for row in body), path.name
    return {name: [row[i] for row in body] for i, name in enumerate(header)}


def _numbers(table: dict[str, list[str]], header: str) -> np.ndarray:
    return np.array([float(v) for v in table[header]])


def _csv(out: Path, slug: str) -> dict[str, list[str]]:
    (path,) = out.glob(f"[0-9][0-9]_{slug}.csv")
    return _table(path)


def _worked(out: Path) -> dict[tuple[str, str], dict[str, str]]:
    with (out / "worked_examples.csv").open(newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {(row["example [-]"], row["quantity [-]"]): row for row in rows}


# --------------------------------------------------------------------------------------------
# Files, sizes, headers, the page
# --------------------------------------------------------------------------------------------


def test_at_least_14_figures_each_a_png_of_at_least_600_by_350(
    out: Path, entries: list[Entry]
) -> None:
    pngs = sorted(out.glob("*.png"))
    assert len(entries) >= 14
    assert [p.name for p in pngs] == sorted(e.png for e in entries)
    for entry in entries:
        width, height = _png_size(out / entry.png)
        assert width >= 600 and height >= 350, entry.png
        assert (width, height) == (entry.width_px, entry.height_px)
        assert b"Software" not in (out / entry.png).read_bytes()  # no matplotlib version chunk


def test_every_png_has_a_csv_whose_header_names_columns_with_units(
    out: Path, entries: list[Entry]
) -> None:
    for entry in entries:
        assert Path(entry.csv).stem == Path(entry.png).stem
        table = _table(out / entry.csv)
        assert len(table) >= 2, entry.csv
        for header in table:
            assert HEADER.match(header), f"{entry.csv}: {header!r} has no [unit]"


def test_the_figures_come_in_the_lecture_order(entries: list[Entry]) -> None:
    assert [e.slug for e in entries] == list(LECTURE_ORDER)
    assert [e.number for e in entries] == list(range(1, len(entries) + 1))
    assert [e.png for e in entries] == [f"{e.number:02d}_{e.slug}.png" for e in entries]
    for entry in entries:
        if entry.slug in SOURCES:
            assert SOURCES[entry.slug] in entry.source, entry.slug
        assert entry.title and entry.source and entry.slide
        sentences = [s for s in re.split(r"(?<=[.;])\s", entry.note) if s]
        assert 1 <= len(sentences) <= 3 and entry.note.endswith("."), entry.note


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.tags: list[str] = []
        self.links: list[tuple[str, str]] = []  # (attribute, value) of src and href
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        for name, value in attrs:
            if name in ("src", "href") and value is not None:
                self.links.append((name, value))

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def test_index_lists_every_figure_in_order_with_title_note_and_source(
    out: Path, entries: list[Entry]
) -> None:
    html = (out / "index.html").read_text(encoding="utf-8")
    page = _Page()
    page.feed(html)
    text = " ".join(" ".join(page.text).split())
    images = [value for name, value in page.links if name == "src"]
    assert images == [e.png for e in entries]
    csvs = [value for name, value in page.links if value.endswith(".csv")]
    assert csvs[: len(entries)] == [e.csv for e in entries]
    assert "worked_examples.csv" in csvs
    position = -1
    for entry in entries:
        heading = f"{entry.number}. {entry.title}"
        assert text.count(heading) == 1, heading
        start = text.index(heading)
        assert start > position  # lecture order
        section = text[start : start + 2000]
        for part in (entry.note, entry.source, entry.slide):
            assert " ".join(part.split()) in section, (entry.slug, part)
        position = start
    assert text.index("Worked examples", position) > position


def test_index_is_self_contained(out: Path) -> None:
    html = (out / "index.html").read_text(encoding="utf-8")
    page = _Page()
    page.feed(html)
    assert "script" not in page.tags and "link" not in page.tags
    assert "style" in page.tags  # the CSS is inline
    for _, value in page.links:
        if value.startswith("#"):
            continue
        assert "://" not in value and not value.startswith("/"), value
        assert (out / value).is_file(), value  # every link resolves inside the directory
    assert "http://" not in html and "https://" not in html


def test_the_page_escapes_its_text(tmp_path: Path) -> None:
    nasty = Entry(
        number=1,
        slug="x",
        title="<script>alert(1)</script> & co",
        note='A "quoted" <b>note</b>.',
        source="Wong & Gillespie",
        slide="<i>slide</i>",
        png='a"b.png',
        csv="a<b.csv",
        width_px=900,
        height_px=500,
    )
    html = render_index([nasty], [], [], [], "w.csv", "w.json")
    assert "<script>" not in html and "<b>note</b>" not in html and "<i>slide</i>" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt; &amp; co" in html
    assert 'src="a&quot;b.png"' in html and 'href="a&lt;b.csv"' in html


# --------------------------------------------------------------------------------------------
# The command, and byte-identical output
# --------------------------------------------------------------------------------------------


def test_the_command_writes_the_directory_and_says_so(
    cli_run: tuple[Path, subprocess.CompletedProcess[str]], entries: list[Entry]
) -> None:
    out, result = cli_run
    assert result.returncode == 0, result.stderr
    assert str(out / "index.html") in result.stdout
    assert f"wrote {len(entries)} figures" in result.stdout
    assert (out / "index.html").is_file()


def test_a_second_run_writes_byte_identical_files(
    out: Path, cli_run: tuple[Path, subprocess.CompletedProcess[str]]
) -> None:
    # The second run is the command's, in another process: the same bytes, file for file.
    other, result = cli_run
    assert result.returncode == 0, result.stderr

    def digests(directory: Path) -> dict[str, str]:
        return {
            p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(directory.iterdir())
        }

    first, second = digests(out), digests(other)
    assert sorted(first) == sorted(second)
    assert [name for name in first if first[name] != second[name]] == []


def test_the_help_explains_the_command(capsys: pytest.CaptureFixture[str]) -> None:
    parser = build_parser()
    assert parser.parse_args(["lecture"]).out == "lecture"
    assert parser.parse_args(["lecture", "--out", "x"]).out == "x"
    with pytest.raises(SystemExit):
        parser.parse_args(["lecture", "--help"])
    help_text = " ".join(capsys.readouterr().out.split())
    for words in ("--out DIR", "PNG", "CSV", "index.html", "worked_examples"):
        assert words in help_text


# --------------------------------------------------------------------------------------------
# The numbers, against closed forms and the lecture
# --------------------------------------------------------------------------------------------


def test_iso8608_class_lines_are_gd_n0_times_n_over_n0_to_the_minus_2(out: Path) -> None:
    # ISO 8608: Gd(n0 = 0.1 cycle/m) = 16e-6 m³ for class A, ×4 per class; waviness w = 2.
    table = _csv(out, "road_psd_iso8608")
    n = _numbers(table, "spatial_frequency [cycle/m]")
    assert n[0] == 0.01 and n[-1] == 10.0
    for k, road_class in enumerate("ABCDEFGH"):
        expected = 16e-6 * 4.0**k * (n / 0.1) ** -2.0
        psd = _numbers(table, f"psd_class_{road_class} [m^3]")
        np.testing.assert_allclose(psd, expected, rtol=1e-12)


def test_the_profile_is_class_c_with_zero_mean(out: Path) -> None:
    table = _csv(out, "road_profile_class_c")
    x, z = _numbers(table, "distance [m]"), _numbers(table, "elevation [m]")
    np.testing.assert_allclose(np.diff(x), 0.05, rtol=1e-9)
    assert x[-1] == pytest.approx(200.0)
    assert abs(z.mean()) < 1e-12
    # Class C: σ² = ∫ Gd dn over 0.01–10 cycle/m = 256e-6 · 0.01 · (1/0.01 − 1/10) ≈ 2.56e-4 m².
    expected_rms = math.sqrt(256e-6 * 0.1**2 * (1 / 0.01 - 1 / 10.0))
    assert float(np.std(z)) == pytest.approx(expected_rms, rel=0.35)


def test_tire_harmonics_fall_30_percent_per_order(out: Path) -> None:
    table = _csv(out, "tire_radial_force_harmonics")
    order = _numbers(table, "order [-]")
    force = _numbers(table, "radial_force_variation [N]")
    frequency = _numbers(table, "frequency [Hz]")
    # 70 % of runout × tire rate (Gillespie): 0.7 × 0.5 mm × 200 kN/m = 70 N, then −30 % per order.
    np.testing.assert_allclose(force, 70.0 * 0.7 ** (order - 1), rtol=1e-12)
    np.testing.assert_allclose(frequency, order * (100 / 3.6) / (2 * math.pi * 0.3), rtol=1e-12)
    imbalance = _numbers(table, "imbalance_force [N]")
    assert imbalance[0] == pytest.approx(0.004 * (100 / 3.6 / 0.3) ** 2, rel=1e-12)


def test_critical_speeds_meet_the_quarter_car_modes(out: Path) -> None:
    table = _csv(out, "tire_critical_speeds")
    omega_sq = np.sort(np.roots([M_S * M_US, -(M_S * K_S + M_S * K_TR + M_US * K_S), K_S * K_TR]))
    body_hz, hop_hz = np.sqrt(omega_sq) / (2 * math.pi)
    for order, mode, f_hz, speed in zip(
        table["order [-]"],
        table["mode [-]"],
        _numbers(table, "mode_frequency [Hz]"),
        _numbers(table, "critical_speed [m/s]"),
        strict=True,
    ):
        assert f_hz == pytest.approx(hop_hz if mode == "wheel hop" else body_hz, rel=1e-9)
        assert speed == pytest.approx(2 * math.pi * 0.3 * f_hz / int(order), rel=1e-12)


def test_janeway_limit_at_1_hz_is_the_lecture_example(out: Path) -> None:
    table = _csv(out, "janeway_limits")
    f = _numbers(table, "frequency [Hz]")
    amplitude = _numbers(table, "max_amplitude [m]")
    assert f[0] == 1.0
    assert amplitude[0] == pytest.approx(12.6 / (2 * math.pi) ** 3, rel=1e-12)
    assert round(amplitude[0], 4) == 0.0508  # lecture: "12.6/(2π·1 Hz)³ = 0.0508 m"
    middle = (f >= 6.0) & (f < 20.0)
    np.testing.assert_allclose(amplitude[middle] * (2 * np.pi * f[middle]) ** 2, 0.33, rtol=1e-12)


def test_iso2631_1978_eight_hour_boundaries(out: Path) -> None:
    table = _csv(out, "iso2631_1978_boundaries")
    f = _numbers(table, "frequency [Hz]")
    fdp = _numbers(table, "fdp_8_h [m/s^2]")
    flat = (f >= 4.0) & (f <= 8.0)
    np.testing.assert_allclose(fdp[flat], 0.315, rtol=1e-12)  # ISO 2631:1978, 8 h, 4–8 Hz
    np.testing.assert_allclose(_numbers(table, "exposure_limit_8_h [m/s^2]"), 2 * fdp, rtol=1e-12)
    np.testing.assert_allclose(
        _numbers(table, "reduced_comfort_8_h [m/s^2]"), fdp / 3.15, rtol=1e-12
    )


def test_wong_7_8_transmissibility_at_resonance_is_the_closed_form(out: Path) -> None:
    table = _csv(out, "sdof_transmissibility")
    r = _numbers(table, "frequency_ratio [-]")
    at_1 = int(np.flatnonzero(r == 1.0)[0])
    columns = [h for h in table if h.startswith("transmissibility")]
    assert len(columns) >= 4
    for header in columns:
        zeta = float(re.findall(r"zeta = ([0-9.]+)", header)[0])
        t = _numbers(table, header)
        assert t[at_1] == pytest.approx(math.sqrt(1 + (2 * zeta) ** 2) / (2 * zeta), rel=1e-12)
        assert t[0] == 1.0
        # everywhere: √((1 + (2ζr)²)/((1 − r²)² + (2ζr)²))
        expected = np.sqrt((1 + (2 * zeta * r) ** 2) / ((1 - r**2) ** 2 + (2 * zeta * r) ** 2))
        np.testing.assert_allclose(t, expected, rtol=1e-9)


def test_quarter_car_body_transmissibility_is_the_lecture_formula_when_undamped(
    out: Path,
) -> None:
    table = _csv(out, "quarter_car_transmissibility")
    f = _numbers(table, "frequency [Hz]")
    w2 = (2 * np.pi * f) ** 2
    # Lecture: Z1/Z0 = k_s k_tr / ((k_s − m_s ω²)(k_tr − m_us ω²) − m_s k_s ω²)
    expected = np.abs(K_S * K_TR / ((K_S - M_S * w2) * (K_TR - M_US * w2) - M_S * K_S * w2))
    body = _numbers(table, "body_transmissibility_undamped [m/m]")
    np.testing.assert_allclose(body, expected, rtol=1e-8)


def test_wheelbase_filter_is_one_at_the_wheelbase_and_zero_at_twice_it(out: Path) -> None:
    table = _csv(out, "wheelbase_filtering")
    wavelength = _numbers(table, "wavelength [m]")
    bounce, pitch = _numbers(table, "bounce_gain [-]"), _numbers(table, "pitch_gain [-]")
    length = PB_LF + PB_LR
    at_l = int(np.argmin(np.abs(wavelength - length)))
    at_2l = int(np.argmin(np.abs(wavelength - 2 * length)))
    assert wavelength[at_l] == pytest.approx(length, rel=1e-12)
    assert wavelength[at_2l] == pytest.approx(2 * length, rel=1e-12)
    assert bounce[at_l] == pytest.approx(1.0, abs=1e-12) and pitch[at_l] < 1e-12
    assert bounce[at_2l] < 1e-12 and pitch[at_2l] == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(bounce, np.abs(np.cos(np.pi * length / wavelength)), atol=1e-12)
    np.testing.assert_allclose(pitch, np.abs(np.sin(np.pi * length / wavelength)), atol=1e-12)


def test_mode_shapes_stand_still_at_the_oscillation_centres(out: Path) -> None:
    table = _csv(out, "pitch_bounce_modes")
    x = _numbers(table, "position_from_cg [m]")
    shapes = [_numbers(table, h) for h in table if h.startswith("mode_")]
    for shape, centre in zip(shapes, (-2.0953, 0.8442), strict=True):
        slope, intercept = np.polyfit(x, shape, 1)
        assert -intercept / slope == pytest.approx(centre, abs=1e-4)


def test_the_bump_reaches_the_rear_wheel_a_wheelbase_later(out: Path) -> None:
    table = _csv(out, "bump_response_half_car")
    t = _numbers(table, "time [s]")
    speed = 55 * 0.44704  # 55 mph
    # A 5 cm × 3 m cosine bump starting 2 m ahead of the front wheel; the rear wheel is L behind.
    for header, behind_m in (("road_front [m]", 0.0), ("road_rear [m]", PB_LF + PB_LR)):
        u = (speed * t - behind_m - 2.0) / 3.0
        expected = np.where((u >= 0) & (u <= 1), 0.025 * (1 - np.cos(2 * np.pi * u)), 0.0)
        np.testing.assert_allclose(_numbers(table, header), expected, atol=1e-12)


# --------------------------------------------------------------------------------------------
# The worked examples
# --------------------------------------------------------------------------------------------


def test_quarter_car_worked_example(out: Path) -> None:
    rows = _worked(out)

    def olley(quantity: str) -> float:
        return float(rows[("quarter car", quantity)]["olley [unit]"])

    # Exact: roots of A1 ω⁴ − B1 ω² + C1 = 0 (lecture), written out here with numpy.
    omega_sq = np.sort(np.roots([M_S * M_US, -(M_S * K_S + M_S * K_TR + M_US * K_S), K_S * K_TR]))
    exact_hz = np.sqrt(omega_sq) / (2 * math.pi)
    assert olley("body frequency (exact)") == pytest.approx(exact_hz[0], rel=1e-12)
    assert olley("wheel-hop frequency (exact)") == pytest.approx(exact_hz[1], rel=1e-12)
    assert round(olley("body frequency (exact)"), 4) == 1.0445
    assert round(olley("wheel-hop frequency (exact)"), 3) == 10.534
    # Approximate (lecture: 1.0451 and 10.528 Hz, i.e. 1.045 and 10.53).
    k_star = K_S * K_TR / (K_S + K_TR)
    assert olley("spring and tire in series") == pytest.approx(k_star, rel=1e-14)
    assert olley("body frequency (approximate)") == pytest.approx(
        math.sqrt(k_star / M_S) / (2 * math.pi), rel=1e-14
    )
    assert round(olley("body frequency (approximate)"), 3) == 1.045
    assert round(olley("wheel-hop frequency (approximate)"), 2) == 10.53
    # The slide's exact body values carry its cancellation; the table says they disagree.
    assert rows[("quarter car", "body frequency (exact)")]["lecture [unit]"] == "1.0442"
    assert rows[("quarter car", "body frequency (exact)")]["agrees [-]"] == "false"
    assert rows[("quarter car", "wheel-hop frequency (exact)")]["agrees [-]"] == "true"


def test_pitch_bounce_worked_example(out: Path) -> None:
    rows = _worked(out)

    def olley(symbol: str) -> float:
        (row,) = [
            r for (e, _), r in rows.items() if e == "pitch-bounce" and r["symbol [-]"] == symbol
        ]
        return float(row["olley [unit]"])

    d1 = (PB_KF + PB_KR) / PB_M
    d2 = (PB_KR * PB_LR - PB_KF * PB_LF) / PB_M
    d3 = (PB_KF * PB_LF**2 + PB_KR * PB_LR**2) / (PB_M * PB_RY**2)
    assert olley("D1") == pytest.approx(d1, rel=1e-14) and round(d1, 2) == 34.43
    assert olley("D2") == pytest.approx(d2, rel=1e-14) and round(d2, 2) == 6.83
    assert olley("D3") == pytest.approx(d3, rel=1e-14) and round(d3, 2) == 39.26
    # Corrected characteristic equation ω⁴ − (D1 + D3) ω² + (D1 D3 − D2²/r_y²) = 0.
    w_sq = np.sort(np.roots([1.0, -(d1 + d3), d1 * d3 - d2**2 / PB_RY**2]))
    f1, f2 = np.sqrt(w_sq) / (2 * math.pi)
    assert olley("f_n1") == pytest.approx(f1, rel=1e-10) and round(f1, 3) == 0.889
    assert olley("f_n2") == pytest.approx(f2, rel=1e-10) and round(f2, 3) == 1.038
    l01, l02 = olley("l01"), olley("l02")
    assert l01 == pytest.approx(d2 / (w_sq[0] - d1), rel=1e-9) and round(l01, 3) == -2.095
    assert l02 == pytest.approx(d2 / (w_sq[1] - d1), rel=1e-9) and round(l02, 3) == 0.844
    assert l01 * l02 == pytest.approx(-(PB_RY**2), rel=1e-12)
    # Beside the slide's printed values: 0.89, 1.04 Hz, −2.09 (truncated) and +0.84 m.
    for symbol, printed, tolerance in (
        ("f_n1", 0.89, 0.005),
        ("f_n2", 1.04, 0.005),
        ("l01", -2.09, 0.01),
        ("l02", 0.84, 0.005),
        ("ω_n1²", 31.17, 0.005),
        ("ω_n2²", 42.52, 0.005),
    ):
        assert abs(olley(symbol) - printed) <= tolerance, symbol


def test_the_worked_examples_json_explains_the_characteristic_equation(out: Path) -> None:
    data = json.loads((out / "worked_examples.json").read_text(encoding="utf-8"))
    note = data["pitch_bounce"]["characteristic_equation"]
    assert "D1 D3 − D2²/r_y²" in note and "D1 D3 − D2/r_y²" in note
    assert data["pitch_bounce"]["vehicle"]["sprung_mass_kg"] == PB_M
    assert data["quarter_car"]["vehicle"]["tire_rate_n_per_m"] == K_TR
    rules = data["olley_rules"]["rules"]
    assert [r["rule"] for r in rules] == [1, 2, 3, 4]
    assert [r["passed"] for r in rules] == [True, True, True, None]  # no roll data: rule 4 open
    html = (out / "index.html").read_text(encoding="utf-8")
    assert "not assessed" in html and "D2²/r_y²" in html
