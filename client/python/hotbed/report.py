"""The study's figures from hotbed results (docs/paper.md), as PNG and as CSV of the plotted data.

    python3 -m hotbed.report RESULT_DIR... -o OUT_DIR
    python3 -m hotbed.report j-0123456789abcdef ... --server localhost:50051 -o OUT_DIR

Each input is a results directory (holding results.h5), a results.h5 itself, or, with --server,
a job id whose results.h5 is fetched through the client. Writes the figures the inputs hold data
for, each as NAME.png beside NAME.csv:

  fig1_snapshots_<run>       the bed coloured by particle temperature at --snapshot-times
  fig2_temperature_profiles  gas and particle temperature against height, averaged over the
                             --profile-window seconds up to --profile-time (default: each
                             run's end), one line per run
  fig3_agglomerate_count     agglomerates (>= 2 spheres) against time
  fig4_mass_distribution     agglomerates by mass at --mass-time
  fig5_force_distributions   cohesion (bridged contacts at --force-time) and repulsion f_rep,max
                             (contacts judged up to --force-time), log scale
  fig6_contact_time          contacts that ended in the --window seconds up to --contact-time-at
  fig7_fluidization          ΔP/(W/A), bubble fraction and the defluidization index against time
  gas_slices_<run>           for a run whose gas grid is more than one cell thick: the voidage
                             of its last snapshot in a horizontal slice (x–y) at half the bed
                             height and a side view (x–z) through the middle of the thickness

A run that ends before a requested time contributes its last frame, and the label says so.
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import h5py
import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

KELVIN = 273.15


@dataclass
class Run:
    """What the report reads of one results.h5 (DESIGN.md §4)."""
    path: Path
    label: str
    key: str  # a file-name-safe name of the run
    case: dict
    attrs: dict
    timeseries: dict
    profiles: dict = field(default_factory=dict)        # name -> (z, frames × nz)
    distributions: dict = field(default_factory=dict)   # name -> (edges, frames × bins)
    snapshots: list = field(default_factory=list)       # (time, group name)

    @property
    def time(self) -> np.ndarray:
        return self.timeseries["time"]

    def gas_on(self) -> np.ndarray:
        """Frames after settling (phase 1); times count from gas-on."""
        phase = self.timeseries.get("phase")
        return np.ones_like(self.time, dtype=bool) if phase is None else phase == 1

    def frame_at(self, t: float) -> int:
        """The last frame at or before t (the last frame when the run ends sooner)."""
        at = np.nonzero(self.time <= t + 1e-9)[0]
        return int(at[-1]) if at.size else 0


def _case_value(case: dict, path: str, default=None):
    node = case
    for part in path.split("."):
        if not isinstance(node, dict):
            return default
        # proto JSON may spell names in lowerCamelCase or as in the .proto
        camel = part.split("_")[0] + "".join(w.title() for w in part.split("_")[1:])
        node = node.get(part, node.get(camel))
        if node is None:
            return default
    return node


def describe(case: dict, attrs: dict) -> tuple:
    """A human label and a file-name key for a run, from its case."""
    t_in = _case_value(case, "gas.inlet_temperature_k")
    u = _case_value(case, "gas.inlet_superficial_velocity_m_per_s")
    dt = _case_value(case, "numerics.dem_time_step_s")
    frozen = _case_value(case, "agglomerates.frozen_rotation", False)
    t_p = None
    species = _case_value(case, "particles.species", [])
    if species:
        t_p = species[0].get("temperature_k", species[0].get("temperatureK"))
    parts, key = [], []
    if t_in is not None:
        parts.append(f"{float(t_in) - KELVIN:.0f} °C")
        key.append(f"{float(t_in) - KELVIN:.0f}C")
    if u is not None:
        parts.append(f"U = {float(u):.2f} m/s")
        key.append(f"U{float(u):.2f}")
    if t_p is not None and t_in is not None and abs(float(t_p) - float(t_in)) < 1e-6:
        parts.append("preheated bed")
        key.append("preheated")
    if frozen:
        parts.append("no rotation")
        key.append("frozen")
    seed = case.get("seed")
    if seed is not None and int(seed) != 1:
        parts.append(f"seed {int(seed)}")
    if dt is not None:
        parts.append(f"Δt = {float(dt):.1e} s")
    if not parts:
        parts.append(case.get("name", "case"))
    name = case.get("name", "case")
    return ", ".join(parts), "_".join([name] + key).replace("/", "_").replace(" ", "_")


def load_run(path) -> Run:
    """Reads a results directory or a results.h5."""
    path = Path(path)
    if path.is_dir():
        path = path / "results.h5"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no results.h5 there")
    with h5py.File(path, "r") as f:
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        case = json.loads(attrs.get("case_json", "{}"))
        ts = {k: np.asarray(f["timeseries"][k]) for k in f["timeseries"]}
        profiles = {}
        if "profiles" in f and "z" in f["profiles"]:
            z = np.asarray(f["profiles"]["z"])
            for name in f["profiles"]:
                if name != "z":
                    profiles[name] = (z, np.asarray(f["profiles"][name]))
        distributions = {}
        for name in f.get("distributions", {}):
            g = f["distributions"][name]
            distributions[name] = (np.asarray(g["bin_edges"]), np.asarray(g["counts"]))
        snapshots = []
        for name in f.get("snapshots", {}):
            snapshots.append((float(f["snapshots"][name].attrs["time"]), name))
    label, key = describe(case, attrs)
    # The run's folder (or file) names it uniquely: several runs may share a case.
    key = path.stem if path.name != "results.h5" else (path.parent.resolve().name or key)
    settling = _case_value(case, "settling.enabled", True)
    gas_on = float(_case_value(case, "settling.duration_s", 1.0)) if settling else 0.0
    # Every time the report shows counts from gas-on, as the paper's do.
    ts["time"] = ts["time"] - gas_on
    snapshots = [(t - gas_on, name) for t, name in snapshots]
    return Run(path, label, key, case, attrs, ts, profiles, distributions, sorted(snapshots))


# ---------------------------------------------------------------------------------------------
# Output helpers


def _write_csv(path: Path, header, rows) -> None:
    with open(path, "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(header)
        writer.writerows(rows)


def _save(fig, out: Path, name: str, written: list) -> None:
    fig.tight_layout()
    fig.savefig(out / f"{name}.png", dpi=110)
    plt.close(fig)
    written.append(out / f"{name}.png")
    written.append(out / f"{name}.csv")


def _centres(edges: np.ndarray) -> np.ndarray:
    """Geometric bin centres of log-spaced edges."""
    return np.sqrt(edges[:-1] * edges[1:])


def _bin_rows(prefix: tuple, edges: np.ndarray, counts: np.ndarray) -> list:
    """CSV rows of one histogram: `prefix`, then each bin's low and high edge and its count."""
    return [(*prefix, f"{a:.4e}", f"{b:.4e}", int(n))
            for a, b, n in zip(edges[:-1], edges[1:], counts)]


def _log_y(ax) -> None:
    """A log count axis where the axis holds any count above zero (else it stays linear: a
    short run may have no agglomerate or bridge yet)."""
    if any(np.nanmax(np.where(np.isfinite(y), y, 0), initial=0) > 0
           for y in (line.get_ydata() for line in ax.get_lines())):
        ax.set_yscale("log")


def _at_label(run: Run, frame: int, wanted: float) -> str:
    t = run.time[frame]
    return run.label if abs(t - wanted) < 1e-6 else f"{run.label} (t = {t:.2f} s, ends before)"


# ---------------------------------------------------------------------------------------------
# Figures


def fig1_snapshots(runs, out, times, written):
    for run in runs:
        if not run.snapshots:
            continue
        chosen = []
        for t in times:
            near = min(run.snapshots, key=lambda s: abs(s[0] - t))
            if abs(near[0] - t) <= 0.5 and near not in chosen:
                chosen.append(near)
        if not chosen:
            continue
        width = _case_value(run.case, "geometry.width_m", 0.06)
        rows = []
        fig, axes = plt.subplots(1, len(chosen), figsize=(2.6 * len(chosen) + 1.0, 5.0),
                                 squeeze=False)
        with h5py.File(run.path, "r") as f:
            frames = [(t, f["snapshots"][g]) for t, g in chosen]
            temps = np.concatenate([np.asarray(s["temperature"]) for _, s in frames])
            lo, hi = float(temps.min()), float(max(temps.max(), temps.min() + 0.1))
            heights = np.concatenate([np.asarray(s["position"])[:, 2] for _, s in frames])
            top = max(0.08, float(np.percentile(heights, 99.5)) * 1.15)
            for ax, (t, snap) in zip(axes[0], frames):
                x = np.asarray(snap["position"])
                r = np.asarray(snap["radius"])
                temp = np.asarray(snap["temperature"])
                body = np.asarray(snap["body"])
                size = (r / width * 72 * 2.2) ** 2 * 4
                points = ax.scatter(x[:, 0] * 1e3, x[:, 2] * 1e3, s=size, c=temp - KELVIN,
                                    cmap="inferno", vmin=lo - KELVIN, vmax=hi - KELVIN,
                                    linewidths=0)
                ax.set_xlim(0, width * 1e3)
                ax.set_ylim(0, top * 1e3)
                ax.set_aspect("equal")
                ax.set_title(f"t = {t:.1f} s")
                ax.set_xlabel("x [mm]")
                rows += [(f"{t:.4f}", f"{p[0]:.6e}", f"{p[2]:.6e}", f"{rr:.4e}", f"{tt:.4f}",
                          int(b)) for p, rr, tt, b in zip(x, r, temp, body)]
            axes[0][0].set_ylabel("z [mm]")
            fig.colorbar(points, ax=axes[0].tolist(), label="particle temperature [°C]",
                         shrink=0.8)
        fig.suptitle(run.label, fontsize=9)
        name = f"fig1_snapshots_{run.key}"
        _write_csv(out / f"{name}.csv",
                   ["time_s", "x_m", "z_m", "radius_m", "temperature_k", "body"], rows)
        fig.savefig(out / f"{name}.png", dpi=110)
        plt.close(fig)
        written += [out / f"{name}.png", out / f"{name}.csv"]


def _gas_grid(snapshot):
    """(nx, ny, nz, width, thickness, height) of a snapshot's gas group."""
    a = snapshot["gas"].attrs
    return (int(a["nx"]), int(a.get("ny", 1)), int(a["nz"]), float(a["width"]),
            float(a["thickness"]), float(a["height"]))


def gas_slices(runs, out, written):
    for run in runs:
        if not run.snapshots:
            continue
        t, group = run.snapshots[-1]
        with h5py.File(run.path, "r") as f:
            snap = f["snapshots"][group]
            if "gas" not in snap:
                continue
            nx, ny, nz, width, thickness, height = _gas_grid(snap)
            if ny < 2:
                continue
            # Cells are stored x fastest, z slowest: index i + nx (j + ny k).
            eps = np.asarray(snap["gas"]["voidage"]).reshape(nz, ny, nx)
            bed = float(np.mean(np.asarray(snap["position"])[:, 2]))
            k = int(np.clip(bed / (height / nz), 0, nz - 1))  # half the bed height (mean z)
            j = ny // 2
        fig, (top, side) = plt.subplots(1, 2, figsize=(9.0, 4.6),
                                        gridspec_kw={"width_ratios": [1, 1]})
        extent_xy = (0, width * 1e3, 0, thickness * 1e3)
        image = top.imshow(eps[k], origin="lower", extent=extent_xy, vmin=0.3, vmax=1.0,
                           cmap="viridis", aspect="equal")
        top.set_title(f"slice z = {(k + 0.5) * height / nz * 1e3:.1f} mm")
        top.set_xlabel("x [mm]")
        top.set_ylabel("y [mm]")
        side.imshow(eps[:, j, :], origin="lower", extent=(0, width * 1e3, 0, height * 1e3),
                    vmin=0.3, vmax=1.0, cmap="viridis", aspect="equal")
        side.set_title(f"side view, y = {(j + 0.5) * thickness / ny * 1e3:.1f} mm")
        side.set_xlabel("x [mm]")
        side.set_ylabel("z [mm]")
        fig.colorbar(image, ax=[top, side], label="voidage ε", shrink=0.8)
        fig.suptitle(f"{run.label}, t = {t:.2f} s", fontsize=9)
        name = f"gas_slices_{run.key}"
        rows = [(kk, jj, ii, f"{eps[kk, jj, ii]:.6f}") for kk in range(nz) for jj in range(ny)
                for ii in range(nx)]
        _write_csv(out / f"{name}.csv", ["k", "j", "i", "voidage"], rows)
        fig.savefig(out / f"{name}.png", dpi=110)
        plt.close(fig)
        written += [out / f"{name}.png", out / f"{name}.csv"]


def fig2_temperature_profiles(runs, out, window, written, at=None):
    usable = [r for r in runs if "gas_temperature" in r.profiles
              and "particle_temperature" in r.profiles and r.gas_on().any()]
    if not usable:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 5), sharey=True)
    rows = []
    for run in usable:
        t_end = run.time[run.gas_on()][-1]
        if at is not None:
            t_end = min(t_end, run.time[run.frame_at(at)])
        pick = run.gas_on() & (run.time > t_end - window - 1e-9) & (run.time <= t_end + 1e-9)
        z, gas = run.profiles["gas_temperature"]
        _, solid = run.profiles["particle_temperature"]
        n = min(len(run.time), gas.shape[0])
        pick = pick[:n]
        gas_mean = np.nanmean(gas[:n][pick], axis=0)
        held = np.where(solid[:n][pick] > 0, solid[:n][pick], np.nan)  # cells with spheres
        counted = np.isfinite(held).sum(axis=0)
        solid_mean = np.where(counted > 0, np.nansum(held, axis=0) / np.maximum(counted, 1),
                              np.nan)
        label = f"{run.label}, t = {t_end - window:.1f}–{t_end:.1f} s"
        axes[0].plot(gas_mean - KELVIN, z * 1e3, label=label)
        axes[1].plot(solid_mean - KELVIN, z * 1e3, label=label)
        rows += [(run.key, f"{t_end - window:.3f}", f"{t_end:.3f}", f"{zz:.5e}", f"{g:.4f}",
                  "" if np.isnan(s) else f"{s:.4f}") for zz, g, s in zip(z, gas_mean, solid_mean)]
    axes[0].set_xlabel("gas temperature [°C]")
    axes[1].set_xlabel("particle temperature [°C] (cells holding spheres)")
    axes[0].set_ylabel("height z [mm]")
    top = max(_case_value(r.case, "geometry.height_m", 0.24) for r in usable)
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.set_ylim(0, min(top, 0.12) * 1e3)
    axes[1].legend(fontsize=7)
    _write_csv(out / "fig2_temperature_profiles.csv",
               ["run", "from_s", "to_s", "z_m", "gas_temperature_k", "particle_temperature_k"],
               rows)
    _save(fig, out, "fig2_temperature_profiles", written)


def fig3_agglomerate_count(runs, out, written):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    rows = []
    for run in runs:
        on = run.gas_on()
        t = run.time[on]
        n = run.timeseries["agglomerate_count"][on]
        ax.plot(t, n, label=run.label)
        rows += [(run.key, f"{a:.4f}", int(b)) for a, b in zip(t, n)]
    ax.set_xlabel("time since gas-on [s]")
    ax.set_ylabel("agglomerates (≥ 2 spheres)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    _write_csv(out / "fig3_agglomerate_count.csv", ["run", "time_s", "agglomerate_count"], rows)
    _save(fig, out, "fig3_agglomerate_count", written)


def fig4_mass_distribution(runs, out, at, written):
    usable = [r for r in runs if "agglomerate_mass" in r.distributions]
    if not usable:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    rows = []
    for run in usable:
        edges, counts = run.distributions["agglomerate_mass"]
        k = run.frame_at(at)
        c = counts[min(k, counts.shape[0] - 1)]
        x = _centres(edges)
        ax.step(x, np.where(c > 0, c, np.nan), where="mid", label=_at_label(run, k, at))
        rows += _bin_rows((run.key, f"{run.time[k]:.4f}"), edges, c)
    ax.set_xscale("log")
    _log_y(ax)
    ax.set_xlabel("agglomerate mass [kg] (a 1 mm sphere: 4.8e-7 kg)")
    ax.set_ylabel(f"agglomerates at t = {at:g} s")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    _write_csv(out / "fig4_mass_distribution.csv",
               ["run", "time_s", "mass_low_kg", "mass_high_kg", "count"], rows)
    _save(fig, out, "fig4_mass_distribution", written)


def fig5_force_distributions(runs, out, at, written):
    usable = [r for r in runs if "cohesion_force" in r.distributions]
    if not usable:
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    rows = []
    for run in usable:
        k = run.frame_at(at)
        edges, cohesion = run.distributions["cohesion_force"]
        c = cohesion[min(k, cohesion.shape[0] - 1)]
        axes[0].step(_centres(edges), c, where="mid", label=_at_label(run, k, at))
        rows += _bin_rows((run.key, "cohesion", f"{run.time[k]:.4f}"), edges, c)
        if "repulsion_force" in run.distributions:
            edges, repulsion = run.distributions["repulsion_force"]
            r = repulsion[: k + 1].sum(axis=0)
            axes[1].step(_centres(edges), r, where="mid", label=_at_label(run, k, at))
            rows += _bin_rows((run.key, "repulsion", f"{run.time[k]:.4f}"), edges, r)
    axes[0].set_title(f"cohesion of the bridged contacts at t = {at:g} s", fontsize=9)
    axes[1].set_title(f"repulsion f_rep,max of the contacts judged up to t = {at:g} s",
                      fontsize=9)
    for ax in axes:
        ax.set_xscale("log")
        _log_y(ax)
        ax.set_xlabel("force [N]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("contacts")
    axes[1].legend(fontsize=7)
    _write_csv(out / "fig5_force_distributions.csv",
               ["run", "force", "time_s", "force_low_n", "force_high_n", "count"], rows)
    _save(fig, out, "fig5_force_distributions", written)


def fig6_contact_time(runs, out, at, window, written):
    usable = [r for r in runs if "contact_time" in r.distributions]
    if not usable:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    rows = []
    for run in usable:
        edges, counts = run.distributions["contact_time"]
        k = run.frame_at(at)
        t_hi = run.time[k]
        pick = (run.time[: counts.shape[0]] > t_hi - window) & (run.time[: counts.shape[0]] <= t_hi)
        c = counts[pick].sum(axis=0)
        ax.step(_centres(edges), c, where="mid", label=_at_label(run, k, at))
        rows += _bin_rows((run.key, f"{t_hi - window:.4f}", f"{t_hi:.4f}"), edges, c)
    ax.set_xscale("log")
    _log_y(ax)
    ax.set_xlabel("contact time [s]")
    ax.set_ylabel(f"contacts ended in the {window:g} s up to t = {at:g} s")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    _write_csv(out / "fig6_contact_time.csv",
               ["run", "from_s", "to_s", "time_low_s", "time_high_s", "count"], rows)
    _save(fig, out, "fig6_contact_time", written)


def fig7_fluidization(runs, out, written):
    usable = [r for r in runs if "pressure_drop_ratio" in r.timeseries]
    if not usable:
        return
    panels = [("pressure_drop_ratio", "ΔP / (W/A)"), ("bubble_fraction", "bubble fraction"),
              ("defluidization_index", "defluidization index")]
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    rows = []
    for run in usable:
        on = run.gas_on()
        t = run.time[on]
        values = [run.timeseries.get(name, np.full(len(run.time), np.nan))[on]
                  for name, _ in panels]
        for ax, v in zip(axes, values):
            ax.plot(t, v, lw=0.8, label=run.label)
        rows += [(run.key, f"{a:.4f}", *(f"{v[i]:.5g}" for v in values))
                 for i, a in enumerate(t)]
    for ax, (_, label) in zip(axes, panels):
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[2].axhline(0.5, color="k", ls=":", lw=0.8)
    axes[2].set_xlabel("time since gas-on [s]")
    axes[0].legend(fontsize=7)
    _write_csv(out / "fig7_fluidization.csv",
               ["run", "time_s", "pressure_drop_ratio", "bubble_fraction",
                "defluidization_index"], rows)
    _save(fig, out, "fig7_fluidization", written)


# ---------------------------------------------------------------------------------------------
# Command


def fetch_job(job_id: str, server: Optional[str], token: Optional[str], into: Path) -> Path:
    """Downloads a job's results.h5 through the client; returns its folder."""
    from hotbed.client import Client
    folder = into / job_id
    folder.mkdir(parents=True, exist_ok=True)
    with Client(server, token) as client:
        client.fetch(job_id, folder, names=["results.h5"])
    return folder


def is_job_id(text: str) -> bool:
    return len(text) == 18 and text.startswith("j-") and all(c in "0123456789abcdef"
                                                            for c in text[2:])


def report(inputs, out, *, server=None, token=None, snapshot_times=(6.0, 12.0, 30.0),
           profile_window=1.0, profile_time=None, mass_time=20.0, force_time=20.0, contact_time_at=15.0,
           contact_window=1.0, cache=None) -> list:
    """Writes every figure the inputs hold data for into `out`; returns the files written."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs = []
    for item in inputs:
        if is_job_id(str(item)) and not Path(item).exists():
            if not server:
                raise ValueError(f"{item}: a job id needs --server")
            item = fetch_job(str(item), server, token, Path(cache or out / "fetched"))
        runs.append(load_run(item))
    if not runs:
        raise ValueError("no inputs")
    written = []
    fig1_snapshots(runs, out, snapshot_times, written)
    fig2_temperature_profiles(runs, out, profile_window, written, profile_time)
    fig3_agglomerate_count(runs, out, written)
    fig4_mass_distribution(runs, out, mass_time, written)
    fig5_force_distributions(runs, out, force_time, written)
    fig6_contact_time(runs, out, contact_time_at, contact_window, written)
    fig7_fluidization(runs, out, written)
    gas_slices(runs, out, written)
    return written


def _times(text: str) -> tuple:
    try:
        return tuple(float(t) for t in text.split(",") if t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated seconds, got {text!r}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m hotbed.report",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+", help="results folders, results.h5 files or job ids")
    parser.add_argument("-o", "--output", required=True, help="folder for the PNG and CSV files")
    parser.add_argument("--server", default=os.environ.get("HOTBED_SERVER"),
                        help="server address, for job ids (default $HOTBED_SERVER)")
    parser.add_argument("--token", default=os.environ.get("HOTBED_TOKEN"))
    parser.add_argument("--snapshot-times", type=_times, default=(6.0, 12.0, 30.0),
                        help="Fig. 1 times [s], comma-separated (default 6,12,30)")
    parser.add_argument("--profile-window", type=float, default=1.0,
                        help="Fig. 2: average over the last this many seconds (default 1)")
    parser.add_argument("--profile-time", type=float, default=None,
                        help="Fig. 2: average up to this time [s] instead of each run's end")
    parser.add_argument("--mass-time", type=float, default=20.0, help="Fig. 4 time [s]")
    parser.add_argument("--force-time", type=float, default=20.0, help="Fig. 5 time [s]")
    parser.add_argument("--contact-time-at", type=float, default=15.0, help="Fig. 6 time [s]")
    parser.add_argument("--window", type=float, default=1.0,
                        help="Fig. 6: contacts ended in this many seconds up to its time")
    args = parser.parse_args(argv)
    try:
        written = report(args.inputs, args.output, server=args.server, token=args.token,
                         snapshot_times=args.snapshot_times, profile_window=args.profile_window,
                         profile_time=args.profile_time,
                         mass_time=args.mass_time, force_time=args.force_time,
                         contact_time_at=args.contact_time_at, contact_window=args.window)
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
