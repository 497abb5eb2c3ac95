"""Benchmark: what one browser frame costs under software rendering, by what it changes.

Run by hand (not a timed test)::

    .venv/bin/python benchmarks/bench_frame_cost.py [--changes 10] [--runs 2]

It opens the dashboard (light rendering, animation paused) in headless Debian Chromium with
SwiftShader at 1440×900, makes one kind of change every 0.3 s from the page itself, and reads
Chrome's trace: the duration of ``SkiaOutputSurfaceImplOnGpu::SwapBuffers``, the GPU process's
wait for SwiftShader to finish the frame (raster, WebGL, compositing) and read it back. The
kinds of change:

- readout: the text of one number in the readouts panel;
- status: the text of the "updated in … ms" figure in the status line;
- chart title: the title text of the first chart, in the panel on the right;
- slider: the front spring slider's thumb moved along its track (style only, no value sent);
- 3D view: a redraw of the scene (viser's own ``requestRender``, which draws for 250 ms);
- charts: a redraw of the two visible uPlot charts.

The baseline, in the same browser and run, is a blank page whose one line of text changes.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.e2e import harness as h

CHANGES = {
    "readout": "() => { document.querySelector('#olley-front-body-hz').textContent ="
    " (1 + Math.random()).toFixed(3); }",
    "status": "() => { document.querySelector('#olley-latency-ms').textContent ="
    " String(10 + Math.floor(90 * Math.random())); }",
    "chart title": "() => { document.querySelector('.u-title').textContent ="
    " 'Body transmissibility ' + Math.floor(10 * Math.random()); }",
    "slider": "() => { const t = document.querySelectorAll('[role=slider]')[5];"
    " t.style.left = (10 + 20 * Math.random()) + '%'; }",
    "3D view": "() => { window.__viserMutable.requestRender(); }",
    "charts": "() => { for (const u of Object.values(window.__viserTestpoints.uplots))"
    " u.chart.redraw(false, false); }",
}
BLANK = "() => { document.body.textContent = String(Math.random()); }"


def _swap_ms(browser: Any, page: Any, change: str, n: int) -> list[float]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "trace.json"
        browser.start_tracing(page=page, path=str(path), categories=["viz"])
        for _ in range(n):
            page.evaluate(change)
            time.sleep(0.3)
        browser.stop_tracing()
        trace = json.loads(path.read_text())
    events = trace["traceEvents"] if isinstance(trace, dict) else trace
    return [
        e["dur"] / 1000.0
        for e in events
        if e.get("name") == "SkiaOutputSurfaceImplOnGpu::SwapBuffers" and e.get("ph") == "X"
    ]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--changes", type=int, default=10, help="changes of each kind per run")
    parser.add_argument("--runs", type=int, default=2, help="fresh pages per kind")
    parser.add_argument("--css", default="", help="a stylesheet to add to the page (a trial)")
    parser.add_argument("--js", default="", help="a function to run in the page (a trial)")
    args = parser.parse_args()

    from playwright.sync_api import sync_playwright

    got: dict[str, list[float]] = {name: [] for name in [*CHANGES, "blank page"]}
    with h.olley_stack(render="light") as (_, ui), sync_playwright() as p:
        browser = h.launch_browser(p)
        for _ in range(args.runs):
            page = h.open_dashboard(browser, h.ui_url(ui))
            time.sleep(2.0)
            if args.css:
                page.add_style_tag(content=args.css)
            if args.js:
                page.evaluate(args.js)
            h.set_paused(page, True)
            time.sleep(2.0)
            for name, change in CHANGES.items():
                got[name] += _swap_ms(browser, page, change, args.changes)
            page.close()
            blank = browser.new_page(viewport=h.VIEWPORT)
            blank.set_content("<body></body>")
            time.sleep(0.5)
            got["blank page"] += _swap_ms(browser, blank, BLANK, args.changes)
            blank.close()
        browser.close()

    print("GPU process time per frame (SwapBuffers), dashboard paused, by what the frame changes")
    for name, ms in got.items():
        print(
            f"{name:<12} median {statistics.median(ms):6.1f} ms   "
            f"quartiles {statistics.quantiles(ms, n=4)[0]:6.1f}–"
            f"{statistics.quantiles(ms, n=4)[2]:6.1f} ms   (n = {len(ms)} frames)"
        )
    base = statistics.median(got["blank page"])
    for name in CHANGES:
        print(f"{name} / blank page (medians): {statistics.median(got[name]) / base:.1f}×")
    return 0


if __name__ == "__main__":
    sys.exit(main())
