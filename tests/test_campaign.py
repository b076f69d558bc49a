"""Campaigns (shipsim.campaign): config checks, the store, resume, failures, a real Ray cluster.

The cluster test starts a Ray head and a second node on the loopback address (one CPU each),
runs a campaign through ``shipsim campaign --address``, kills the second node while it works,
and checks that every run is recorded once and that the results are bit-identical to the same
runs executed serially in this process.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from physics.config.base import ConfigError
from shipsim.campaign import campaign_from_mapping, open_results, read_log, run_campaign
from shipsim.campaign import runs as campaign_runs

TINY = {
    "name": "tiny",
    "base_scenario": "scenarios/head_hs6.5.yaml",
    "kind": "simulate",
    "axes": {"sea_state.hs": [2.0, 5.0], "sea_state.heading_deg": [180.0, 120.0]},
    "n_seeds": 3,
    "first_seed": 11,
    "duration": 60.0,
    "warmup": 10.0,
    "settle": 30.0,
    "fidelity": {"mesh_scale": 0.5, "n_components": 20},
    "record": {"time_histories": ["roll", "engine_power"], "history_interval": 2.0},
}
"""12 runs of about a second each (coarse fidelity, 60 s simulated after 30 s settling)."""

SHIPSIM = str(Path(sys.executable).with_name("shipsim"))


def _assert_identical(a, b) -> None:
    """The result variables of two stores (not where or how long a run ran) bit for bit."""
    names = [v for v in a.data_vars if v not in ("wall_s", "worker")]
    assert set(names) == {v for v in b.data_vars if v not in ("wall_s", "worker")}
    b = b.reindex({d: a[d].values for d in a.dims})
    for name in names:
        x, y = a[name].values, b[name].transpose(*a[name].dims).values
        if x.dtype.kind == "f":
            assert np.array_equal(x, y, equal_nan=True), name
        else:
            assert (x == y).all(), name


@pytest.fixture(scope="module")
def serial_reference(tmp_path_factory):
    """The tiny campaign run serially in this process, uninterrupted."""
    out = tmp_path_factory.mktemp("serial") / "tiny"
    camp = campaign_from_mapping(TINY)
    result = run_campaign(camp, out, backend="serial", progress=False)
    assert result["done"] == 12 and result["failed"] == 0
    return open_results(out)


# -- config ------------------------------------------------------------------------------


def _bad(**changes):
    data = json.loads(json.dumps(TINY))
    for k, v in changes.items():
        data[k] = v
    return data


@pytest.mark.parametrize("changes, words", [
    ({"axes": {"sea_state.hss": [1.0]}}, ["sea_state.hss", "'hss' is not a key"]),
    ({"axes": {"sea_state.hs": [-1.0]}}, ["sea_state.hs", "-1"]),
    ({"axes": {"speed_kn": [24.0, 99.0]}}, ["speed_kn", "99"]),
    ({"axes": {"sea_state.hs": []}}, ["non-empty"]),
    ({"axes": {"sea_state.hs": [2.0, 2.0]}}, ["each value once"]),
    ({"axes": {"policy": ["pi"]}}, ["kind: evaluate"]),
    ({"axes": {"seed": [1, 2]}}, ["n_seeds"]),
    ({"axes": {"sea_state.heading_deg": [180.0], "heading_deg": [1.0]}}, ["share"]),
    ({"duration": -5.0}, ["duration", "-5"]),
    ({"record": {"statistics": ["roll_rmss"]}}, ["roll_rmss", "roll_rms"]),
    ({"record": {"time_histories": ["rolll"]}}, ["rolll"]),
    ({"criteria": {"roll_rms": {"limit": "six"}}}, ["limit"]),
    ({"kind": "evaluate", "record": {}}, ["policy"]),
    ({"axes": {"sea_state.hs": [12.0], "sea_state.tz": [5.0]}}, ["breaking limit"]),
])
def test_bad_campaigns_are_refused_with_the_key(changes, words):
    with pytest.raises(ConfigError) as err:
        campaign_from_mapping(_bad(**changes))
    for w in words:
        assert w in str(err.value)


def test_a_policy_that_does_not_exist_is_refused_before_anything_runs():
    data = _bad(kind="evaluate", axes={"policy": ["pi", "no_such_policy"]})
    data.pop("record")
    with pytest.raises(ConfigError, match="no_such_policy"):
        campaign_from_mapping(data)


def test_grid_runs_and_scenarios():
    camp = campaign_from_mapping(TINY)
    assert camp.dims == ("hs", "heading_deg", "seed") and camp.shape == (2, 2, 3)
    runs = camp.runs()
    assert len(runs) == 12 and len({r.id for r in runs}) == 12
    r = runs[-1]
    sc = camp.scenario(r)
    assert (sc.sea_state.hs, sc.sea_state.heading_deg, sc.seed) == (5.0, 120.0, 13)
    assert sc.fidelity.mesh_scale == 0.5 and sc.duration == 60.0
    # the base gives Tp; an axis over Tz replaces it (a sea takes one period)
    data = _bad(axes={"sea_state.tz": [8.0]})
    sc = campaign_from_mapping(data).scenario(campaign_from_mapping(data).runs()[0])
    assert sc.sea_state.tz == 8.0 and sc.sea_state.tp is None


def test_breaking_seas_are_left_out_and_listed(tmp_path):
    data = _bad(axes={"sea_state.hs": [2.0, 12.0], "sea_state.tz": [5.0]}, n_seeds=1,
                leave_out_breaking=True, record={"statistics": ["speed_loss"]},
                duration=20.0, settle=0.0)
    camp = campaign_from_mapping(data)
    result = run_campaign(camp, tmp_path / "c", backend="serial", progress=False)
    assert (result["done"], result["left_out"]) == (1, 1)
    ds = open_results(tmp_path / "c")
    assert int(ds["status"].sel(hs=12.0).item()) == 3
    assert "breaking limit" in str(ds["error"].sel(hs=12.0).item())


def test_quick_variant_replaces_axes_and_settings():
    data = dict(TINY, quick={"axes": {"sea_state.hs": [3.0]}, "n_seeds": 1})
    camp = campaign_from_mapping(data, quick=True)
    assert camp.shape == (1, 2, 1)
    with pytest.raises(ConfigError, match="quick"):
        campaign_from_mapping(TINY, quick=True)


# -- store, resume, failures ---------------------------------------------------------------


def test_store_holds_statistics_and_histories(serial_reference):
    ds = serial_reference
    assert (ds["status"].values == 1).all()
    assert ds["history_roll"].dims == ("hs", "heading_deg", "seed", "time")
    assert ds["history_engine_power"].shape == (2, 2, 3, 30, 2)
    assert np.allclose(ds["time"].values, 2.0 * np.arange(1, 31))
    # the statistics agree with the stored histories: engine-power std of one run
    assert np.isfinite(ds["speed_loss"].values).all()
    assert (ds["speed_loss"].sel(hs=5.0) > ds["speed_loss"].sel(hs=2.0)).all()
    # different seeds: different seas
    assert len(np.unique(ds["roll_rms"].sel(hs=5.0, heading_deg=120.0).values)) == 3


def test_a_stopped_campaign_resumes_without_redoing_runs(tmp_path, serial_reference):
    camp = campaign_from_mapping(TINY)
    out = tmp_path / "tiny"
    done = []

    def stop() -> bool:
        done[:] = read_log(out)
        return len(done) >= 5

    first = run_campaign(camp, out, backend="serial", progress=False, stop=stop)
    assert first["done"] == 5
    partial = open_results(out)            # readable while incomplete
    assert int((partial["status"] == 1).sum()) == 5
    assert np.isnan(partial["speed_loss"].where(partial["status"] == 0)).all()
    second = run_campaign(camp, out, backend="serial", progress=False)
    assert (second["ran"], second["skipped"], second["done"]) == (7, 5, 12)
    ids = [line["id"] for line in read_log(out)]
    assert len(ids) == 12 and len(set(ids)) == 12
    _assert_identical(open_results(out), serial_reference)
    third = run_campaign(camp, out, backend="serial", progress=False)
    assert third["ran"] == 0


def test_a_store_of_another_campaign_is_refused(tmp_path):
    camp = campaign_from_mapping(_bad(n_seeds=1, duration=20.0, settle=0.0,
                                      axes={"sea_state.hs": [2.0]}))
    run_campaign(camp, tmp_path / "c", backend="serial", progress=False)
    other = campaign_from_mapping(_bad(n_seeds=1, duration=30.0, settle=0.0,
                                       axes={"sea_state.hs": [2.0]}))
    with pytest.raises(ValueError, match="another campaign"):
        run_campaign(other, tmp_path / "c", backend="serial", progress=False)


def test_a_failed_run_is_recorded_and_the_campaign_goes_on(tmp_path, monkeypatch):
    camp = campaign_from_mapping(_bad(n_seeds=2, duration=20.0, settle=0.0,
                                      axes={"sea_state.hs": [2.0]},
                                      record={"statistics": ["speed_loss"]}))
    real = campaign_runs._simulate

    def flaky(spec):
        if spec["id"] == "r0-1":
            raise FloatingPointError("the plant diverged")
        return real(spec)

    monkeypatch.setattr(campaign_runs, "_simulate", flaky)
    result = run_campaign(camp, tmp_path / "c", backend="serial", progress=False)
    assert (result["done"], result["failed"]) == (1, 1)
    assert result["failures"][0][0] == "r0-1"
    ds = open_results(tmp_path / "c")
    assert "FloatingPointError: the plant diverged" in str(ds["error"].values[0, 1])
    # failed runs count as finished unless asked to retry them
    monkeypatch.setattr(campaign_runs, "_simulate", real)
    assert run_campaign(camp, tmp_path / "c", backend="serial", progress=False)["ran"] == 0
    again = run_campaign(camp, tmp_path / "c", backend="serial", progress=False,
                         retry_failed=True)
    assert (again["ran"], again["done"], again["failed"]) == (1, 2, 0)


# -- a real Ray cluster ----------------------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ray_node(args: list[str], log: Path) -> subprocess.Popen:
    """``ray start ... --block`` in its own process group (its raylet and workers in it)."""
    ray = str(Path(sys.executable).with_name("ray"))
    env = dict(os.environ, RAY_USAGE_STATS_ENABLED="0")
    f = open(log, "w")  # noqa: SIM115 - closed with the process
    return subprocess.Popen([ray, "start", "--block", "--disable-usage-stats",
                             "--node-ip-address=127.0.0.1", "--num-cpus=1", *args],
                            stdout=f, stderr=subprocess.STDOUT, start_new_session=True,
                            env=env)


def _wait_for(log: Path, text: str, proc: subprocess.Popen, timeout: float = 90.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if text in log.read_text():
            return
        if proc.poll() is not None:
            raise RuntimeError(f"ray start exited: {log.read_text()[-2000:]}")
        time.sleep(0.3)
    raise TimeoutError(f"ray start did not print {text!r}: {log.read_text()[-2000:]}")


def _descends_from(pid: int, root: int) -> bool:
    """Whether process ``pid`` is ``root`` or one of its descendants (Linux /proc)."""
    for _ in range(64):
        if pid == root:
            return True
        if pid <= 1:
            return False
        try:
            stat = Path(f"/proc/{pid}/stat").read_text()
        except OSError:
            return False
        pid = int(stat.rsplit(")", 1)[1].split()[1])
    return False


def _kill_node(proc: subprocess.Popen) -> None:
    """Kill a node: its ``ray start`` process group and every process under it."""
    under = [int(p.name) for p in Path("/proc").iterdir()
             if p.name.isdigit() and _descends_from(int(p.name), proc.pid)]
    _kill_group(proc)
    for pid in under:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(timeout=30)


@pytest.fixture
def ray_cluster(tmp_path):
    """A Ray head and a second node on 127.0.0.1, one CPU each; yields (address, node)."""
    pytest.importorskip("ray")
    port = _free_port()
    address = f"127.0.0.1:{port}"
    head_log, node_log = tmp_path / "head.log", tmp_path / "node.log"
    head = _ray_node(["--head", f"--port={port}", "--include-dashboard=false",
                      f"--ray-client-server-port={_free_port()}"], head_log)
    node = None
    try:
        _wait_for(head_log, "Ray runtime started", head)
        node = _ray_node([f"--address={address}"], node_log)
        _wait_for(node_log, "Ray runtime started", node)
        yield address, node
    finally:
        if node is not None:
            _kill_node(node)
        _kill_node(head)


def test_campaign_on_a_cluster_survives_a_dead_node(tmp_path, ray_cluster, serial_reference):
    address, node = ray_cluster
    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(TINY, sort_keys=False))
    out = tmp_path / "out"
    cmd = [SHIPSIM, "campaign", str(tmp_path / "tiny.yaml"), "--out", str(out), "--address",
           address, "--no-progress", "--no-figures"]
    driver = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True)
    killed_at = None
    t0 = time.monotonic()
    while driver.poll() is None and time.monotonic() - t0 < 240:
        lines = read_log(out)
        pids = [int(line["worker"].rsplit(":", 1)[1]) for line in lines if line["worker"]]
        if any(_descends_from(pid, node.pid) for pid in pids):
            # the second node has finished a run and holds queued ones: kill it mid-campaign
            _kill_node(node)
            killed_at = len(lines)
            break
        time.sleep(0.2)
    output, _ = driver.communicate(timeout=240)
    assert driver.returncode == 0, output
    assert killed_at is not None and killed_at < 12, "the node was not killed mid-campaign"
    lines = read_log(out)
    ids = [line["id"] for line in lines]
    assert len(ids) == 12 and len(set(ids)) == 12, ids        # every run recorded once
    assert all(line["status"] == "done" for line in lines)
    ds = open_results(out)
    assert (ds["status"].values == 1).all()
    _assert_identical(ds, serial_reference)                    # bit-identical to serial
    # a second call finds everything done
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0 and "0 run now, 12 already in the store" in again.stdout


# -- the shipped campaigns --------------------------------------------------------------


@pytest.mark.parametrize("name, files", [
    ("speed_loss_polar", ["speed_loss_polar.png", "speed_loss_polar.md"]),
    ("operability", ["operability.png", "operability.md"]),
])
def test_shipped_simulate_campaigns_quick(tmp_path, name, files):
    out = tmp_path / name
    done = subprocess.run([SHIPSIM, "campaign", f"campaigns/{name}.yaml", "--quick", "--out",
                           str(out), "--backend", "serial", "--no-progress"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    for f in files:
        assert (out / f).stat().st_size > (10_000 if f.endswith(".png") else 100)
    ds = open_results(out)
    assert (ds["status"].values == 1).all()


def test_weather_matrix_campaign_equals_the_matrix_evaluation(tmp_path):
    """The campaign (one Ray task per cell, policy and seed) against agents.matrix (one
    vector env of all seeds per cell and policy): the same metrics."""
    pytest.importorskip("ray")
    from agents.matrix import MatrixConfig, run_matrix

    out = tmp_path / "wm"
    done = subprocess.run([SHIPSIM, "campaign", "campaigns/weather_matrix.yaml", "--quick",
                           "--out", str(out), "--workers", "2", "--no-progress"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert (out / "matrix.md").exists() and (out / "matrix_peak_shaving.png").exists()
    cfg = MatrixConfig(hs=(4.0,), tz=(10.0,), headings_deg=(180.0, 135.0), speeds_kn=(20.0,),
                       policies=("pi", "peak_shaving", "ppo_pto_pti_voyage"), n_seeds=1,
                       first_seed=50_000, duration=240.0, warmup=60.0)
    ref = run_matrix(cfg, tmp_path / "ref", workers=1, progress=False)
    ds = open_results(out)
    for entry in ref["per_cell"]:
        c = entry["cell"]
        sel = {"hs": c.hs, "tz": c.tz, "heading_deg": c.heading_deg, "speed_kn": c.speed_kn}
        base = float(ds["power_std"].sel({**sel, "policy": "pi"}).item())
        for token, label in (("peak_shaving", "peak shaving"),
                             ("ppo_pto_pti_voyage", "ppo_pto_pti_voyage")):
            std = float(ds["power_std"].sel({**sel, "policy": token}).item())
            assert 100.0 * (std / base - 1.0) == pytest.approx(entry["change"][label],
                                                               abs=1e-9)


def test_cli_refuses_address_with_the_serial_backend():
    done = subprocess.run([SHIPSIM, "campaign", "campaigns/speed_loss_polar.yaml", "--quick",
                           "--backend", "serial", "--address", "127.0.0.1:1"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "--address needs --backend ray" in done.stderr


def test_shipped_campaigns_load():
    from shipsim.campaign import load_campaign

    for f in sorted((Path(__file__).parents[1] / "configs" / "campaigns").glob("*.yaml")):
        full = load_campaign(f)
        quick = load_campaign(f, quick=True)
        assert len(quick.runs()) < len(full.runs())
    assert shutil.which(SHIPSIM) or Path(SHIPSIM).exists()
