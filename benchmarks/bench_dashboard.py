"""Benchmark: time from a slider change to updated readouts, curves and animation.

Run by hand (not a timed test)::

    .venv/bin/python benchmarks/bench_dashboard.py [--changes 30] [--render light|full]

It starts the API and the dashboard on free ports, opens the dashboard in headless Chromium
(Debian's, software WebGL), and changes the front spring slider, each time to a value not
seen before, letting go between changes as a person does, in four series: by key (ArrowRight
on the focused thumb) with the animation playing, then paused; by click on the track, paused,
then playing. Each change is timed in the page itself, from the input event's own time stamp
(``timeStamp`` of the keydown or pointerdown, so an input that waits behind a long frame
counts that wait), to the frame that draws everything: a ``MutationObserver`` sees the
status line of the new setup, which the dashboard sends in one batch with the slider path's
answers (readouts, every curve, the new animation), and the mark is taken once the main
thread has rendered the frame that contains it (that frame if the change came inside its
animation-frame callbacks, where viser applies batches that touch the scene, else the next
one). The compositor then puts that frame on screen, which JavaScript cannot time. Beside it:

- server: the dashboard's own figure, from receiving the slider value to sending everything;
- GPU: the CPU time of the browser's GPU process during the change and the pause after it,
  less its idle rate measured just before the series. Under SwiftShader this is where WebGL,
  raster and compositing run, on the same two cores as the servers.

Then a drag: 20 key presses as fast as the browser takes them, timed from the last one to the
frame with its final readout (latest wins, no queue of stale setups).

Each change's API requests are counted in the API's own access log (the report, then the
ride-limiting speed once the slider rests).

The baselines, in the same browser and run and timed the same way by key, are a minimal viser
app (one slider, one HTML readout) and the same app whose slider also moves a box in 3D: the
ratios of the medians say what Olley adds to viser's own round trip, without and with the 3D
frame that every change of the dashboard needs (the car drives a new simulation).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import httpx
from olley_shared.schemas.half_car import HalfCarEquivalentsResponse
from olley_shared.schemas.quarter_car import QuarterCarModesResponse
from olley_ui import setup as su
from olley_ui.readouts import fmt_hz

from tests.e2e import harness as h

LABEL = "Spring k_s [kN/m]"
PAUSE_S = 1.0
"""The pause after each change [s]: the ride-limiting speed is asked for 0.3 s after the
report is drawn, so its request falls in the change's own window."""
BASELINE_LABEL = "Baseline slider"

PAGE_TIMER = """
(() => {
  const bench = (window.__olleyBench = {key: null, marks: {}, want: {}, inFrame: false});
  // Whether the page is in a frame's animation-frame phase: a DOM change made there (viser
  // applies scene batches, and the GUI changes in them, inside its render loop) is drawn by
  // that same frame; a change made in an ordinary task waits for the next frame.
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((t) => {
    if (!bench.inFrame) {
      bench.inFrame = true;
      setTimeout(() => { bench.inFrame = false; }, 0);
    }
    cb(t);
  });
  for (const type of ["keydown", "pointerdown"]) {
    document.addEventListener(type, (e) => {
      bench.key = e.timeStamp;
      bench.marks = {};
    }, true);
  }
  const rendered = (mark) => { mark.frame = performance.now() - bench.key; };
  const check = () => {
    if (bench.key === null) return;
    for (const [name, w] of Object.entries(bench.want)) {
      if (bench.marks[name]) continue;
      const node = document.querySelector(w.selector);
      if (!node) continue;
      const got = w.attribute ? node.getAttribute(w.attribute) : node.textContent;
      const ok = w.above !== undefined ? Number(got) > w.above : got === w.text;
      if (!ok) continue;
      const mark = (bench.marks[name] = {dom: performance.now() - bench.key});
      // The end of the main thread's rendering of the frame that draws the change (style,
      // layout, paint and commit; the compositor then puts it on screen).
      if (bench.inFrame) setTimeout(() => rendered(mark), 0);
      else raf(() => setTimeout(() => rendered(mark), 0));
    }
  };
  new MutationObserver(check).observe(document, {
    subtree: true, childList: true, characterData: true, attributes: true,
  });
})();
"""


def _gpu_cpu_s() -> float:
    """CPU time [s] used so far by the browser's GPU processes (software WebGL, raster and
    compositing all run there under SwiftShader), from ``/proc``."""
    total = 0.0
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            if b"--type=gpu-process" not in (proc / "cmdline").read_bytes():
                continue
            fields = (proc / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    return total


class GpuMeter:
    """GPU-process CPU time per change, above the page's idle rate: ``idle()`` first, then one
    ``with meter:`` around each change and the time the page is left to draw it."""

    def __init__(self) -> None:
        self.idle_s_per_s = 0.0
        self.per_change_s: list[float] = []
        self._start = (0.0, 0.0)

    def idle(self, seconds: float = 2.0) -> None:
        cpu, wall = _gpu_cpu_s(), time.perf_counter()
        time.sleep(seconds)
        self.idle_s_per_s = (_gpu_cpu_s() - cpu) / (time.perf_counter() - wall)

    def __enter__(self) -> None:
        self._start = (_gpu_cpu_s(), time.perf_counter())

    def __exit__(self, *_: object) -> None:
        cpu, wall = self._start
        used = _gpu_cpu_s() - cpu - self.idle_s_per_s * (time.perf_counter() - wall)
        self.per_change_s.append(used)

    def ms(self) -> list[float]:
        return [1000.0 * s for s in self.per_change_s]


def _wait_marks(page: Any, want: dict[str, dict[str, Any]], timeout_ms: float = 30_000) -> None:
    page.wait_for_function(
        "(names) => names.every((n) => window.__olleyBench.marks[n]?.frame !== undefined)",
        arg=list(want),
        polling=10,
        timeout=timeout_ms,
    )


def _timed(page: Any, want: dict[str, dict[str, Any]], act: Callable[[], None]) -> dict[str, float]:
    """Do ``act`` (a key press or a click); the frame times [ms] of each wanted change."""
    page.evaluate("(w) => { window.__olleyBench.want = w; }", want)
    act()
    _wait_marks(page, want)
    marks = page.evaluate("() => window.__olleyBench.marks")
    return {name: float(marks[name]["frame"]) for name in want}


def _press(page: Any, want: dict[str, dict[str, Any]], key: str = "ArrowRight") -> dict[str, float]:
    """Press ``key`` on the focused slider; the frame times [ms] of each wanted change."""
    return _timed(page, want, lambda: page.keyboard.press(key))


def _new_page(browser: Any, url: str, ready_selector: str) -> Any:
    context = browser.new_context(viewport=h.VIEWPORT)
    context.add_init_script(PAGE_TIMER)
    page = context.new_page()
    page.goto(url)
    page.wait_for_selector(ready_selector, timeout=60_000)
    return page


def _baseline_ms(browser: Any, changes: int, *, scene: bool = False) -> list[float]:
    """Key to frame in a minimal viser app: one slider and one HTML readout, and with
    ``scene`` one box that the slider moves (so each change also needs a 3D frame)."""
    import viser

    server = viser.ViserServer(host="127.0.0.1", port=h.free_port(), verbose=False)
    try:

        @server.on_client_connect
        def _(client: viser.ClientHandle) -> None:
            slider = client.gui.add_slider(
                BASELINE_LABEL, min=0.0, max=1000.0, step=1.0, initial_value=0.0
            )
            readout = client.gui.add_html('<span id="baseline-value">0</span>')
            box = client.scene.add_box("/box", dimensions=(1.0, 1.0, 1.0)) if scene else None

            @slider.on_update
            def _(_: object) -> None:
                with client.atomic():
                    readout.content = f'<span id="baseline-value">{slider.value:g}</span>'
                    if box is not None:
                        box.position = (0.0, 0.0, 0.002 * slider.value)

        page = _new_page(browser, f"http://127.0.0.1:{server.get_port()}", "#baseline-value")
        time.sleep(1.0)
        h.slider_row(page, BASELINE_LABEL).locator("[role=slider]").focus()
        times: list[float] = []
        for i in range(1, changes + 1):
            want = {"readout": {"selector": "#baseline-value", "text": str(i)}}
            times.append(_press(page, want)["readout"])
            time.sleep(0.3)
        page.context.close()
        return times
    finally:
        server.stop()


def _p(values: list[float], q: float) -> float:
    s = sorted(values)
    return s[min(len(s) - 1, max(0, round(q * (len(s) - 1))))]


def _expected(api_url: str, k_kn: float) -> str:
    """The front body frequency the page must show for k_s = ``k_kn``, asked of the API."""
    setup = su.set_value(su.Setup(), "vehicle.front.spring_rate_n_per_m", k_kn * 1000.0)
    body = setup.vehicle.model_dump(mode="json")
    r = httpx.post(f"{api_url}/api/v1/half-car/equivalents", json=body)
    quarter_car = HalfCarEquivalentsResponse.model_validate_json(r.content).front_quarter_car
    r = httpx.post(f"{api_url}/api/v1/quarter-car/modes", json=quarter_car.model_dump())
    return fmt_hz(
        QuarterCarModesResponse.model_validate_json(r.content).modes[0].natural_frequency_hz
    )


def _updates(page: Any) -> int:
    return int(page.get_attribute("#olley-status", "data-updates") or 0)


@dataclass
class Series:
    """One series of changes: key (or click) → the frame that draws everything [ms], the
    server's own time to send everything [ms], and, with the animation paused (else the
    animation's own frames would be counted), the GPU process's CPU time [ms]."""

    page_ms: list[float] = field(default_factory=list)
    server_ms: list[float] = field(default_factory=list)
    gpu_ms: list[float] = field(default_factory=list)
    requests: list[int] = field(default_factory=list)
    """API requests per change, from the API's access log (the benchmark's own are left out)."""


def _series(page: Any, api: h.Service, changes: int, *, click: bool, paused: bool) -> Series:
    """``changes`` slider changes, each to a value not seen before (the client's cache of API
    answers only serves the requests that this slider does not change), with a pause after
    each as a person lets go, looks, and moves again (long enough for the later request of
    the ride-limiting speed).

    By key: ArrowRight on the focused thumb (+0.5 kN/m). By click: a press on the track, in
    turn 8 px right of where the thumb stood when the series began and back near it, 1 px
    further right each time (one new value per click, sent at once, as by a person who
    clicks where the value should be; a pixel is about 2 kN/m)."""
    thumb = h.slider_row(page, LABEL).locator("[role=slider]")
    box = thumb.bounding_box()
    x0, y = box["x"] + 0.5 * box["width"], box["y"] + 0.5 * box["height"]
    meter = GpuMeter()
    if paused:
        meter.idle()
    out = Series()
    seen: set[float] = set()
    api_url = h.api_url(api)
    for i in range(changes):
        since = h.log_size(api)
        want = {
            "everything": {
                "selector": "#olley-status",
                "attribute": "data-updates",
                "above": _updates(page),
            }
        }
        if click:
            x = x0 + (8.0 if i % 2 == 0 else 0.0) + i

            def act(x: float = x) -> None:
                page.mouse.click(x, y)
        else:

            def act() -> None:
                page.keyboard.press("ArrowRight")

        with meter if paused else contextlib.nullcontext():
            got = _timed(page, want, act)
            time.sleep(PAUSE_S)  # let go, look, move again
        out.requests.append(len(h.api_requests(api, since)))
        value = h.slider_value(page, LABEL)
        if value in seen:
            raise AssertionError(f"k_s = {value} kN/m came twice: its answers were cached")
        seen.add(value)
        expected = _expected(api_url, value)
        shown = page.inner_text("#olley-front-body-hz")
        if shown != expected:
            raise AssertionError(f"the page shows {shown} Hz, the API gives {expected} Hz")
        out.page_ms.append(got["everything"])
        out.server_ms.append(float(page.inner_text("#olley-latency-ms")))
    out.gpu_ms = meter.ms() if paused else []
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--changes", type=int, default=30)
    parser.add_argument("--render", choices=("light", "full"), default="light")
    parser.add_argument(
        "--paused-changes", type=int, default=15, help="more changes with the animation paused"
    )
    args = parser.parse_args()

    from playwright.sync_api import sync_playwright

    with h.olley_stack(render=args.render) as (api, ui), sync_playwright() as p:
        browser = h.launch_browser(p)
        page = _new_page(browser, h.ui_url(ui), "#olley-status[data-updates]")
        time.sleep(2.0)
        thumb = h.slider_row(page, LABEL).locator("[role=slider]")
        series: dict[str, Series] = {}
        paused_now = False
        for name, paused, n in (
            ("key", False, args.changes),
            ("key, paused", True, args.paused_changes),
            ("click, paused", True, args.paused_changes),
            ("click", False, args.changes),
        ):
            if paused != paused_now:
                h.set_paused(page, paused)
                paused_now = paused
            thumb.focus()
            time.sleep(1.0)
            series[name] = _series(page, api, n, click=name.startswith("click"), paused=paused)
        # A drag: 20 steps as fast as the page takes the key presses.
        start = h.slider_value(page, LABEL)
        final = _expected(h.api_url(api), round(start + 10.0, 3))
        want = {"readouts": {"selector": "#olley-front-body-hz", "text": final}}
        page.evaluate("(w) => { window.__olleyBench.want = w; }", want)
        for _ in range(20):
            page.keyboard.press("ArrowRight")
        _wait_marks(page, want)
        drag_ms = float(page.evaluate("() => window.__olleyBench.marks.readouts.frame"))
        page.context.close()
        baseline_ms = _baseline_ms(browser, args.changes)
        scene_baseline_ms = _baseline_ms(browser, args.changes, scene=True)
        browser.close()

    def line(name: str, v: list[float], note: str) -> str:
        return (
            f"{name:<22} median {statistics.median(v):6.1f} ms   p90 {_p(v, 0.9):6.1f} ms   "
            f"min {min(v):6.1f} ms   max {max(v):6.1f} ms   (n = {len(v)})  [{note}]"
        )

    print(f"Slider change → updated readouts, curves and animation ({args.render} rendering)")
    for name, ser in series.items():
        print(line(f"page ({name})", ser.page_ms, "input → frame drawing everything"))
        print(line("  server", ser.server_ms, "slider value in → everything sent"))
        counts = {n: ser.requests.count(n) for n in sorted(set(ser.requests))}
        print(f"  API requests per change: {counts} (requests: changes)")
        if ser.gpu_ms:
            print(line("  GPU", ser.gpu_ms, "GPU-process CPU per change, above idle"))
    print(line("baseline", baseline_ms, "minimal viser app: one slider, one readout"))
    print(line("baseline", scene_baseline_ms, "the same, and the slider moves a box in 3D"))
    for name, base in (("baseline", baseline_ms), ("3D baseline", scene_baseline_ms)):
        for kind in ("key", "click"):
            ratio = statistics.median(series[kind].page_ms) / statistics.median(base)
            print(f"{kind} / {name} (medians): {ratio:.1f}×")
    print(f"drag of 20 steps: final readout drawn {drag_ms:.0f} ms after the last key press")
    return 0


if __name__ == "__main__":
    sys.exit(main())
