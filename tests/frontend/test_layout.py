"""The widgets, built on a real viser server's GUI (no browser): one slider per setup path with
its unit, one dropdown per choice, the road's own sliders shown, a setup shown on them."""

from __future__ import annotations

from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any

import pytest
import viser
from olley_ui import layout
from olley_ui import setup as su
from olley_ui import sliders as sl

from tests.e2e.harness import free_port


@pytest.fixture(scope="module")
def gui() -> Iterator[layout.Gui]:
    server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    client: Any = SimpleNamespace(gui=server.gui)  # make_gui uses the client's GUI alone
    try:
        yield layout.make_gui(client, su.Setup(), "light", 1.0)
    finally:
        server.stop()


def test_every_slider_drives_its_path_with_its_unit(gui: layout.Gui) -> None:
    assert set(gui.sliders) == set(sl.SLIDER_BY_PATH)
    for path, handle in gui.sliders.items():
        spec = sl.SLIDER_BY_PATH[path]
        assert handle.label == spec.gui_label
        assert (handle.min, handle.max, handle.step) == (spec.minimum, spec.maximum, spec.step)
        assert handle.value == spec.to_display(su.get_value(su.Setup(), path))


def test_every_choice_offers_its_values(gui: layout.Gui) -> None:
    assert set(gui.choices) == set(su.CHOICES)
    for path, dropdown in gui.choices.items():
        labels = [layout.CHOICE_LABELS[path][v] for v in su.CHOICES[path]]
        assert list(dropdown.options) == labels
        assert layout.choice_value(path, dropdown.value) == su.get_value(su.Setup(), path)


@pytest.mark.parametrize("kind", su.DASHBOARD_ROAD_KINDS)
def test_a_road_shows_its_own_sliders(gui: layout.Gui, kind: str) -> None:
    layout.show_road_widgets(gui, su.set_value(su.Setup(), "road_kind", kind))
    shown = {p for paths in sl.ROAD_SLIDERS.values() for p in paths if gui.sliders[p].visible}
    assert shown == set(sl.ROAD_SLIDERS[kind])  # type: ignore[index]
    assert gui.random_button.visible == (kind != "random")


def test_a_setup_is_shown_on_the_widgets(gui: layout.Gui) -> None:
    s = su.set_values(
        su.Setup(),
        {
            "vehicle.front.spring_rate_n_per_m": 61_500.0,
            "psd_kind": "power_law",
            "tire_force_source": "force",
            "vehicle.sprung_mass_kg": 5_000.0,  # beyond the slider: the range widens
        },
    )
    layout.show_setup(gui, s)
    assert gui.sliders["vehicle.front.spring_rate_n_per_m"].value == 61.5
    assert gui.sliders["vehicle.sprung_mass_kg"].value == 5000.0
    assert gui.sliders["vehicle.sprung_mass_kg"].max >= 5000.0
    assert layout.choice_value("psd_kind", gui.choices["psd_kind"].value) == "power_law"
    assert gui.sliders["power_law.g_m3"].visible and not gui.choices["iso8608.road_class"].visible
    assert gui.sliders["tire_first_harmonic_force_n"].visible
    assert not gui.sliders["tire.radial_runout_m"].visible
