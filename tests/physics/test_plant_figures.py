"""Figures of coupled runs (physics/plant/figures.py): every family writes a non-empty PNG.

One short coarse run (mesh_scale 0.5, 30 wave components, mean-value engine, 20 s after 10 s
of settling) of head_hs6.5 and one of the governor ramp feed every figure function.
"""

import json

import numpy as np
import pytest

from physics.config.base import from_mapping, to_mapping
from physics.config.loader import load
from physics.config.scenario import ScenarioConfig
from physics.engine import turbomaps
from physics.plant import figures as F
from physics.plant.simulator import Simulator

COARSE = {"mesh_scale": 0.5, "n_components": 30, "engine_model": "mean_value"}


def coarse(name, **changes):
    data = to_mapping(load(ScenarioConfig, f"scenarios/{name}.yaml"))
    data.update(fidelity=COARSE, **changes)
    return from_mapping(ScenarioConfig, data)


@pytest.fixture(scope="module")
def head():
    return Simulator(coarse("head_hs6.5")).run(20.0, settle=10.0)


@pytest.fixture(scope="module")
def ramp():
    # no settling: the plant clock runs during it and the ramp would start there
    sc = coarse("governor_ramp", setpoint_ramp={"start_time": 10.0, "ratio": 1.3333})
    return Simulator(sc).run(40.0, settle=0.0)


def assert_png(path):
    import matplotlib.image as mpimg

    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert path.stat().st_size > 10_000
    img = mpimg.imread(path)
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 400
    assert float(img[..., :3].std()) > 0.02  # not a blank canvas


@pytest.mark.parametrize("func", [F.wave_trains_figure, F.motions_figure, F.propeller_figure,
                                  F.engine_figure, F.compressor_map_figure,
                                  F.port_starboard_figure, F.governor_figure])
def test_each_family_writes_a_png(func, head, tmp_path):
    assert_png(func(head, tmp_path / "sub" / "fig.png"))


def test_overlays_of_several_runs(head, ramp, tmp_path):
    calm = head.copy()
    calm.attrs["hs_m"] = 0.0  # drawn in the still-water style
    paths = F.comparison_figures([calm, head, ramp], tmp_path)
    assert [p.name for p in paths] == ["compare_waves.png", "compare_motions.png",
                                       "compare_propeller.png", "compare_engine.png",
                                       "compare_compressor.png"]
    for p in paths:
        assert_png(p)
    with pytest.raises(ValueError, match="at least one"):
        F.motions_figure([], tmp_path / "x.png")


def test_run_figures_picks_the_families_of_the_run(head, ramp, tmp_path):
    assert F.figure_families(head) == ["waves", "motions", "propeller", "engine",
                                       "compressor", "port_starboard"]
    assert F.figure_families(ramp) == ["motions", "propeller", "engine", "compressor",
                                       "governor"]
    rolled = ramp.copy(deep=True)  # calm water, but rolling
    rolled["roll"][:] = 5.0 * np.sin(np.arange(rolled.sizes["time"]) / 10.0)
    assert "port_starboard" in F.figure_families(rolled)
    paths = F.run_figures(ramp, tmp_path)
    assert [p.name for p in paths] == [f"governor_ramp_{f}.png"
                                       for f in F.figure_families(ramp)]
    for p in paths:
        assert_png(p)


def test_the_ramp_run_follows_its_setpoint(ramp):
    """Steady setpoint, then the rate-limited ramp, which the engine follows."""
    sp = ramp["setpoint_rpm"].sel(side="port").values
    rpm = ramp["engine_rpm"].sel(side="port").values
    rate = json.loads(ramp.attrs["scenario"])["engine"]["governor"]["setpoint_rate_rpm_per_s"]
    t = ramp["time"].values
    before, during = t < 10.0, t > 12.0
    np.testing.assert_allclose(sp[before], ramp.attrs["setpoint_rpm"], rtol=1e-9)
    slope = np.polyfit(t[during], sp[during], 1)[0]
    assert slope == pytest.approx(rate, rel=0.02)
    assert np.all(np.abs(rpm[during] - sp[during]) < 15.0)  # within 15 rpm during the ramp


def test_compressor_map_lines_scale_the_kernel_map(head):
    comp = json.loads(head.attrs["scenario"])["engine"]["turbocharger"]["compressor"]
    speeds, lines, (f_s, pr_s) = F.compressor_map_lines(head)
    i = int(np.argmin(np.abs(speeds - comp["design_speed_rpm"])))
    assert speeds[i] == pytest.approx(comp["design_speed_rpm"], rel=1e-12)
    f, pr = lines[i]
    # the design point (design flow, design pressure ratio) lies on the design-speed line;
    # 1 %: linear interpolation between table heads 0.05 apart
    order = np.argsort(f)
    assert np.interp(comp["design_corrected_flow"], f[order], pr[order]) == pytest.approx(
        comp["design_pressure_ratio"], rel=1e-2)
    # the surge line meets the design-speed line at 72 % of the design flow (turbomaps)
    assert f_s[i] == pytest.approx(0.72 * comp["design_corrected_flow"], rel=1e-2)
    # each line ends on the surge line, which rises with flow; heads follow psi = K phi^1.2
    for (fl, p), fs, ps in zip(lines, f_s, pr_s, strict=True):
        assert fl[-1] == fs and p[-1] == ps and np.all(fl >= fs - 1e-12)
    assert np.all(np.diff(f_s) > 0) and np.all(np.diff(pr_s) > 0)
    _, _, k = turbomaps.generic_compressor_map()
    head_d = comp["design_pressure_ratio"] ** turbomaps.K_COMP - 1.0
    psi = (pr_s ** turbomaps.K_COMP - 1.0) / head_d
    np.testing.assert_allclose(psi, k * (f_s / comp["design_corrected_flow"]) ** 1.2,
                               rtol=1e-12)
    # the run's operating points are right of the surge line (positive surge margin)
    assert float(head["surge_margin"].min()) > 0.0


def test_engine_figure_marks_the_mcr(head, tmp_path, monkeypatch):
    """The brake-power panel carries a line at the engine's MCR (the run's attribute)."""
    import matplotlib.axes

    from physics.plant import figures as F

    assert head.attrs["engine_mcr_kw"] == pytest.approx(12_000.0)
    lines = []
    original = matplotlib.axes.Axes.axhline

    def spy(self, y=0, *args, **kwargs):
        lines.append((y, kwargs.get("label")))
        return original(self, y, *args, **kwargs)

    monkeypatch.setattr(matplotlib.axes.Axes, "axhline", spy)
    F.engine_figure(head, tmp_path / "engine.png")
    assert (pytest.approx(12_000.0), "MCR") in lines
